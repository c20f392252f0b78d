/**
 * The cylindrical lattice's frame as the EFFD mesh kernels use it (slide "Extended Free Form
 * Deformation"): the inside tests with their tolerance, the degenerate cylinder, the angle
 * parameter r = angle/2π, the axis nudge of the normals, the handles' checks and the identity's
 * partials of the sum of the moves.
 *
 * Trap: ../effd.ts's `cylindricalLocalCoords` and `deformPointCylindrical` use these same
 * functions, so that a vertex gets bit for bit the same (r, s, t) in the slide's form and in the
 * kernels. No module-level mutable state (the constants are numbers).
 */
import type { CylindricalLattice } from './lattices';

// Cylindrical parameters within this of their range count as inside (and are clamped), so that a
// vertex exactly on the cylinder's wall or caps is not left behind by rounding.
const INSIDE_TOLERANCE = 1e-9;
export const TWO_PI = 2 * Math.PI;
// Off the axis by this fraction of the radius, the mesh normals of axis vertices are evaluated
// (see deformNormalsCylindrical): far below a Float32 mesh's spacing, far above rounding.
export const AXIS_NUDGE = 1e-6;

/** A radius ≤ 0, a zero height or anything not finite: the functions return null / false. */
export function degenerate(lattice: CylindricalLattice): boolean {
  const { radius, height, baseCenter: c } = lattice;
  const badRadius = !(radius > 0) || !Number.isFinite(radius);
  const badHeight = height === 0 || !Number.isFinite(height);
  return badRadius || badHeight || !c.every(Number.isFinite);
}

/** s clamped when inside up to INSIDE_TOLERANCE, NaN when outside. */
export function insideRadial(s: number): number {
  return s <= 1 ? s : s <= 1 + INSIDE_TOLERANCE ? 1 : NaN;
}

/** t clamped when inside up to INSIDE_TOLERANCE, NaN when outside. */
export function insideHeight(t: number): number {
  if (t >= 0 && t <= 1) return t;
  if (t >= -INSIDE_TOLERANCE && t < 0) return 0;
  if (t > 1 && t <= 1 + INSIDE_TOLERANCE) return 1;
  return NaN;
}

/** r = angle/2π in [0, 1) with the angle atan2(dy, dx) taken in [0, 2π) (0 on the axis). */
export function angleParameter(dx: number, dy: number): number {
  let angle = Math.atan2(dy, dx);
  if (angle < 0) angle += TWO_PI;
  const r = angle / TWO_PI;
  return r < 1 ? r : 0;
}

/** The number of distinct handles. */
export function handleCount(lattice: CylindricalLattice): number {
  return lattice.handles.length / 3;
}

export function checkHandle(lattice: CylindricalLattice, h: number): void {
  if (!Number.isInteger(h) || h < 0 || h >= handleCount(lattice)) {
    throw new RangeError(`handle ${h} is outside 0..${handleCount(lattice) - 1}`);
  }
}

/** Every node (i, j, k) bound to handle h, in flat order. @throws RangeError for an unknown handle. */
export function handleNodes(lattice: CylindricalLattice, h: number): [number, number, number][] {
  checkHandle(lattice, h);
  const { m, n } = lattice;
  const nodes: [number, number, number][] = [];
  lattice.nodeHandle.forEach((bound, q) => {
    if (bound === h) nodes.push([Math.floor(q / ((m + 1) * (n + 1))), Math.floor(q / (n + 1)) % (m + 1), q % (n + 1)]);
  });
  return nodes;
}

export function checkMesh(src: Float32Array, out: Float32Array, perVertex: number): void {
  if (src.length % 3 !== 0) throw new RangeError('src must hold x, y, z per vertex (length a multiple of 3)');
  if (out.length < (src.length / 3) * perVertex) throw new RangeError('out is too short for src');
}

export function checkCylinder(lattice: CylindricalLattice): void {
  const { l, m, n } = lattice;
  if (lattice.points.length !== (l + 1) * (m + 1) * (n + 1) * 3) throw new RangeError('lattice.points has the wrong length');
}

/**
 * The identity's partials in (s, r, t) at (dx, dy) = X − baseCenter, added to the sum's (the sum of
 * the moves, X + Σ B ΔP): X = c + (sR cos 2πr, sR sin 2πr, t·h), so ∂X/∂s = R(dx, dy, 0)/ρ,
 * ∂X/∂r = 2π(−dy, dx, 0), ∂X/∂t = (0, 0, h). With them J = (M_id + M)·D = I + M·D. Adds to
 * res[o..o+8] (∂/∂s at o, ∂/∂r at o + 3, ∂/∂t at o + 6).
 */
export function addIdentityPartials(res: Float64Array, o: number, dx: number, dy: number, rho: number, radius: number, height: number): void {
  res[o]! += (radius * dx) / rho;
  res[o + 1]! += (radius * dy) / rho;
  res[o + 3]! += -TWO_PI * dy;
  res[o + 4]! += TWO_PI * dx;
  res[o + 8]! += height;
}
