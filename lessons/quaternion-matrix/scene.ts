/**
 * The 3D view of the quaternion ⇄ matrix lesson: the world axes i, j, k; the columns of M drawn
 * as the turned frame M·i, M·j, M·k; the teapot turned by M; the quaternion's axis with its angle
 * θ; and, once the way back is shown, the vector part of the quaternion found from M (along q⃗
 * for +q, against it for −q).
 *
 * No DOM here (the kit may run this in a worker): text in the view goes through in-scene labels.
 * The model is plain data; the teapot's turn between steps 0 and 1 is a slerp from the identity
 * to the rotation as given, so a q with q0 < 0 visibly takes the long way (θ > 180°).
 */
import { LineBasicMaterial } from 'three';
import { defineScene } from '../../src/runtime/scene';
import { createArc, createArrow, createAxes, createFrameGizmo, createLabel, createLights, FRAME_COLORS } from '../../src/three/helpers';
import { createTeapot } from '../../src/three/teapot';
import { setObjectMatrix } from '../../src/three/convert';
import { createSegments } from '../../src/three/segments';
import { slerp, toMatrix } from '../../src/math/quaternion';
import type { Mat4, Quat, Vec3 } from '../../src/math/types';
import type { QuaternionMatrixSceneModel } from './model';
import { formatDegrees } from '../../src/kit/format';
import type { Lang } from '../../src/kit/i18n';

/** The steps the picture changes at (steps: q, M, rotation, pivot, back, sign, precision, study): the teapot turned by M, the pivot's column lit, q back drawn. */
const STEP = { M: 1, pivot: 3, back: 4 } as const;
const AXIS_INK = '#14213d';
const BACK_COLOR = '#b8323f';
const DIM = '#a3abb9';
const AXIS_LENGTH = 2.5;
const TURN_SECONDS = 1.1;
const IDENTITY: Quat = [1, 0, 0, 0];

const scaleV = (v: Vec3, s: number): Vec3 => [v[0] * s, v[1] * s, v[2] * s];
const addV = (a: Vec3, b: Vec3): Vec3 => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const lengthV = (v: Vec3) => Math.hypot(v[0], v[1], v[2]);
const ease = (t: number) => t * t * (3 - 2 * t);

/** A unit vector perpendicular to the unit vector u (where the angle's arc starts). */
function perpendicular(u: Vec3): Vec3 {
  const other: Vec3 = Math.abs(u[2]) < 0.9 ? [0, 0, 1] : [1, 0, 0];
  const c: Vec3 = [u[1] * other[2] - u[2] * other[1], u[2] * other[0] - u[0] * other[2], u[0] * other[1] - u[1] * other[0]];
  return scaleV(c, 1 / lengthV(c));
}

/** The rotation block of a Mat4 as a clean homogeneous matrix (M44 = 1, no translation). */
function rotationOnly(m: Mat4): Mat4 {
  const r = new Float64Array(16);
  for (const k of [0, 1, 2, 4, 5, 6, 8, 9, 10]) r[k] = m[k]!;
  r[15] = 1;
  return r;
}

const columns = (m: Mat4): [Vec3, Vec3, Vec3] => [0, 4, 8].map((o) => [m[o]!, m[o + 1]!, m[o + 2]!] as Vec3) as [Vec3, Vec3, Vec3];

