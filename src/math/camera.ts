/**
 * The camera matrix C: world (WCS) -> camera (CCS). Slides "Matrice de caméra : direction de
 * visée par défaut", "Translation au point d'observation", "Rotation autour de l'axe k de WCS",
 * "Rotation autour de l'axe U de CCS", "Inversion de l'axe U de CCS", "Matrice de Caméra",
 * "Choix de direction de visée", and the overview "Calcul du plan de caméra (U, V)" (`cameraPlane`).
 *
 * Conventions: Mat4 is column-major, column vectors, P_c = C P_w. The world is z-up; the camera
 * sits at C = ρ(sin φ cos θ, sin φ sin θ, cos φ) (θ azimuth from x, φ polar angle from z).
 *
 * Traps, written where they bite:
 * - The rows U, V, N of the closed-form C are a LEFT-handed frame: U ∧ V = −N (U right, V up,
 *   N forward, the viewing direction CO/‖CO‖). That is what M_u's flip of U is for. A point in
 *   front of the camera has z_c > 0.
 * - three.js and OpenGL cameras are RIGHT-handed and look along −z: their view matrix is
 *   S·C with S = diag(1, 1, −1, 1) (see `openGLView`).
 * - The look-at slide's V = N ∧ U points DOWN and makes a right-handed frame; `lookAtFrame`
 *   computes it as written, `lookAtFrameFixed` and `lookAtMatrix` use V = U ∧ N, which matches
 *   the closed form.
 */
import { fromRows, translation } from './mat4';
import type { Mat4, Vec3 } from './types';
import { cross, dot, length, normalize, sub } from './vec3';

/** A camera frame: U (screen right), V (screen up, except in `lookAtFrame`), N (viewing direction). */
export interface CameraFrame {
  readonly U: Vec3;
  readonly V: Vec3;
  readonly N: Vec3;
}

/** The four factors of C = [M_u][R_u][R_z][T], each a 4×4 matrix. */
export interface CameraFactors {
  readonly T: Mat4;
  readonly Rz: Mat4;
  readonly Ru: Mat4;
  readonly Mu: Mat4;
}

/** The world's vertical axis k, the default "up" of the look-at slide (U ⊥ k). */
const K: Vec3 = [0, 0, 1];

/**
 * Relative threshold under which N ∧ up counts as zero (N ∥ up): ‖N ∧ up‖ ≤ 1e-12·‖N‖‖up‖,
 * i.e. the angle between N and ±up is below about 1e-12 rad. It also catches sin(π) ≈ 1.2e-16,
 * so φ = π is as degenerate as φ = 0.
 */
const PARALLEL_TOLERANCE = 1e-12;

/**
 * Camera position (slide "Matrice de caméra : direction de visée par défaut"):
 * C = (x0, y0, z0) = ρ(sin φ cos θ, sin φ sin θ, cos φ).
 * @param rho distance from the world origin O (world units, ρ > 0)
 * @param theta azimuth θ in the plane Oxy, from x (radians)
 * @param phi polar angle φ from k (radians, 0 ≤ φ ≤ π)
 * @returns the point C in world coordinates
 */
export function cameraPosition(rho: number, theta: number, phi: number): Vec3 {
  const sp = Math.sin(phi);
  return [rho * sp * Math.cos(theta), rho * sp * Math.sin(theta), rho * Math.cos(phi)];
}

/**
 * The factors of C = [M_u][R_u][R_z][T] as the slides print them under "Transformation
 * inverse" (the frame-change forms, which act on coordinates), so that
 * product(Mu, Ru, Rz, T) = cameraMatrix(ρ, θ, φ) to machine precision:
 * - T  ("Translation au point d'observation"): rows [1 0 0 −x0; 0 1 0 −y0; 0 0 1 −z0; 0 0 0 1],
 *   with (x0, y0, z0) = cameraPosition(ρ, θ, φ);
 * - Rz ("Rotation autour de l'axe k de WCS", the inverse of the rotation by θ − π/2):
 *   rows [sin θ −cos θ 0 0; cos θ sin θ 0 0; 0 0 1 0; 0 0 0 1];
 * - Ru ("Rotation autour de l'axe U de CCS", printed [R_x], the inverse of the rotation by π − φ):
 *   rows [1 0 0 0; 0 −cos φ sin φ 0; 0 −sin φ −cos φ 0; 0 0 0 1];
 * - Mu ("Inversion de l'axe U de CCS"): diag(−1, 1, 1, 1), the switch to an indirect frame.
 * @param rho distance ρ (world units)
 * @param theta azimuth θ (radians)
 * @param phi polar angle φ (radians)
 * @returns the four matrices {T, Rz, Ru, Mu}
 */
