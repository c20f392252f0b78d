/**
 * ffd's target task (src/kit/exercises.ts, TargetTaskSpec), loaded when the learner shows the
 * target: drag control points until the deformed probe X_def lands on a target drawn at X + d, d
 * drawn for the page's seed. Met, the probe inside the box, when ‖X_def − (X + d)‖ ≤ 0.05. Every
 * d offered rises by 0.2 to 0.3: at the opening probe none of the presets moves it up or down (the
 * bulge, the bend and the twist are horizontal there), and one step of the editor (0.05) moves X_def
 * by at most 0.05, so neither the opening state nor one click meets it.
 */
import type { TargetTaskSpec } from '../../src/kit/exercises';
import type { Vec3 } from '../../src/math/types';

export const TOLERANCE = 0.05;

const SIDE = [-0.2, -0.1, 0, 0.1, 0.2];
/** Every d offered. */
export const CANDIDATES: readonly { readonly dx: number; readonly dy: number; readonly dz: number }[] = SIDE.flatMap((dx) => SIDE.flatMap((dy) => [0.2, 0.25, 0.3].map((dz) => ({ dx, dy, dz }))));

export const targets: readonly TargetTaskSpec<unknown, { readonly X: Vec3; readonly Xdef: Vec3 | null; readonly inside: boolean }>[] = [
  {
    id: 'land-on',
    kind: 'target',
    params: ['P'],
    givenSymbols: { dx: { symbol: 'd₁', unit: '' }, dy: { symbol: 'd₂', unit: '' }, dz: { symbol: 'd₃', unit: '' } },
    target: (d) => ({ ...d.pick(CANDIDATES) }),
    // the gap to X + d, component by component (no square root: it runs on every update)
    met: (t, _p, m) => {
      if (!m.inside || !m.Xdef) return false;
      const a = m.Xdef[0] - m.X[0] - t.dx!, b = m.Xdef[1] - m.X[1] - t.dy!, c = m.Xdef[2] - m.X[2] - t.dz!;
      return a * a + b * b + c * c <= TOLERANCE * TOLERANCE + 1e-12;
    },
  },
];
