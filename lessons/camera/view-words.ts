/**
 * The camera lesson's 3D view in words (lesson.ts `describeView`, src/kit/view-words.ts): where the
 * camera is, where its frame points, and which frame the view draws at this step. Both languages
 * side by side, from the same values.
 */
import type { Lang } from '../../src/kit/i18n';
import { formatVector } from '../../src/kit/format';
import type { Vec3 } from '../../src/math/types';
import { rowsOf, type CameraModel } from './model';

/** The frame the gizmo shows at each step (steps: wcs, T, Rz, Ru, Mu, C): its name at steps 1 to 3. */
const AFTER = ['', 'T', 'Rz·T', 'Ru·Rz·T'];

const WORDS = {
  fr: {
    pole: { north: ', à la verticale vers le bas', south: ', à la verticale vers le haut' },
    camera: (at: string, pole: string, N: string, U: string, V: string) =>
      `La caméra en ${at} regarde O${pole} selon N = ${N} ; U = ${U} pointe vers la droite de son image (en médaillon) et V = ${V} vers le haut.`,
    world: 'Le repère dessiné est celui du monde, i, j, k en O.',
    after: (name: string, axes: string) => `Le repère dessiné à la caméra est celui d’après ${name}, d’axes ${axes}.`,
    own: 'Le repère dessiné à la caméra est U, V, N.',
  },
  en: {
    pole: { north: ', straight down', south: ', straight up' },
    camera: (at: string, pole: string, N: string, U: string, V: string) =>
      `The camera at ${at} looks at O${pole} along N = ${N}; U = ${U} points to the right of its picture (the inset) and V = ${V} up.`,
    world: 'The frame drawn is the world’s, i, j, k at O.',
    after: (name: string, axes: string) => `The frame drawn at the camera is the one after ${name}, with axes ${axes}.`,
    own: 'The frame drawn at the camera is U, V, N.',
  },
} as const;

export function describeView(m: CameraModel, lang: Lang, step: number): string {
  const w = WORDS[lang];
  const v = (x: readonly number[]) => formatVector(x, 2, lang);
  const [U, V, N] = rowsOf(m.C) as [Vec3, Vec3, Vec3];
  const frame = m.stepFrames[step];
  const drawn = step === 0 ? w.world : step < AFTER.length && frame ? w.after(AFTER[step]!, [frame.U, frame.V, frame.N].map(v).join(', ')) : w.own;
  return `${w.camera(v(m.position), m.pole ? w.pole[m.pole] : '', v(N), v(U), v(V))} ${drawn}`;
}
