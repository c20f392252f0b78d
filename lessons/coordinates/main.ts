import { mountLesson } from '../../src/kit/mount';
import { startViewportClient } from '../../src/runtime/viewport-client';
import type { PagePart } from '../../src/kit/lesson';
import lesson, { type CoordinatesModel } from './lesson';
import { createEditors } from './editors';
import './coordinates.css';

// The spherical and cylindrical editors, right after the kit's controls: they show the model's
// other forms of p and write p back through the store, with or without the 3D view.
const editors: PagePart<CoordinatesModel> = (ctx) => {
  const e = createEditors(ctx.model, ctx.words, ctx.lang);
  ctx.place(e.element, 'after-controls');
  e.connect((p) => ctx.store.setParams({ p }));
  return { update: (model) => e.show(model), setLang: (lang) => e.setWords(ctx.words, lang) };
};

await mountLesson(lesson, { parts: [editors], scene: startViewportClient });
