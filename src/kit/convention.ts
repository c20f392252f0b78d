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
  course: { fr: 'le cours (diapositives)', en: 'the course (slides)' },
  opengl: { fr: 'OpenGL / three.js', en: 'OpenGL / three.js' },
  webgpu: { fr: 'WebGPU', en: 'WebGPU' },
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
