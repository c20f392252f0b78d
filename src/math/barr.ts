/**
 * Barr's global deformations and the normals of a deformed surface. Slides: "Déformations",
 * "Modèles de Barr" ("Transformation d'échelle", "Déformation d'échelle (tapering) sur un axe",
 * "Rotation autour d'un axe", "Déformation, torsion autour d'un axe", "Problème : calcul de
 * normales après déformation", "Solution : Jacobien de la déformation", "Calcul de la normale au
 * point déformé", "Calcul de normales après torsion autour de l'axe O_z", "Matrice des
 * cofacteurs"), and A. H. Barr, "Global and local deformations of solid primitives",
 * SIGGRAPH '84, for the bend.
 *
 * A deformation maps the point P(x, y, z) of the object to P_def(X, Y, Z) (lower case before,
 * upper case after, as on the slides). Its Jacobian J = ∂(X, Y, Z)/∂(x, y, z) is a Mat3
 * (column-major, see mat3.ts): J_ij = ∂X_i/∂x_j. Taper and twist act along the z axis of the
 * z-up world; a profile is a function of the undeformed height z, with its exact derivative.
 */
import { cofactor3, fromRows3, transformVec3 } from './mat3';
import type { Mat3, Vec3 } from './types';

/**
 * A profile: a scalar function of the height z (the slide's r = f(z) or θ = f(z)) and its exact
 * derivative df = f′ (the slide's r′ or θ′), which the Jacobians need.
 */
export type Profile = {
  /** The value at height z (z in length units; a taper ratio, or a twist angle in radians). */
  f(z: number): number;
  /** The exact derivative d f / d z at height z (per length unit). */
  df(z: number): number;
};

/** The constant profile f(z) = c, f′(z) = 0 (taper by c: the slide's "transformation d'échelle" in x and y). */
export function constantProfile(c: number): Profile {
  return { f: () => c, df: () => 0 };
}

/** The linear profile f(z) = a + b z, f′(z) = b (a cone-like taper, or a uniform twist of b radians per unit). */
export function linearProfile(a: number, b: number): Profile {
  return { f: (z) => a + b * z, df: () => b };
}

/**
 * A smooth ease from value f0 at height z0 to f1 at height z1, constant outside [z0, z1]:
 * f(z) = f0 + (f1 − f0)·(3u² − 2u³) with u = (z − z0)/(z1 − z0) clamped to [0, 1];
 * f′(z) = (f1 − f0)·6u(1 − u)/(z1 − z0) inside, 0 outside (C¹ everywhere).
 * @throws RangeError when z0 = z1 (there is no interval to ease over).
 */
export function smoothstepProfile(z0: number, z1: number, f0: number, f1: number): Profile {
  if (!(z1 !== z0) || !Number.isFinite(z1 - z0)) {
    throw new RangeError('smoothstepProfile needs two distinct finite heights z0 ≠ z1');
  }
  const width = z1 - z0;
  const u = (z: number): number => Math.min(1, Math.max(0, (z - z0) / width));
  return {
    f: (z) => {
      const t = u(z);
      return f0 + (f1 - f0) * t * t * (3 - 2 * t);
    },
    df: (z) => {
      const t = u(z);
      return ((f1 - f0) * 6 * t * (1 - t)) / width;
    },
  };
}

/**
 * A sinusoidal profile f(z) = mean + amplitude·sin(ω z + phase), f′(z) = amplitude·ω·cos(ω z + phase)
 * (ω in radians per length unit): a waist that narrows and widens, or a twist that swings back and forth.
 */
export function sinusoidProfile(mean: number, amplitude: number, omega: number, phase = 0): Profile {
  return {
    f: (z) => mean + amplitude * Math.sin(omega * z + phase),
    df: (z) => amplitude * omega * Math.cos(omega * z + phase),
  };
}

/**
 * Tapering along z (slide "Déformation d'échelle (tapering) sur un axe"):
 * [X Y Z]ᵗ = [r 0 0; 0 r 0; 0 0 1]·[x y z]ᵗ = (r x, r y, z) with r = f(z).
 * With a constant profile it is the slide's "transformation d'échelle" diag(r, r, 1).
 * @param p the undeformed point (x, y, z).
 * @param r the profile r = f(z) (a ratio, no unit).
 * @returns the deformed point (X, Y, Z).
 */
