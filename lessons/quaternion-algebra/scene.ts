/**
 * The quaternion-algebra lesson's 3D view (z-up world, axes i, j, k): the vector parts p⃗ and q⃗
 * (their tips can be dragged; the scalar parts stay), and per step what the step is about:
 * - parts, rules, pairs: p⃗, q⃗ and the vector part of pq;
 * - group: −q⃗, the vector part of the conjugate q̄;
 * - annex: the vector part of q p q⁻¹, reached from p⃗ by turning about q⃗ (the arc);
 * - commute: p⃗ ∧ q⃗, and the vector parts of pq and qp drawn from O: both are
 *   s ± p⃗∧q⃗ with s = q0 p⃗ + p0 q⃗ (the dot), so the segment from the tip of qp⃗ to the tip of
 *   pq⃗ is 2 p⃗∧q⃗.
 * Works on the model only (plain data), never on the page: no DOM here.
 */
import { LineDashedMaterial } from 'three';
import { defineScene } from '../../src/runtime/scene';
import type { Lang } from '../../src/kit/i18n';
import { createArc, createArrow, createAxes, createGroundGrid, createLabel, createPointMarker, type Arrow, type Label } from '../../src/three/helpers';
import { enableDragging } from '../../src/three/drag';
import { createSegments } from '../../src/three/segments';
import { add, dot, length, scale, sub } from '../../src/math/vec3';
import type { Vec3 } from '../../src/math/types';
import { SHOWN, STEP, type AlgebraSceneModel, type ArrowName } from './model';

/** Colours of the view (also used by the page's legend): dark enough for labels on the light background. */
export const COLORS = {
  p: '#d35400',
  q: '#00838f',
  qConj: '#4f9fa6',
  cross: '#6a1b9a',
  pq: '#ad1457',
  qp: '#37474f',
  rotated: '#b8323f',
} as const;

const NAMES: Record<Lang, Record<ArrowName, string>> = {
  fr: { p: 'p⃗', q: 'q⃗', qConj: '−q⃗ (de q̄)', cross: 'p⃗ ∧ q⃗', pq: 'pq⃗', qp: 'qp⃗', diff: '2 p⃗ ∧ q⃗', rotated: 'q p q⁻¹' },
  en: { p: 'p⃗', q: 'q⃗', qConj: '−q⃗ (of q̄)', cross: 'p⃗ ∧ q⃗', pq: 'pq⃗', qp: 'qp⃗', diff: '2 p⃗ ∧ q⃗', rotated: 'q p q⁻¹' },
};

/** Where a label goes: a little beyond the tip, along the arrow. */
function labelAt(from: Vec3, to: Vec3, gap = 0.28): Vec3 {
  const d = sub(to, from);
  const l = length(d);
  return l > 0 ? add(to, scale(d, gap / l)) : to;
}

