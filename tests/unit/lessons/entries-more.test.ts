// The entry exercises of quaternion-algebra, quaternion-rotation (p′), quaternion-matrix (q from M),
// barr, ffd and effd, against references that do not use the code their right answers call:
// Hamilton's i, j, k table, Rodrigues' formula, finite differences, tangents kept perpendicular,
// the box rebuilt from (r, s, t), the binomial formula, the count of merged nodes, atan2 in degrees.
// And their givens are what their text says: numbers a student computes by hand.
import { describe, expect, it } from 'vitest';
import type { EntryExerciseSpec, Givens } from '../../../src/kit/exercises';
import { seededGivens } from '../../../src/kit/answers/seed';
import { fromMatrix, toMatrix } from '../../../src/math/quaternion';
import { linearProfile, taperJacobian, twist } from '../../../src/math/barr';
import { transformVec3 } from '../../../src/math/mat3';
import type { Quat, Vec3 } from '../../../src/math/types';
import { entries as algebra } from '../../../lessons/quaternion-algebra/entries';
import { entries as rotation } from '../../../lessons/quaternion-rotation/entries';
import { entries as matrix } from '../../../lessons/quaternion-matrix/entries';
import { entries as barr } from '../../../lessons/barr/entries';
import { entries as ffd } from '../../../lessons/ffd/entries';
import { entries as effd } from '../../../lessons/effd/entries';

const SEEDS = Array.from({ length: 100 }, (_, k) => `seed-${k}`);
const find = (list: readonly EntryExerciseSpec[], id: string) => list.find((e) => e.id === id)!;
/** Every seed's givens and right answer. */
const drawn = (e: EntryExerciseSpec) => SEEDS.map((s) => {
  const g = seededGivens(s, e.id, e.given);
  return { g, right: e.right(g) };
});
const close = (a: readonly number[], b: readonly number[], eps = 1e-9) => {
  expect(a.length).toBe(b.length);
  a.forEach((x, i) => expect(x).toBeCloseTo(b[i]!, -Math.log10(eps)));
};
const dot = (a: Vec3, b: Vec3) => a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
const crossOf = (a: Vec3, b: Vec3): Vec3 => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const quat = (g: Givens, n: string): Quat => [g[`${n}0`]!, g[`${n}1`]!, g[`${n}2`]!, g[`${n}3`]!];

describe('quaternion-algebra', () => {
  // the slide's rules: ii = jj = kk = −1, ij = k, jk = i, ki = j, and the other orders negated; basis 1, i, j, k
  const TABLE: readonly (readonly [number, number])[][] = [
    [[1, 0], [1, 1], [1, 2], [1, 3]],
    [[1, 1], [-1, 0], [1, 3], [-1, 2]],
    [[1, 2], [-1, 3], [-1, 0], [1, 1]],
    [[1, 3], [1, 2], [-1, 1], [-1, 0]],
  ];
  const byTable = (p: Quat, q: Quat) => {
    const out = [0, 0, 0, 0];
    for (let a = 0; a < 4; a++) for (let b = 0; b < 4; b++) out[TABLE[a]![b]![1]] += TABLE[a]![b]![0] * p[a]! * q[b]!;
    return out;
  };
  it('pq-by-hand: pq by the i, j, k table, small integers, p⃗ ∧ q⃗ ≠ 0 and pq neither real nor pure', () => {
    for (const { g, right } of drawn(find(algebra, 'pq-by-hand'))) {
      const [p, q] = [quat(g, 'p'), quat(g, 'q')];
      for (const x of [...p, ...q]) expect([-2, -1, 0, 1, 2]).toContain(x);
      close(right, byTable(p, q));
      expect(byTable(q, p).some((x, i) => Math.abs(x - right[i]!) > 0.5)).toBe(true);
      expect(right[0]).not.toBe(0);
      expect(right.slice(1).some((x) => x !== 0)).toBe(true);
    }
  });
  it('inverse-by-hand: q q⁻¹ = q⁻¹ q = [1, (0, 0, 0)], q⃗ ≠ 0', () => {
    for (const { g, right } of drawn(find(algebra, 'inverse-by-hand'))) {
      const q = quat(g, 'q');
      expect(q.slice(1).some((x) => x !== 0)).toBe(true);
      close(byTable(q, right as unknown as Quat), [1, 0, 0, 0]);
      close(byTable(right as unknown as Quat, q), [1, 0, 0, 0]);
    }
  });
});

describe('quaternion-rotation: rotate-by-hand', () => {
  it('p′ is Rodrigues’ rotation of p, integers, p off the axis, not (1, 1, 1)', () => {
    for (const { g, right } of drawn(find(rotation, 'rotate-by-hand'))) {
      const axis: Vec3 = [g.ax!, g.ay!, g.az!];
      const l = Math.hypot(...axis);
      const u: Vec3 = [axis[0] / l, axis[1] / l, axis[2] / l];
      const p: Vec3 = [g.px!, g.py!, g.pz!];
      const t = (g.theta! * Math.PI) / 180;
      const uxp = crossOf(u, p);
      const k = dot(u, p) * (1 - Math.cos(t));
      close(right, [0, 1, 2].map((i) => p[i]! * Math.cos(t) + uxp[i]! * Math.sin(t) + u[i]! * k));
      for (const x of right) expect(Math.abs(x - Math.round(x))).toBeLessThan(1e-9);
      expect(Math.hypot(...crossOf(u, p))).toBeGreaterThan(0);
      expect(p).not.toEqual([1, 1, 1]);
    }
  });
});

