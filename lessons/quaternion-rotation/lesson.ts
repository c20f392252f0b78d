/**
 * The quaternion rotation lesson (slides "Quaternions et rotations", "Enchaînement de rotations"
 * and the annex's PyOpenGL animation). Five parts, in ten sections, one per presentation step
 * (constants.ts: SECTIONS, PART_OF):
 *   rotate  — q = [cos θ/2, sin θ/2 q̂] (rotate), then p' = q p q⁻¹: the point, the circle it travels (point);
 *   compose — q2q1 (compose), q2(q1 p q1⁻¹)q2⁻¹ = (q2q1) p (q2q1)⁻¹ (assoc), the other order q1q2 (reverse);
 *   euler   — q = q_pitch q_yaw q_roll as the slide writes it (euler), the other orders, gimbal lock (gimbal);
 *   annex   — the sphere turning about (√2/2, −√2/2, 0) (annex), and why the annex needed xyz_to_zxy (y-up);
 *   slerp   — slerp(q_a, ±q_b, t), the short and the long way, the path of a point.
 * The page and the scene show one part at a time (its controls, panels, prose, exercises, objects);
 * presenting shows only the section's own panels.
 *
 * Conventions: quaternions scalar first [q0, q1, q2, q3]; Hamilton's product, so q2q1 rotates by
 * q1 first; z-up world: roll about i (x), pitch about j (y), yaw about k (z), every angle by the
 * right-hand rule about its axis. Angles are degrees in the URL and the controls, radians in
 * src/math. compute returns plain data (arrays, numbers, strings, null): structured-cloneable.
 */
import { cross, length as vlength } from '../../src/math/vec3';
import { defineLesson } from '../../src/kit/lesson';
import { angle, choice, degrees, length, vec3, type ParamValues } from '../../src/kit/params';
import { formatDegrees, formatExponent, formatNumber, formatQuaternion, formatVector } from '../../src/kit/format';
import { ORDERS, PART_OF, SECTIONS, orderText, type Part, type Section } from './constants';
import { compute } from './model';
import { describeView } from './view-words';
import formulas from './formulas.ts?tex';



export { compute, orderedProduct, xyzToZxy, type EulerModel, type RotationModel, type SlerpModel } from './model';

// The constants the scene needs too live in constants.ts (the scene runs in a worker without this file's text).
export { ANNEX_AXIS, ANNEX_POINT, BODY_NOSE, BODY_WING, ORDERS, PART_OF, PARTS, SECTIONS, SLERP_SAMPLES, orderText, type Order, type Part, type Section } from './constants';

