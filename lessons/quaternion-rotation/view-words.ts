/**
 * The quaternion-rotation lesson's 3D view in words (lesson.ts `describeView`,
 * src/kit/view-words.ts): the part the view draws (model.part: rotate, compose, euler, annex,
 * slerp) as it draws it. The view is given the degenerate models too (degenerateScene 'current'),
 * keeping each part's last valid picture: so these words say what is missing.
 */
import type { Lang } from '../../src/kit/i18n';
import { formatDegrees, formatNumber, formatVector } from '../../src/kit/format';
import { degrees } from '../../src/kit/params';
import { rotatePoint } from '../../src/math/quaternion';
import type { Vec3 } from '../../src/math/types';
import { ANNEX_AXIS, BODY_NOSE, orderText } from './constants';
import type { RotationModel } from './model';

const X: Vec3 = [1, 0, 0];

const WORDS = {
  fr: {
    kept: ' ; la vue garde sa dernière image.',
    'axis-zero': 'L’axe q⃗ est nul : il n’y a pas de rotation',
    'axis2-zero': 'L’axe de q₂ est nul : il n’y a pas de seconde rotation',
    antipodal: 'q_a et q_b sont opposés : slerp n’a pas de réponse',
    rotate: (axis: string, unit: string, p: string, theta: string, image: string) =>
      `L’axe q⃗ = ${axis} (q̂ = ${unit}) passant par O, et le point p en ${p} tourné de θ = ${theta} jusqu’à p′ en ${image}`,
    circle: (r: string) => `, sur un cercle de rayon ${r} autour de l’axe.`,
    onAxis: ', sur l’axe même : il ne bouge pas.',
    compose: (p: string, t1: string, u1: string, p1: string, t2: string, u2: string, end: string, p2: string, other: string) =>
      `p en ${p} est tourné par q₁ (${t1} autour de ${u1}) jusqu’en ${p1}, puis par q₂ (${t2} autour de ${u2}) jusqu’en ${end} ; dans l’autre ordre, en clair, il passe par ${p2} et finit en ${other}`,
    commute: ', le même point : les deux rotations commutent',
    euler: (pitch: string, yaw: string, roll: string, nose: string, order: string, angle: string) =>
      `Le petit avion orienté par q_pitch q_yaw q_roll (tangage ${pitch}, lacet ${yaw}, roulis ${roll}), le nez vers ${nose}, avec ses trois axes d’Euler ; à côté, l’ordre ${order} donne une orientation à ${angle} de la première.`,
    lock: ' Blocage de cardan : l’axe du roulis est sur celui du tangage.',
    playing: (r: string, axis: string, speed: string) => `La sphère de l’annexe sur son cercle de rayon ${r} autour de l’axe ${axis}, l’animation lancée à ${speed} par seconde.`,
    paused: (theta: string, axis: string, p: string) => `La sphère de l’annexe arrêtée à θ = ${theta} sur son cercle autour de l’axe ${axis} : elle est en ${p}.`,
    gl: (p: string) => ` Dans le repère de l’annexe, y vers le haut, ce point s’écrit ${p}.`,
    slerp: (t: string, nose: string, path: string, turn: string) =>
      `Le petit avion à slerp(q_a, q_b, t = ${t}), le nez en ${nose}, entre ses deux positions q_a et q_b en transparence ; le chemin ${path}, un tour de ${turn} en tout, est en trait plein, l’autre en clair.`,
    short: 'court',
    long: 'long',
  },
  en: {
    kept: '; the view keeps its last picture.',
    'axis-zero': 'The axis q⃗ is zero: there is no rotation',
    'axis2-zero': 'The axis of q₂ is zero: there is no second rotation',
    antipodal: 'q_a and q_b are opposite: slerp has no answer',
    rotate: (axis: string, unit: string, p: string, theta: string, image: string) =>
      `The axis q⃗ = ${axis} (q̂ = ${unit}) through O, and the point p at ${p} turned by θ = ${theta} to p′ at ${image}`,
    circle: (r: string) => `, on a circle of radius ${r} about the axis.`,
    onAxis: ', on the axis itself: it does not move.',
    compose: (p: string, t1: string, u1: string, p1: string, t2: string, u2: string, end: string, p2: string, other: string) =>
      `p at ${p} is turned by q₁ (${t1} about ${u1}) to ${p1}, then by q₂ (${t2} about ${u2}) to ${end}; in the other order, drawn light, it goes by ${p2} to ${other}`,
    commute: ', the same point: the two rotations commute',
    euler: (pitch: string, yaw: string, roll: string, nose: string, order: string, angle: string) =>
      `The little plane oriented by q_pitch q_yaw q_roll (pitch ${pitch}, yaw ${yaw}, roll ${roll}), its nose towards ${nose}, with its three Euler axes; beside it, the order ${order} gives an orientation ${angle} away.`,
    lock: ' Gimbal lock: the roll axis lies on the pitch axis.',
    playing: (r: string, axis: string, speed: string) => `The annex’s sphere on its circle of radius ${r} about the axis ${axis}, the animation playing at ${speed} per second.`,
    paused: (theta: string, axis: string, p: string) => `The annex’s sphere stopped at θ = ${theta} on its circle about the axis ${axis}: it is at ${p}.`,
    gl: (p: string) => ` In the annex’s y-up frame, this point is ${p}.`,
    slerp: (t: string, nose: string, path: string, turn: string) =>
      `The little plane at slerp(q_a, q_b, t = ${t}), its nose at ${nose}, between its two poses q_a and q_b, see-through; the ${path} path, a turn of ${turn} in all, is drawn solid, the other light.`,
    short: 'short',
    long: 'long',
  },
} as const;

export function describeView(m: RotationModel, lang: Lang): string {
  const w = WORDS[lang];
  const v = (x: readonly number[] | null) => formatVector(x, 2, lang);
  const deg = (x: number) => formatDegrees(x, 2, lang);
  const num = (x: number) => formatNumber(x, 2, lang);
  if (m.degenerate) return w[m.degenerate] + w.kept;
  switch (m.part) {
    case 'rotate': {
      const head = w.rotate(v(m.axis), v(m.axisUnit), v(m.p), deg(degrees(m.theta)), v(m.pPrime));
      return head + (m.circle && m.circle.radius > 1e-9 ? w.circle(num(m.circle.radius)) : w.onAxis);
    }
    case 'compose':
      return `${w.compose(v(m.p), deg(degrees(m.theta)), v(m.axisUnit), v(m.p1), deg(degrees(m.theta2)), v(m.axis2Unit), v(m.pCompose), v(m.p2), v(m.pSwapped))}${m.commute ? w.commute : ''}.`;
    case 'euler': {
      const e = m.euler;
      const text = w.euler(deg(e.pitch), deg(e.yaw), deg(e.roll), v(rotatePoint(e.q, X)), orderText(e.order), deg(e.orderAngle));
      return e.lock ? text + w.lock : text;
    }
    case 'annex': {
      const a = m.annex;
      const axis = v(ANNEX_AXIS);
      const text = a.playing && a.speed > 0 ? w.playing(num(a.radius), axis, deg(a.speed)) : w.paused(deg(a.phase), axis, v(a.pPrime));
      return m.section === 'y-up' && !(a.playing && a.speed > 0) ? text + w.gl(v(a.gl)) : text;
    }
    case 'slerp': {
      const s = m.slerp;
      const nose = s.q ? rotatePoint(s.q, BODY_NOSE) : null;
      return w.slerp(num(s.t), v(nose), (s.cosOmega ?? 0) >= 0 ? w.short : w.long, s.turn === null ? '—' : deg(s.turn));
    }
  }
}