export function taper(p: Vec3, r: Profile): Vec3 {
  const [x, y, z] = p;
  const k = r.f(z);
  return [k * x, k * y, z];
}

/**
 * The Jacobian of the taper (slide "Solution : Jacobien de la déformation" applied to the taper):
 * J = [r 0 r′x; 0 r r′y; 0 0 1], r = f(z), r′ = f′(z); det J = r².
 * @param p the undeformed point (x, y, z).
 * @param r the taper profile.
 * @returns J as a Mat3 (column-major).
 */
export function taperJacobian(p: Vec3, r: Profile): Mat3 {
  const [x, y, z] = p;
  const k = r.f(z), dk = r.df(z);
  return fromRows3([
    [k, 0, dk * x],
    [0, k, dk * y],
    [0, 0, 1],
  ]);
}

/**
 * Twist about z (slides "Rotation autour d'un axe", "Déformation, torsion autour d'un axe"):
 * X = x cos θ − y sin θ, Y = x sin θ + y cos θ, Z = z, with θ = f(z) (radians): each slice
 * z = const turns rigidly by its own angle.
 * @param p the undeformed point (x, y, z).
 * @param theta the angle profile θ = f(z), in radians.
 * @returns the deformed point (X, Y, Z).
 */
export function twist(p: Vec3, theta: Profile): Vec3 {
  const [x, y, z] = p;
  const a = theta.f(z);
  const c = Math.cos(a), s = Math.sin(a);
  return [x * c - y * s, x * s + y * c, z];
}

/**
 * The Jacobian of the twist, exactly as the slide "Calcul de normales après torsion autour de
 * l'axe O_z" writes it:
 * [J] = [cos θ  −sin θ  −θ′(x sin θ + y cos θ);  sin θ  cos θ  θ′(x cos θ − y sin θ);  0 0 1]
 * (= [cos θ −sin θ −θ′Y; sin θ cos θ θ′X; 0 0 1], the slide's "on en déduit"); det J = 1.
 * @param p the undeformed point (x, y, z).
 * @param theta the angle profile θ = f(z) (radians) and θ′ (radians per length unit).
 * @returns J as a Mat3 (column-major).
 */
export function twistJacobian(p: Vec3, theta: Profile): Mat3 {
  const [x, y, z] = p;
  const a = theta.f(z), da = theta.df(z);
  const c = Math.cos(a), s = Math.sin(a);
  return fromRows3([
    [c, -s, -da * (x * s + y * c)],
    [s, c, da * (x * c - y * s)],
    [0, 0, 1],
  ]);
}

/**
 * The cofactor matrix of the twist's Jacobian, as the slide "Matrice des cofacteurs" prints it:
 * [J̃] = [cos θ −sin θ 0; sin θ cos θ 0; θ′y −θ′x 1], where x, y are the UNDEFORMED coordinates
 * (the slide recovers them from the deformed ones as x = X cos θ + Y sin θ, y = −X sin θ + Y cos θ).
 * Since det J = 1, J̃ = ᵗ[J⁻¹] and the normal after the twist is N = J̃ n (slide "Calcul de normale
 * après déformation"; its last line writes the product with the letters X, Y, Z and x, y, z, but
 * what it multiplies is the normal n).
 * @param p the undeformed point (x, y, z).
 * @param theta the angle profile.
 * @returns J̃ as a Mat3 (column-major); equals cofactor3(twistJacobian(p, theta)).
 */
export function twistCofactor(p: Vec3, theta: Profile): Mat3 {
  const [x, y, z] = p;
  const a = theta.f(z), da = theta.df(z);
  const c = Math.cos(a), s = Math.sin(a);
  return fromRows3([
    [c, -s, 0],
    [s, c, 0],
    [da * y, -da * x, 1],
  ]);
}

/**
 * The normal at the deformed point (slide "Calcul de la normale au point déformé"):
 * N = det(J)·ᵗ[J⁻¹]·n, computed as the cofactor matrix times n, N = J̃ n (equal where J is
 * invertible). The cofactor form needs no inverse: it maps t₁∧t₂ to (J t₁)∧(J t₂) for ANY J, so N is
 * the cross product of the deformed tangents whenever n = t₁∧t₂. N is not normalised (slide
 * "Remarques": det(J) only scales it; normalise it for shading). Where det J = 0 (a taper with
 * r = 0 squashes a slice to a point) N is still finite: it is the zero vector exactly when J
 * collapses the tangent plane ⟂ n to a line or a point, where the deformed surface has no normal;
 * otherwise it is the true normal of the deformed surface there.
 * @param J the Jacobian of the deformation at the undeformed point.
 * @param n the normal before deformation (any length).
 * @returns N = J̃ n, never NaN for finite J and n.
 */