export const params = [
  choice('section', { fr: 'Partie', en: 'Section' }, {
    options: [
      { value: 'rotate', label: { fr: '1. Rotation : le quaternion q', en: '1. Rotation: the quaternion q' } },
      { value: 'point', label: { fr: '2. Le point : p′ = q p q⁻¹', en: '2. The point: p′ = q p q⁻¹' } },
      { value: 'compose', label: { fr: '3. Enchaînement : q₂q₁', en: '3. Composition: q₂q₁' } },
      { value: 'assoc', label: { fr: '4. Associativité', en: '4. Associativity' } },
      { value: 'reverse', label: { fr: '5. L’autre ordre : q₁q₂', en: '5. The other order: q₁q₂' } },
      { value: 'euler', label: { fr: '6. Tangage, lacet, roulis', en: '6. Pitch, yaw, roll' } },
      { value: 'gimbal', label: { fr: '7. L’ordre, le blocage de cardan', en: '7. The order, gimbal lock' } },
      { value: 'annex', label: { fr: '8. L’animation de l’annexe', en: '8. The annex’s animation' } },
      { value: 'y-up', label: { fr: '9. L’annexe, y vers le haut', en: '9. The annex, y up' } },
      { value: 'slerp', label: { fr: '10. Interpolation (slerp)', en: '10. Interpolation (slerp)' } },
    ],
    default: 'rotate',
  }),
  vec3('axis', { fr: 'Axe q⃗ (q₁)', en: 'Axis q⃗ (q₁)' }, { min: -2, max: 2, step: 0.01, default: [0, -1, 1], direction: true }),
  angle('angle', { fr: 'Angle θ (q₁)', en: 'Angle θ (q₁)' }, { min: -360, max: 360, step: 1, default: 90 }),
  vec3('point', { fr: 'Point p⃗', en: 'Point p⃗' }, { min: -2, max: 2, step: 0.01, default: [1, 1, 1] }),
  vec3('axis2', { fr: 'Axe de q₂', en: 'Axis of q₂' }, { min: -2, max: 2, step: 0.01, default: [0, 0, 1], direction: true }),
  angle('angle2', { fr: 'Angle θ₂ (q₂)', en: 'Angle θ₂ (q₂)' }, { min: -360, max: 360, step: 1, default: 90 }),
  angle('pitch', { fr: 'Tangage (pitch, autour de j)', en: 'Pitch (about j)' }, { min: -180, max: 180, step: 1, default: 30, wrap: true }),
  angle('yaw', { fr: 'Lacet (yaw, autour de k)', en: 'Yaw (about k)' }, { min: -180, max: 180, step: 1, default: 50, wrap: true }),
  angle('roll', { fr: 'Roulis (roll, autour de i)', en: 'Roll (about i)' }, { min: -180, max: 180, step: 1, default: 20, wrap: true }),
  choice('order', { fr: 'Autre ordre comparé', en: 'Other order compared' }, {
    options: ORDERS.filter((o) => o !== 'pyr').map((o) => ({ value: o, label: { fr: orderText(o), en: orderText(o) } })),
    default: 'ypr',
  }),
  choice('play', { fr: 'Animation', en: 'Animation' }, {
    options: [
      { value: 'play', label: { fr: 'Lecture', en: 'Play' } },
      { value: 'pause', label: { fr: 'Pause', en: 'Pause' } },
    ],
    default: 'play',
  }),
  length('speed', { fr: 'Vitesse', en: 'Speed' }, { min: 0, max: 180, step: 1, default: 40, unit: '°/s' }),
  angle('phase', { fr: 'θ de l’animation', en: 'θ of the animation' }, { min: 0, max: 360, step: 0.1, default: 0, wrap: true }),
  length('t', { fr: 'Paramètre t', en: 'Parameter t' }, { min: 0, max: 1, step: 0.01, default: 0.35 }),
  choice('path', { fr: 'Chemin', en: 'Path' }, {
    options: [
      { value: 'short', label: { fr: 'court (q_a·q_b ≥ 0)', en: 'short (q_a·q_b ≥ 0)' } },
      { value: 'long', label: { fr: 'long (l’autre signe de q_b)', en: 'long (the other sign of q_b)' } },
    ],
    default: 'short',
  }),
] as const;

// model.ts writes out what compute reads; defineLesson checks these values against it
export type Params = ParamValues<typeof params>;

/** The sections of these parts. */
const of = (...parts: readonly Part[]): readonly Section[] => SECTIONS.filter((s) => parts.includes(PART_OF[s]));

/**
 * Where each control, panel, prose slot and exercise belongs, by part: shown in every section of
 * its parts (main.ts shows only the current part's); presenting narrows the panels to the step's own.
 */
export const SECTION_OF = {
  params: {
    section: SECTIONS, axis: of('rotate', 'compose', 'slerp'), angle: of('rotate', 'compose', 'slerp'), point: of('rotate', 'compose'),
    axis2: of('compose', 'slerp'), angle2: of('compose', 'slerp'), pitch: of('euler'), yaw: of('euler'), roll: of('euler'), order: of('euler'),
    play: of('annex'), speed: of('annex'), phase: of('annex'), t: of('slerp'), path: of('slerp'),
  },
  panels: {
    axisUnit: of('rotate'), q: of('rotate', 'compose'), p: of('rotate'), qp: of('rotate'), pPrime: of('rotate'),
    q2: of('compose'), q2q1: of('compose'), q1q2: of('compose'), pCompose: of('compose'), pProduct: of('compose'), pSwapped: of('compose'), assocGap: of('compose'),
    qPitch: of('euler'), qYaw: of('euler'), qRoll: of('euler'), qPYR: of('euler'), qOrder: of('euler'), orderAngle: of('euler'), eulerDet: of('euler'),
    qAnnex: of('annex'), pAnnex: of('annex'), pGL: of('annex'),
    qa: of('slerp'), qb: of('slerp'), cosOmega: of('slerp'), slerp: of('slerp'),
  },
  prose: {
    rotation: of('rotate'), 'normalised-axis': of('rotate'), composition: of('compose'), euler: of('euler'), gimbal: of('euler'),
    annex: of('annex'), 'y-up': of('annex'), slerp: of('slerp'), 'q-and-minus-q': of('slerp', 'rotate'),
  },
  exercises: { 'annex-test': of('rotate'), 'full-turn': of('rotate'), 'q-by-hand': of('rotate'), 'rotate-by-hand': of('rotate'), commute: of('compose'), lock: of('euler'), 'gl-up': of('annex'), 'long-way': of('slerp'), 'turn-onto': of('rotate') },
} satisfies Record<string, Record<string, readonly Section[]>>;