export function cameraFactors(rho: number, theta: number, phi: number): CameraFactors {
  const [x0, y0, z0] = cameraPosition(rho, theta, phi);
  const st = Math.sin(theta), ct = Math.cos(theta);
  const sp = Math.sin(phi), cp = Math.cos(phi);
  return {
    T: fromRows([
      [1, 0, 0, -x0],
      [0, 1, 0, -y0],
      [0, 0, 1, -z0],
      [0, 0, 0, 1],
    ]),
    Rz: fromRows([
      [st, -ct, 0, 0],
      [ct, st, 0, 0],
      [0, 0, 1, 0],
      [0, 0, 0, 1],
    ]),
    Ru: fromRows([
      [1, 0, 0, 0],
      [0, -cp, sp, 0],
      [0, -sp, -cp, 0],
      [0, 0, 0, 1],
    ]),
    Mu: fromRows([
      [-1, 0, 0, 0],
      [0, 1, 0, 0],
      [0, 0, 1, 0],
      [0, 0, 0, 1],
    ]),
  };
}

/**
 * The factors as each slide prints them FIRST, before "Transformation inverse": the motions
 * that carry the world axes onto the camera's (the camera's placement), each the inverse of
 * the matching `cameraFactors` entry:
 * - T: rows [1 0 0 x0; 0 1 0 y0; 0 0 1 z0; 0 0 0 1];
 * - Rz: the rotation by θ − π/2 about k, rows [cos(θ−π/2) −sin(θ−π/2) 0 0; sin(θ−π/2) cos(θ−π/2) 0 0; …];
 * - Ru: the rotation by π − φ about U, rows [1 0 0 0; 0 cos(π−φ) −sin(π−φ) 0; 0 sin(π−φ) cos(π−φ) 0; …];
 * - Mu: diag(−1, 1, 1, 1) (its own inverse).
 * @param rho distance ρ (world units)
 * @param theta azimuth θ (radians)
 * @param phi polar angle φ (radians)
 * @returns the four matrices {T, Rz, Ru, Mu}
 */
export function cameraPlacementFactors(rho: number, theta: number, phi: number): CameraFactors {
  const [x0, y0, z0] = cameraPosition(rho, theta, phi);
  const a = theta - Math.PI / 2;
  const b = Math.PI - phi;
  return {
    T: translation(x0, y0, z0),
    Rz: fromRows([
      [Math.cos(a), -Math.sin(a), 0, 0],
      [Math.sin(a), Math.cos(a), 0, 0],
      [0, 0, 1, 0],
      [0, 0, 0, 1],
    ]),
    Ru: fromRows([
      [1, 0, 0, 0],
      [0, Math.cos(b), -Math.sin(b), 0],
      [0, Math.sin(b), Math.cos(b), 0],
      [0, 0, 0, 1],
    ]),
    Mu: fromRows([
      [-1, 0, 0, 0],
      [0, 1, 0, 0],
      [0, 0, 1, 0],
      [0, 0, 0, 1],
    ]),
  };
}

/**
 * The camera matrix in closed form (slide "Matrice de Caméra", "Transformation inverse
 * résultante"), rows
 *   [ −sin θ        cos θ         0       0 ]
 *   [ −cos φ cos θ  −cos φ sin θ  sin φ   0 ]
 *   [ −sin φ cos θ  −sin φ sin θ  −cos φ  ρ ]
 *   [ 0             0             0       1 ]
 * Its rows are U, V, N (slide "Repère de Transformation (U, V, N)"), a LEFT-handed orthonormal
 * frame (U ∧ V = −N) with N = CO/‖CO‖; it maps the camera position to the origin and the world
 * origin to (0, 0, ρ), in front of the camera.
 * @param rho distance ρ (world units)
 * @param theta azimuth θ (radians)
 * @param phi polar angle φ (radians)
 * @returns C, world -> camera coordinates
 */
