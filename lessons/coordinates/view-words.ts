/**
 * The coordinates lesson's 3D view in words (lesson.ts `describeView`, src/kit/view-words.ts): the
 * point P with the construction of the step (steps: triads, cartesian, spherical, cylindrical),
 * and the triad beside it, direct or indirect.
 */
import type { Lang } from '../../src/kit/i18n';
import { formatDegrees, formatNumber, formatVector } from '../../src/kit/format';
import { degrees } from '../../src/kit/params';
import type { CoordinatesModel } from './model';

const WORDS = {
  fr: {
    point: (p: string) => `Le point P en ${p}`,
    cartesian: (foot: string) => `, relié en pointillés à son pied H en ${foot} sur le plan Oxy et aux axes.`,
    origin: 'Le point P est en O : ρ = 0, θ et φ ne sont pas définis.',
    spherical: (rho: string, theta: string, phi: string) => ` : OP de longueur ρ = ${rho}, l’arc θ = ${theta} dans Oxy depuis i et l’arc φ = ${phi} depuis k.`,
    sphericalAxis: (rho: string, phi: string) => ` est sur l’axe z : OP de longueur ρ = ${rho}, φ = ${phi}, et θ n’est pas défini.`,
    cylindrical: (r: string, theta: string, z: string) => ` : r = OH = ${r} dans Oxy, le même θ = ${theta}, et z = HP = ${z}.`,
    cylindricalAxis: (z: string) => ` est sur l’axe z : r = 0, θ n’est pas défini, et z = HP = ${z}.`,
    triad: (name: string, direct: boolean) =>
      ` À côté, le trièdre ${name} est ${direct ? 'direct : le pouce i′∧j′ pointe le long de k′' : 'indirect : le pouce i′∧j′ pointe à l’opposé de k′'}.`,
  },
  en: {
    point: (p: string) => `The point P at ${p}`,
    cartesian: (foot: string) => `, with dashed lines to its foot H at ${foot} on the plane Oxy and to the axes.`,
    origin: 'The point P is at O: ρ = 0, and θ and φ are not defined.',
    spherical: (rho: string, theta: string, phi: string) => `: OP of length ρ = ${rho}, the arc θ = ${theta} in Oxy from i and the arc φ = ${phi} from k.`,
    sphericalAxis: (rho: string, phi: string) => ` is on the z axis: OP of length ρ = ${rho}, φ = ${phi}, and θ is not defined.`,
    cylindrical: (r: string, theta: string, z: string) => `: r = OH = ${r} in Oxy, the same θ = ${theta}, and z = HP = ${z}.`,
    cylindricalAxis: (z: string) => ` is on the z axis: r = 0, θ is not defined, and z = HP = ${z}.`,
    triad: (name: string, direct: boolean) =>
      ` Beside it, the triad ${name} is ${direct ? 'direct: the thumb i′∧j′ points along k′' : 'indirect: the thumb i′∧j′ points against k′'}.`,
  },
} as const;

export function describeView(m: CoordinatesModel, lang: Lang, step: number): string {
  const w = WORDS[lang];
  const num = (x: number) => formatNumber(x, 2, lang);
  const deg = (x: number) => formatDegrees(degrees(x), 2, lang);
  const { rho, theta, phi } = m.spherical;
  const { i, j, k } = m.triad;
  const name = `(${i[0] < 0 ? '−i' : 'i'}, ${j[1] < 0 ? '−j' : 'j'}, ${k[2] < 0 ? '−k' : 'k'})`;
  const point = w.point(formatVector(m.p, 2, lang));
  let text: string;
  if (step >= 2 && m.undefinedAngles === 'origin') text = w.origin;
  else if (step === 2) text = point + (m.undefinedAngles ? w.sphericalAxis(num(rho), deg(phi)) : w.spherical(num(rho), deg(theta), deg(phi)));
  else if (step >= 3) text = point + (m.undefinedAngles ? w.cylindricalAxis(num(m.cylindrical.z)) : w.cylindrical(num(m.cylindrical.r), deg(theta), num(m.cylindrical.z)));
  else if (step === 1) text = point + w.cartesian(formatVector(m.foot, 2, lang));
  else text = `${point}.`;
  return text + w.triad(name, m.handedness === 'direct');
}
