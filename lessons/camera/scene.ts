/**
 * The camera lesson's 3D view: the world from outside (axes i, j, k, the ground, a teapot at O,
 * the lesson camera with its frustum and its frame), and in an inset the picture seen through
 * the camera, whose pose comes from C alone (three.js view matrix = diag(1, 1, −1, 1)·C).
 */
import { PerspectiveCamera } from 'three';
import { defineScene } from '../../src/runtime/scene';
import { createArrow, createAxes, createFrameGizmo, createFrustum, createGroundGrid, createLights } from '../../src/three/helpers';
import { createTeapot } from '../../src/three/teapot';
import { setCameraFromViewMatrix } from '../../src/three/convert';
import { insetRect } from '../../src/three/viewport';
import type { Vec3 } from '../../src/math/types';
import type { CameraModel, Frame } from './model';
import type { TargetView } from './target-scene';

const FOV_Y = 50; // degrees, the inset camera's vertical field of view
const ASPECT = 4 / 3; // the inset keeps this shape, so the frustum drawn outside is exactly what it shows
const STEP_SECONDS = 0.7;
const PHONE_INSET = 0.3; // the inset's share of a narrow canvas's height (src/styles/lesson.css places its caption)

const lerp = (a: Vec3, b: Vec3, t: number): Vec3 => [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t];
const lerpFrame = (a: Frame, b: Frame, t: number): Frame => ({ U: lerp(a.U, b.U, t), V: lerp(a.V, b.V, t), N: lerp(a.N, b.N, t), origin: lerp(a.origin, b.origin, t) });
const ease = (t: number) => t * t * (3 - 2 * t);

export const createScene = defineScene<CameraModel>((ctx) => {
  const { viewport } = ctx;
  const { scene } = viewport;
  // Seen from the side of the default camera (θ = 30°): from azimuth −60°, a little above.
  // That pose frames the lesson camera up to ρ = 8 (the default); farther, the whole pose is
  // scaled about O with ρ (plus the camera frame's size), so the camera and its frustum stay in
  // the same place of the picture for every ρ the slider or the URL allows.
  const HOME: Vec3 = [8, -14, 8], HOME_TARGET: Vec3 = [2, 1, 1.5], FRAMED_RHO = 8, GIZMO = 1.6;
  let framing = 0;
  const frameFor = (rho: number) => {
    const k = Math.max(1, (rho + GIZMO) / (FRAMED_RHO + GIZMO));
    if (k === framing) return;
    framing = k;
    viewport.setHome([HOME[0] * k, HOME[1] * k, HOME[2] * k], [HOME_TARGET[0] * k, HOME_TARGET[1] * k, HOME_TARGET[2] * k]);
  };
  frameFor(FRAMED_RHO);

  const axes = createAxes({ length: 3 });
  const grid = createGroundGrid({ size: 16, divisions: 16 });
  const teapot = createTeapot(1.6, { onGround: true });
  const lights = createLights();
  const frustum = createFrustum();
  const gizmo = createFrameGizmo({ length: GIZMO });
  const sight = createArrow([0, 0, 0], [0, 0, 1], '#6a1b9a', { radius: 0.012 });
  for (const o of [axes, grid, teapot, lights, frustum, gizmo, sight]) scene.add(o.object);

  const wideInset = insetRect(0.36, 'bottom-right', 12, ASPECT);
  const phoneInset = (width: number, height: number) => {
    const h = Math.round(height * PHONE_INSET), w = Math.round(h * ASPECT);
    return { x: width - w - 8, y: 8, w, h };
  };
  const lensCamera = new PerspectiveCamera(FOV_Y, 4 / 3, 0.1, 200);
  lensCamera.up.set(0, 0, 1);
  scene.add(lensCamera);
  const inset = {
    camera: lensCamera,
    // on a phone a smaller inset (30% of the canvas's height, not insetRect's 45%), so the main view stays readable;
    // the kit's .viewport__caption CSS sits on its top edge at either size
    rect: (width: number, height: number) => (width < 480 ? phoneInset(width, height) : wideInset(width, height)),
    background: '#ffffff',
    border: '#14213d',
    hide: [frustum.object, gizmo.object, sight.object],
  };
  viewport.setViews([viewport.mainView, inset]);

  // A caption over the inset says what it is (the canvas itself is one picture for assistive tech);
  // the kit's .viewport__caption CSS puts it on the inset's top edge.
  const setCaption = (lang: 'fr' | 'en') => ctx.caption('inset', { text: lang === 'fr' ? 'Vu par la caméra' : 'Through the camera' });
  setCaption(ctx.lang);

  // the target task's ghost camera and its view (target-scene.ts), loaded when first shown
  let targetView: Promise<TargetView> | null = null;
  let targetRho = 0;
  let lessonRho = FRAMED_RHO;

  let shown: Frame | null = null;
  let stopAnimation: (() => void) | null = null;
  let lastStep = -1;

  return {
    update(model, step, { animate }) {
      const [U, V, N] = [0, 1, 2].map((i) => [model.C[i]!, model.C[4 + i]!, model.C[8 + i]!] as Vec3) as [Vec3, Vec3, Vec3];
      const rho = (lessonRho = Math.hypot(...model.position));
      frameFor(Math.max(rho, targetRho));
      frustum.setFromCamera(model.position, U, V, N, (FOV_Y * Math.PI) / 180, ASPECT, 0.4, Math.min(3, Math.max(rho * 0.45, 0.6)));
      sight.update(model.position, [0, 0, 0]);
      setCameraFromViewMatrix(lensCamera, model.C);
      lensCamera.far = rho + 20;
      lensCamera.updateProjectionMatrix();

      const target = model.stepFrames[step]!;
      stopAnimation?.();
      stopAnimation = null;
      if (animate && shown && step !== lastStep) {
        const from = shown;
        let t = 0;
        stopAnimation = viewport.animate((dt) => {
          t = Math.min(1, t + dt / STEP_SECONDS);
          shown = lerpFrame(from, target, ease(t));
          gizmo.setFrame(shown.U, shown.V, shown.N, shown.origin);
          return t < 1;
        });
      } else {
        shown = target;
        gizmo.setFrame(target.U, target.V, target.N, target.origin);
      }
      lastStep = step;
    },
    target(target) {
      if (!target && !targetView) return;
      targetRho = target?.rho ?? 0;
      frameFor(Math.max(lessonRho, targetRho));
      void (targetView ??= import('./target-scene').then((m) => m.createTargetView(ctx, inset, FOV_Y, ASPECT, { createFrustum, setCameraFromViewMatrix }))).then((v) => v.set(target));
    },
    setLang(lang) {
      setCaption(lang);
      void targetView?.then((v) => v.setLang(lang));
    },
    dispose() {
      stopAnimation?.();
      ctx.caption('inset', null);
      void targetView?.then((v) => v.dispose());
    },
  };
});
