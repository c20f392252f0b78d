/**
 * Mounts the quaternion ⇄ matrix lesson with its page part: the "case taken" card (card.ts),
 * right after the panels, following every update; it marks the largest candidate in the `pivot`
 * panel through the kit. The input mode's controls are shown by the kit (`groups` in lesson.ts).
 */
import { mountLesson } from '../../src/kit/mount';
import { startViewportClient } from '../../src/runtime/viewport-client';
import type { PagePart } from '../../src/kit/lesson';
import lesson, { type QuaternionMatrixModel } from './lesson';
import { createCard } from './card';
import './quaternion-matrix.css';

const caseCard: PagePart<QuaternionMatrixModel> = (ctx) => {
  const card = createCard(ctx.words, (entries) => ctx.markEntries('pivot', entries, 'qm-is-pivot'));
  ctx.place(card.element, 'after-panels');
  let lang = ctx.lang;
  return {
    update: (model) => card.show(model, lang),
    setLang: (l) => (lang = l),
  };
};

await mountLesson(lesson, { parts: [caseCard], scene: startViewportClient });
