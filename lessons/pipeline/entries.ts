/**
 * pipeline's entry exercises (typed answers, src/kit/answers/), loaded when they come near the
 * screen (`LessonSpec.entries`): their givens, right answers and likely mistakes. The givens are a
 * point already in the camera's frame, never the page's (its panels follow the house's point), so
 * no panel answers them.
 */
import type { EntryExerciseSpec, Givens } from '../../src/kit/exercises';
import { answerSpec } from '../../src/kit/answers/check';
import { generic } from '../../src/kit/answers/mistakes';
import { perspective } from '../../src/math/projection';
import { perspectiveGL, viewportMatrix } from '../../src/math/pipeline';
import { transformHomogeneous } from '../../src/math/mat4';

const SIZES = [[640, 480], [800, 600], [400, 300], [500, 500]] as const;

/** The course's pixel of a camera-frame point: M_P for d, the division by w, the window h = d·tan(f_y/2), the viewport (y down). */
function coursePixel(g: Givens): number[] {
  const W = g.W!, H = g.H!;
  const fovy = Math.PI / 2;
  const clip = transformHomogeneous(perspective(g.d!)!, [g.x!, g.y!, g.z!, 1]);
  const pd = [clip[0] / clip[3], clip[1] / clip[3], clip[2] / clip[3], 1] as const;
  const px = transformHomogeneous(viewportMatrix(W, H, 'course', g.d!, { fovy, aspect: W / H, near: 0.1, far: 100 }), pd);
  return [px[0], px[1]];
}

/** OpenGL's NDC of a camera-frame point (looking down −z): gluPerspective with f_y = 90°, aspect 1, then the division by w = −z. */
function openGLNdc(g: Givens): number[] {
  const clip = transformHomogeneous(perspectiveGL({ fovy: Math.PI / 2, aspect: 1, near: g.n!, far: g.f! }), [g.x!, g.y!, g.z!, 1]);
  return [clip[0] / clip[3], clip[1] / clip[3], clip[2] / clip[3]];
}

export const entries: readonly EntryExerciseSpec[] = [
  {
    // the whole course chain from the camera's frame: P_d = (d·x/z, d·y/z, d), the window of
    // half-height h = d·tan(45°) = d and half-width (W/H)·h brought to [−1, 1], then the pixel, y down
    id: 'pixel-by-hand',
    kind: 'entry',
    quantity: 'P_px',
    answer: answerSpec('vector', 2, 0.5),
    given: (d) => {
      const [W, H] = d.pick(SIZES);
      return { d: d.pick([1, 2, 3]), x: d.int(-2, 2), y: d.pick([-2, -1, 1, 2]), z: d.pick([2, 4, 5]), W, H };
    },
    givenSymbols: { d: { symbol: 'd', unit: '' }, x: { symbol: 'x_c', unit: '' }, y: { symbol: 'y_c', unit: '' }, z: { symbol: 'z_c', unit: '' }, W: { symbol: 'W', unit: '' }, H: { symbol: 'H', unit: '' } },
    right: coursePixel,
    // y counted up (no flip) is the likely slip; no mistake of the kit's list names it: the marks say which entry is off
    mistakes: [],
  },
  {
    // OpenGL's clip coordinates and the division by w = −z (beyond the slides: gluPerspective)
    id: 'ndc-by-hand',
    kind: 'entry',
    quantity: 'P_ndc',
    answer: answerSpec('vector', 3, 0.005),
    given: (d) => {
      const n = d.pick([1, 2]), f = d.pick([3, 4, 6]);
      return { n, f, x: d.int(-2, 2), y: d.pick([-2, -1, 1, 2]), z: -d.int(n, f) };
    },
    givenSymbols: { n: { symbol: 'n', unit: '' }, f: { symbol: 'f', unit: '' }, x: { symbol: 'x_c', unit: '' }, y: { symbol: 'y_c', unit: '' }, z: { symbol: 'z_c', unit: '' } },
    right: openGLNdc,
    // dividing by z instead of w = −z flips every sign
    mistakes: [generic.negated],
  },
];
