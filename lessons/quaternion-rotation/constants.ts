/** Constants of the quaternion-rotation lesson shared by lesson.ts and scene.ts (no text, no kit). */
import type { Vec3 } from '../../src/math/types';

/**
 * The lesson's sections, one per presentation step (the `section` parameter's values, in order):
 * each is one idea of one of the five parts below, small enough to fit a projector beside the view.
 * A URL written before a part was split names its first section (`section=compose`), which is kept.
 */
export const SECTIONS = ['rotate', 'point', 'compose', 'assoc', 'reverse', 'euler', 'gimbal', 'annex', 'y-up', 'slerp'] as const;
export type Section = (typeof SECTIONS)[number];

/** The five parts: the scene draws one part's objects, the page shows one part's controls, panels, prose and exercises. */
export const PARTS = ['rotate', 'compose', 'euler', 'annex', 'slerp'] as const;
export type Part = (typeof PARTS)[number];

/** The part each section belongs to. */
export const PART_OF: Readonly<Record<Section, Part>> = {
  rotate: 'rotate', point: 'rotate',
  compose: 'compose', assoc: 'compose', reverse: 'compose',
  euler: 'euler', gimbal: 'euler',
  annex: 'annex', 'y-up': 'annex',
  slerp: 'slerp',
};

/** The six orders of three rotations about j (pitch), k (yaw) and i (roll); the slide's is `pyr`. */
export const ORDERS = ['pyr', 'pry', 'ypr', 'yrp', 'rpy', 'ryp'] as const;
export type Order = (typeof ORDERS)[number];
const FACTOR_NAME = { p: 'pitch', y: 'yaw', r: 'roll' } as const;

/** The annex's animation: `axe=[sqrt(2)/2,-sqrt(2)/2,0.0]`, `point=[0,delta,delta,delta]` with delta = 0.5. */
export const ANNEX_AXIS: Vec3 = [Math.SQRT2 / 2, -Math.SQRT2 / 2, 0];
export const ANNEX_POINT: Vec3 = [0.5, 0.5, 0.5];

/** Points of the model drawn on the slerp section (in the body frame of the little plane). */
export const BODY_NOSE: Vec3 = [1.6, 0, 0];
export const BODY_WING: Vec3 = [0, 1.1, 0];
/** Samples of the slerp paths (t = 0 … 1). */
export const SLERP_SAMPLES = 48;

/** `q_pitch q_yaw q_roll` for 'pyr', and so on. */
export function orderText(order: Order): string {
  return [...order].map((c) => `q_${FACTOR_NAME[c as 'p' | 'y' | 'r']}`).join(' ');
}