export function cameraMatrix(rho: number, theta: number, phi: number): Mat4 {
  const st = Math.sin(theta), ct = Math.cos(theta);
  const sp = Math.sin(phi), cp = Math.cos(phi);
  return fromRows([
    [-st, ct, 0, 0],
    [-cp * ct, -cp * st, sp, 0],
    [-sp * ct, -sp * st, -cp, rho],
    [0, 0, 0, 1],
  ]);
}

/**
 * The rows U, V, N of the closed-form camera matrix (slide "Matrice de Caméra"):
 * U = (−sin θ, cos θ, 0), V = (−cos φ cos θ, −cos φ sin θ, sin φ), N = (−sin φ cos θ, −sin φ sin θ, −cos φ).
 * Unlike the look-at construction it stays defined at φ = 0 and φ = π (looking straight down or
 * up): U depends only on θ, so θ still chooses which way is "right" when N ∥ k.
 * @param theta azimuth θ (radians)
 * @param phi polar angle φ (radians)
 * @returns the left-handed orthonormal frame {U, V, N} (U ∧ V = −N)
 */
export function cameraFrame(theta: number, phi: number): CameraFrame {
  const st = Math.sin(theta), ct = Math.cos(theta);
  const sp = Math.sin(phi), cp = Math.cos(phi);
  return {
    U: [-st, ct, 0],
    V: [-cp * ct, -cp * st, sp],
    N: [-sp * ct, -sp * st, -cp],
  };
}

// The unit vector N ∧ up / ‖N ∧ up‖ for a unit n, or null when n ∥ up (relative threshold above).
function rightVector(n: Vec3, up: Vec3): Vec3 | null {
  const c = cross(n, up);
  const upLength = length(up);
  if (!(length(c) > PARALLEL_TOLERANCE * upLength)) return null; // also catches up = 0 and NaN
  return normalize(c);
}

/**
 * The look-at frame EXACTLY as the slide "Choix de direction de visée" writes it:
 * N normalised, U = N ∧ up / ‖N ∧ up‖ (U ⊥ k when up = k), V = N ∧ U / ‖N ∧ U‖.
 * With N the viewing direction this V points DOWN and (U, V, N) is RIGHT-handed (U ∧ V = N),
 * unlike the closed form; `lookAtFrameFixed` gives the frame that matches `cameraMatrix`.
 * @param N the viewing direction, any length (the slide writes it O'C/‖O'C‖; we take it from
 *   the camera towards the aimed point, as in the default case N = CO/‖CO‖)
 * @param up the vector U must be perpendicular to (default k = (0, 0, 1))
 * @returns {U, V, N}, or null when N is zero or N ∥ up: ‖N ∧ up‖ ≤ 1e-12·‖N‖‖up‖
 *   (then U is undefined; this includes up = 0)
 */
export function lookAtFrame(N: Vec3, up: Vec3 = K): CameraFrame | null {
  const n = normalize(N);
  if (n === null) return null;
  const U = rightVector(n, up);
  if (U === null) return null;
  const V = normalize(cross(n, U));
  return V === null ? null : { U, V, N: n };
}

/**
 * The look-at frame with the fix that matches the closed form (see DESIGN.md "Where the slides
 * disagree"): N normalised, U = N ∧ up / ‖N ∧ up‖, V = U ∧ N (instead of the slide's N ∧ U).
 * V then points up and (U, V, N) is left-handed (U ∧ V = −N), like the rows of `cameraMatrix`.
 * @param N the viewing direction (camera -> aimed point), any length
 * @param up the vector U must be perpendicular to (default k = (0, 0, 1))
 * @returns {U, V, N}, or null when N is zero or ‖N ∧ up‖ ≤ 1e-12·‖N‖‖up‖ (N ∥ up)
 */
export function lookAtFrameFixed(N: Vec3, up: Vec3 = K): CameraFrame | null {
  const n = normalize(N);
  if (n === null) return null;
  const U = rightVector(n, up);
  if (U === null) return null;
  const V = normalize(cross(U, n)); // unit already (U ⊥ N, both unit); normalising removes rounding
  return V === null ? null : { U, V, N: n };
}

