/**
 * The look-at lesson's 3D view in words (lesson.ts `describeView`, src/kit/view-words.ts): the eye
 * and the aimed point, the vectors the view draws at this step (N; U from the second step; the
 * slide's V from the third; the fixed V′ from the fifth) and the pictures in the insets. The view
 * draws the degenerate cases as they are (degenerateScene 'current'): so do these words.
 */
import type { Lang } from '../../src/kit/i18n';
import { formatVector } from '../../src/kit/format';
import type { LookAtModel } from './model';

/** The first step that shows each thing (steps: N, U, V, Cslide, fix, C), as the scene draws them. */
const STEP = { U: 1, V: 2, fix: 4 } as const;

const WORDS = {
  fr: {
    samePoint: (at: string) => `L’œil C et le point visé O′ sont tous deux en ${at} : il n’y a pas de direction de visée N, ni d’image.`,
    vertical: (eye: string, target: string, way: 'down' | 'up', N: string) =>
      `L’œil C en ${eye} regarde O′ en ${target} à la verticale, vers le ${way === 'down' ? 'bas' : 'haut'} : N = ${N} est parallèle à k et U = N∧k/‖N∧k‖ n’existe pas.`,
    ring: ' Un anneau en C montre toutes les directions horizontales qu’il pourrait prendre.',
    looks: (eye: string, target: string, N: string) => `L’œil C en ${eye} regarde O′ en ${target} selon N = ${N}`,
    U: (U: string) => ` ; U = ${U}`,
    V: (V: string) => `, le V de la diapositive = ${V} pointe vers le bas`,
    fix: (V: string) => ` et le V′ corrigé = ${V} vers le haut`,
    slide: ' En médaillon, l’image que donne le repère de la diapositive, à l’envers',
    fixed: ', et celle du repère corrigé, à l’endroit',
  },
  en: {
    samePoint: (at: string) => `The eye C and the aimed point O′ are both at ${at}: there is no viewing direction N, and no picture.`,
    vertical: (eye: string, target: string, way: 'down' | 'up', N: string) =>
      `The eye C at ${eye} looks straight ${way} at O′ at ${target}: N = ${N} is parallel to k, and U = N∧k/‖N∧k‖ does not exist.`,
    ring: ' A ring at C shows every horizontal direction it could take.',
    looks: (eye: string, target: string, N: string) => `The eye C at ${eye} looks at O′ at ${target} along N = ${N}`,
    U: (U: string) => `; U = ${U}`,
    V: (V: string) => `, the slide’s V = ${V} points down`,
    fix: (V: string) => ` and the fixed V′ = ${V} up`,
    slide: ' Inset, the picture the slide’s frame gives, upside down',
    fixed: ', and the fixed frame’s, upright',
  },
} as const;

export function describeView(m: LookAtModel, lang: Lang, step: number): string {
  const w = WORDS[lang];
  const v = (x: readonly number[] | null) => formatVector(x, 2, lang);
  if (m.degenerate === 'same-point') return w.samePoint(v(m.eye));
  if (m.degenerate) return w.vertical(v(m.eye), v(m.target), m.degenerate, v(m.N)) + (step >= STEP.U ? w.ring : '');
  let text = w.looks(v(m.eye), v(m.target), v(m.N));
  if (step >= STEP.U) text += w.U(v(m.U));
  if (step >= STEP.V) text += w.V(v(m.V));
  if (step >= STEP.fix) text += w.fix(v(m.Vfix));
  text += '.';
  if (step >= STEP.V) text += w.slide + (step >= STEP.fix ? w.fixed : '') + '.';
  return text;
}