export const createScene = defineScene<AlgebraSceneModel>((ctx) => {
  const { viewport } = ctx;
  const { scene } = viewport;
  // From azimuth −55°, elevation 30° (x to the right, y going away, z up): the annex's axis
  // (0, −1, 1)/√2 is 31° from the line of sight, so the half-turn's arc is seen open, and its
  // point (1, 1, 1) at 80°, seen side-on. The default p and q were chosen for this pose: no
  // vector of the picture within 53° of the line of sight, none along an axis.
  viewport.setHome([4.3, -6.1, 4.6], [0, 0, 0.4]);

  const axes = createAxes({ length: 2.2, radius: 0.016 });
  const grid = createGroundGrid({ size: 8, divisions: 8 });
  scene.add(axes.object, grid.object);

  const arrow = (color: string, radius = 0.035): Arrow => createArrow([0, 0, 0], [1, 0, 0], color, { radius });
  const arrows: Record<ArrowName, Arrow> = {
    p: arrow(COLORS.p, 0.035),
    q: arrow(COLORS.q, 0.035),
    qConj: arrow(COLORS.qConj, 0.03),
    cross: arrow(COLORS.cross, 0.04),
    pq: arrow(COLORS.pq, 0.034),
    qp: arrow(COLORS.qp, 0.034),
    diff: arrow(COLORS.cross, 0.018),
    rotated: arrow(COLORS.rotated, 0.034),
  };
  const labelColor: Record<ArrowName, string> = { ...COLORS, qConj: '#00666f', diff: COLORS.cross };
  const labels = Object.fromEntries(
    (Object.keys(arrows) as ArrowName[]).map((n) => [n, createLabel(NAMES[ctx.lang][n], { color: labelColor[n], height: n === 'diff' ? 0.26 : 0.32, italic: n !== 'rotated' })]),
  ) as Record<ArrowName, Label>;
  for (const n of Object.keys(arrows) as ArrowName[]) scene.add(arrows[n].object, labels[n].object);

  // s = q0 p⃗ + p0 q⃗, the point both products' vector parts are symmetric about
  const common = createPointMarker({ color: COLORS.cross, radius: 0.06 });
  scene.add(common.object);
  // the tips of p⃗ and q⃗: draggable handles
  // a little wider than the arrow heads (3 × 0.035): the handle is what the pointer finds at the tip
  const pTip = createPointMarker({ color: COLORS.p, radius: 0.13 });
  const qTip = createPointMarker({ color: COLORS.q, radius: 0.13 });
  scene.add(pTip.object, qTip.object);

  // the rotation axis of q (through O along q⃗), dashed, and the arc from p⃗ to q p q⁻¹
  const axisLine = createSegments(1, new LineDashedMaterial({ color: COLORS.q, dashSize: 0.15, gapSize: 0.1 }));
  scene.add(axisLine.object);
  const arc = createArc([0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], COLORS.rotated);
  scene.add(arc.object);

  let current: AlgebraSceneModel | null = null;
  let lang = ctx.lang;

  const dragging = enableDragging(viewport, [
    { object: pTip.object, position: () => current?.pVec ?? [0, 0, 0], onDrag: (v) => current && ctx.setParams({ p: [current.p[0], ...v] }) },
    { object: qTip.object, position: () => current?.qVec ?? [0, 0, 0], onDrag: (v) => current && ctx.setParams({ q: [current.q[0], ...v] }) },
  ]);

  const show = (name: ArrowName, from: Vec3, to: Vec3, visible: boolean) => {
    const on = visible && length(sub(to, from)) > 1e-9;
    arrows[name].setVisible(on);
    labels[name].setVisible(on);
    if (!on) return;
    arrows[name].update(from, to);
    labels[name].setPosition(labelAt(from, to));
  };

  return {
    update(model, step) {
      current = model;
      const shown = new Set(SHOWN[step] ?? SHOWN[STEP.commute]!);
      const O: Vec3 = [0, 0, 0];
      const { pVec, qVec, cross, common: s } = model;
      show('p', O, pVec, true);
      show('q', O, qVec, true);
      pTip.setPosition(pVec);
      qTip.setPosition(qVec);
      show('qConj', O, scale(qVec, -1), shown.has('qConj'));
      show('cross', O, cross, shown.has('cross'));
      const pqVec: Vec3 = [model.pq[1], model.pq[2], model.pq[3]];
      const qpVec: Vec3 = [model.qp[1], model.qp[2], model.qp[3]];
      show('pq', O, pqVec, shown.has('pq'));
      show('qp', O, qpVec, shown.has('qp'));
      show('diff', qpVec, pqVec, shown.has('diff'));
      // the 2 p⃗∧q⃗ label sits at the middle of its segment, off to the side of s
      if (shown.has('diff')) labels.diff.setPosition(add(s, scale(cross, 0.5)));
      common.setVisible(shown.has('diff'));
      common.setPosition(s);

      const rotated = model.qpqInv === null ? null : ([model.qpqInv[1], model.qpqInv[2], model.qpqInv[3]] as Vec3);
      show('rotated', O, rotated ?? O, shown.has('rotated') && rotated !== null);
      const rot = model.rotation;
      const annexOn = shown.has('rotated') && rot !== null;
      axisLine.setVisible(annexOn);
      arc.setVisible(annexOn);
      if (annexOn && rot && rotated) {
        const reach = Math.max(2.5, length(pVec) * 1.2);
        axisLine.set([[scale(rot.axis, -reach), scale(rot.axis, reach)]]);
        // the circle p⃗ travels on: centred on the axis at the foot of p⃗, turning by θ
        const centre = scale(rot.axis, dot(pVec, rot.axis));
        arc.update(centre, pVec, rotated, rot.axis, rot.theta);
      }
      ctx.requestRender();
    },
    setLang(next) {
      lang = next;
      for (const n of Object.keys(labels) as ArrowName[]) labels[n].setText(NAMES[lang][n]);
      ctx.requestRender();
    },
    dispose() {
      dragging.dispose();
      axisLine.dispose();
    },
  };
});
