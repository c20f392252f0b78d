/**
 * Hamilton's rules as data (slide "Quaternions : Définition"): the product of two basis units
 * e_r e_c for r, c ∈ {1, i, j, k}, as the slide writes them:
 *   i² = j² = k² = −1,  ij = −ji = k,  jk = −kj = i,  ki = −ik = j.
 * Row = left factor, column = right factor (the product is not commutative).
 * Pure: no DOM. The page's multiplication table (table.ts) draws this, and the unit tests
 * rebuild the product pq from these sixteen cells alone, independently of src/math's `mul`.
 */
import type { Quat } from '../../src/math/types';

/** A basis unit by its index in [q0, q1, q2, q3]: 0 = 1, 1 = i, 2 = j, 3 = k. */
export type Unit = 0 | 1 | 2 | 3;

/** The names of the units as the slides write them. */
export const UNIT_NAMES = ['1', 'i', 'j', 'k'] as const;

/** e_r e_c = sign · e_unit. */
export interface UnitProduct {
  readonly sign: 1 | -1;
  readonly unit: Unit;
}

const u = (sign: 1 | -1, unit: Unit): UnitProduct => Object.freeze({ sign, unit });

/** TABLE[r][c] = e_r e_c, written out from the slide's rules (no formula behind it). */
export const TABLE: readonly (readonly UnitProduct[])[] = Object.freeze([
  //  ·1          ·i          ·j          ·k
  [u(1, 0), u(1, 1), u(1, 2), u(1, 3)], // 1·
  [u(1, 1), u(-1, 0), u(1, 3), u(-1, 2)], // i·   ii = −1, ij = k, ik = −j
  [u(1, 2), u(-1, 3), u(-1, 0), u(1, 1)], // j·   ji = −k, jj = −1, jk = i
  [u(1, 3), u(1, 2), u(-1, 1), u(-1, 0)], // k·   ki = j, kj = −i, kk = −1
].map((row) => Object.freeze(row)));

/** The name of sign·unit: `k`, `−j`, `−1`. */
export function unitText(p: UnitProduct): string {
  return `${p.sign < 0 ? '\u2212' : ''}${UNIT_NAMES[p.unit]}`;
}

/** Which of the slide's rules a cell is: its id names a text in the table module. */
export type RuleId = 'neutral' | 'square' | 'pair';

export function ruleOf(r: Unit, c: Unit): RuleId {
  if (r === 0 || c === 0) return 'neutral';
  return r === c ? 'square' : 'pair';
}

/**
 * One cell's contribution to the product pq: p_r q_c · e_r e_c = (sign · p_r q_c) e_unit.
 */
export function term(p: Quat, q: Quat, r: Unit, c: Unit): { value: number; unit: Unit } {
  const t = TABLE[r]![c]!;
  return { value: t.sign * p[r] * q[c], unit: t.unit };
}

/** The cells (r, c) whose product falls on `unit`, in row order: four of them for each unit. */
export function cellsOf(unit: Unit): readonly (readonly [Unit, Unit])[] {
  const cells: [Unit, Unit][] = [];
  for (let r = 0; r < 4; r++) for (let c = 0; c < 4; c++) if (TABLE[r]![c]!.unit === unit) cells.push([r as Unit, c as Unit]);
  return cells;
}

/** pq by expanding (Σ p_r e_r)(Σ q_c e_c) over the sixteen cells: Hamilton's rules and nothing else. */
export function tableProduct(p: Quat, q: Quat): Quat {
  const out = [0, 0, 0, 0];
  for (let r = 0; r < 4; r++) {
    for (let c = 0; c < 4; c++) {
      const t = term(p, q, r as Unit, c as Unit);
      out[t.unit]! += t.value;
    }
  }
  return out as unknown as Quat;
}