/** Which case of the slide "Calcul du plan de caméra (U, V)" a camera plane was computed in. */
export type CameraPlaneCase = 'default' | 'chosen';

/**
 * The camera plane (U, V) and the viewing direction N, in the two cases of the slide "Calcul du
 * plan de caméra (U, V)":
 * 1. camera position OC, default viewing direction CO: N = CO/‖CO‖ = −OC/‖OC‖ (the camera looks
 *    at the world origin; slide "Matrice de caméra : direction de visée par défaut");
 * 2. camera position OC, chosen viewing direction N (slide "Choix de direction de visée").
 * In both, U = N ∧ k/‖N ∧ k‖ (horizontal: the picture does not tilt) and V = U ∧ N (the fix of
 * `lookAtFrameFixed`, so V points up and the frame is the closed form's, left-handed: U ∧ V = −N).
 * For C = cameraPosition(ρ, θ, φ) with 0 < φ < π, case 1 gives the rows of cameraMatrix(ρ, θ, φ).
 * @param position the camera position OC (world units)
 * @param direction the chosen viewing direction N, any length (case 2); omitted: case 1
 * @returns {U, V, N} and the case, or null when there is no direction (C = O in case 1, N = 0 in
 *   case 2) or N ∥ k (‖N ∧ k‖ ≤ 1e-12·‖N‖: looking straight down or up, U undefined)
 */
export function cameraPlane(position: Vec3, direction?: Vec3): (CameraFrame & { readonly case: CameraPlaneCase }) | null {
  const N = direction ?? sub([0, 0, 0], position);
  const frame = lookAtFrameFixed(N);
  return frame === null ? null : { ...frame, case: direction === undefined ? 'default' : 'chosen' };
}

/**
 * The camera matrix for a camera at `eye` aiming at `target`, in the convention of
 * `cameraMatrix` (slide "Choix de direction de visée" with the fix V = U ∧ N):
 * N = (target − eye)/‖target − eye‖, U = N ∧ up/‖N ∧ up‖, V = U ∧ N; rows U, V, N and
 * translation −R·eye, i.e. rows [U −U·eye; V −V·eye; N −N·eye; 0 0 0 1].
 * lookAtMatrix(cameraPosition(ρ, θ, φ), [0, 0, 0]) equals cameraMatrix(ρ, θ, φ) for 0 < φ < π.
 * @param eye the camera position C (world units)
 * @param target the aimed point (world units)
 * @param up the vector U must be perpendicular to (default k; the slide's U ⊥ k)
 * @returns the world -> camera matrix, or null when eye = target (no direction) or the
 *   direction is parallel to up (‖N ∧ up‖ ≤ 1e-12·‖N‖‖up‖: looking straight up or down)
 */
export function lookAtMatrix(eye: Vec3, target: Vec3, up: Vec3 = K): Mat4 | null {
  const frame = lookAtFrameFixed(sub(target, eye), up);
  if (frame === null) return null;
  const { U, V, N } = frame;
  return fromRows([
    [U[0], U[1], U[2], -dot(U, eye)],
    [V[0], V[1], V[2], -dot(V, eye)],
    [N[0], N[1], N[2], -dot(N, eye)],
    [0, 0, 0, 1],
  ]);
}

/**
 * The right-handed view matrix of OpenGL, gl-matrix `mat4.lookAt` and three.js
 * (`camera.matrixWorldInverse`) for the slide's camera matrix C: S·C with S = diag(1, 1, −1, 1).
 * Why: three.js builds its camera axes x = up ∧ z / ‖…‖, y = z ∧ x with z = (eye − target)/‖…‖,
 * so x = N ∧ k/‖…‖ = U, y = (−N) ∧ U = U ∧ N = V and z = −N: both cameras agree on right (U)
 * and up (V) and differ only in the sign of the depth axis (three.js looks along −z, the slide
 * along +N). S is its own inverse, so C = S·view, and the camera's world matrix is (S·C)⁻¹.
 * @param c a camera matrix in the slide's convention (rows U, V, N, translation)
 * @returns S·C: the same matrix with its third row negated
 */
export function openGLView(c: Mat4): Mat4 {
  const out = Float64Array.from(c);
  for (let j = 0; j < 4; j++) out[j * 4 + 2] = -c[j * 4 + 2]!;
  return out;
}

