/**
 * The object the chain moves: a small house, as plain data (no three.js), so that `compute` can
 * check in Node where the projective part sends it. Base on the plane z = 0, centred on O,
 * x ∈ [−0.5, 0.5], y ∈ [−0.4, 0.4], walls up to z = 1, the ridge along x at z = 1.5, a door on
 * the −y wall and a chimney on the −y slope near +x: nothing about it is symmetric, so every
 * rotation and mirror shows.
 */
import { transformHomogeneous } from '../../src/math/mat4';
import type { Mat4, Vec3 } from '../../src/math/types';

/** A face: its corners in order (counter-clockwise seen from outside) and a colour name. */
export interface Face {
  readonly corners: readonly Vec3[];
  readonly part: 'wall' | 'roof' | 'door' | 'chimney' | 'floor';
}

const [X, Y, H, R] = [0.5, 0.4, 1, 1.5];
// chimney: a square prism from the roof up to z = 1.75, x ∈ [0.15, 0.3], y ∈ [−0.25, −0.1]
const [cx0, cx1, cy0, cy1, cz1] = [0.15, 0.3, -0.25, -0.1, 1.75];
/** Height of the −y roof slope above (x, y): from z = 1 at y = −0.4 to z = 1.5 at y = 0. */
const roofAt = (y: number) => H + ((R - H) * (y + Y)) / Y;

export const faces: readonly Face[] = [
  { part: 'floor', corners: [[-X, -Y, 0], [-X, Y, 0], [X, Y, 0], [X, -Y, 0]] },
  { part: 'wall', corners: [[-X, -Y, 0], [X, -Y, 0], [X, -Y, H], [-X, -Y, H]] },
  { part: 'wall', corners: [[X, Y, 0], [-X, Y, 0], [-X, Y, H], [X, Y, H]] },
  { part: 'wall', corners: [[X, -Y, 0], [X, Y, 0], [X, Y, H], [X, 0, R], [X, -Y, H]] },
  { part: 'wall', corners: [[-X, Y, 0], [-X, -Y, 0], [-X, -Y, H], [-X, 0, R], [-X, Y, H]] },
  { part: 'roof', corners: [[-X, -Y, H], [X, -Y, H], [X, 0, R], [-X, 0, R]] },
  { part: 'roof', corners: [[X, Y, H], [-X, Y, H], [-X, 0, R], [X, 0, R]] },
  // the door, a hair in front of the −y wall
  { part: 'door', corners: [[-0.3, -Y - 0.005, 0], [-0.08, -Y - 0.005, 0], [-0.08, -Y - 0.005, 0.6], [-0.3, -Y - 0.005, 0.6]] },
  { part: 'chimney', corners: [[cx0, cy0, roofAt(cy0)], [cx1, cy0, roofAt(cy0)], [cx1, cy0, cz1], [cx0, cy0, cz1]] },
  { part: 'chimney', corners: [[cx1, cy0, roofAt(cy0)], [cx1, cy1, roofAt(cy1)], [cx1, cy1, cz1], [cx1, cy0, cz1]] },
  { part: 'chimney', corners: [[cx1, cy1, roofAt(cy1)], [cx0, cy1, roofAt(cy1)], [cx0, cy1, cz1], [cx1, cy1, cz1]] },
  { part: 'chimney', corners: [[cx0, cy1, roofAt(cy1)], [cx0, cy0, roofAt(cy0)], [cx0, cy0, cz1], [cx0, cy1, cz1]] },
  { part: 'chimney', corners: [[cx0, cy0, cz1], [cx1, cy0, cz1], [cx1, cy1, cz1], [cx0, cy1, cz1]] },
];

/** Every distinct corner of the house (its convex hull's vertices are among them). */
export const corners: readonly Vec3[] = (() => {
  const seen = new Map<string, Vec3>();
  for (const f of faces) for (const c of f.corners) seen.set(c.join(','), c);
  return [...seen.values()];
})();

/** The outline drawn over the faces: each face's border, as segments. */
export const edges: readonly (readonly [Vec3, Vec3])[] = faces.flatMap((f) => f.corners.map((c, k) => [c, f.corners[(k + 1) % f.corners.length]!] as const));

/** The probe point's default: the +x end of the ridge. */
export const RIDGE_END: Vec3 = [X, 0, R];

/** Below this, a w' counts as zero (the point is sent to infinity). */
export const W_EPSILON = 1e-9;

/** The smallest and largest w' over the house's corners under M. */
export function wOver(M: Mat4): [number, number] {
  let lo = Infinity;
  let hi = -Infinity;
  for (const c of corners) {
    const w = transformHomogeneous(M, [c[0], c[1], c[2], 1])[3];
    lo = Math.min(lo, w);
    hi = Math.max(hi, w);
  }
  return [lo, hi];
}

/**
 * w' keeps one strict sign over the whole house, so M draws it in one piece. w' is an affine
 * function of the point, so its extremes over the (convex hull of the) house are at corners.
 */
export const oneSign = ([lo, hi]: readonly [number, number]): boolean => lo > W_EPSILON || hi < -W_EPSILON;
