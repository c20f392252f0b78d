/**
 * The projection lesson's 3D view in words (lesson.ts `describeView`, src/kit/view-words.ts): the
 * probe and its image in space (with Thalès' triangles in perspective), then the picture of the
 * grid of cubes and its vanishing points; the grid in space too at the steps that draw it.
 */
import type { Lang } from '../../src/kit/i18n';
import { formatNumber, formatVector, listSeparator } from '../../src/kit/format';
import type { ProjectionModel } from './model';

/** The first of the three-axes steps (steps: types, thales, axis, matrix, divide, three, vanishing): the grid in space shows at step 0 and from there. */
const STEP_THREE = 5;
const NAMES = ['Fx', 'Fy', 'Fz'] as const;

const WORDS = {
  fr: {
    perspective: (d: string, Po: string, Pd: string) => `Perspective de centre O sur le plan z = ${d} : Pₒ en ${Po} a pour image Pd en ${Pd}, avec les triangles semblables de Thalès`,
    parallel: (Po: string, Pd: string) => `Projection parallèle à k sur le plan z = 0 : Pₒ en ${Po} a pour image Pd en ${Pd}`,
    behind: ' ; Pₒ est derrière O, son image est retournée',
    noImage: (Po: string) => `Pₒ en ${Po} est dans le plan z = 0 du centre : w = 0, il n’a pas d’image`,
    picture: (distances: string, count: string) => ` À droite, l’image de la grille de cubes${distances}, ${count}`,
    distances: (d: string) => ` par (dx ; dy ; dz) = (${d})`,
    count: ['sans point de fuite', 'avec 1 point de fuite', 'avec 2 points de fuite', 'avec 3 points de fuite'],
    grid: ' À gauche, la grille et son image sont dessinées aussi.',
  },
  en: {
    perspective: (d: string, Po: string, Pd: string) => `Perspective from the centre O onto the plane z = ${d}: Pₒ at ${Po} has the image Pd at ${Pd}, with the similar triangles of Thales`,
    parallel: (Po: string, Pd: string) => `Parallel projection along k onto the plane z = 0: Pₒ at ${Po} has the image Pd at ${Pd}`,
    behind: '; Pₒ is behind O, so its image is turned over',
    noImage: (Po: string) => `Pₒ at ${Po} is in the centre’s plane z = 0: w = 0, and it has no image`,
    picture: (distances: string, count: string) => ` On the right, the picture of the grid of cubes${distances}, ${count}`,
    distances: (d: string) => ` through (dx, dy, dz) = (${d})`,
    count: ['with no vanishing point', 'with 1 vanishing point', 'with 2 vanishing points', 'with 3 vanishing points'],
    grid: ' On the left, the grid and its image are drawn too.',
  },
} as const;

export function describeView(m: ProjectionModel, lang: Lang, step: number): string {
  const w = WORDS[lang];
  const v = (x: readonly number[]) => formatVector(x, 2, lang);
  const persp = m.mode === 'perspective';
  const Po = v(m.Po.slice(0, 3));
  let text = m.Pd === null ? w.noImage(Po) : persp ? w.perspective(formatNumber(m.d, 2, lang), Po, v(m.Pd)) : w.parallel(Po, v(m.Pd));
  if (m.Pd && m.behind) text += w.behind;
  text += '.';
  if (m.picture) {
    const shown = m.picture.vanishing;
    const distances = persp ? w.distances(m.distances.map((d) => (Number.isFinite(d) ? formatNumber(d, 2, lang) : '∞')).join(listSeparator(lang))) : '';
    const list = shown.map((f) => `${NAMES[f.axis]} ${v(f.point)}`).join(', ');
    text += w.picture(distances, w.count[shown.length]!) + (list ? `${lang === 'fr' ? ' : ' : ': '}${list}` : '') + '.';
    if (step === 0 || step >= STEP_THREE) text += w.grid;
  }
  return text;
}
