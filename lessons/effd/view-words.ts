/**
 * The EFFD lesson's words made in TypeScript: the counted phrases of its text's live values
 * (`movedText`, `twinsText`) and its 3D view in words (lesson.ts `describeView`,
 * src/kit/view-words.ts), which reuses them: the object in the cylindrical lattice, how many
 * points are moved, the selected one and its twins, the box lattice beside it and the probe's two
 * images (the status says when the probe is outside). Kept short: every byte here is on the page's
 * JavaScript budget.
 */
import type { Lang } from '../../src/kit/i18n';
import { formatVector } from '../../src/kit/format';
import { plural } from '../../src/kit/plural';
import type { EffdModel } from './model';

export const nodeName = (n: readonly number[]) => `P${n[0]},${n[1]},${n[2]}`;

/** The counted phrases the text shows live, in each language. */
const COUNTED = {
  moved: {
    fr: { zero: 'aucun point de contrôle n’est déplacé', one: '{n} point de contrôle est déplacé', other: '{n} points de contrôle sont déplacés' },
    en: { zero: 'no control point is moved', one: '{n} control point is moved', other: '{n} control points are moved' },
  },
  // the selected node and its twins (itself included): alone, or one of n merged nodes
  twins: {
    fr: { one: 'n’est fondu avec aucun autre nœud', other: 'est l’un des {n} nœuds fondus en un seul point\u202f: {list}' },
    en: { one: 'is merged with no other node', other: 'is one of {n} nodes merged into one point: {list}' },
  },
} as const;

/** « 16 points de contrôle sont déplacés », "16 control points are moved". */
export const movedText = (m: EffdModel, lang: Lang) => plural(lang, m.moves.length, COUNTED.moved[lang]);
/** What the selected node is merged with: "is one of 2 nodes merged into one point: P0,2,2, P8,2,2". */
export const twinsText = (m: EffdModel, lang: Lang) => plural(lang, m.twins.length, COUNTED.twins[lang]).replace('{list}', m.twins.map(nodeName).join(', '));

const WORDS = {
  fr: {
    object: { vase: 'Le vase', cylinder: 'Le cylindre' },
    lattice: (object: string, moved: string, name: string, move: string, twins: string) =>
      `${object} dans la grille cylindrique de l’EFFD, où ${moved} ; le point choisi ${name}, ${move}, ${twins}.`,
    rest: 'à sa place',
    by: (d: string) => `déplacé de ${d}`,
    box: (X: string, Xdef: string, Xbox: string) => ` Dans l’autre moitié, les mêmes déplacements sur une grille 4 × 4 × 4 ; le point sondé X en ${X} va en ${Xdef} par l’EFFD et en ${Xbox} par la grille.`,
    slide: ' La somme est Σ B P telle quelle.',
    undeformed: ' L’objet au repos est en fil de fer.',
  },
  en: {
    object: { vase: 'The vase', cylinder: 'The cylinder' },
    lattice: (object: string, moved: string, name: string, move: string, twins: string) =>
      `${object} in the EFFD’s cylindrical lattice, where ${moved}; the selected point ${name}, ${move}, ${twins}.`,
    rest: 'at rest',
    by: (d: string) => `moved by ${d}`,
    box: (X: string, Xdef: string, Xbox: string) => ` In the other half, the same moves on a 4 × 4 × 4 box lattice; the probe X at ${X} goes to ${Xdef} by EFFD and to ${Xbox} by the box.`,
    slide: ' The sum is Σ B P as written.',
    undeformed: ' The object at rest is a wireframe.',
  },
} as const;

export function describeView(m: EffdModel, lang: Lang): string {
  const w = WORDS[lang];
  const v = (x: readonly number[]) => formatVector(x, 2, lang);
  const d = m.dPsel;
  const move = d.some((x) => x !== 0) ? w.by(v(d)) : w.rest;
  let text = w.lattice(w.object[m.object], movedText(m, lang), nodeName(m.select), move, twinsText(m, lang)) + w.box(v(m.probe), v(m.Xdef), v(m.Xbox));
  if (m.sum === 'slide') text += w.slide;
  return m.undeformed ? text + w.undeformed : text;
}