const DASH = '—';

export default defineLesson({
  slug: import.meta.lessonSlug,
  params,
  steps: SECTIONS.map((id) => ({ id })),
  compute,
  // the ten sections are the ten steps; each shows only its part's controls, panels, prose and exercises
  stepsFollow: 'section',
  groups: { param: 'section', ...SECTION_OF },
  status: (m) => {
    if (m.degenerate) return { kind: 'degenerate', slot: `degenerate-${m.degenerate}` };
    if (m.part === 'euler' && m.euler.lock) return { kind: 'info', slot: `gimbal-${m.euler.lock}` };
    if (m.part === 'euler' && m.euler.orderLock) return { kind: 'info', slot: 'gimbal-other' };
    if (m.part === 'compose' && m.commute) return { kind: 'info', slot: 'commute' };
    return null;
  },
  statusSlots: ['degenerate-axis-zero', 'degenerate-axis2-zero', 'degenerate-antipodal', 'gimbal-plus', 'gimbal-minus', 'gimbal-other', 'commute'],
  panels: [
    { name: 'axisUnit', kind: 'vector', value: (m) => m.axisUnit, formula: 'axisUnit', steps: [0] },
    { name: 'q', kind: 'vector', value: (m) => m.q, formula: 'q', steps: [0, 2] },
    { name: 'p', kind: 'vector', value: (m) => m.pQuat, formula: 'p', steps: [1] },
    { name: 'qp', kind: 'vector', value: (m) => m.qp, formula: 'qp', steps: [1] },
    { name: 'pPrime', kind: 'vector', value: (m) => m.pPrime, formula: 'pPrime', steps: [1] },
    { name: 'q2', kind: 'vector', value: (m) => m.q2, formula: 'q2', steps: [2] },
    { name: 'q2q1', kind: 'vector', value: (m) => m.q2q1, formula: 'q2q1', steps: [2] },
    { name: 'q1q2', kind: 'vector', value: (m) => m.q1q2, formula: 'q1q2', steps: [4] },
    { name: 'pCompose', kind: 'vector', value: (m) => m.pCompose, formula: 'pCompose', steps: [3] },
    { name: 'pProduct', kind: 'vector', value: (m) => m.pProduct, formula: 'pProduct', steps: [3, 4] },
    { name: 'pSwapped', kind: 'vector', value: (m) => m.pSwapped, formula: 'pSwapped', steps: [4] },
    { name: 'assocGap', kind: 'scalar', value: (m) => m.assocGap, formula: 'assocGap', steps: [3] },
    { name: 'qPitch', kind: 'vector', value: (m) => m.euler.qPitch, formula: 'qPitch', steps: [5] },
    { name: 'qYaw', kind: 'vector', value: (m) => m.euler.qYaw, formula: 'qYaw', steps: [5] },
    { name: 'qRoll', kind: 'vector', value: (m) => m.euler.qRoll, formula: 'qRoll', steps: [5] },
    { name: 'qPYR', kind: 'vector', value: (m) => m.euler.q, formula: 'qPYR', steps: [5, 6] },
    { name: 'qOrder', kind: 'vector', value: (m) => m.euler.qOrder, formula: 'qOrder', steps: [6] },
    { name: 'orderAngle', kind: 'scalar', value: (m) => m.euler.orderAngle, formula: 'orderAngle', steps: [6] },
    { name: 'eulerDet', kind: 'scalar', value: (m) => m.euler.det, formula: 'eulerDet', steps: [6] },
    { name: 'qAnnex', kind: 'vector', value: (m) => m.annex.q, formula: 'qAnnex', steps: [7] },
    { name: 'pAnnex', kind: 'vector', value: (m) => m.annex.pPrime, formula: 'pAnnex', steps: [7, 8] },
    { name: 'pGL', kind: 'vector', value: (m) => m.annex.gl, formula: 'pGL', steps: [8] },
    { name: 'qa', kind: 'vector', value: (m) => m.slerp.qa, formula: 'qa', steps: [9] },
    { name: 'qb', kind: 'vector', value: (m) => m.slerp.qb, formula: 'qb', steps: [9] },
    { name: 'cosOmega', kind: 'scalar', value: (m) => m.slerp.cosOmega, formula: 'cosOmega', steps: [9] },
    { name: 'slerp', kind: 'vector', value: (m) => m.slerp.q, formula: 'slerp', steps: [9] },
  ],
  formulas,
  prose: ['rotation', 'normalised-axis', 'composition', 'euler', 'gimbal', 'annex', 'y-up', 'slerp', 'q-and-minus-q'],
  exercises: [
    {
      id: 'annex-test',
      kind: 'state',
      // the annex's test: (1, 1, 1) turned by π about (0, −√2/2, √2/2) gives (−1, −1, −1); any half-turn about an axis ⊥ (1,1,1) does
      check: (p, m) => p.point.every((x) => x === 1) && m.pPrime !== null && m.pPrime.every((x) => Math.abs(x + 1) < 1e-9),
    },
    { id: 'full-turn', kind: 'choice', options: ['same', 'inverse', 'identity'], answer: 'same' },
    {
      id: 'commute',
      kind: 'state',
      // two rotations about different axes, neither the identity, whose products agree as rotations (q2q1 = ±q1q2)
      check: (_p, m) => {
        if (!m.commute || !m.axisUnit || !m.axis2Unit || !m.q || !m.q2) return false;
        const apart = vlength(cross(m.axisUnit, m.axis2Unit)) > 1e-6;
        const turns = Math.abs(Math.abs(m.q[0]) - 1) > 1e-9 && Math.abs(Math.abs(m.q2[0]) - 1) > 1e-9;
        return apart && turns;
      },
    },
    { id: 'lock', kind: 'state', check: (p) => PART_OF[p.section] === 'euler' && Math.abs(p.yaw) === 90 },
    { id: 'gl-up', kind: 'choice', options: ['x', 'y', 'z'], answer: 'z' },
    { id: 'long-way', kind: 'choice', options: ['same', 'reverse', 'other'], answer: 'other' },
    { id: 'q-by-hand', kind: 'entry' },
    { id: 'rotate-by-hand', kind: 'entry' },
    { id: 'turn-onto', kind: 'target' },
  ],
  live: (m, _p, lang) => ({
    axisUnit: formatVector(m.axisUnit, 2, lang),
    rawAngle: (() => {
      // the angle of [cos θ/2, sin θ/2 q⃗] with q⃗ NOT normalised: 2 atan2(‖q⃗‖ sin θ/2, cos θ/2)
      const l = vlength(m.axis);
      return l > 0 ? formatDegrees(degrees(2 * Math.atan2(l * Math.sin(m.theta / 2), Math.cos(m.theta / 2))), 2, lang) : DASH;
    })(),
    q: formatQuaternion(m.q, 2, lang),
    pPrime: formatVector(m.pPrime, 2, lang),
    assocGap: formatExponent(m.assocGap, lang),
    orderGap: m.orderGap === null ? DASH : formatNumber(m.orderGap, 2, lang),
    order: orderText(m.euler.order),
    orderAngle: formatDegrees(m.euler.orderAngle, 2, lang),
    det: formatNumber(m.euler.det, 2, lang),
    annexP: formatVector(m.annex.pPrime, 2, lang),
    annexGL: formatVector(m.annex.gl, 2, lang),
    omega: m.slerp.omega === null ? DASH : formatDegrees(m.slerp.omega, 2, lang),
    turn: m.slerp.turn === null ? DASH : formatDegrees(m.slerp.turn, 2, lang),
  }),
  entries: () => import('./entries'),
  targets: () => import('./targets'),
  scene: () => import('./scene'),
  // each section of the scene keeps its own last valid picture, so it is given every model
  degenerateScene: 'current',
  text: { fr: () => import('./text.fr.md'), en: () => import('./text.en.md') },
  viewLabel: {
    fr: 'Vue 3D selon la partie choisie : l’axe de rotation (son extrémité se déplace à la souris), le point p et son image p′ avec le cercle parcouru ; deux rotations enchaînées dans les deux ordres ; un petit avion orienté par tangage, lacet et roulis, ses trois axes d’Euler et un autre ordre à côté ; la sphère de l’annexe qui tourne ; l’interpolation slerp et le chemin du nez de l’avion.',
    en: '3D view for the chosen section: the rotation axis (drag its tip), the point p and its image p′ with the circle it travels; two rotations composed in both orders; a small plane oriented by pitch, yaw and roll, its three Euler axes and another order beside it; the annex’s turning sphere; slerp and the path of the plane’s nose.',
  },
  describeView,
});
