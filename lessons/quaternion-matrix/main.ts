/**
 * Mounts the quaternion ⇄ matrix lesson with its page part: the "case taken" card (card.ts),
 * right after the panels, following every update; it marks the largest candidate in the `pivot`
 * panel through the kit. Presenting, each of the card's boxes is a figure of its step (the largest
 * candidate, the case's formulas, the study), the round trip goes with q back. The input mode's
 * controls are shown by the kit (`groups` in lesson.ts).
 */
import { mountLesson } from '../../src/kit/mount';
import { startViewportClient } from '../../src/runtime/viewport-client';
import type { PagePart } from '../../src/kit/lesson';
import lesson, { type QuaternionMatrixModel } from './lesson';
import { createCard } from './card';
import './quaternion-matrix.css';

const caseCard: PagePart<QuaternionMatrixModel> = (ctx) => {
  const card = createCard(ctx.words, (entries) => ctx.markEntries('pivot', entries, 'qm-is-pivot'));
  const stepOf = (id: string) => lesson.steps.findIndex((s) => s.id === id);
  ctx.place(card.trip, { afterPanel: 'qBack' });
  ctx.place(card.element, 'after-panels', { steps: [stepOf('pivot')] });
  ctx.place(card.cases, 'after-panels', { steps: [stepOf('back')] });
  ctx.place(card.study, 'after-panels', { steps: [stepOf('study')] });
  let lang = ctx.lang;
  return {
    update: (model) => card.show(model, lang),
    setLang: (l) => (lang = l),
  };
};

await mountLesson(lesson, { parts: [caseCard], scene: startViewportClient });
