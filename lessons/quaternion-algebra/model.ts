/**
 * The quaternion-algebra lesson's model, shared by the page (lesson.ts) and the worker
 * (scene.ts): the type of what `compute` returns, what the scene reads of it, and `compute`
 * itself, pure (it runs in Node), with the annex's test of annex.ts.
 */
import { add, complexPairMul, conjugate, divide, inverse, mul, norm, sub, vectorPart } from '../../src/math/quaternion';
import { cross, length, scale } from '../../src/math/vec3';
import type { Quat, Vec3 } from '../../src/math/types';
import { classLines, runAnnex, type AnnexRun } from './annex';

export interface AlgebraModel {
  p: Quat;
  q: Quat;
  pVec: Vec3;
  qVec: Vec3;
  sum: Quat;
  pq: Quat;
  qp: Quat;
  /** pq − qp, as src/math's products give it. */
  diff: Quat;
  /** p⃗ ∧ q⃗. */
  cross: Vec3;
  /** q0 p⃗ + p0 q⃗: the part of the vector the two products share (pq⃗ = common + p⃗∧q⃗, qp⃗ = common − p⃗∧q⃗). */
  common: Vec3;
  /** max |(pq − qp) − [0, 2 p⃗∧q⃗]|: rounding only. */
  diffGap: number;
  /** p⃗ ∧ q⃗ = 0 (to rounding): the vector parts are parallel (or one is zero) and pq = qp. */
  commute: boolean;
  qConj: Quat;
  pNorm: number;
  qNorm: number;
  /** null for q = 0: it has no inverse. */
  qInv: Quat | null;
  qqInv: Quat | null;
  /** max |q q⁻¹ − [1, (0, 0, 0)]|, null for q = 0. */
  qqInvGap: number | null;
  /** p / q = p q⁻¹ (the annex's __div__), null for q = 0. */
  pOverQ: Quat | null;
  /** q⁻¹ p, null for q = 0: equal to p / q only when p⃗ ∧ q⃗ = 0. */
  qInvP: Quat | null;
  /** The rest of the annex's class on p and q, as a Python session prints it (annex.ts, `classLines`). */
  classLines: string[];
  /** q p q⁻¹ (p as a whole quaternion, as the annex computes it), null for q = 0. */
  qpqInv: Quat | null;
  /** The rotation q p q⁻¹ applies to p⃗: angle 2 atan2(‖q⃗‖, q0) about q⃗/‖q⃗‖ (null when q⃗ = 0 or q = 0). */
  rotation: { axis: Vec3; theta: number } | null;
  /** pq by the annex's complex pairs, and its largest gap to Hamilton's pq. */
  complexPair: Quat;
  pairGap: number;
  /** The annex's test with its own numbers (does not depend on the controls). */
  annex: AnnexRun;
}

const maxAbs = (xs: readonly number[]) => xs.reduce((m, x) => Math.max(m, Math.abs(x)), 0);

/** Computed once: the annex's numbers are its own, not the controls'. */
const annex = runAnnex();

export function compute(v: { p: Quat; q: Quat }): AlgebraModel {
  const { p, q } = v;
  const pVec = vectorPart(p);
  const qVec = vectorPart(q);
  const pq = mul(p, q);
  const qp = mul(q, p);
  const diff = sub(pq, qp);
  const c = cross(pVec, qVec);
  const common: Vec3 = [q[0] * pVec[0] + p[0] * qVec[0], q[0] * pVec[1] + p[0] * qVec[1], q[0] * pVec[2] + p[0] * qVec[2]];
  const diffGap = maxAbs(sub(diff, [0, 2 * c[0], 2 * c[1], 2 * c[2]]));
  const pL = length(pVec);
  const qL = length(qVec);
  // parallel to rounding: |p⃗ ∧ q⃗| ≤ 1e-12 |p⃗||q⃗| (exactly 0 when either vector part is 0)
  const commute = length(c) <= 1e-12 * pL * qL;
  const qInv = inverse(q);
  const qqInv = qInv === null ? null : mul(q, qInv);
  const qpqInv = qInv === null ? null : mul(mul(q, p), qInv);
  const complexPair = complexPairMul(p, q);
  const qN = norm(q);
  return {
    p, q, pVec, qVec,
    sum: add(p, q),
    pq, qp, diff, cross: c, common, diffGap, commute,
    qConj: conjugate(q),
    pNorm: norm(p),
    qNorm: qN,
    qInv, qqInv,
    qqInvGap: qqInv === null ? null : maxAbs(sub(qqInv, [1, 0, 0, 0])),
    qpqInv,
    pOverQ: divide(p, q),
    qInvP: qInv === null ? null : mul(qInv, p),
    classLines: classLines(p, q),
    rotation: qInv !== null && qL > 0 ? { axis: scale(qVec, 1 / qL), theta: 2 * Math.atan2(qL, q[0]) } : null,
    complexPair,
    pairGap: maxAbs(sub(complexPair, pq)),
    annex,
  };
}

/** What the scene reads (the annex's console, the class's session and the other products stay on the page). */
export type AlgebraSceneModel = Pick<AlgebraModel, 'p' | 'q' | 'pVec' | 'qVec' | 'cross' | 'common' | 'pq' | 'qp' | 'qpqInv' | 'rotation'>;

export const sceneModel = (m: AlgebraModel): AlgebraSceneModel => ({
  p: m.p, q: m.q, pVec: m.pVec, qVec: m.qVec, cross: m.cross, common: m.common, pq: m.pq, qp: m.qp, qpqInv: m.qpqInv, rotation: m.rotation,
});

/** The lesson's steps by name (lesson.ts declares them in this order). */
export const STEP = { parts: 0, rules: 1, group: 2, divide: 3, pairs: 4, annex: 5, print: 6, ours: 7, class: 8, commute: 9 } as const;

/** The arrows of the 3D view. */
export type ArrowName = 'p' | 'q' | 'qConj' | 'cross' | 'pq' | 'qp' | 'diff' | 'rotated';

/** Which arrows each step shows. */
export const SHOWN: Record<number, readonly ArrowName[]> = {
  [STEP.parts]: ['p', 'q'],
  [STEP.rules]: ['p', 'q', 'pq'],
  [STEP.group]: ['p', 'q', 'qConj'],
  [STEP.divide]: ['p', 'q'],
  [STEP.pairs]: ['p', 'q', 'pq'],
  [STEP.annex]: ['p', 'q', 'rotated'],
  [STEP.print]: ['p', 'q', 'rotated'],
  [STEP.ours]: ['p', 'q', 'rotated'],
  [STEP.class]: ['p', 'q'],
  [STEP.commute]: ['p', 'q', 'cross', 'pq', 'qp', 'diff'],
};
