/**
 * The quaternion-rotation lesson's 3D view, one group of objects per part (model.part; each of the
 * lesson's sections shows one part, constants.ts):
 * - rotate: the axis (its tip draggable) and the normalised axis q̂, the point p (draggable), its
 *   image p′ = q p q⁻¹, the circle p travels around the axis and the arc of angle θ;
 * - compose: two axes, the path p → q₁ → q₂ (solid) and the other order (light), both ends;
 * - euler: a small plane oriented by q_pitch q_yaw q_roll with its three Euler axes, and beside it
 *   the same angles in another order;
 * - annex: the annex's sphere turning about (√2/2, −√2/2, 0), with OpenGL's y-up axes named;
 * - slerp: the plane at slerp(q_a, q_b, t), see-through at q_a and q_b, and the paths of its nose
 *   and wing tip on the spheres around it (the chosen path solid, the other light).
 *
 * Everything is drawn from the model (plain data) alone; nothing here touches the DOM, so the
 * module can move to a worker as it is. Where a section's data is missing (a zero axis, opposite
 * quaternions) its objects keep their last valid positions. The annex's animation runs through
 * viewport.animate and advances the `phase` parameter with ctx.setParams, so the panels and the
 * URL follow it.
 */
import { Group, LineBasicMaterial, Mesh, MeshBasicMaterial, MeshStandardMaterial, SphereGeometry } from 'three';
import { defineScene } from '../../src/runtime/scene';
import type { Lang } from '../../src/kit/i18n';
import { createArc, createArrow, createAxes, createGroundGrid, createLabel, createLights, createPointMarker, type Arc } from '../../src/three/helpers';
import { enableDragging } from '../../src/three/drag';
import { createPolyline, type Polyline } from '../../src/three/segments';
import { fromAxisAngle, rotatePoint } from '../../src/math/quaternion';
import { add, normalize, scale, sub } from '../../src/math/vec3';
import type { Vec3 } from '../../src/math/types';
import type { RotationModel } from './model';
import { ANNEX_AXIS, ANNEX_POINT, BODY_NOSE, orderText, PARTS, SLERP_SAMPLES, type Part } from './constants';
import { createPlane } from './plane';
import { EULER_AT, HOMES } from './views';
import type { TargetDraw } from './target-scene';

const INK = '#14213d';
const Q1 = '#e65100'; // q₁ (and q of part 1): orange
const Q2 = '#00838f'; // q₂: teal
const IMAGE = '#c2185b'; // p′ and the path of the slide's order: magenta
const SWAPPED = '#5e35b1'; // the other order: deep purple
const FAINT = '#9aa5b8';
const GL = '#6b7280'; // OpenGL's axis names
const ANNEX_GREEN = '#2e9d3a'; // glColor3f(0.0,1.0,0.0), a little darker so it reads on light grey

const WORDS: Record<Lang, { pitch: string; yaw: string; roll: string }> = {
  fr: { pitch: 'tangage', yaw: 'lacet', roll: 'roulis' },
  en: { pitch: 'pitch', yaw: 'yaw', roll: 'roll' },
};

/** The foot of the perpendicular from p on the line through O along the unit vector u. */
const foot = (p: Vec3, u: Vec3): Vec3 => scale(u, p[0] * u[0] + p[1] * u[1] + p[2] * u[2]);

