/**
 * The projection lesson's own page part (main thread; its CSS is projection.css): the slide's
 * xOz figure of the similar triangles (diagram.ts), live under the 3D view. The figure follows
 * the last valid model (a degenerate one has no image point to draw).
 */
import type { PagePart } from '../../src/kit/lesson';
import type { ParamValues } from '../../src/kit/params';
import { createDiagram } from './diagram';
import lesson, { type ProjectionModel } from './lesson';

type Params = ParamValues<typeof lesson.params>;

/** The steps whose text the figure illustrates: Thalès's similar triangles, and x_d = d·x₀/z. */
export const FIGURE_STEPS = ['thales', 'axis'].map((id) => lesson.steps.findIndex((s) => s.id === id));

export const projectionFigure: PagePart<ProjectionModel, Params> = (ctx) => {
  const diagram = createDiagram(ctx.words, ctx.lang);
  // a figure of the Thalès and one-axis steps (presenting shows it beside the view then, and not in the drawer)
  ctx.place(diagram.element, 'below-viewport', { steps: FIGURE_STEPS });
  return {
    update(model, params) {
      if (lesson.status?.(model, params)?.kind !== 'degenerate') diagram.update(model);
    },
    setLang: (lang) => diagram.setLang(lang),
  };
};
