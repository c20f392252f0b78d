/**
 * The convention switch (DESIGN.md, "What every page exposes": `conv=course|opengl|webgpu` where a
 * lesson has a camera or a projection): one choice parameter, the same on every such lesson, so the
 * URL, the control's name and its labels agree everywhere. The maths of each convention is
 * src/math/pipeline.ts; a lesson shows the factors that change with its `groups` (CONVENTION_SHOWN).
 */
import { CONVENTIONS, type Convention } from '../math/pipeline';
import { choice } from './params';
import type { Label } from './params';

const LABELS: Readonly<Record<Convention, Label>> = {
  course: { fr: 'le cours (z vers le haut, Mᵤ, M_P pour d)', en: 'the course (z up, Mᵤ, M_P for d)' },
  opengl: { fr: 'OpenGL / three.js (y vers le haut, −z, profondeur [−1, 1])', en: 'OpenGL / three.js (y up, −z, depth [−1, 1])' },
  webgpu: { fr: 'WebGPU (comme OpenGL, profondeur [0, 1])', en: 'WebGPU (as OpenGL, depth [0, 1])' },
};

/** The `conv` parameter: course (the default, the slides'), opengl (three.js, OpenGL), webgpu. */
export function conventionParam() {
  return choice('conv', { fr: 'Convention', en: 'Convention' }, {
    options: CONVENTIONS.map((value) => ({ value, label: LABELS[value] })),
    default: 'course',
  });
}

/** The conventions other than the course's: where a lesson shows the factors that change (its groups' values). */
export const OTHER_CONVENTIONS: readonly Convention[] = ['opengl', 'webgpu'];
