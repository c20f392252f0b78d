/**
 * The coordinates lesson's model, shared by the page (lesson.ts) and the worker (scene.ts): the
 * triad's flip, the type of what `compute` returns, and `compute` itself, pure (it runs in Node).
 */
import { cartesianToCylindrical, cartesianToSpherical, handedness, tripleProduct, type Handedness } from '../../src/math/coordinates';
import { fromRows3 } from '../../src/math/mat3';
import type { Mat3, Vec3 } from '../../src/math/types';

/** Which axis of (i, j, k) is turned round: none, or one of the three. */
export type Flip = 'none' | 'x' | 'y' | 'z';

/** The lesson's model: everything the panels, the text and the scene show. */
export interface CoordinatesModel {
  /** P in Cartesian coordinates. */
  p: Vec3;
  /** Spherical coordinates of P, angles in radians (θ in (−π, π], φ in [0, π]). */
  spherical: { rho: number; theta: number; phi: number };
  /** Cylindrical coordinates of P, θ in radians. */
  cylindrical: { r: number; theta: number; z: number };
  /** The foot of P on the plane Oxy, H = (x, y, 0). */
  foot: Vec3;
  /** Where an angle is undefined: at O (θ and φ), on the z axis (θ); null elsewhere. */
  undefinedAngles: 'origin' | 'z-axis' | null;
  /** The drawn triad: the world's axes, one of them negated when `flip` says so. */
  triad: { i: Vec3; j: Vec3; k: Vec3 };
  /** The triad as the columns of a 3×3 matrix [i j k] (its determinant is the triple product). */
  triadMatrix: Mat3;
  /** (i ∧ j) · k of the drawn triad: +1 direct, −1 indirect. */
  triple: number;
  /** The triad's handedness, from src/math (never null here: the axes are orthonormal). */
  handedness: Handedness;
}

const negate = (v: Vec3): Vec3 => [-v[0] + 0, -v[1] + 0, -v[2] + 0];

/** The world's triad with the `flip` axis negated. */
export function flippedTriad(flip: Flip): { i: Vec3; j: Vec3; k: Vec3 } {
  const i: Vec3 = [1, 0, 0], j: Vec3 = [0, 1, 0], k: Vec3 = [0, 0, 1];
  return { i: flip === 'x' ? negate(i) : i, j: flip === 'y' ? negate(j) : j, k: flip === 'z' ? negate(k) : k };
}

export function compute(params: { p: Vec3; flip: Flip }): CoordinatesModel {
  const p: Vec3 = [params.p[0], params.p[1], params.p[2]];
  const spherical = cartesianToSpherical(p);
  const cylindrical = cartesianToCylindrical(p);
  const triad = flippedTriad(params.flip);
  const triple = tripleProduct(triad.i, triad.j, triad.k);
  const hand = handedness(triad.i, triad.j, triad.k);
  if (hand === null) throw new Error('unreachable: a flipped orthonormal triad is never flat');
  const { i, j, k } = triad;
  return {
    p,
    spherical: { ...spherical },
    cylindrical: { ...cylindrical },
    foot: [p[0], p[1], 0],
    undefinedAngles: spherical.rho === 0 ? 'origin' : cylindrical.r === 0 ? 'z-axis' : null,
    triad,
    triadMatrix: fromRows3([[i[0], j[0], k[0]], [i[1], j[1], k[1]], [i[2], j[2], k[2]]]),
    triple,
    handedness: hand,
  };
}
