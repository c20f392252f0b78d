/**
 * The pipeline lesson's 3D view in words (lesson.ts `describeView`, src/kit/view-words.ts): where
 * the point is in the world and in the picture, and whether it is inside the view volume. Both
 * languages side by side, from the same values.
 */
import type { Lang } from '../../src/kit/i18n';
import { formatNumber, formatVector } from '../../src/kit/format';
import type { ClipSide, PipelineModel } from './model';

const WORDS = {
  fr: {
    world: (p: string, c: string) => `Le point P de la maison est en ${p} dans le monde ; la caméra, en ${c}, le regarde par sa pyramide de vision.`,
    pixel: (x: string, y: string, w: number, h: number) => `Dans l’image de ${w} × ${h} pixels, P tombe sur le pixel (${x} ; ${y}), compté depuis le coin en haut à gauche.`,
    outside: {
      behind: 'P est derrière la caméra : il n’a pas de pixel.',
      left: 'P est hors du volume de vision, à gauche : son pixel est hors de l’image.',
      right: 'P est hors du volume de vision, à droite : son pixel est hors de l’image.',
      below: 'P est hors du volume de vision, en dessous : son pixel est hors de l’image.',
      above: 'P est hors du volume de vision, au-dessus : son pixel est hors de l’image.',
      near: 'P est plus près que le plan proche : il est coupé.',
      far: 'P est au-delà du plan lointain : il est coupé.',
    } satisfies Record<Exclude<ClipSide, 'inside'>, string>,
  },
  en: {
    world: (p: string, c: string) => `The house's point P is at ${p} in the world; the camera, at ${c}, looks at it through its viewing pyramid.`,
    pixel: (x: string, y: string, w: number, h: number) => `In the ${w} × ${h} pixel picture, P falls on pixel (${x}, ${y}), counted from the top-left corner.`,
    outside: {
      behind: 'P is behind the camera: it has no pixel.',
      left: 'P is outside the view volume, on the left: its pixel is off the picture.',
      right: 'P is outside the view volume, on the right: its pixel is off the picture.',
      below: 'P is outside the view volume, below: its pixel is off the picture.',
      above: 'P is outside the view volume, above: its pixel is off the picture.',
      near: 'P is nearer than the near plane: it is clipped.',
      far: 'P is beyond the far plane: it is clipped.',
    } satisfies Record<Exclude<ClipSide, 'inside'>, string>,
  },
} as const;

export function describeView(m: PipelineModel, lang: Lang): string {
  const w = WORDS[lang];
  const v = (x: readonly number[]) => formatVector(x, 2, lang);
  const first = w.world(v(m.pointWorld), v(m.cameraPosition));
  const s = m.stages;
  if (!s) return first;
  if (s.clip === 'behind' || !s.P_px) return `${first} ${w.outside.behind}`;
  const pixel = w.pixel(formatNumber(s.P_px[0], 2, lang), formatNumber(s.P_px[1], 2, lang), m.width, m.height);
  return s.clip === 'inside' ? `${first} ${pixel}` : `${first} ${pixel} ${w.outside[s.clip]}`;
}
