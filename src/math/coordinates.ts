/**
 * Coordinate systems of 3D space. Slides: "Systèmes de coordonnées", "Trièdres
 * directs/indirects", "Coordonnées cartésiennes, sphériques, cylindriques".
 *
 * Conventions: the world is z-up. Spherical (ρ, θ, φ): θ is the azimuth, measured in the
 * Oxy plane from x towards y; φ is the polar angle, measured from z. Cylindrical (r, θ, z):
 * the same θ, r the distance to the z axis. Angles in radians. The conversions back to
 * angles return θ in (−π, π] (atan2) and φ in [0, π].
 *
 * Trap: three.js's `Spherical` and `Cylindrical` are y-up (φ from +y, θ from +z towards +x);
 * its angles equal ours only after the axis relabelling (x, y, z) → (y, z, x).
 */
import type { Vec3 } from './types';
import { cross, dot, normalize } from './vec3';

/** Spherical coordinates: ρ ≥ 0 the distance to O, θ the azimuth, φ the polar angle (radians). */
export interface Spherical {
  readonly rho: number;
  readonly theta: number;
  readonly phi: number;
}

/** Cylindrical coordinates: r ≥ 0 the distance to the z axis, θ the azimuth (radians), z the height. */
export interface Cylindrical {
  readonly r: number;
  readonly theta: number;
  readonly z: number;
}

/** A triad is direct (right-handed, like (i, j, k)) or indirect (left-handed). */
export type Handedness = 'direct' | 'indirect';

// A relative size below which a triad counts as flat: |(i∧j)·k| ≤ FLAT · ‖i‖‖j‖‖k‖. The ratio is
// 1 for an orthogonal triad and 0 for a coplanar one; 1e-12 leaves room for rounding only.
const FLAT = 1e-12;

function assertFinite(fn: string, values: readonly number[]): void {
  if (!values.every(Number.isFinite)) {
    throw new RangeError(`${fn}: expects finite numbers, received ${values.join(', ')}`);
  }
}

// atan2(y, x) folded into (−π, π], with θ = 0 when x = y = 0 (on the z axis the azimuth is
// undefined; atan2 of signed zeros would give ±0 or ±π there) and −0 turned into 0.
function azimuth(x: number, y: number): number {
  if (x === 0 && y === 0) return 0;
  const theta = Math.atan2(y, x);
  return theta === -Math.PI ? Math.PI : theta + 0;
}

/**
 * The Cartesian point of spherical coordinates (slide "Coordonnées cartésiennes,
 * sphériques, cylindriques"): p = ρ (sin φ cos θ, sin φ sin θ, cos φ).
 * @param rho distance to the origin (length unit; a negative ρ gives the opposite point)
 * @param theta azimuth in the Oxy plane from x towards y (radians)
 * @param phi polar angle from z (radians)
 * @returns the point (x, y, z)
 * @throws RangeError when an argument is not a finite number (not a point of space)
 */
export function sphericalToCartesian(rho: number, theta: number, phi: number): Vec3 {
  assertFinite('sphericalToCartesian', [rho, theta, phi]);
  const s = Math.sin(phi);
  return [rho * s * Math.cos(theta), rho * s * Math.sin(theta), rho * Math.cos(phi)];
}

/**
 * The spherical coordinates of a point (slide "Coordonnées cartésiennes, sphériques,
 * cylindriques"): ρ = ‖p‖, θ = atan2(y, x), φ = atan2(√(x² + y²), z) (= arccos(z/ρ), but
 * accurate near the poles).
 * Where an angle is undefined it is set, never NaN: at the origin θ = φ = 0; on the z axis
 * θ = 0 (and φ is 0 above O, π below).
 * @param p the point (x, y, z)
 * @returns {rho, theta, phi} with ρ ≥ 0, θ in (−π, π], φ in [0, π]
 * @throws RangeError when a coordinate is not a finite number
 */
export function cartesianToSpherical(p: Vec3): Spherical {
  const [x, y, z] = p;
  assertFinite('cartesianToSpherical', [x, y, z]);
  const r = Math.hypot(x, y);
  const rho = Math.hypot(x, y, z);
  if (rho === 0) return { rho: 0, theta: 0, phi: 0 };
  return { rho, theta: azimuth(x, y), phi: Math.atan2(r, z) };
}

/**
 * The Cartesian point of cylindrical coordinates (slide "Coordonnées cartésiennes,
 * sphériques, cylindriques"): p = (r cos θ, r sin θ, z).
 * @param r distance to the z axis (length unit)
 * @param theta azimuth in the Oxy plane from x towards y (radians)
 * @param z height along k (length unit)
 * @returns the point (x, y, z)
 * @throws RangeError when an argument is not a finite number
 */
export function cylindricalToCartesian(r: number, theta: number, z: number): Vec3 {
  assertFinite('cylindricalToCartesian', [r, theta, z]);
  return [r * Math.cos(theta), r * Math.sin(theta), z];
}

/**
 * The cylindrical coordinates of a point (slide "Coordonnées cartésiennes, sphériques,
 * cylindriques"): r = √(x² + y²), θ = atan2(y, x), z = z.
 * On the z axis (r = 0) the azimuth is undefined and set to θ = 0, never NaN.
 * @param p the point (x, y, z)
 * @returns {r, theta, z} with r ≥ 0 and θ in (−π, π]
 * @throws RangeError when a coordinate is not a finite number
 */
export function cartesianToCylindrical(p: Vec3): Cylindrical {
  const [x, y, z] = p;
  assertFinite('cartesianToCylindrical', [x, y, z]);
  return { r: Math.hypot(x, y), theta: azimuth(x, y), z };
}

/**
 * The triple product (a ∧ b) · c (slide "Trièdres directs/indirects"): the signed volume of
 * the parallelepiped on a, b, c, equal to det[a b c].
 * @returns a number, positive for a direct triad, negative for an indirect one, 0 when flat
 */
export function tripleProduct(a: Vec3, b: Vec3, c: Vec3): number {
  return dot(cross(a, b), c);
}

/**
 * Whether the triad (i, j, k) is direct or indirect (slide "Trièdres directs/indirects"):
 * the sign of (i ∧ j) · k; (i, j, k) of the world is direct.
 * @returns 'direct' when (i∧j)·k > 0, 'indirect' when < 0, and null when the triad is flat
 *   (a zero or non-finite vector, or |(i∧j)·k| ≤ 1e-12 ‖i‖‖j‖‖k‖: coplanar up to rounding)
 */
export function handedness(i: Vec3, j: Vec3, k: Vec3): Handedness | null {
  // Unit vectors make the test scale-free: 1e-200-long axes neither underflow nor read as flat.
  const a = normalize(i), b = normalize(j), c = normalize(k);
  if (a === null || b === null || c === null) return null;
  const t = tripleProduct(a, b, c);
  if (!(Math.abs(t) > FLAT)) return null;
  return t > 0 ? 'direct' : 'indirect';
}
