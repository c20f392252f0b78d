/**
 * The FFD lesson's target in the 3D view (its target task, targets.ts), loaded by scene.ts when the
 * learner first shows it: a green point at X + d, where the deformed probe X_def must land, in a
 * see-through green ball drawn through the teapot, and a green dashed line from the probe X to it.
 */
import { LineDashedMaterial, Mesh, MeshBasicMaterial, SphereGeometry } from 'three';
import type { Scene } from 'three';
import { createSegments } from '../../src/three/segments';
import type { Vec3 } from '../../src/math/types';

export const TARGET_COLOR = '#15803d';

export interface TargetDraw {
  set(target: Readonly<Record<string, number>> | null): void;
  /** The probe X (the target is drawn at X + d). */
  update(probe: Vec3): void;
  dispose(): void;
}

export function createTargetDraw(scene: Scene): TargetDraw {
  const dot = new Mesh(new SphereGeometry(0.045, 12, 8), new MeshBasicMaterial({ color: TARGET_COLOR, depthTest: false }));
  const ball = new Mesh(new SphereGeometry(0.12, 20, 14), new MeshBasicMaterial({ color: TARGET_COLOR, transparent: true, opacity: 0.45, depthTest: false, depthWrite: false }));
  ball.renderOrder = 3;
  dot.renderOrder = 4;
  const link = createSegments(1, new LineDashedMaterial({ color: TARGET_COLOR, dashSize: 0.05, gapSize: 0.05 }));
  scene.add(dot, ball, link.object);
  let d: Vec3 | null = null;
  let probe: Vec3 = [0, 0, 0];
  const draw = () => {
    for (const o of [dot, ball, link.object]) o.visible = d !== null;
    if (!d) return;
    const at: Vec3 = [probe[0] + d[0], probe[1] + d[1], probe[2] + d[2]];
    dot.position.set(at[0], at[1], at[2]);
    ball.position.set(at[0], at[1], at[2]);
    link.set([[probe, at]]);
  };
  return {
    set(target) {
      d = target ? [target.dx!, target.dy!, target.dz!] : null;
      draw();
    },
    update(p) {
      probe = p;
      draw();
    },
    dispose() {
      for (const m of [dot, ball]) {
        m.geometry.dispose();
        m.material.dispose();
      }
      link.dispose();
    },
  };
}
