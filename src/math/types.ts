/**
 * Shared value types of src/math.
 *
 * Conventions, stated once for every module:
 * - column vectors, P' = M P; a chain P' = Mn … M1 P applies M1 first;
 * - matrices are Float64Array in COLUMN-MAJOR order (gl-matrix, three.js `Matrix4.elements`,
 *   WebGL). The slide's entry M_ij (row i, column j, 1-based) is `m[(j-1)*4 + (i-1)]` in a
 *   Mat4 and `m[(j-1)*3 + (i-1)]` in a Mat3. Trap: a literal `new Float64Array([...])`
 *   written row by row is the TRANSPOSE; use `fromRows`;
 * - quaternions are SCALAR FIRST, [q0, q1, q2, q3] as on the slides; gl-matrix and three.js
 *   store x, y, z, w (convert with `toXYZW` / `fromXYZW`);
 * - the world is z-up (the camera turns about k); angles are radians.
 */

/** A point or a direction of 3D space. */
export type Vec3 = readonly [number, number, number];
/** A homogeneous point (x, y, z, w). */
export type Vec4 = readonly [number, number, number, number];
/** A quaternion [q0, q1, q2, q3] = q0 + q1 i + q2 j + q3 k, scalar first. */
export type Quat = readonly [number, number, number, number];
/** A 3×3 matrix, 9 entries, column-major. */
export type Mat3 = Float64Array;
/** A 4×4 homogeneous matrix, 16 entries, column-major. */
export type Mat4 = Float64Array;
