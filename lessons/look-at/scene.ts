/**
 * The look-at lesson's 3D view: the world from outside (axes i, j, k, the ground, a teapot at O),
 * the eye C and the aimed point O′ as draggable points, the slide's N, U, V and the fixed V′ at C,
 * the camera's pyramid; and two insets:
 * - left, the picture the slide's frame (U, V = N∧U, N) gives. That frame is right-handed, which
 *   no three.js camera can take (its axes (U, V, −N) must be a rotation). Cslide = C·W with
 *   W = C⁻¹·Cslide the mirror in the plane (C; U, N), so the inset draws what the fixed camera
 *   sees of a mirrored copy of the world (W applied to a group: three.js then flips the faces'
 *   winding itself): exactly the slide's picture, upside down. Only the sprite letters i, j, k
 *   stay readable (sprites always face the camera).
 * - right, the picture of the fixed frame (U, V′ = U∧N, N), the camera lesson's convention, placed
 *   from C alone (three.js view matrix = diag(1, 1, −1, 1)·C).
 * With N ∥ k the slide's U does not exist: no U, V or picture is drawn, but a ring of all the
 * horizontal directions that would fit.
 */
import { Group, PerspectiveCamera, Scene, type Object3D } from 'three';
import { defineScene } from '../../src/runtime/scene';
import type { Lang } from '../../src/kit/i18n';
import {
  createArc, createArrow, createAxes, createFrustum, createGroundGrid, createLabel, createLights, createPointMarker,
  FRAME_COLORS,
} from '../../src/three/helpers';
import { createTeapot } from '../../src/three/teapot';
import { setCameraFromViewMatrix, toMatrix4 } from '../../src/three/convert';
import { enableDragging } from '../../src/three/drag';
import type { View, ViewRect } from '../../src/three/viewport';
import { add, length, scale, sub } from '../../src/math/vec3';
import type { Vec3 } from '../../src/math/types';
import type { LookAtModel } from './model';

const FOV_Y = 50; // degrees, the insets' vertical field of view
const ASPECT = 4 / 3; // the insets keep this shape, so the pyramid drawn outside is what they show
const ARROW = 2.2; // drawn length of the unit vectors U, V, V′, N
const EYE_COLOR = '#14213d';
const TARGET_COLOR = '#c0392b';
const SLIDE_V_COLOR = '#c2185b'; // the slide's V (pointing down): another hue than V′'s teal
const [U_COLOR, VFIX_COLOR, N_COLOR] = FRAME_COLORS;
const MARGIN = 12;
/** The first step that shows each thing (steps: N, U, V, Cslide, fix, C): U and V with the slide's picture, then V′ with the upright one. */
const STEP = { U: 1, V: 2, fix: 4 } as const;
/**
 * The main view's home pose: far enough to see most of the eye's box [−8, 8]³, from an azimuth
 * (−15°) at 45° to both U and N of the default camera (θ = 30°), so neither is seen end-on.
 * aimed below the ground so the scene sits above the two insets. The main camera's vertical
 * field of view is the viewport's default, 40°.
 */
export const HOME: { readonly position: Vec3; readonly target: Vec3 } = { position: [19, -4.5, 12.5], target: [0.5, 0.5, -1.5] };

const CAPTIONS: Record<Lang, { slide: string; fix: string }> = {
  fr: { slide: 'V = N ∧ U (diapositive)', fix: 'V′ = U ∧ N (corrigé)' },
  en: { slide: 'V = N ∧ U (slide)', fix: 'V′ = U ∧ N (fixed)' },
};

/** Two insets side by side along the bottom edge, 4:3, as tall as `fraction` of the canvas when they fit. */
function insetPair(part: 0 | 1, onRect: (r: ViewRect) => void): (width: number, height: number) => ViewRect {
  return (width, height) => {
    let h = Math.round(height * (width < 480 ? 0.42 : 0.34));
    let w = Math.round(h * ASPECT);
    const maxW = Math.floor((width - 3 * MARGIN) / 2);
    if (w > maxW) {
      w = maxW;
      h = Math.round(w / ASPECT);
    }
    const r = { x: part === 0 ? MARGIN : width - w - MARGIN, y: MARGIN, w, h };
    onRect(r);
    return r;
  };
}

