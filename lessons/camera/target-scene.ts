/**
 * The camera lesson's target in the 3D view (its target task, targets.ts), loaded by scene.ts when
 * the learner first shows it: a green ghost camera with its frustum where the target camera stands,
 * and beside the lesson's inset a second one, "Target view", the picture that camera sees. The two
 * insets have the same size, field of view and aspect: the task is met when they show the same
 * picture. Neither inset draws the ghost (as neither draws the lesson camera's own frustum).
 */
import { PerspectiveCamera } from 'three';
import { cameraMatrix, cameraPosition } from '../../src/math/camera';
import type { createFrustum } from '../../src/three/helpers';
import type { setCameraFromViewMatrix } from '../../src/three/convert';
import type { View } from '../../src/three/viewport';
import type { SceneContext } from '../../src/runtime/scene';
import type { Lang } from '../../src/kit/i18n';
import type { Vec3 } from '../../src/math/types';

export const TARGET_COLOR = '#2e7d32';

export interface TargetView {
  set(target: Readonly<Record<string, number>> | null): void;
  setLang(lang: Lang): void;
  dispose(): void;
}

/** What the scene hands over of what it imports already (imported here, they would be split into chunks of their own, and every page would load one more). */
export interface SceneTools {
  readonly createFrustum: typeof createFrustum;
  readonly setCameraFromViewMatrix: typeof setCameraFromViewMatrix;
}

/**
 * @param inset the lesson's inset (through the lesson camera): the target's mirrors it on the left
 * @param fovY the insets' vertical field of view, degrees; `aspect` their shape
 */
export function createTargetView(ctx: SceneContext, inset: View, fovY: number, aspect: number, { createFrustum, setCameraFromViewMatrix }: SceneTools): TargetView {
  const { viewport } = ctx;
  const ghost = createFrustum({ color: TARGET_COLOR });
  viewport.scene.add(ghost.object);
  const lens = new PerspectiveCamera(fovY, aspect, 0.1, 200);
  lens.up.set(0, 0, 1);
  viewport.scene.add(lens);
  const hide = [...(inset.hide ?? []), ghost.object];
  const lessonInset: View = { ...inset, hide };
  const targetInset: View = {
    camera: lens,
    rect: (width, height) => {
      const r = inset.rect(width, height);
      return { ...r, x: width - r.x - r.w };
    },
    background: '#ffffff',
    border: TARGET_COLOR,
    hide,
  };
  let lang = ctx.lang;
  let shown = false;
  const caption = () => ctx.caption('target', shown ? { text: lang === 'fr' ? 'Vue cible' : 'Target view', className: 'viewport__caption--target' } : null);
  return {
    set(target) {
      shown = target !== null;
      ghost.setVisible(shown);
      if (target) {
        const rho = target.rho!, theta = (target.theta! * Math.PI) / 180, phi = (target.phi! * Math.PI) / 180;
        const C = cameraMatrix(rho, theta, phi);
        const [U, V, N] = [0, 1, 2].map((i) => [C[i]!, C[4 + i]!, C[8 + i]!] as Vec3) as [Vec3, Vec3, Vec3];
        ghost.setFromCamera(cameraPosition(rho, theta, phi), U, V, N, (fovY * Math.PI) / 180, aspect, 0.4, Math.min(3, Math.max(rho * 0.45, 0.6)));
        setCameraFromViewMatrix(lens, C);
        lens.far = rho + 20;
        lens.updateProjectionMatrix();
      }
      viewport.setViews(shown ? [viewport.mainView, lessonInset, targetInset] : [viewport.mainView, inset]);
      caption();
      ctx.requestRender();
    },
    setLang(l) {
      lang = l;
      caption();
    },
    dispose() {
      ctx.caption('target', null);
      ghost.dispose();
    },
  };
}