export const createScene = defineScene<RotationModel>((ctx) => {
  const { viewport } = ctx;
  const { scene } = viewport;
  const disposers: (() => void)[] = [];
  const keep = <T extends { dispose(): void }>(x: T): T => (disposers.push(() => x.dispose()), x);

  const axes = keep(createAxes({ length: 2.2 }));
  const grid = keep(createGroundGrid({ size: 8, divisions: 8 }));
  scene.add(axes.object, grid.object, keep(createLights()).object);

  const groups = Object.fromEntries(PARTS.map((s) => [s, new Group()])) as Record<Part, Group>;
  for (const g of Object.values(groups)) {
    g.visible = false;
    scene.add(g);
  }
  /** A part's objects are shown once it has had one valid model (before that they would be placeholders). */
  const drawn: Record<Part, boolean> = { rotate: false, compose: false, euler: false, annex: false, slerp: false };

  const label = (text: string, color: string, height = 0.3) => keep(createLabel(text, { color, height }));
  const marker = (color: string, radius: number) => keep(createPointMarker({ color, radius }));
  const arrow = (color: string, radius: number) => keep(createArrow([0, 0, 0], [0, 0, 1], color, { radius }));
  const arc = (color: string, arrowHead = true) => keep(createArc([0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1], color, { arrowHead }));
  const line = (color: string, opacity = 1) => keep(createPolyline(SLERP_SAMPLES + 1, new LineBasicMaterial({ color, transparent: opacity < 1, opacity })));

  // ---- rotate --------------------------------------------------------------------------------
  const R = {
    line: line(Q1, 0.6),
    raw: arrow(Q1, 0.014),
    unit: arrow(Q1, 0.04),
    tip: marker(Q1, 0.1),
    tipLabel: label('q⃗', Q1),
    unitLabel: label('q̂', Q1),
    p: marker(INK, 0.085),
    pLabel: label('p', INK),
    image: marker(IMAGE, 0.085),
    imageLabel: label('p′', IMAGE),
    circle: arc(FAINT, false),
    arc: arc(IMAGE),
    toP: line(FAINT),
    toImage: line(FAINT),
    center: marker(FAINT, 0.04),
    thetaLabel: label('θ', IMAGE, 0.26),
  };
  groups.rotate.add(...Object.values(R).map((o) => o.object));

  // ---- compose -------------------------------------------------------------------------------
  const C = {
    line1: line(Q1, 0.6),
    line2: line(Q2, 0.6),
    axis1: arrow(Q1, 0.03),
    axis2: arrow(Q2, 0.03),
    tip1: marker(Q1, 0.1),
    tip2: marker(Q2, 0.1),
    label1: label('q₁', Q1),
    label2: label('q₂', Q2),
    p: marker(INK, 0.085),
    pLabel: label('p', INK),
    mid: marker(Q1, 0.05),
    midOther: marker(Q2, 0.05),
    end: marker(IMAGE, 0.09),
    endLabel: label('(q₂q₁) p (q₂q₁)⁻¹', IMAGE, 0.24),
    endOther: marker(SWAPPED, 0.09),
    endOtherLabel: label('(q₁q₂) p (q₁q₂)⁻¹', SWAPPED, 0.24),
    first: arc(Q1),
    second: arc(Q2),
    firstOther: arc('#80cbc4'),
    secondOther: arc('#ffb74d'),
  };
  groups.compose.add(...Object.values(C).map((o) => o.object));

  // ---- euler ---------------------------------------------------------------------------------
  const mainPlane = keep(createPlane({ scale: 0.85 }));
  const otherPlane = keep(createPlane({ scale: 0.85, wingColor: SWAPPED }));
  const E = {
    pitch: arrow('#2e7d32', 0.045),
    yaw: arrow('#1565c0', 0.035),
    roll: arrow('#c62828', 0.02),
    pitchLabel: label('pitch', '#2e7d32', 0.26),
    yawLabel: label('yaw', '#1565c0', 0.26),
    rollLabel: label('roll', '#c62828', 0.26),
    mainTitle: label(orderText('pyr'), INK, 0.28),
    otherTitle: label(orderText('ypr'), SWAPPED, 0.28),
  };
  groups.euler.add(mainPlane.object, otherPlane.object, ...Object.values(E).map((o) => o.object));

  // ---- annex ---------------------------------------------------------------------------------
  const annexAxes = keep(createAxes({ length: 1.1 }));
  const sphereGeometry = new SphereGeometry(0.09, 24, 16);
  const sphereMaterial = new MeshStandardMaterial({ color: ANNEX_GREEN, roughness: 0.45 });
  disposers.push(() => (sphereGeometry.dispose(), sphereMaterial.dispose()));
  const sphere = new Mesh(sphereGeometry, sphereMaterial);
  const A = {
    line: line(Q1, 0.6),
    axis: arrow(Q1, 0.012),
    axisLabel: label('(√2/2, −√2/2, 0)', Q1, 0.11),
    start: marker(INK, 0.03),
    startLabel: label('(½, ½, ½)', INK, 0.1),
    circle: arc(FAINT, false),
    arc: arc(ANNEX_GREEN),
    glX: label('x GL', GL, 0.1),
    glY: label('y GL (up)', GL, 0.1),
    glZ: label('z GL', GL, 0.1),
  };
  A.glZ.setPosition([1.25, -0.2, -0.12]);
  A.glX.setPosition([-0.15, 1.3, -0.12]);
  A.glY.setPosition([0.35, 0.1, 1.32]);
  groups.annex.add(annexAxes.object, sphere, ...Object.values(A).map((o) => o.object));

  // ---- slerp ---------------------------------------------------------------------------------
  const movingPlane = keep(createPlane());
  const ghostA = keep(createPlane({ ghost: true, wingColor: Q1 }));
  const ghostB = keep(createPlane({ ghost: true, wingColor: Q2 }));
  const shellGeometry = new SphereGeometry(BODY_NOSE[0], 24, 12);
  const shellMaterial = new MeshBasicMaterial({ color: '#8d99ae', wireframe: true, transparent: true, opacity: 0.07, depthWrite: false });
  disposers.push(() => (shellGeometry.dispose(), shellMaterial.dispose()));
  const shell = new Mesh(shellGeometry, shellMaterial);
  const S = {
    nose: line(IMAGE),
    wing: line(Q1),
    noseOther: line(IMAGE, 0.3),
    wingOther: line(Q1, 0.3),
    noseAt: marker(IMAGE, 0.07),
    labelA: label('q_a', Q1, 0.26),
    labelB: label('q_b', Q2, 0.26),
  };
  groups.slerp.add(movingPlane.object, ghostA.object, ghostB.object, shell, ...Object.values(S).map((o) => o.object));

  // ---- dragging ------------------------------------------------------------------------------
  let current: RotationModel | null = null;
  const dragging = enableDragging(viewport, [
    { object: R.tip.object, position: () => current?.axis ?? [0, 0, 1], onDrag: (p) => ctx.setParams({ axis: p }) },
    { object: R.p.object, position: () => current?.p ?? [0, 0, 0], onDrag: (p) => ctx.setParams({ point: p }) },
    { object: C.tip1.object, position: () => current?.axis ?? [0, 0, 1], onDrag: (p) => ctx.setParams({ axis: p }) },
    { object: C.tip2.object, position: () => current?.axis2 ?? [0, 0, 1], onDrag: (p) => ctx.setParams({ axis2: p }) },
    { object: C.p.object, position: () => current?.p ?? [0, 0, 0], onDrag: (p) => ctx.setParams({ point: p }) },
  ]);

  // ---- drawing -------------------------------------------------------------------------------
  /** A line through O along u, ±reach. */
  const axisLine = (l: Polyline, u: Vec3, reach: number) => l.set([scale(u, -reach), scale(u, reach)]);
  const beyond = (p: Vec3, from: Vec3, gap: number): Vec3 => {
    const d = normalize(sub(p, from));
    return d ? add(p, scale(d, gap)) : add(p, [0, 0, gap]);
  };
  /** An arc from p turning by `sweep` about the line through O along u (hidden when p is on the axis). */
  const turn = (a: Arc, p: Vec3, u: Vec3, sweep: number) => a.update(foot(p, u), p, p, u, sweep);

  function drawRotate(m: RotationModel): boolean {
    const { q, axisUnit: u, pPrime, circle } = m;
    if (!q || !u || !pPrime || !circle) return false;
    axisLine(R.line, u, 3.2);
    R.raw.update([0, 0, 0], m.axis);
    R.unit.update([0, 0, 0], u);
    R.tip.setPosition(m.axis);
    R.tipLabel.setPosition(beyond(m.axis, [0, 0, 0], 0.28));
    // q̂ is named beside its tip, off the line, so the two names never overlap
    const side = normalize([u[1] - u[2], u[2] - u[0], u[0] - u[1]]) ?? [0, 0, 1];
    R.unitLabel.setPosition(add(u, scale(side, 0.22)));
    R.p.setPosition(m.p);
    R.pLabel.setPosition(add(beyond(m.p, circle.center, 0.22), [0, 0, 0.12]));
    R.image.setPosition(pPrime);
    R.imageLabel.setPosition(beyond(pPrime, circle.center, 0.25));
    const onAxis = circle.radius < 1e-9;
    for (const o of [R.circle, R.arc, R.toP, R.toImage, R.center, R.thetaLabel]) o.object.visible = !onAxis;
    if (!onAxis) {
      turn(R.circle, m.p, u, 2 * Math.PI);
      turn(R.arc, m.p, u, m.theta);
      R.toP.set([circle.center, m.p]);
      R.toImage.set([circle.center, pPrime]);
      R.center.setPosition(circle.center);
      const half = rotatePoint([Math.cos(m.theta / 4), ...scale(u, Math.sin(m.theta / 4))] as const, m.p)!;
      R.thetaLabel.setText(`θ = ${Math.round((m.theta * 180) / Math.PI)}°`);
      R.thetaLabel.setPosition(beyond(half, circle.center, 0.3));
    }
    return true;
  }

  function drawCompose(m: RotationModel): boolean {
    const { axisUnit: u1, axis2Unit: u2, p1, pCompose, p2, pSwapped } = m;
    if (!u1 || !u2 || !p1 || !pCompose || !p2 || !pSwapped) return false;
    axisLine(C.line1, u1, 3.2);
    axisLine(C.line2, u2, 3.2);
    C.axis1.update([0, 0, 0], m.axis);
    C.axis2.update([0, 0, 0], m.axis2);
    C.tip1.setPosition(m.axis);
    C.tip2.setPosition(m.axis2);
    C.label1.setPosition(beyond(m.axis, [0, 0, 0], 0.28));
    C.label2.setPosition(beyond(m.axis2, [0, 0, 0], 0.28));
    C.p.setPosition(m.p);
    C.pLabel.setPosition(add(m.p, [0, 0, 0.25]));
    C.mid.setPosition(p1);
    C.midOther.setPosition(p2);
    C.end.setPosition(pCompose);
    C.endOther.setPosition(pSwapped);
    // the two end labels go above and below their points, so they stay apart when the ends are close
    C.endLabel.setPosition(add(pCompose, [0, 0, 0.3]));
    C.endOtherLabel.setPosition(add(pSwapped, [0, 0, -0.3]));
    turn(C.first, m.p, u1, m.theta);
    turn(C.second, p1, u2, m.theta2);
    turn(C.firstOther, m.p, u2, m.theta2);
    turn(C.secondOther, p2, u1, m.theta);
    return true;
  }

  function drawEuler(m: RotationModel): boolean {
    const e = m.euler;
    mainPlane.set(e.q, EULER_AT.main);
    otherPlane.set(e.qOrder, EULER_AT.other);
    const c = EULER_AT.main;
    E.pitch.update(c, add(c, scale(e.axes.pitch, 1.75)));
    E.yaw.update(c, add(c, scale(e.axes.yaw, 1.75)));
    E.roll.update(c, add(c, scale(e.axes.roll, 2.05)));
    E.pitchLabel.setPosition(add(c, scale(e.axes.pitch, 2.0)));
    E.yawLabel.setPosition(add(c, scale(e.axes.yaw, 2.0)));
    // at gimbal lock the roll axis lies on the pitch axis: its name moves aside so both stay readable
    E.rollLabel.setPosition(add(add(c, scale(e.axes.roll, 2.3)), e.lock ? [0, 0, 0.3] : [0, 0, 0]));
    E.mainTitle.setPosition(add(c, [0, 0, 1.55]));
    E.otherTitle.setText(orderText(e.order));
    E.otherTitle.setPosition(add(EULER_AT.other, [0, 0, 1.55]));
    return true;
  }

  function drawAnnex(m: RotationModel): boolean {
    const a = m.annex;
    axisLine(A.line, ANNEX_AXIS, 1.3);
    A.axis.update([0, 0, 0], ANNEX_AXIS);
    A.axisLabel.setPosition(add(ANNEX_AXIS, [0.05, -0.1, 0.1]));
    A.start.setPosition(ANNEX_POINT);
    A.startLabel.setPosition(add(ANNEX_POINT, [0, 0, 0.14]));
    sphere.position.set(a.pPrime[0], a.pPrime[1], a.pPrime[2]);
    turn(A.circle, ANNEX_POINT, ANNEX_AXIS, 2 * Math.PI);
    A.arc.setVisible(a.theta > 1e-6);
    if (a.theta > 1e-6) turn(A.arc, ANNEX_POINT, ANNEX_AXIS, a.theta);
    return true;
  }

  function drawSlerp(m: RotationModel): boolean {
    const s = m.slerp;
    if (!s.qa || !s.qb || !s.q || !s.path) return false;
    movingPlane.set(s.q, [0, 0, 0]);
    ghostA.set(s.qa, [0, 0, 0]);
    ghostB.set(s.qb, [0, 0, 0]);
    S.nose.set(s.path.nose);
    S.wing.set(s.path.wing);
    S.noseOther.object.visible = s.otherPath !== null;
    S.wingOther.object.visible = s.otherPath !== null;
    if (s.otherPath) {
      S.noseOther.set(s.otherPath.nose);
      S.wingOther.set(s.otherPath.wing);
    }
    S.noseAt.setPosition(rotatePoint(s.q, BODY_NOSE)!);
    S.labelA.setPosition(scale(rotatePoint(s.qa, BODY_NOSE)!, 1.18));
    S.labelB.setPosition(scale(rotatePoint(s.qb, BODY_NOSE)!, 1.18));
    return true;
  }

  const draw: Record<Part, (m: RotationModel) => boolean> = { rotate: drawRotate, compose: drawCompose, euler: drawEuler, annex: drawAnnex, slerp: drawSlerp };
  const handles: Record<Part, { visible: boolean }[]> = {
    rotate: [R.tip.object, R.p.object], compose: [C.tip1.object, C.tip2.object, C.p.object], euler: [], annex: [], slerp: [],
  };

  // ---- the annex's animation: θ advances at `speed` °/s and is written back to `phase` ----------
  let stopAnimation: (() => void) | null = null;
  let exactPhase = 0;
  let speed = 0;
  let writing = false;
  const runAnimation = (want: boolean) => {
    if (want && !stopAnimation) {
      stopAnimation = viewport.animate((dt) => {
        exactPhase = (exactPhase + speed * dt) % 360;
        writing = true;
        try {
          ctx.setParams({ phase: exactPhase });
        } finally {
          writing = false;
        }
        return true;
      });
    } else if (!want && stopAnimation) {
      stopAnimation();
      stopAnimation = null;
    }
  };

  // the target task's planes A, q A and B (target-scene.ts), loaded when first shown, in the rotate part
  let targetDraw: Promise<TargetDraw> | null = null;

  let shown: Part | null = null;
  const setLang = (lang: Lang) => {
    E.pitchLabel.setText(WORDS[lang].pitch);
    E.yawLabel.setText(WORDS[lang].yaw);
    E.rollLabel.setText(WORDS[lang].roll);
  };
  setLang(ctx.lang);

  return {
    update(model, _step, { animate }) {
      current = model;
      const part = model.part;
      if (part !== shown) {
        shown = part;
        const home = HOMES[part];
        viewport.setHome(home.position, home.target);
        grid.setVisible(part !== 'annex');
        axes.setVisible(part !== 'annex');
      }
      if (draw[part](model)) drawn[part] = true;
      if (part === 'rotate') void targetDraw?.then((t) => (t.update(model.q), viewport.requestRender()));
      for (const s of PARTS) {
        groups[s].visible = s === part && drawn[s];
        for (const h of handles[s]) h.visible = s === part && drawn[s];
      }
      // the animation keeps its own unrounded θ; a θ set by the learner (slider, URL) restarts it from there
      if (!writing) exactPhase = model.annex.phase;
      speed = model.annex.speed;
      runAnimation(animate && part === 'annex' && model.annex.playing && speed > 0);
      viewport.requestRender();
    },
    target(target) {
      if (!target && !targetDraw) return;
      void (targetDraw ??= import('./target-scene').then((m) => m.createTargetDraw(groups.rotate, { createPlane, fromAxisAngle }))).then((t) => {
        t.set(target);
        t.update(current?.q ?? null);
        viewport.requestRender();
      });
    },
    setLang,
    dispose() {
      void targetDraw?.then((t) => t.dispose());
      runAnimation(false);
      dragging.dispose();
      disposers.forEach((d) => d());
    },
  };
});