export const createScene = defineScene<LookAtModel>((ctx) => {
  const { viewport } = ctx;
  const { scene } = viewport;
  viewport.setHome(HOME.position, HOME.target);

  // ---- the world, and its mirrored copy for the slide's picture ------------------------------
  const axes = createAxes({ length: 3 });
  const grid = createGroundGrid({ size: 16, divisions: 16 });
  const teapot = createTeapot(1.6, { onGround: true });
  const targetMarker = createPointMarker({ color: TARGET_COLOR, radius: 0.16 });
  // O′ is often inside the teapot (O is the middle of its base): draw it over everything, so it
  // can be seen and grabbed, and marks the centre of both pictures.
  targetMarker.object.material.depthTest = false;
  targetMarker.object.renderOrder = 30;
  for (const o of [axes, grid, teapot, createLights(), targetMarker]) scene.add(o.object);

  const mirrorScene = new Scene();
  const mirrored = new Group();
  mirrored.matrixAutoUpdate = false; // its matrix is the model's W
  // clones share the geometries and materials; the lights are new so their target is in the group
  const mirrorTarget = targetMarker.object.clone();
  mirrored.add(axes.object.clone(), grid.object.clone(), teapot.object.clone(), createLights().object, mirrorTarget);
  mirrorScene.add(mirrored);

  // ---- the eye, the frame, the pyramid ------------------------------------------------------
  const eyeMarker = createPointMarker({ color: EYE_COLOR, radius: 0.2 });
  const eyeLabel = createLabel('C', { color: EYE_COLOR, height: 0.6, anchor: [0, 0] });
  const targetLabel = createLabel('O′', { color: TARGET_COLOR, height: 0.6, anchor: [0, 0] });
  const sight = createArrow([0, 0, 0], [0, 0, 1], N_COLOR, { radius: 0.012, headLength: 0.001 });
  const arrow = (color: string) => createArrow([0, 0, 0], [0, 0, 1], color, { radius: 0.03 });
  const vectors = { N: arrow(N_COLOR), U: arrow(U_COLOR), V: arrow(SLIDE_V_COLOR), Vfix: arrow(VFIX_COLOR) };
  const vectorLabels = {
    N: createLabel('N', { color: N_COLOR, height: 0.55 }),
    U: createLabel('U', { color: U_COLOR, height: 0.55 }),
    V: createLabel('V', { color: SLIDE_V_COLOR, height: 0.55 }),
    Vfix: createLabel('V′', { color: VFIX_COLOR, height: 0.55 }),
  };
  const frustum = createFrustum();
  // N ∥ k: every horizontal direction at C would do for U
  const ring = createArc([0, 0, 0], [1, 0, 0], [1, 0, 0], [0, 0, 1], U_COLOR, { arrowHead: false, sweep: 2 * Math.PI });
  const ringLabel = createLabel('U ?', { color: U_COLOR, height: 0.55 });
  const outside: Object3D[] = [
    eyeMarker.object, eyeLabel.object, targetLabel.object, sight.object, frustum.object, ring.object, ringLabel.object,
    ...Object.values(vectors).map((a) => a.object), ...Object.values(vectorLabels).map((l) => l.object),
  ];
  for (const o of outside) scene.add(o);

  // ---- the two insets ------------------------------------------------------------------------
  const makeCamera = () => {
    const c = new PerspectiveCamera(FOV_Y, ASPECT, 0.1, 200);
    c.up.set(0, 0, 1);
    return c;
  };
  const fixCamera = makeCamera();
  const slideCamera = makeCamera();
  scene.add(fixCamera);
  mirrorScene.add(slideCamera);

  // Each inset's caption sits on its top edge: the rectangle is known when the view is drawn.
  interface InsetCaption { readonly id: 'slide' | 'fix'; rect: ViewRect | null; shown: boolean }
  const slideCaption: InsetCaption = { id: 'slide', rect: null, shown: false };
  const fixCaption: InsetCaption = { id: 'fix', rect: null, shown: false };
  let captionLang: Lang = ctx.lang;
  const showCaption = (c: InsetCaption) =>
    ctx.caption(c.id, c.shown && c.rect ? { text: CAPTIONS[captionLang][c.id], rect: c.rect } : null);
  const place = (c: InsetCaption) => (r: ViewRect) => {
    if (c.rect && c.rect.x === r.x && c.rect.y === r.y && c.rect.w === r.w && c.rect.h === r.h) return;
    c.rect = r;
    showCaption(c);
  };
  const slideView: View = { camera: slideCamera, scene: mirrorScene, rect: insetPair(0, place(slideCaption)), background: '#ffffff', border: '#14213d' };
  const fixView: View = { camera: fixCamera, rect: insetPair(1, place(fixCaption)), background: '#ffffff', border: '#14213d', hide: outside };
  const setLang = (lang: Lang) => {
    captionLang = lang;
    showCaption(slideCaption);
    showCaption(fixCaption);
  };
  setLang(ctx.lang);

  // ---- dragging C and O′ ---------------------------------------------------------------------
  let current: LookAtModel | null = null;
  const dragging = enableDragging(viewport, [
    { object: eyeMarker.object, position: () => current?.eye ?? [0, 0, 0], onDrag: (p) => ctx.setParams({ eye: p }) },
    { object: targetMarker.object, position: () => current?.target ?? [0, 0, 0], onDrag: (p) => ctx.setParams({ target: p }) },
  ]);

  const showVector = (name: keyof typeof vectors, v: Vec3 | null, at: Vec3, visible: boolean) => {
    const on = visible && v !== null;
    vectors[name].setVisible(on);
    vectorLabels[name].setVisible(on);
    if (!on) return;
    const tip = add(at, scale(v, ARROW));
    vectors[name].update(at, tip);
    vectorLabels[name].setPosition(add(tip, scale(v, 0.3)));
  };

  return {
    update(model, step) {
      current = model;
      const { eye, target, N, U, V, Vfix, C, mirror } = model;
      eyeMarker.setPosition(eye);
      targetMarker.setPosition(target);
      mirrorTarget.position.set(target[0], target[1], target[2]);
      eyeLabel.setPosition(add(eye, [0.18, 0.18, 0.18]));
      targetLabel.setPosition(add(target, [0.15, 0.15, 0.15]));
      sight.update(eye, target);

      showVector('N', N, eye, true);
      showVector('U', U, eye, step >= STEP.U);
      showVector('V', V, eye, step >= STEP.V);
      showVector('Vfix', Vfix, eye, step >= STEP.fix);

      const vertical = model.degenerate === 'down' || model.degenerate === 'up';
      ringLabel.setVisible(vertical && step >= STEP.U);
      ring.setVisible(vertical && step >= STEP.U);
      if (vertical) {
        ring.update(eye, add(eye, [1.2, 0, 0]), add(eye, [1.2, 0, 0]), [0, 0, 1], 2 * Math.PI);
        ringLabel.setPosition(add(eye, [1.45, 0, 0.2]));
      }

      // The pyramid of the frame being explained (its "up" mark is on the V side); the pictures.
      const distance = length(sub(target, eye));
      const shownV = step < STEP.fix ? V : Vfix;
      const hasFrame = U !== null && N !== null && shownV !== null && C !== null && mirror !== null;
      frustum.setVisible(hasFrame && step >= STEP.V);
      if (hasFrame) {
        frustum.setFromCamera(eye, U, shownV, N, (FOV_Y * Math.PI) / 180, ASPECT, 0.4, Math.min(3, Math.max(distance * 0.45, 0.6)));
        setCameraFromViewMatrix(fixCamera, C);
        setCameraFromViewMatrix(slideCamera, C);
        for (const c of [fixCamera, slideCamera]) {
          c.far = distance + 30;
          c.updateProjectionMatrix();
        }
        toMatrix4(mirror, mirrored.matrix);
        mirrored.matrixWorldNeedsUpdate = true;
      }
      const views: View[] = [viewport.mainView];
      if (hasFrame && step >= STEP.V) views.push(slideView);
      if (hasFrame && step >= STEP.fix) views.push(fixView);
      slideCaption.shown = views.includes(slideView);
      fixCaption.shown = views.includes(fixView);
      showCaption(slideCaption);
      showCaption(fixCaption);
      viewport.setViews(views);
    },
    setLang,
    dispose() {
      dragging.dispose();
      ctx.caption('slide', null);
      ctx.caption('fix', null);
    },
  };
});
