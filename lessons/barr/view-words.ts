/**
 * The Barr lesson's 3D view in words (lesson.ts `describeView`, src/kit/view-words.ts): what the
 * deformation did to the bar (how far its top is turned, how much it is scaled), and the probe with
 * what the step draws there (the columns of J; then J n and N, and the angle between them).
 */
import type { Lang } from '../../src/kit/i18n';
import { formatDegrees, formatNumber, formatVector } from '../../src/kit/format';
import { HEIGHT, type FaceId, type ProfileKind } from './deformation';
import type { BarrModel } from './model';

/** The steps the picture changes at (steps: deform, jacobian, naive, cofactor, volume, twist), as the scene draws them. */
const STEP = { jacobian: 1, naive: 2 } as const;

const WORDS = {
  fr: {
    profile: { linear: 'profil linéaire', quadratic: 'profil quadratique', sine: 'profil sinus' },
    bar: 'La barre, ombrée deux fois (J n dans la première moitié de la vue, N dans la seconde), est ',
    scale: (e: string) => `mise à l’échelle selon x par e_x = ${e}`,
    taper: (profile: string, top: string) => `effilée par r(z) = 1 + a·g(z) (${profile}) : sa section est multipliée par ${top} en haut`,
    twist: (profile: string, top: string) => `tordue autour de z par θ(z) = a·g(z) (${profile}) : son sommet est tourné de ${top}`,
    bend: (top: string) => `fléchie vers +x : son sommet est tourné de ${top}`,
    middle: (mid: string) => ` (${mid} à mi-hauteur)`,
    probe: (P: string, face: string, Pdef: string) => ` Le point sondé P en ${P}${face} a pour image ${Pdef}`,
    on: (face: string) => `, sur ${face},`,
    top: 'le dessus (z = 2)',
    bottom: 'le dessous (z = 0)',
    side: (k: string) => `la face latérale ${k}`,
    columns: ' ; les colonnes de J y sont dessinées',
    apart: (a: string) => ` ; J n et N y font un angle de ${a}`,
    singular: (at: string) => ` det J = 0 en ${at} : la vue garde sa dernière image valide.`,
  },
  en: {
    profile: { linear: 'linear profile', quadratic: 'quadratic profile', sine: 'sine profile' },
    bar: 'The bar, shaded twice (J n in the first half of the view, N in the second), is ',
    scale: (e: string) => `scaled along x by e_x = ${e}`,
    taper: (profile: string, top: string) => `tapered by r(z) = 1 + a·g(z) (${profile}): its cross-section is scaled by ${top} at the top`,
    twist: (profile: string, top: string) => `twisted about z by θ(z) = a·g(z) (${profile}): its top is turned by ${top}`,
    bend: (top: string) => `bent towards +x: its top is turned by ${top}`,
    middle: (mid: string) => ` (${mid} at mid-height)`,
    probe: (P: string, face: string, Pdef: string) => ` The probe P at ${P}${face} goes to ${Pdef}`,
    on: (face: string) => `, on ${face},`,
    top: 'the top (z = 2)',
    bottom: 'the bottom (z = 0)',
    side: (k: string) => `side face ${k}`,
    columns: '; the columns of J are drawn there',
    apart: (a: string) => `; there J n and N are ${a} apart`,
    singular: (at: string) => ` det J = 0 at ${at}: the view keeps its last valid picture.`,
  },
} satisfies Record<Lang, { profile: Record<ProfileKind, string> } & Record<string, unknown>>;

export function describeView(m: BarrModel, lang: Lang, step: number): string {
  const w = WORDS[lang];
  const num = (x: number) => formatNumber(x, 2, lang);
  const deg = (x: number) => formatDegrees(x, 2, lang);
  const { kind, profile, amount } = m.deformation;
  const top = m.top ?? 0;
  // the sine profile comes back at the top: its largest effect is at mid-height, g(H/2) = H/π
  const mid = (text: string) => (profile === 'sine' ? w.middle(text) : '');
  let text = w.bar;
  if (kind === 'scale') text += w.scale(num(1 + amount));
  else if (kind === 'taper') text += w.taper(w.profile[profile], num(top)) + mid(num(1 + (amount * HEIGHT) / Math.PI));
  else if (kind === 'twist') text += w.twist(w.profile[profile], deg(top)) + mid(deg((amount * HEIGHT) / Math.PI));
  else text += w.bend(deg(top));
  const face = (f: FaceId) => (f === 'top' ? w.top : f === 'bottom' ? w.bottom : w.side(f.slice(5)));
  text += '.' + w.probe(formatVector(m.P, 2, lang), m.onSurface ? w.on(face(m.face)) : '', formatVector(m.Pdef, 2, lang));
  if (step === STEP.jacobian) text += w.columns;
  else if (step >= STEP.naive && m.naiveError !== null) text += w.apart(deg(m.naiveError));
  text += '.';
  if (m.singular) text += w.singular(`${m.singular.axis} = ${num(m.singular.at)}`);
  return text;
}
