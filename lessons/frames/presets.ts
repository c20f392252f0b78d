/**
 * Ready-made frames (U, V, N, origin) for the preset choice of the frames lesson. Every
 * component sits on the controls' step grid (0.01 for the axes, 0.1 for the origin), so a
 * preset is reproduced exactly by the sliders and by the URL: the orthonormal ones use the
 * 3-4-5 triangle (0.6, 0.8) instead of cos 30°, which no 0.01 grid holds.
 * Pure data and one pure function; no DOM.
 */
import type { Vec3 } from '../../src/math/types';

export interface FrameValues {
  readonly U: Vec3;
  readonly V: Vec3;
  readonly N: Vec3;
  readonly origin: Vec3;
}

export type PresetName = 'world' | 'object' | 'camera' | 'skewed' | 'scaled';

/**
 * The camera of the CCS: the closed form of the camera lesson (`cameraMatrix`) at ρ = 5,
 * θ = arctan(3/4) ≈ 36.87°, φ = arctan(4/3) ≈ 53.13°, chosen so that sin and cos are 0.6 and
 * 0.8 and every entry of its frame is a two-decimal number.
 */
export const CAMERA = { rho: 5, theta: Math.atan2(3, 4), phi: Math.atan2(4, 3) } as const;

export const PRESETS: Readonly<Record<PresetName, FrameValues>> = {
  // The world frame itself: C is the identity.
  world: { U: [1, 0, 0], V: [0, 1, 0], N: [0, 0, 1], origin: [0, 0, 0] },
  // An orthonormal, direct object frame, tilted: U ∧ V = N exactly in decimals.
  object: { U: [0.8, 0.6, 0], V: [-0.48, 0.64, 0.6], N: [0.36, -0.48, 0.8], origin: [-2, -1, 0] },
  // The rows of cameraMatrix(CAMERA): U = (−sin θ, cos θ, 0), V = (−cos φ cos θ, −cos φ sin θ, sin φ),
  // N = (−sin φ cos θ, −sin φ sin θ, −cos φ), at C = ρ(sin φ cos θ, sin φ sin θ, cos φ). Left-handed.
  camera: { U: [-0.6, 0.8, 0], V: [-0.48, -0.36, 0.8], N: [-0.64, -0.48, -0.6], origin: [3.2, 2.4, 3] },
  // Unit vectors, but U and V make an angle of about 53° (U·V = 0.6).
  skewed: { U: [0.8, 0.6, 0], V: [0, 1, 0], N: [0, 0, 1], origin: [-2, -1, 0] },
  // Orthogonal, but ‖U‖ = 1.25, ‖V‖ = 0.8 and ‖N‖ = 1.2.
  scaled: { U: [1, 0.75, 0], V: [-0.48, 0.64, 0], N: [0, 0, 1.2], origin: [-2, -1, 0] },
};

export const PRESET_NAMES = Object.keys(PRESETS) as PresetName[];

const same = (a: Vec3, b: Vec3) => a[0] === b[0] && a[1] === b[1] && a[2] === b[2];

/** The preset whose four vectors are exactly these, or null (a frame of the learner's own). */
export function matchingPreset(f: FrameValues): PresetName | null {
  for (const name of PRESET_NAMES) {
    const p = PRESETS[name];
    if (same(p.U, f.U) && same(p.V, f.V) && same(p.N, f.N) && same(p.origin, f.origin)) return name;
  }
  return null;
}
