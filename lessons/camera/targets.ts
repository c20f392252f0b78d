/**
 * camera's target task (src/kit/exercises.ts, TargetTaskSpec), loaded when the learner shows the
 * target: a target camera drawn for the page's seed, to be matched with the ρ, θ, φ sliders.
 * Met when ρ is within 0.3 and θ and φ within 3° of the target's (θ up to a full turn). The target
 * is never the opening view (ρ = 8, θ = 30°, φ = 60°) nor one step of a slider from it: its θ is at
 * least 15° from 30°, and its φ keeps away from the poles, where θ would not show.
 */
import type { TargetTaskSpec } from '../../src/kit/exercises';

export const RHO_TOLERANCE = 0.3;
export const ANGLE_TOLERANCE = 3;

/** The gap between two azimuths, in degrees, in (−180, 180]. */
const azimuthGap = (a: number, b: number) => {
  const d = (((a - b) % 360) + 360) % 360;
  return d > 180 ? d - 360 : d;
};

export const targets: readonly TargetTaskSpec<{ readonly rho: number; readonly theta: number; readonly phi: number }>[] = [
  {
    id: 'match-view',
    kind: 'target',
    params: ['rho', 'theta', 'phi'],
    target: (d) => ({
      rho: d.int(3, 12),
      theta: d.pick([-165, -150, -135, -120, -105, -90, -75, -60, -45, -30, -15, 0, 60, 75, 90, 105, 120, 135, 150, 165, 180]),
      phi: d.pick([30, 45, 75, 90, 105, 120, 135]),
    }),
    met: (t, p) => Math.abs(p.rho - t.rho!) <= RHO_TOLERANCE + 1e-9 && Math.abs(azimuthGap(p.theta, t.theta!)) <= ANGLE_TOLERANCE + 1e-9 && Math.abs(p.phi - t.phi!) <= ANGLE_TOLERANCE + 1e-9,
  },
];
