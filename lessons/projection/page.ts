/**
 * The projection lesson's own page parts (main thread): the CSS of its caption and figure, and
 * the slide's xOz figure of the similar triangles (diagram.ts), live under the 3D view. The
 * figure follows the last valid model (a degenerate one has no image point to draw).
 */
import type { PagePart } from '../../src/kit/lesson';
import type { ParamValues } from '../../src/kit/params';
import { createDiagram } from './diagram';
import { SPACE_SHARE, STACK_BELOW } from './layout';
import lesson, { type ProjectionModel } from './lesson';

// The caption of the picture part sits at its top-right corner, in both layouts.
const CSS = `
.viewport__caption.projection-caption { top: 8px; right: 8px; bottom: auto; border-radius: 4px; }
.projection-diagram { margin: 0; padding: 0.5rem 0.75rem; background: var(--card, #fff); border: 1px solid var(--line, #d0d5dd);
  border-radius: var(--radius, 10px); }
.projection-diagram svg { display: block; max-height: 190px; }
.projection-diagram figcaption { font-size: 0.9rem; margin-top: 0.25rem; }
@media (max-width: 600px) { #viewport { aspect-ratio: 4 / 5; } }
@container (max-width: ${STACK_BELOW - 1}px) { .viewport__caption.projection-caption { top: calc(${SPACE_SHARE * 100}% + 8px); } }
body.present .projection-diagram { padding: 0.3rem; }
body.present .projection-diagram svg { max-height: 150px; }
/* beside the view (a figure of its steps) it may be larger where the screen is tall */
body.present .lesson__side .projection-diagram svg { max-height: min(240px, 24vh); }
`;

type Params = ParamValues<typeof lesson.params>;

/** The steps whose text the figure illustrates: Thalès's similar triangles, and x_d = d·x₀/z. */
export const FIGURE_STEPS = ['thales', 'axis'].map((id) => lesson.steps.findIndex((s) => s.id === id));

export const projectionFigure: PagePart<ProjectionModel, Params> = (ctx) => {
  // a constructed style sheet, not a <style> element: the page's Content-Security-Policy refuses
  // inline <style> (src/kit/build/csp.ts); the CSS is made here from the layout's numbers
  const sheet = new CSSStyleSheet();
  sheet.replaceSync(CSS);
  document.adoptedStyleSheets = [...document.adoptedStyleSheets, sheet];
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
