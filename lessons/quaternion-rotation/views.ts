/**
 * Where the quaternion-rotation scene puts its camera and its planes, per section: plain data with
 * no imports, shared by scene.ts and the browser test (which computes where a handle is drawn).
 */
type Vec3 = readonly [number, number, number];
/** The scene's five parts (constants.ts's PARTS; repeated here, as this file imports nothing). */
type Part = 'rotate' | 'compose' | 'euler' | 'annex' | 'slerp';

/** The main camera's home pose for each part (z-up; the viewport's field of view is 40°). */
export const HOMES: Readonly<Record<Part, { position: Vec3; target: Vec3 }>> = {
  // seen from well off the plane of the default circle (⊥ (0, −1, 1)), so it reads as a wide ellipse
  rotate: { position: [4.6, -3.8, 3.7], target: [0, 0, 0.2] },
  compose: { position: [5.2, -2.6, 3.8], target: [0, 0, 0.2] },
  euler: { position: [9.2, -1.3, 4.4], target: [0, 0, 0.1] },
  annex: { position: [3.1, 2.0, 2.1], target: [0.05, 0, 0.25] },
  slerp: { position: [5.6, 3.6, 3.4], target: [0, 0, 0] },
};
/** Where the two planes of the euler section sit: the slide's order on the left, the other on the right. */
export const EULER_AT: { main: Vec3; other: Vec3 } = { main: [0, -2.6, 0], other: [0, 2.6, 0] };

