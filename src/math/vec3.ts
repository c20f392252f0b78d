/**
 * 3D vectors as readonly tuples. Every function returns a new value.
 * Slides: "Systèmes de coordonnées", "Transformation de repères" (dot and cross products).
 */
import type { Vec3 } from './types';

/** Sum u + v. */
export function add(u: Vec3, v: Vec3): Vec3 {
  return [u[0] + v[0], u[1] + v[1], u[2] + v[2]];
}

/** Difference u − v (the vector from v to u). */
export function sub(u: Vec3, v: Vec3): Vec3 {
  return [u[0] - v[0], u[1] - v[1], u[2] - v[2]];
}

/** Scalar multiple s·u. */
export function scale(u: Vec3, s: number): Vec3 {
  return [u[0] * s, u[1] * s, u[2] * s];
}

/** Dot product u · v = uₓvₓ + u_yv_y + u_zv_z (slide "Repère orthonormé": U·V = 0). */
export function dot(u: Vec3, v: Vec3): number {
  return u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
}

/**
 * Cross product u ∧ v (written ∧ on the slides, "Choix de direction de visée"):
 * (u_y v_z − u_z v_y, u_z vₓ − uₓ v_z, uₓ v_y − u_y vₓ).
 */
export function cross(u: Vec3, v: Vec3): Vec3 {
  return [u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]];
}

/** Euclidean length ‖u‖ = √(u · u), computed with hypot so huge or tiny entries do not overflow. */
export function length(u: Vec3): number {
  return Math.hypot(u[0], u[1], u[2]);
}

/**
 * Unit vector u / ‖u‖ (slide: U = N∧k / ‖N∧k‖).
 * @returns null when ‖u‖ is 0 or not finite: a zero vector has no direction.
 */
export function normalize(u: Vec3): Vec3 | null {
  const l = length(u);
  if (!(l > 0) || !Number.isFinite(l)) return null;
  return [u[0] / l, u[1] / l, u[2] / l];
}