export function deformNormal(J: Mat3, n: Vec3): Vec3 {
  return transformVec3(cofactor3(J), n);
}

/**
 * Barr's bend (SIGGRAPH '84, "Global and local deformations of solid primitives"), along y in
 * the y–z plane (x unchanged); bending is cut to the region ymin ≤ y ≤ ymax.
 */
export type BendParams = {
  /** Curvature k = 1/radius of the bent axis, per length unit (k = 0: no bend). */
  readonly k: number;
  /** The slab of y that bends; outside it the object continues rigidly. */
  readonly ymin: number;
  readonly ymax: number;
  /** The centre of the bend, where the angle is zero; defaults to ymin (the part below stays put). */
  readonly y0?: number;
};

// sin(u)/u, with its limit 1 at u = 0 (accurate for small u: sin is, there is no cancellation).
function sinc(u: number): number {
  return u === 0 ? 1 : Math.sin(u) / u;
}

function bendAngle(y: number, b: BendParams): { theta: number; yhat: number; y0: number } {
  if (!(b.ymin <= b.ymax)) throw new RangeError('bend: needs ymin ≤ ymax');
  const y0 = b.y0 ?? b.ymin;
  const yhat = Math.min(b.ymax, Math.max(b.ymin, y));
  return { theta: b.k * (yhat - y0), yhat, y0 };
}

/**
 * Barr's bend about the x-parallel axis through (y0, 1/k) (Barr 1984):
 * θ = k(ŷ − y0) with ŷ = clamp(y, ymin, ymax), and
 *   X = x,
 *   Y = −sin θ (z − 1/k) + y0 + cos θ (y − ŷ),
 *   Z =  cos θ (z − 1/k) + 1/k + sin θ (y − ŷ)
 * (the last terms vanish inside the region and continue the object rigidly outside it).
 * Computed as sin θ / k = (ŷ − y0)·sinc θ and (1 − cos θ)/k = (ŷ − y0)·sin(θ/2)·sinc(θ/2), so
 * k → 0 tends smoothly to the identity and k = 0 is the identity.
 * @param p the undeformed point (x, y, z).
 * @param b curvature k (per length unit), region [ymin, ymax], centre y0 (defaults to ymin).
 * @returns the deformed point (X, Y, Z).
 * @throws RangeError when ymin > ymax.
 */
export function bend(p: Vec3, b: BendParams): Vec3 {
  const [x, y, z] = p;
  const { theta, yhat, y0 } = bendAngle(y, b);
  const c = Math.cos(theta), s = Math.sin(theta);
  const d = yhat - y0;
  const sinOverK = d * sinc(theta);
  const oneMinusCosOverK = d * Math.sin(theta / 2) * sinc(theta / 2);
  const rest = y - yhat; // 0 inside the region
  return [x, -s * z + sinOverK + y0 + c * rest, c * z + oneMinusCosOverK + s * rest];
}

/**
 * The Jacobian of Barr's bend (Barr 1984): with k̂ = k inside ymin < y < ymax and 0 outside,
 * J = [1 0 0; 0 cos θ (1 − k̂ z) −sin θ; 0 sin θ (1 − k̂ z) cos θ], det J = 1 − k̂ z.
 * At y = ymin or ymax exactly (where the derivative in y jumps unless z = 0) the inside value is returned.
 * @param p the undeformed point (x, y, z).
 * @param b the bend parameters as for `bend`.
 * @returns J as a Mat3 (column-major).
 * @throws RangeError when ymin > ymax.
 */
export function bendJacobian(p: Vec3, b: BendParams): Mat3 {
  const [, y, z] = p;
  const { theta } = bendAngle(y, b);
  const c = Math.cos(theta), s = Math.sin(theta);
  const khat = y >= b.ymin && y <= b.ymax ? b.k : 0;
  const stretch = 1 - khat * z;
  return fromRows3([
    [1, 0, 0],
    [0, c * stretch, -s],
    [0, s * stretch, c],
  ]);
}
