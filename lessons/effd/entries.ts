/**
 * effd's entry exercises (typed answers, src/kit/answers/), loaded with the lesson's text
 * (`LessonSpec.entries`): their givens, right answers and likely mistakes. Nothing here is
 * imported by lesson.ts: the page loads it with the text, not with the 3D view.
 */
import type { EntryExerciseSpec, Givens } from '../../src/kit/exercises';
import { answerSpec } from '../../src/kit/answers/check';
import { createCylindricalLattice, cylindricalLocalCoords, handleCount } from '../../src/math/effd';
import type { Vec3 } from '../../src/math/types';

/** The lesson's cylinder: base centre at the origin, radius ρ_max = 1.2, height H = 2 (lattice.ts). */
const RADIUS = 1.2;
const HEIGHT = 2;

/**
 * Points of the cylinder at an angle θ that is a multiple of 45° (never 0: r = 0 is the seam, and
 * the page's probe (1, 0, 1)), at a distance from the axis read off by hand.
 */
const DIRECTIONS: readonly { theta: number; at: (a: number) => readonly [number, number]; sizes: readonly number[] }[] = [
  { theta: 45, at: (a) => [a, a], sizes: [0.3, 0.6] },
  { theta: 90, at: (a) => [0, a], sizes: [0.3, 0.6, 0.9, 1.2] },
  { theta: 135, at: (a) => [-a, a], sizes: [0.3, 0.6] },
  { theta: 180, at: (a) => [-a, 0], sizes: [0.3, 0.6, 0.9, 1.2] },
  { theta: 225, at: (a) => [-a, -a], sizes: [0.3, 0.6] },
  { theta: 270, at: (a) => [0, -a], sizes: [0.3, 0.6, 0.9, 1.2] },
  { theta: 315, at: (a) => [a, -a], sizes: [0.3, 0.6] },
];

const rest = (g: Givens) => createCylindricalLattice([0, 0, 0], RADIUS, HEIGHT, g.l!, g.m!, g.n!);

export const entries: readonly EntryExerciseSpec[] = [
  {
    // the handles: (l + 1)(m + 1)(n + 1) nodes, the seam P_ljk = P_0jk and every level of the axis merged
    id: 'handles-by-hand',
    kind: 'entry',
    quantity: 'handles',
    answer: answerSpec('number', 1, 0),
    given: (d) => {
      // not the page's own lattice, l = 8, m = 2, n = 3 (exercise 3 asks its count)
      for (let tries = 0; tries < 64; tries++) {
        const g = { l: d.pick([4, 6, 8, 12]), m: d.int(1, 3), n: d.int(1, 4) };
        if (!(g.l === 8 && g.m === 2 && g.n === 3)) return g;
      }
      return { l: 6, m: 2, n: 3 };
    },
    givenSymbols: { l: { symbol: 'l', unit: '' }, m: { symbol: 'm', unit: '' }, n: { symbol: 'n', unit: '' } },
    right: (g) => [handleCount(rest(g))],
    mistakes: [],
  },
  {
    // the cylindrical parameters (lesson's "Une grille cylindrique"): r = θ/2π, s = ρ/ρ_max, t = z/H
    id: 'cylinder-by-hand',
    kind: 'entry',
    quantity: 'rst',
    answer: answerSpec('vector', 3, 0.002),
    given: (d) => {
      const dir = d.pick(DIRECTIONS);
      const [x, y] = dir.at(d.pick(dir.sizes));
      return { x, y, z: d.pick([0.5, 1, 1.5]) };
    },
    givenSymbols: { x: { symbol: 'x', unit: '' }, y: { symbol: 'y', unit: '' }, z: { symbol: 'z', unit: '' } },
    right: (g) => Array.from(cylindricalLocalCoords(rest({ l: 8, m: 2, n: 3 }), [g.x!, g.y!, g.z!] as Vec3) ?? [0, 0, 0]),
    mistakes: [
      // r = θ/2π with θ in degrees
      {
        name: 'degrees',
        answer: (r) => [r[0]! * 360 / (2 * Math.PI), r[1]!, r[2]!],
      },
    ],
  },
];
