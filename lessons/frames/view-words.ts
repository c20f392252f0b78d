/**
 * The frames lesson's 3D view in words (lesson.ts `describeView`, src/kit/view-words.ts): the point
 * P in the world, then as the steps add them the object frame with its teapot, P read along U, V, N
 * (and the ghost P′ where the frame is not orthonormal), and the camera's reading.
 */
import type { Lang } from '../../src/kit/i18n';
import { formatVector } from '../../src/kit/format';
import type { FramesModel, Shape } from './model';

/** First step at which each group appears (steps: wcs, ocs, matrix, coordinates, ccs, …), as the scene draws them. */
const FROM_STEP = { object: 1, objectPath: 3, camera: 4 } as const;
/** Below this distance P′ and P are one point (the scene's own threshold). */
const GHOST_MIN = 1e-6;

const WORDS = {
  fr: {
    point: (P: string) => `Le point P en ${P}, atteint depuis O le long de i, j, k.`,
    frame: (O: string, U: string, V: string, N: string, shape: string) => ` Le repère de l’objet en O = ${O} : U = ${U}, V = ${V}, N = ${N}, ${shape}, avec la théière qu’il place.`,
    shape: { orthonormal: 'orthonormé', scaled: 'orthogonal mais pas unitaire (la théière est étirée)', skewed: 'non orthogonal (la théière est cisaillée)', flat: 'plat (U, V et N sont coplanaires)' },
    hand: { direct: ', direct', indirect: ', indirect (la théière est retournée en miroir)' },
    reads: (p: string) => ` Le long de U, V, N depuis O, P se lit ${p}`,
    ghost: (p: string) => ` ; le chemin finit en P′ = ${p}, pas en P`,
    camera: (C: string, p: string) => ` ; la caméra en ${C} le lit ${p} le long de ses axes`,
  },
  en: {
    point: (P: string) => `The point P at ${P}, reached from O along i, j, k.`,
    frame: (O: string, U: string, V: string, N: string, shape: string) => ` The object frame at O = ${O}: U = ${U}, V = ${V}, N = ${N}, ${shape}, with the teapot it places.`,
    shape: { orthonormal: 'orthonormal', scaled: 'orthogonal but not unit (the teapot is stretched)', skewed: 'not orthogonal (the teapot is sheared)', flat: 'flat (U, V and N are coplanar)' },
    hand: { direct: ', direct', indirect: ', indirect (the teapot is mirrored)' },
    reads: (p: string) => ` Along U, V, N from O, P reads ${p}`,
    ghost: (p: string) => `; the path ends at P′ = ${p}, not at P`,
    camera: (C: string, p: string) => `; the camera at ${C} reads it ${p} along its own axes`,
  },
} satisfies Record<Lang, { shape: Record<Shape, string> } & Record<string, unknown>>;

export function describeView(m: FramesModel, lang: Lang, step: number): string {
  const w = WORDS[lang];
  const v = (x: readonly number[]) => formatVector(x, 2, lang);
  let text = w.point(v(m.pWorld));
  if (step >= FROM_STEP.object) {
    const hand = m.shape === 'flat' || !m.ortho.handedness ? '' : w.hand[m.ortho.handedness];
    text += w.frame(v(m.origin), v(m.U), v(m.V), v(m.N), w.shape[m.shape] + hand);
  }
  if (step >= FROM_STEP.objectPath) {
    text += w.reads(v(m.pObject));
    if (m.backError > GHOST_MIN) text += w.ghost(v(m.pBack));
    if (step >= FROM_STEP.camera) text += w.camera(v(m.camera.position), v(m.pCamera));
    text += '.';
  }
  return text;
}
