/**
 * The quaternion-rotation lesson's target in the 3D view (its target task, targets.ts), loaded by
 * scene.ts when the learner first shows it, in the rotate part's group: the little plane A turned by
 * the lesson's q (solid; at q = 1 it is at rest, nose along i, left wing along j) and B, the plane
 * turned by the target rotation (see-through, green), both about one centre up and to the left of
 * the rotation's drawing as the part's home camera sees it. The task is met when A covers B.
 */
import type { Group } from 'three';
import type { fromAxisAngle } from '../../src/math/quaternion';
import type { Quat, Vec3 } from '../../src/math/types';
import type { createPlane } from './plane';

const SCALE = 0.6;
/** Where both planes turn about: in the part's free corner (views.ts HOMES.rotate looks from (4.6, −3.8, 3.7)). */
export const TARGET_AT: Vec3 = [-1, -1.2, 1.6];

export interface TargetDraw {
  set(target: Readonly<Record<string, number>> | null): void;
  /** The lesson's rotation q (null for a zero axis: the plane keeps its last place). */
  update(q: Quat | null): void;
  dispose(): void;
}

/** What the scene hands over of what it imports already (imported here, they would be split into chunks of their own, and every page would load one more). */
export interface SceneTools {
  readonly createPlane: typeof createPlane;
  readonly fromAxisAngle: typeof fromAxisAngle;
}

export function createTargetDraw(group: Group, { createPlane, fromAxisAngle }: SceneTools): TargetDraw {
  /** The target's rotation: about (ax, ay, az) by `angle` degrees. */
  const targetRotation = (t: Readonly<Record<string, number>>): Quat | null => fromAxisAngle([t.ax!, t.ay!, t.az!], (t.angle! * Math.PI) / 180);
  const turned = createPlane({ scale: SCALE });
  const b = createPlane({ ghost: true, scale: SCALE, wingColor: '#2e7d32', bodyColor: '#66bb6a' });
  turned.set([1, 0, 0, 0], TARGET_AT);
  const planes = [turned, b];
  for (const p of planes) {
    p.setVisible(false);
    group.add(p.object);
  }
  return {
    set(target) {
      const q = target && targetRotation(target);
      if (q) b.set(q, TARGET_AT);
      planes.forEach((p) => p.setVisible(q !== null));
    },
    update(q) {
      if (q) turned.set(q, TARGET_AT);
    },
    dispose() {
      planes.forEach((p) => p.dispose());
    },
  };
}
