/**
 * quaternion-rotation's target task (src/kit/exercises.ts, TargetTaskSpec), loaded when the learner
 * shows the target: find the rotation q (axis q⃗ and angle θ of part 1) that takes the little plane
 * A, at rest, onto B, the plane turned by a rotation drawn for the page's seed. Met in part 1 when
 * the rotation left between q A and B turns by at most 5°: 2 acos |q · q_B| ≤ 5° (q and −q are the
 * same rotation). B's rotation is about a simple axis (along the axes, or the diagonal of a face or
 * of the cube) by a multiple of 30° or 45°, at least 20° from the opening q (about (0, −1, 1) by
 * 90°), so neither the opening state nor one step of a control meets it.
 */
import type { TargetTaskSpec } from '../../src/kit/exercises';
import { dot, fromAxisAngle } from '../../src/math/quaternion';
import type { Quat, Vec3 } from '../../src/math/types';
import type { RotationModel } from './model';
import { radians } from '../../src/kit/params';

export const TOLERANCE_DEGREES = 5;

/** The angle (degrees) of the rotation that takes q onto r: 2 acos |q · r|, both unit quaternions. */
export const rotationGap = (q: Quat, r: Quat): number => (2 * Math.acos(Math.min(1, Math.abs(dot(q, r)))) * 180) / Math.PI;

const AXES: readonly Vec3[] = [
  [1, 0, 0], [0, 1, 0], [0, 0, 1], [-1, 0, 0], [0, -1, 0], [0, 0, -1],
  [1, 1, 0], [1, -1, 0], [1, 0, 1], [-1, 0, 1], [0, 1, 1], [0, 1, -1], [1, 1, 1], [1, -1, 1], [-1, 1, 1], [1, 1, -1],
];
const ANGLES = [45, 60, 90, 120, 135, 150, 180, -45, -90, -120];
const OPENING = fromAxisAngle([0, -1, 1], radians(90))!;

/** Every target offered: an axis and an angle, at least 20° from the opening rotation. */
export const CANDIDATES: readonly { readonly ax: number; readonly ay: number; readonly az: number; readonly angle: number }[] = AXES.flatMap(([ax, ay, az]) =>
  ANGLES.map((angle) => ({ ax, ay, az, angle })),
).filter((c) => rotationGap(fromAxisAngle([c.ax, c.ay, c.az], radians(c.angle))!, OPENING) >= 20);

export const targets: readonly TargetTaskSpec<unknown, Pick<RotationModel, 'part' | 'q'>>[] = [
  {
    id: 'turn-onto',
    kind: 'target',
    params: ['axis', 'angle'],
    target: (d) => ({ ...d.pick(CANDIDATES) }),
    met: (t, _p, m) => {
      if (m.part !== 'rotate' || !m.q) return false;
      const b = fromAxisAngle([t.ax!, t.ay!, t.az!], radians(t.angle!));
      return b !== null && rotationGap(m.q, b) <= TOLERANCE_DEGREES + 1e-9;
    },
  },
];
