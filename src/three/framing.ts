/**
 * The starting camera of a lesson whose view must hold a whole lattice (ffd, effd): how far back
 * to stand so that every point is in the picture, whatever the canvas's shape. Pure: Vec3 in,
 * a distance out.
 */
import { cross, dot, length, normalize, scale, sub } from '../math/vec3';
import type { Vec3 } from '../math/types';

/**
 * How far from `target` a perspective camera must stand, on the line from `target` through
 * `from`, for every point to be in its picture (z up, vertical field of view `fovDeg`, aspect
 * width / height), each at most `fill` of the way from the picture's centre to its edge. At
 * least the distance of `from` itself: a wide screen keeps the pose, a phone's narrow view
 * moves back until the whole lattice is in it.
 */
export function framingDistance(points: readonly Vec3[], from: Vec3, target: Vec3, fovDeg: number, aspect: number, fill = 0.92): number {
  const back = normalize(sub(from, target)) ?? [0, 0, 1];
  const forward = scale(back, -1);
  const right = normalize(cross(forward, [0, 0, 1])) ?? [1, 0, 0];
  const up = cross(right, forward);
  const tanV = Math.tan((fovDeg * Math.PI) / 360) * fill;
  const tanH = tanV * aspect;
  let d = length(sub(from, target));
  for (const p of points) {
    const q = sub(p, target);
    // the point's depth in front of the camera is d − q·back: it must see |x| ≤ tanH·depth and |y| ≤ tanV·depth
    d = Math.max(d, dot(q, back) + Math.abs(dot(q, right)) / tanH, dot(q, back) + Math.abs(dot(q, up)) / tanV);
  }
  return d;
}