export const createScene = defineScene<QuaternionMatrixSceneModel>((ctx) => {
  const { viewport } = ctx;
  const { scene } = viewport;
  const { width, height } = viewport.size();
  // a narrow canvas (a phone held upright) sees less to the sides: back away along the same line
  const back = width / Math.max(1, height) < 1.2 ? 1.12 : 1;
  viewport.setHome([5.9 * back, 2.7 * back, 3.3 * back], [0, 0, 0.15]);

  const lights = createLights();
  const axes = createAxes({ length: 1.9, labelHeight: 0.34 });
  const frame = createFrameGizmo({ length: 1.6, labels: ['M·i', 'M·j', 'M·k'], labelHeight: 0.32, radius: 0.028 });
  const teapot = createTeapot(0.95, { color: '#d9a066' });
  const axisArrow = createArrow([0, 0, 0], [0, 0, AXIS_LENGTH], AXIS_INK, { radius: 0.02 });
  const backArrow = createArrow([0, 0, 0], [0, 0, 1.9], BACK_COLOR, { radius: 0.034 });
  const arc = createArc([0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], AXIS_INK, { headLength: 0.2 });
  const axisLabel = createLabel('q⃗', { color: AXIS_INK, height: 0.34, italic: true });
  const backLabel = createLabel('+q', { color: BACK_COLOR, height: 0.3 });
  const angleLabel = createLabel('θ', { color: AXIS_INK, height: 0.24, anchor: [0, 0.5] });

  // the whole axis line, through O in both directions (thin, so the arrow stays the one to read)
  const axisLine = createSegments(1, new LineBasicMaterial({ color: AXIS_INK, transparent: true, opacity: 0.45 }));

  for (const o of [lights, axes, frame, teapot, axisArrow, backArrow, arc, axisLabel, backLabel, angleLabel]) scene.add(o.object);
  scene.add(axisLine.object);

  // θ's label writes its number as the page does (a decimal comma in French)
  let lang: Lang = ctx.lang;
  let angleShown = 0;
  const angleText = () => `θ = ${formatDegrees((angleShown * 180) / Math.PI, 2, lang)}`;

  let shown: Quat = IDENTITY;
  let stopAnimation: (() => void) | null = null;
  let lastStep = -1;

  const place = (q: Quat) => {
    const m = toMatrix(q);
    setObjectMatrix(teapot.object, rotationOnly(m));
  };

  return {
    setLang(l) {
      lang = l;
      angleLabel.setText(angleText());
      ctx.requestRender();
    },
    update(model, step, { animate }) {
      const R = model.R ? rotationOnly(model.R) : rotationOnly(toMatrix(IDENTITY));
      const turned = step >= STEP.M;
      const target = turned && model.rotation ? model.rotation : IDENTITY;

      // the turned frame: the columns of M (of the typed matrix as it is, in matrix mode)
      const [c1, c2, c3] = columns(R);
      frame.setFrame(c1, c2, c3, [0, 0, 0]);
      frame.setVisible(turned);
      const pivotColumn = model.pivot === 'M11' ? 0 : model.pivot === 'M22' ? 1 : model.pivot === 'M33' ? 2 : -1;
      frame.arrows.forEach((a, k) => a.setColor(step === STEP.pivot && pivotColumn >= 0 && k !== pivotColumn ? DIM : FRAME_COLORS[k]!));

      // the quaternion's axis and angle (the identity has no axis: nothing to draw)
      const u = model.axis;
      const angle = model.angle ?? 0;
      const hasAxis = u !== null && angle > 1e-12 && Math.abs(angle - 2 * Math.PI) > 1e-12;
      axisArrow.setVisible(hasAxis);
      arc.setVisible(hasAxis);
      axisLabel.setVisible(hasAxis);
      angleLabel.setVisible(hasAxis);
      axisLine.setVisible(hasAxis);
      if (hasAxis) {
        axisArrow.update([0, 0, 0], scaleV(u, AXIS_LENGTH));
        axisLabel.setPosition(scaleV(u, AXIS_LENGTH + 0.3));
        axisLine.set([[scaleV(u, -AXIS_LENGTH), scaleV(u, AXIS_LENGTH)]]);
        const centre = scaleV(u, 1.95);
        const start = addV(centre, scaleV(perpendicular(u), 0.68));
        arc.update(centre, start, start, u, angle);
        angleShown = angle;
        angleLabel.setText(angleText());
        angleLabel.setPosition(addV(start, scaleV(perpendicular(u), 0.12)));
      }

      // the way back: qBack's vector part, along q⃗ (+q) or against it (−q)
      const b = model.backVector;
      const showBack = step >= STEP.back && b !== null && lengthV(b) > 1e-12;
      backArrow.setVisible(showBack);
      backLabel.setVisible(showBack);
      if (showBack) {
        const d = scaleV(b, 1 / lengthV(b));
        backArrow.update([0, 0, 0], scaleV(d, 1.9));
        backLabel.setText(model.sign === -1 ? '−q' : model.sign === 1 ? '+q' : 'q');
        backLabel.setPosition(addV(scaleV(d, 1.55), scaleV(perpendicular(d), -0.32)));
      }

      // the teapot: turned by M; between steps 0 and 1, a slerp from the identity
      stopAnimation?.();
      stopAnimation = null;
      const stepChanged = lastStep !== -1 && (step >= 1) !== (lastStep >= 1);
      if (animate && stepChanged && model.rotation) {
        const from = shown;
        const to = target;
        let t = 0;
        stopAnimation = viewport.animate((dt) => {
          t = Math.min(1, t + dt / TURN_SECONDS);
          const q = slerp(from, to, ease(t));
          if (q) place(q);
          shown = t < 1 && q ? q : to;
          if (t >= 1) {
            if (turned) setObjectMatrix(teapot.object, R);
            else place(IDENTITY);
          }
          return t < 1;
        });
      } else {
        shown = target;
        if (turned) setObjectMatrix(teapot.object, R);
        else place(IDENTITY);
      }
      lastStep = step;
    },
    dispose() {
      stopAnimation?.();
      axisLine.dispose();
    },
  };
});
