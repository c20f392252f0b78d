/**
 * ffd's entry exercises (typed answers, src/kit/answers/), loaded with the lesson's text
 * (`LessonSpec.entries`): their givens, right answers and likely mistakes. Nothing here is
 * imported by lesson.ts: the page loads it with the text, not with the 3D view.
 */
import type { EntryExerciseSpec, Givens } from '../../src/kit/exercises';
import { answerSpec } from '../../src/kit/answers/check';
import { bernstein, createLattice, localCoords } from '../../src/math/ffd';
import type { Vec3 } from '../../src/math/types';

/** Quarters: r, s, t, so that X and every Bernstein factor can be written by hand. */
const QUARTERS = [0.25, 0.5, 0.75] as const;

/**
 * A box X0 + rR + sS + tT with R along x, T along z and S leaning in the x–y plane (S_x ≠ 0 makes
 * the slide's cross products needed: r is not (x − x0)/R_x then); lengths unlike the page's default box.
 */
const frameOf = (g: Givens) => ({
  X0: [g.x0!, g.y0!, g.z0!] as Vec3, R: [g.Rx!, 0, 0] as Vec3, S: [g.Sx!, g.Sy!, 0] as Vec3, T: [0, 0, g.Tz!] as Vec3,
});

export const entries: readonly EntryExerciseSpec[] = [
  {
    // the slide's "Calcul des paramètres 0 ≤ (r, s, t) ≤ 1": r = (S∧T)·(X − X0) / R·(S∧T), and so on
    id: 'rst-by-hand',
    kind: 'entry',
    quantity: 'rst',
    answer: answerSpec('vector', 3, 0.002),
    given: (d) => {
      const g = { x0: d.int(-2, 0), y0: d.int(-2, 0), z0: d.int(-1, 0), Rx: d.pick([2, 4]), Sx: d.pick([-1, 0, 1, 2]), Sy: d.pick([2, 4]), Tz: d.pick([1, 2]) };
      const [r, s, t] = [d.pick(QUARTERS), d.pick(QUARTERS), d.pick(QUARTERS)];
      // X = X0 + rR + sS + tT, written out: r, s, t themselves are not among the givens
      return { ...g, x: g.x0 + r * g.Rx + s * g.Sx, y: g.y0 + s * g.Sy, z: g.z0 + t * g.Tz };
    },
    givenSymbols: {
      x0: { symbol: 'x₀', unit: '' }, y0: { symbol: 'y₀', unit: '' }, z0: { symbol: 'z₀', unit: '' },
      Rx: { symbol: 'R_x', unit: '' }, Sx: { symbol: 'S_x', unit: '' }, Sy: { symbol: 'S_y', unit: '' }, Tz: { symbol: 'T_z', unit: '' },
      x: { symbol: 'x', unit: '' }, y: { symbol: 'y', unit: '' }, z: { symbol: 'z', unit: '' },
    },
    right: (g) => {
      const f = frameOf(g);
      return Array.from(localCoords(createLattice(f.X0, f.R, f.S, f.T, 1, 1, 1), [g.x!, g.y!, g.z!]) ?? [0, 0, 0]);
    },
    // X0 − X for X − X0 (written here, not kit's generic.negated: its module brings the 4×4 inverse to this page, near its JS budget)
    mistakes: [{ name: 'negated', answer: (r) => r.map((x) => -x) }],
  },
  {
    // one control point's weight at (r, s, t): B_l,i(r)·B_m,j(s)·B_n,k(t) (slide "Calcul de déformation")
    id: 'w-by-hand',
    kind: 'entry',
    quantity: 'w',
    answer: answerSpec('number', 1, 0.0005),
    given: (d) => {
      // a weight of at least 0.01: one worth computing, and never the page's small weight of P₃₀₃
      for (let tries = 0; tries < 64; tries++) {
        const [l, m, n] = [d.int(1, 3), d.int(1, 3), d.int(1, 3)];
        const g = { l, m, n, i: d.int(0, l), j: d.int(0, m), k: d.int(0, n), r: d.pick(QUARTERS), s: d.pick(QUARTERS), t: d.pick(QUARTERS) };
        if (weightOf(g) >= 0.01) return g;
      }
      return { l: 2, m: 3, n: 1, i: 1, j: 2, k: 0, r: 0.5, s: 0.25, t: 0.75 };
    },
    givenSymbols: {
      l: { symbol: 'l', unit: '' }, m: { symbol: 'm', unit: '' }, n: { symbol: 'n', unit: '' },
      i: { symbol: 'i', unit: '' }, j: { symbol: 'j', unit: '' }, k: { symbol: 'k', unit: '' },
      r: { symbol: 'r', unit: '' }, s: { symbol: 's', unit: '' }, t: { symbol: 't', unit: '' },
    },
    right: (g) => [weightOf(g)],
    mistakes: [],
  },
];

function weightOf(g: Givens): number {
  return bernstein(g.l!, g.i!, g.r!) * bernstein(g.m!, g.j!, g.s!) * bernstein(g.n!, g.k!, g.t!);
}