describe('quaternion-matrix: q-from-m', () => {
  it('M of the answer is the given M; the four cases all come up', () => {
    const pivots = new Set<string>();
    for (const { g, right } of drawn(find(matrix, 'q-from-m'))) {
      const m = toMatrix(right as unknown as Quat);
      for (let r = 1; r <= 3; r++) for (let c = 1; c <= 3; c++) expect(m[(c - 1) * 4 + (r - 1)]).toBeCloseTo(g[`M${r}${c}`]!, 12);
      expect(Math.hypot(...right)).toBeCloseTo(1, 12);
      const M4 = new Float64Array(16);
      for (let r = 1; r <= 3; r++) for (let c = 1; c <= 3; c++) M4[(c - 1) * 4 + (r - 1)] = g[`M${r}${c}`]!;
      M4[15] = 1;
      pivots.add(fromMatrix(M4)!.pivot);
    }
    expect([...pivots].sort()).toEqual(['M11', 'M22', 'M33', 'trace']);
  });
});

describe('barr', () => {
  it('j-by-hand: J is the twist’s derivative (central differences), θ a multiple of 45°', () => {
    for (const { g, right } of drawn(find(barr, 'j-by-hand'))) {
      expect(((g.a! * g.z!) % 45 + 45) % 45).toBe(0);
      const theta = linearProfile(0, (g.a! * Math.PI) / 180);
      const P: Vec3 = [g.x!, g.y!, g.z!];
      const h = 1e-6;
      for (let c = 0; c < 3; c++) {
        const plus = [...P] as [number, number, number], minus = [...P] as [number, number, number];
        plus[c] += h;
        minus[c] -= h;
        const [a, b] = [twist(plus, theta), twist(minus, theta)];
        for (let r = 0; r < 3; r++) expect(right[c * 3 + r]).toBeCloseTo((a[r]! - b[r]!) / (2 * h), 6);
      }
    }
  });
  it('n-by-hand: N is perpendicular to the deformed face (J t for every tangent t ⊥ n), outward, and det(J)·J⁻ᵀ n', () => {
    for (const { g, right } of drawn(find(barr, 'n-by-hand'))) {
      const n: Vec3 = [g.nx!, g.ny!, g.nz!];
      const P: Vec3 = [g.x!, g.y!, g.z!];
      // P on the face: the plane n·P = 0.5 (a side) or z = 2 (the top)
      expect(dot(n, P)).toBeCloseTo(n[2] === 1 ? 2 : 0.5, 12);
      const J = taperJacobian(P, linearProfile(1, g.a!));
      const N = right as unknown as Vec3;
      const axes: Vec3[] = [[1, 0, 0], [0, 1, 0], [0, 0, 1]];
      const tangents = axes.map((e) => crossOf(n, e)).filter((t) => Math.hypot(...t) > 0);
      for (const t of tangents) expect(dot(N, transformVec3(J, t))).toBeCloseTo(0, 12);
      expect(dot(N, n)).toBeGreaterThan(0);
      // det J = r² for the taper, and N·(J n) = det(J)·(n·n)
      const r = 1 + g.a! * g.z!;
      expect(dot(N, transformVec3(J, n))).toBeCloseTo(r * r, 12);
    }
  });
});

describe('ffd', () => {
  it('rst-by-hand: X0 + rR + sS + tT gives X back, r, s, t quarters', () => {
    for (const { g, right } of drawn(find(ffd, 'rst-by-hand'))) {
      const [r, s, t] = right as [number, number, number];
      for (const u of right) expect([0.25, 0.5, 0.75].some((q) => Math.abs(q - u) < 1e-12)).toBe(true);
      close([g.x0! + r * g.Rx! + s * g.Sx!, g.y0! + s * g.Sy!, g.z0! + t * g.Tz!], [g.x!, g.y!, g.z!]);
    }
  });
  it('w-by-hand: the binomial formula, at least 0.01', () => {
    const fact = (n: number): number => (n <= 1 ? 1 : n * fact(n - 1));
    const B = (n: number, i: number, u: number) => (fact(n) / (fact(i) * fact(n - i))) * u ** i * (1 - u) ** (n - i);
    for (const { g, right } of drawn(find(ffd, 'w-by-hand'))) {
      expect(right[0]).toBeCloseTo(B(g.l!, g.i!, g.r!) * B(g.m!, g.j!, g.s!) * B(g.n!, g.k!, g.t!), 12);
      expect(right[0]).toBeGreaterThanOrEqual(0.01);
    }
  });
});

describe('effd', () => {
  it('handles-by-hand: l nodes around (the seam), l·m off the axis and one on it at each of the n + 1 levels; never the page’s 68', () => {
    for (const { g, right } of drawn(find(effd, 'handles-by-hand'))) {
      expect(right).toEqual([(g.l! * g.m! + 1) * (g.n! + 1)]);
      expect(right[0]).not.toBe(68);
    }
  });
  it('cylinder-by-hand: r the angle in degrees over 360, s the distance over 1.2, t the height over 2; never on the seam', () => {
    for (const { g, right } of drawn(find(effd, 'cylinder-by-hand'))) {
      const deg = ((Math.atan2(g.y!, g.x!) * 180) / Math.PI + 360) % 360;
      expect(deg % 45).toBeCloseTo(0, 9);
      close(right, [deg / 360, Math.hypot(g.x!, g.y!) / 1.2, g.z! / 2]);
      expect(right[0]).toBeGreaterThan(0);
      expect(right[1]).toBeLessThanOrEqual(1 + 1e-12);
    }
  });
});
