// The entry exercises of coordinates, homogeneous, frames, camera (R_z), look-at and projection
// (P_d, three-axis M_P): their right answers against the slides' formulas written out by hand
// (not the src/math calls the exercises use), for 1000 seeds each, worked examples with exact
// values, and the givens kept computable by hand (small integers, angles a student knows).
import { describe, expect, it } from 'vitest';
import type { EntryExerciseSpec, Givens } from '../../../src/kit/exercises';
import { seededGivens } from '../../../src/kit/answers/seed';
import { entries as coordinates } from '../../../lessons/coordinates/entries';
import { entries as homogeneous } from '../../../lessons/homogeneous/entries';
import { entries as frames } from '../../../lessons/frames/entries';
import { entries as camera } from '../../../lessons/camera/entries';
import { entries as lookAt } from '../../../lessons/look-at/entries';
import { entries as projection } from '../../../lessons/projection/entries';

const rad = (d: number) => (d * Math.PI) / 180;
const cos = (d: number) => Math.cos(rad(d)), sin = (d: number) => Math.sin(rad(d));
/** Rows as the slide writes them → the flat column-major order of src/math. */
const columnMajor = (rows: number[][]) => rows[0]!.flatMap((_, j) => rows.map((r) => r[j]!));
const byId = (list: readonly EntryExerciseSpec[], id: string) => list.find((e) => e.id === id)!;
const seeds = Array.from({ length: 1000 }, (_, k) => `hand-${k}`);
const givensOf = (e: EntryExerciseSpec) => seeds.map((s) => seededGivens(s, e.id, e.given));

/** Every seed's right answer equals the formula, to 1e-12. */
function agrees(e: EntryExerciseSpec, formula: (g: Givens) => number[]) {
  for (const g of givensOf(e)) {
    const want = formula(g);
    const got = e.right(g);
    expect(got.length, e.id).toBe(want.length);
    got.forEach((x, i) => expect(Math.abs(x - want[i]!), `${e.id} ${JSON.stringify(g)} entry ${i}`).toBeLessThan(1e-12));
  }
}

const KNOWN_ANGLES = new Set([0, 30, 45, 60, 90, 120, 135, 150, 180, -30, -45, -60, -90, -120, -135, -150]);

