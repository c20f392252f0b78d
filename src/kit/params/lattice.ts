/**
 * The lattice kind: the moved control points of an FFD or EFFD lattice, written
 * `P=i,j,k,dx,dy,dz;i,j,k,dx,dy,dz` (DESIGN.md, page contract): indices from 0, each point's
 * displacement from its rest position (X0 + (i/l)R + (j/m)S + (k/n)T for a box), in world units.
 * Only moved points are listed, so the rest lattice is the empty text and a URL stays short.
 *
 * The value is a list of moves sorted by (i, j, k), one per point, none of them zero: two lists
 * that move the lattice alike are the same list. Fitting a candidate:
 * - an entry that is not six numbers, or whose indices are not integers in [0, maxIndex], is
 *   dropped with an 'invalid' notice;
 * - a component beyond ±range is clamped ('clamped'), every component snapped onto the step grid;
 * - of two entries naming the same point, the last one counts (as the last drag would);
 * - an entry that comes out zero is the point at rest, so it is left out.
 * A text none of whose entries can be read takes the default.
 *
 * The kind knows neither the lattice's degrees (l, m, n are other parameters) nor which points
 * a lesson merges: dropping points beyond the current degrees and writing a merged point under
 * one name are the lesson's `derive`. The facade (../params.ts) does not re-export its builder
 * `lattice()`: the lessons that declare a lattice import it from this module, so only their
 * pages hold the lattice's editor.
 */
import type { Vec3 } from '../../math/types';
import { shortest } from '../format';
import { buildLatticeControl } from '../dom/lattice-control';
import type { Label, ParamKind, Status } from './kind';
import { fitNumber, MAX_NUMBER_TEXT, rangeProblem, readNumber } from './numeric';
import { freezeMoves, latticeSpec, type LatticeMove, type LatticeMoves, type LatticeSpec } from './lattice-spec';
import { checked } from './registry';

export { latticeMoveAt, latticeSpec, withLatticeMove, type LatticeMove, type LatticeMoves, type LatticeSpec } from './lattice-spec';

// One entry brought onto the spec, or null when it is not a point of this lattice.
function fitMove(spec: LatticeSpec, entry: unknown): { move: LatticeMove; clamped: boolean } | null {
  if (typeof entry !== 'object' || entry === null) return null;
  const { i, j, k, d } = entry as { i?: unknown; j?: unknown; k?: unknown; d?: unknown };
  const indices = [i, j, k];
  if (!indices.every((x, a) => typeof x === 'number' && Number.isInteger(x) && x >= 0 && x <= spec.maxIndex[a]!)) return null;
  if (!Array.isArray(d) || d.length !== 3) return null;
  // a loop, not map/some: a lesson's derive hands in dozens of moves on every slider tick
  const dd: number[] = [];
  let clamped = false;
  for (const x of d) {
    const part = fitNumber(x, -spec.range, spec.range, spec.step, false);
    if (part === null) return null;
    dd.push(part.value);
    clamped ||= part.clamped;
  }
  return { move: { i: i as number, j: j as number, k: k as number, d: dd as unknown as Vec3 }, clamped };
}

const sameMoves = (a: unknown, b: unknown): boolean =>
  Array.isArray(a) && Array.isArray(b) && a.length === b.length &&
  (a as LatticeMove[]).every((m, n) => {
    const o = (b as LatticeMove[])[n]!;
    return m.i === o.i && m.j === o.j && m.k === o.k && m.d.every((x, c) => x === o.d[c]);
  });

export const latticeKind: ParamKind<LatticeSpec> = {
  check(spec) {
    if (!spec.maxIndex.every((m) => Number.isInteger(m) && m >= 1)) return 'maxIndex holds three integers ≥ 1';
    if (!(Number.isInteger(spec.maxMoves) && spec.maxMoves >= 1)) return 'maxMoves must be an integer ≥ 1';
    return rangeProblem([-spec.range], [spec.range], spec.step) ?? (spec.range > 0 ? null : 'range must be > 0');
  },
  read(spec, text) {
    if (text.length > spec.maxMoves * 6 * MAX_NUMBER_TEXT) return undefined;
    // Unreadable entries become entries no point matches, so that `fit` drops them and says so.
    return text
      .split(';')
      .filter((entry) => entry.trim() !== '')
      .map((entry) => {
        const xs = entry.split(',').map((x) => readNumber(x) ?? NaN);
        return xs.length === 6 ? { i: xs[0], j: xs[1], k: xs[2], d: xs.slice(3) } : null;
      });
  },
  fit(spec, value) {
    const invalid = { value: spec.default, status: 'invalid' as const };
    if (!Array.isArray(value)) return invalid;
    const byPoint = new Map<string, LatticeMove>();
    let status: Status = 'ok';
    for (const entry of value as unknown[]) {
      const fitted = fitMove(spec, entry);
      if (fitted === null) {
        status = 'invalid';
        continue;
      }
      if (fitted.clamped && status === 'ok') status = 'clamped';
      const key = `${fitted.move.i},${fitted.move.j},${fitted.move.k}`;
      byPoint.delete(key); // the last entry for a point counts
      byPoint.set(key, fitted.move);
    }
    const moves = [...byPoint.values()].filter((m) => m.d.some((x) => x !== 0));
    if (moves.length > spec.maxMoves) {
      status = 'invalid';
      moves.splice(0, moves.length - spec.maxMoves); // keep the latest ones
    }
    if (value.length > 0 && byPoint.size === 0) return invalid;
    return { value: freezeMoves(moves), status };
  },
  write: (_spec, value) => value.map((m) => [m.i, m.j, m.k, ...m.d].map((x) => shortest(x)).join(',')).join(';'),
  // commas and semicolons stay readable (`P=1,2,0,0,0,0.5;3,3,3,0.1,0,0`)
  encode: (text) => encodeURIComponent(text).replace(/%2C/gi, ',').replace(/%3B/gi, ';'),
  same: sameMoves,
  control: (spec, ctx) => buildLatticeControl(spec, ctx, latticeKind),
};

/**
 * The moved control points of a lattice, `P=i,j,k,dx,dy,dz;…` in the URL (indices from 0, each
 * point's displacement from its rest position); only moved points are listed, sorted, none zero.
 * `maxIndex` bounds i, j, k; each component lies in [−range, range] on the step grid.
 * @example lattice('P', { fr: 'Points de contrôle', en: 'Control points' }, { maxIndex: [5, 5, 5], range: 10, step: 0.001 })
 * @throws RangeError on an invalid declaration (maxIndex not integers ≥ 1, a bad range or step, a default that is not a valid lattice)
 */
export function lattice<N extends string>(
  name: N,
  label: Label,
  o: { maxIndex: readonly [number, number, number]; range: number; step: number; maxMoves?: number; default?: LatticeMoves },
): LatticeSpec<N> {
  return checked(latticeKind, latticeSpec(name, label, o));
}
