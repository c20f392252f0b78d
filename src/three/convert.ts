/**
 * Adapters from src/math values to three.js math objects, and back. The only place where
 * our storage orders meet three.js's, so the traps are written down here:
 *
 * - Matrices: our `Mat4` is 16 numbers in COLUMN-MAJOR order, and so is three.js's
 *   `Matrix4.elements`: the 16 entries are copied straight across, no transpose.
 *   But `Matrix4.set(n11, n12, …, n44)` takes its arguments ROW by row (as a slide prints
 *   them): never feed it `elements`-ordered numbers.
 * - Quaternions: ours are SCALAR FIRST [q0, q1, q2, q3] (as on the slides); three.js's
 *   `Quaternion` is (x, y, z, w) with w the scalar: q0 ↔ w, q1 ↔ x, q2 ↔ y, q3 ↔ z.
 * - Cameras: the slides' camera frame (U right, V up, N forward, the viewing direction) is
 *   LEFT-handed (U ∧ V = −N). A three.js camera looks along its local −z with x right and
 *   y up, a right-handed frame: its local axes are (U, V, −N), and its view matrix
 *   (`matrixWorldInverse`) is S·C with S = diag(1, 1, −1, 1) and C the slides' camera matrix.
 * - The world is z-up everywhere; `Object3D.DEFAULT_UP` is y and global, so every camera made
 *   for the site sets `camera.up.set(0, 0, 1)` itself (see `createViewport`).
 *
 * Every function takes an optional `target` to write into (no allocation in a drag handler)
 * and returns it.
 */
import { Matrix4, Quaternion, Vector3, type Camera, type Object3D } from 'three';
import type { Mat4, Quat, Vec3 } from '../math/types';

/**
 * Our column-major `Mat4` into a three.js `Matrix4` (entries copied straight into `.elements`,
 * both column-major; `Matrix4.set` would want rows).
 * @example toMatrix4(product(Mu, Ru, Rz, T), mesh.matrix)
 */
export function toMatrix4(m: Mat4, target: Matrix4 = new Matrix4()): Matrix4 {
  if (m.length !== 16) throw new RangeError(`toMatrix4 expects 16 entries, got ${m.length}`);
  const e = target.elements;
  for (let k = 0; k < 16; k++) e[k] = m[k]!;
  return target;
}

/**
 * A three.js `Matrix4` as our `Mat4` (a new Float64Array of its column-major `.elements`).
 * @example const C = fromMatrix4(camera.matrixWorldInverse)
 */
export function fromMatrix4(m: Matrix4, target: Mat4 = new Float64Array(16)): Mat4 {
  const e = m.elements;
  for (let k = 0; k < 16; k++) target[k] = e[k]!;
  return target;
}

/**
 * A `Vec3` tuple as a three.js `Vector3`.
 * @example mesh.position.copy(toVector3(p))  // or toVector3(p, mesh.position)
 */
export function toVector3(v: Vec3, target: Vector3 = new Vector3()): Vector3 {
  return target.set(v[0], v[1], v[2]);
}

/** A three.js `Vector3` as a `Vec3` tuple. @example const p: Vec3 = fromVector3(mesh.position) */
export function fromVector3(v: Vector3): Vec3 {
  return [v.x, v.y, v.z];
}

/**
 * Our scalar-first quaternion [q0, q1, q2, q3] as a three.js `Quaternion` (x, y, z, w) =
 * (q1, q2, q3, q0). Not normalised: three.js's rotations assume a unit quaternion, so pass
 * `normalize(q)` when q may not be one.
 * @example mesh.quaternion.copy(toThreeQuaternion(fromAxisAngle(axis, theta)!))
 */
export function toThreeQuaternion(q: Quat, target: Quaternion = new Quaternion()): Quaternion {
  return target.set(q[1], q[2], q[3], q[0]);
}

/** A three.js `Quaternion` (x, y, z, w) as our scalar-first [w, x, y, z]. */
export function fromThreeQuaternion(q: Quaternion): Quat {
  return [q.w, q.x, q.y, q.z];
}

/**
 * Place an object by a whole 4×4 matrix of ours (an object frame, a chain Mn…M1, even a
 * projective matrix: the vertex shader applies it in homogeneous coordinates, though normals
 * and lighting are then only approximate). Turns off `matrixAutoUpdate`, so the object's
 * position / rotation / scale are ignored from then on. The object should sit directly in
 * the scene (or in a parent with an identity matrix) for `m` to be its world matrix.
 * @example setObjectMatrix(teapot.object, product(translation(1, 0, 0), rotationZ(a)))
 */
export function setObjectMatrix(object: Object3D, m: Mat4): void {
  object.matrixAutoUpdate = false;
  toMatrix4(m, object.matrix);
  object.matrixWorldNeedsUpdate = true;
}

