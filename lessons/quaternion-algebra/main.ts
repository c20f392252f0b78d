/**
 * Mounts the quaternion-algebra lesson with the page's own parts (page.ts: examples, Hamilton's
 * table, the annex's console), which follow every update of the store.
 */
import { mountLesson } from '../../src/kit/mount';
import { startViewportClient } from '../../src/runtime/viewport-client';
import type { PagePart } from '../../src/kit/lesson';
import type { Lang } from '../../src/kit/i18n';
import lesson, { type AlgebraModel } from './lesson';
import { mountExtras } from './page';
import './quaternion-algebra.css';

const extras: PagePart<AlgebraModel> = (ctx) => {
  const parts = mountExtras(ctx);
  let lang: Lang = ctx.lang;
  return {
    update: (model) => parts.update(model, lang),
    setLang: (l) => (lang = l),
  };
};

await mountLesson(lesson, { parts: [extras], scene: startViewportClient });
