/**
 * The 3D view's home pose (world units, z up): the three frames and P all in sight, U, V, N well
 * apart on screen. A narrow canvas (a phone held upright) sees less to the sides, so the camera
 * backs away along the same line of sight.
 */
import type { Vec3 } from '../../src/math/types';

const TARGET: Vec3 = [0.8, 0.7, 1.4];
const POSITION: Vec3 = [7.7, -4.6, 6.3];
/** The viewport's default vertical field of view, degrees (src/three/viewport.ts). */
export const HOME_FOV = 40;

/** The home position and target for a canvas of this width / height. */
export function homePose(aspect: number): { position: Vec3; target: Vec3 } {
  const k = aspect < 1.3 ? 1.3 : 1;
  const position = POSITION.map((x, i) => TARGET[i]! + k * (x - TARGET[i]!)) as unknown as Vec3;
  return { position, target: TARGET };
}