/** Tolerance of `setCameraFromFrame` on unit lengths, right angles and handedness. */
export const FRAME_TOLERANCE = 1e-6;

/**
 * Put a three.js camera at `eye` looking along N, with U to the right of its image and V up:
 * the slides' camera frame, LEFT-handed (U ∧ V = −N) as the closed-form camera gives it.
 * The three.js camera's local axes become (U, V, −N), a rotation, so `camera.position` and
 * `camera.quaternion` are set and `matrixWorld` updated; its view matrix is then S·C with
 * S = diag(1, 1, −1, 1).
 *
 * U, V, N are normalised first; a frame whose vectors are not orthogonal, or that is
 * RIGHT-handed (the look-at slide's V = N ∧ U, pointing down), is not a camera pose that
 * three.js can render without mirroring: the camera is left unchanged and false is returned,
 * so the lesson can say so instead of drawing a mirrored picture.
 * The camera must sit directly in the scene (no transformed parent).
 * @returns true when the camera was placed.
 * @example const { U, V, N } = cameraFrame(theta, phi); setCameraFromFrame(cam, cameraPosition(rho, theta, phi), U, V, N)
 */
export function setCameraFromFrame(camera: Camera, eye: Vec3, U: Vec3, V: Vec3, N: Vec3, tolerance = FRAME_TOLERANCE): boolean {
  const u = new Vector3(U[0], U[1], U[2]);
  const v = new Vector3(V[0], V[1], V[2]);
  const back = new Vector3(-N[0], -N[1], -N[2]);
  const lu = u.length(), lv = v.length(), ln = back.length();
  if (!(lu > 0 && lv > 0 && ln > 0) || ![lu, lv, ln].every(Number.isFinite)) return false;
  u.divideScalar(lu);
  v.divideScalar(lv);
  back.divideScalar(ln);
  const orthogonal = Math.abs(u.dot(v)) <= tolerance && Math.abs(u.dot(back)) <= tolerance && Math.abs(v.dot(back)) <= tolerance;
  // (U, V, −N) direct  ⇔  (U ∧ V)·(−N) = +1  ⇔  (U, V, N) left-handed.
  const direct = Math.abs(new Vector3().crossVectors(u, v).dot(back) - 1) <= tolerance;
  if (!orthogonal || !direct) return false;
  const basis = new Matrix4().makeBasis(u, v, back);
  camera.quaternion.setFromRotationMatrix(basis);
  camera.position.set(eye[0], eye[1], eye[2]);
  // Keep camera.up consistent with the z-up world (the orbit control or lookAt may read it later).
  camera.up.set(0, 0, 1);
  camera.updateMatrixWorld(true);
  return true;
}

/**
 * Put a three.js camera where the slides' camera matrix C (world -> camera coordinates, rows
 * U, V, N and translation −R·eye, `cameraMatrix` / `lookAtMatrix` / `frameMatrix`) says:
 * the eye is −Rᵀ t, the frame is C's first three rows. Same conditions as
 * `setCameraFromFrame`, and C's rows U, V, N must be unit vectors and its last row 0 0 0 1.
 * @returns true when the camera was placed, false (camera unchanged) otherwise.
 * @example setCameraFromViewMatrix(lessonCamera, model.C)
 */
export function setCameraFromViewMatrix(camera: Camera, C: Mat4, tolerance = FRAME_TOLERANCE): boolean {
  if (C.length !== 16) return false;
  if (Math.abs(C[3]!) > tolerance || Math.abs(C[7]!) > tolerance || Math.abs(C[11]!) > tolerance || Math.abs(C[15]! - 1) > tolerance) {
    return false;
  }
  const U: Vec3 = [C[0]!, C[4]!, C[8]!];
  const V: Vec3 = [C[1]!, C[5]!, C[9]!];
  const N: Vec3 = [C[2]!, C[6]!, C[10]!];
  // The eye below assumes unit rows; a scaled C is not a camera pose.
  for (const r of [U, V, N]) if (Math.abs(Math.hypot(r[0], r[1], r[2]) - 1) > tolerance) return false;
  const t0 = C[12]!, t1 = C[13]!, t2 = C[14]!;
  // C = [R | t] with t = −R·eye and R orthonormal, so eye = −Rᵀ t = −(t0 U + t1 V + t2 N).
  const eye: Vec3 = [
    -(t0 * U[0] + t1 * V[0] + t2 * N[0]),
    -(t0 * U[1] + t1 * V[1] + t2 * N[1]),
    -(t0 * U[2] + t1 * V[2] + t2 * N[2]),
  ];
  return setCameraFromFrame(camera, eye, U, V, N, tolerance);
}
