/**
 * The FFD lesson's words made in TypeScript: the counted phrases of its text's live values
 * (`counted`), a control point's name, and its 3D view in words (lesson.ts `describeView`,
 * src/kit/view-words.ts), which reuses them: the object in its lattice, how many control points
 * are moved, the selected one, the probe and its image. Kept short: every byte here is on the
 * page's JavaScript budget.
 */
import type { Lang } from '../../src/kit/i18n';
import { formatVector } from '../../src/kit/format';
import { plural, type PluralForms } from '../../src/kit/plural';
import type { FfdModel } from './model';

/** The counted phrases the text shows live, in each language. */
const COUNTED: Readonly<Record<'count' | 'moved' | 'ignored' | 'heaviest', Readonly<Record<Lang, PluralForms>>>> = {
  count: { fr: { one: '{n} point de contrôle', other: '{n} points de contrôle' }, en: { one: '{n} control point', other: '{n} control points' } },
  moved: {
    fr: { zero: 'aucun point n’est déplacé', one: '{n} point est déplacé', other: '{n} points sont déplacés' },
    en: { zero: 'no point is moved', one: '{n} point is moved', other: '{n} points are moved' },
  },
  ignored: {
    fr: { zero: 'aucun n’est ignoré', one: '{n} est ignoré', other: '{n} sont ignorés' },
    en: { zero: 'none is ignored', one: '{n} is ignored', other: '{n} are ignored' },
  },
  heaviest: {
    fr: { one: 'le point le plus lourd est {list}', other: '{n} points sont à égalité, les plus lourds : {list}' },
    en: { one: 'the heaviest point is {list}', other: '{n} points tie for the heaviest: {list}' },
  },
};
export const counted = (what: keyof typeof COUNTED, n: number, lang: Lang): string => plural(lang, n, COUNTED[what][lang]);

/** A control point's name: P303. */
export const pointName = (ijk: readonly number[]): string => `P${ijk.join('')}`;

const WORDS = {
  fr: {
    object: { teapot: 'La théière', box: 'Le pavé subdivisé', dense: 'La théière dense' },
    lattice: (object: string, count: string, size: string, moved: string, name: string, move: string) =>
      `${object} dans une grille de ${count} (${size}), où ${moved} ; le point choisi ${name}, en orange, ${move}.`,
    rest: 'est à sa place',
    by: (d: string) => `est déplacé de ${d}`,
    probe: (X: string, Xdef: string) => ` Le point sondé X en ${X} a pour image X_def en ${Xdef}.`,
    outside: (X: string) => ` Le point sondé X en ${X} est hors de la boîte : il ne bouge pas.`,
    flat: ' R, S et T sont coplanaires : il n’y a pas de boîte.',
    undeformed: ' L’objet au repos est en fil de fer.',
  },
  en: {
    object: { teapot: 'The teapot', box: 'The subdivided box', dense: 'The dense teapot' },
    lattice: (object: string, count: string, size: string, moved: string, name: string, move: string) =>
      `${object} in a lattice of ${count} (${size}), where ${moved}; the selected point ${name}, in orange, ${move}.`,
    rest: 'is at rest',
    by: (d: string) => `is moved by ${d}`,
    probe: (X: string, Xdef: string) => ` The probe X at ${X} goes to X_def at ${Xdef}.`,
    outside: (X: string) => ` The probe X at ${X} is outside the box: it stays where it is.`,
    flat: ' R, S and T are coplanar: there is no box.',
    undeformed: ' The object at rest is a wireframe.',
  },
} as const;

export function describeView(m: FfdModel, lang: Lang): string {
  const w = WORDS[lang];
  const v = (x: readonly number[]) => formatVector(x, 2, lang);
  const { l, m: dm, n } = m.frame;
  const d = m.selectedMove;
  const size = `${l + 1} × ${dm + 1} × ${n + 1}`;
  let text = w.lattice(w.object[m.mesh], counted('count', (l + 1) * (dm + 1) * (n + 1), lang), size, counted('moved', m.moves.length, lang), pointName(m.selected), d.some((x) => x !== 0) ? w.by(v(d)) : w.rest);
  text += m.coplanar ? w.flat : m.inside && m.Xdef ? w.probe(v(m.X), v(m.Xdef)) : w.outside(v(m.X));
  return m.undeformed ? text + w.undeformed : text;
}