describe('the new entry exercises compute what the slides say', () => {
  it('coordinates: P = ρ(sin φ cos θ, sin φ sin θ, cos φ), and (ρ, θ, φ) back with θ in (−180°, 180°]', () => {
    agrees(byId(coordinates, 'cartesian-by-hand'), (g) => [g.rho! * sin(g.phi!) * cos(g.theta!), g.rho! * sin(g.phi!) * sin(g.theta!), g.rho! * cos(g.phi!)]);
    const back = byId(coordinates, 'spherical-by-hand');
    for (const g of givensOf(back)) {
      const [rho, theta, phi] = back.right(g);
      expect(rho).toBeCloseTo(Math.hypot(g.x!, g.y!, g.z!), 12);
      expect(KNOWN_ANGLES.has(Math.round(theta!)) && Math.abs(theta! - Math.round(theta!)) < 1e-9 && theta !== 180).toBe(true);
      expect(KNOWN_ANGLES.has(Math.round(phi!)) && Math.abs(phi! - Math.round(phi!)) < 1e-9).toBe(true);
      // and the point comes back from them
      expect(rho! * sin(phi!) * cos(theta!)).toBeCloseTo(g.x!, 12);
      expect(rho! * sin(phi!) * sin(theta!)).toBeCloseTo(g.y!, 12);
      expect(rho! * cos(phi!)).toBeCloseTo(g.z!, 12);
    }
    // P = (0, −2, 2): ρ = 2√2, θ = −90°, φ = 45°
    expect(back.right({ x: 0, y: -2, z: 2 })).toBeCloseToArray([2 * Math.SQRT2, -90, 45], 1e-12);
  });

  it('homogeneous: [M] = R_z(α)·T(a, b, c) has the rotated translation in its last column; P′ = R_y(α)P + (a, b, c)', () => {
    agrees(byId(homogeneous, 'chain-by-hand'), ({ a, b, c, alpha }) => {
      const C = cos(alpha!), S = sin(alpha!);
      return columnMajor([[C, -S, 0, C * a! - S * b!], [S, C, 0, S * a! + C * b!], [0, 0, 1, c!], [0, 0, 0, 1]]);
    });
    agrees(byId(homogeneous, 'image-by-hand'), ({ x, y, z, alpha, a, b, c }) => {
      const C = cos(alpha!), S = sin(alpha!);
      return [C * x! + S * z! + a!, y! + b!, -S * x! + C * z! + c!];
    });
    // T(1, 0, 2) then R_z(90°): the translation turns to (0, 1, 2)
    expect(byId(homogeneous, 'chain-by-hand').right({ a: 1, b: 0, c: 2, alpha: 90 })).toBeCloseToArray(
      columnMajor([[0, -1, 0, 0], [1, 0, 0, 1], [0, 0, 1, 2], [0, 0, 0, 1]]), 1e-15);
  });

  it('frames: [C] has rows U, V, N and last column −R·O; P_OCS = (U·OP, V·OP, N·OP)', () => {
    const axes = (al: number) => [[cos(al), sin(al), 0], [-sin(al), cos(al), 0], [0, 0, 1]];
    const dot = (u: number[], v: number[]) => u[0]! * v[0]! + u[1]! * v[1]! + u[2]! * v[2]!;
    agrees(byId(frames, 'frame-matrix-by-hand'), ({ alpha, a, b, c }) =>
      columnMajor([...axes(alpha!).map((r) => [...r, -dot(r, [a!, b!, c!])]), [0, 0, 0, 1]]));
    agrees(byId(frames, 'frame-point-by-hand'), ({ alpha, a, b, c, x, y, z }) => axes(alpha!).map((r) => dot(r, [x! - a!, y! - b!, z! - c!])));
    // turned by 90°: U = j, V = −i; O = (1, 0, 0), P = (1, 2, 3) gives (2, 0, 3)
    expect(byId(frames, 'frame-point-by-hand').right({ alpha: 90, a: 1, b: 0, c: 0, x: 1, y: 2, z: 3 })).toBeCloseToArray([2, 0, 3], 1e-15);
  });

  it('camera: R_z(θ − π/2) has rows (sin θ, cos θ), (−cos θ, sin θ), the transpose of the page’s R_z', () => {
    agrees(byId(camera, 'rz-by-hand'), ({ theta }) => {
      const C = cos(theta!), S = sin(theta!);
      return columnMajor([[S, C, 0, 0], [-C, S, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]);
    });
  });

  it('look-at: U = (d_y, −d_x, 0)/h and the slide’s V = (d_x d_z, d_y d_z, −h²)/(‖d‖ h) for d = O′ − C, h = ‖(d_x, d_y)‖', () => {
    const sight = (g: Givens) => [g.tx! - g.cx!, g.ty! - g.cy!, g.tz! - g.cz!];
    agrees(byId(lookAt, 'u-by-hand'), (g) => {
      const [dx, dy] = sight(g);
      const h = Math.hypot(dx!, dy!);
      return [dy! / h, -dx! / h, 0];
    });
    agrees(byId(lookAt, 'v-by-hand'), (g) => {
      const [dx, dy, dz] = sight(g);
      const h = Math.hypot(dx!, dy!), n = Math.hypot(dx!, dy!, dz!);
      return [(dx! * dz!) / (n * h), (dy! * dz!) / (n * h), -(h * h) / (n * h)];
    });
    // the sight's length is a whole number: N has rational entries
    for (const e of lookAt) for (const g of givensOf(e)) expect(Number.isInteger(Math.hypot(...sight(g)))).toBe(true);
  });

  it('projection: P_d = (d·x₀/z, d·y₀/z, d); the three-axis M_P has 1/d_x, 1/d_y, 1/d_z in its last row', () => {
    agrees(byId(projection, 'pd-by-hand'), ({ d, x0, y0, z }) => [(d! * x0!) / z!, (d! * y0!) / z!, d!]);
    agrees(byId(projection, 'mp3-by-hand'), ({ dx, dy, dz }) => columnMajor([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [1 / dx!, 1 / dy!, 1 / dz!, 0]]));
  });

  it('the givens are small integers, and angles a student knows', () => {
    for (const e of [...coordinates, ...homogeneous, ...frames, ...camera, ...lookAt, ...projection]) {
      for (const g of givensOf(e)) {
        for (const [k, v] of Object.entries(g)) {
          expect(Number.isInteger(v), `${e.id} ${k}`).toBe(true);
          if (e.givenSymbols[k]?.unit === '°') expect(KNOWN_ANGLES.has(v), `${e.id} ${k} = ${v}`).toBe(true);
          else expect(Math.abs(v), `${e.id} ${k} = ${v}`).toBeLessThanOrEqual(20);
        }
      }
    }
  });

  it('no givens are another exercise’s answer: P = (0, −3, 0) (coordinates), U = j (look-at), P_o = (2, −1, 4) for d = 2 (projection)', () => {
    for (const g of givensOf(byId(coordinates, 'spherical-by-hand'))) expect([g.x, g.y, g.z]).not.toEqual([0, -3, 0]);
    for (const g of givensOf(byId(coordinates, 'cartesian-by-hand'))) expect([g.rho, g.theta, g.phi]).not.toEqual([3, -90, 90]);
    const u = byId(lookAt, 'u-by-hand');
    for (const g of givensOf(u)) expect(Math.abs(u.right(g)[1]! - 1)).toBeGreaterThan(1e-3);
    for (const g of givensOf(byId(projection, 'pd-by-hand'))) expect([g.d, g.x0, g.y0, g.z]).not.toEqual([2, 2, -1, 4]);
  });
});
