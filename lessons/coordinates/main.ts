import { mountLesson } from '../../src/kit/mount';
import { startViewportClient } from '../../src/runtime/viewport-client';
import { parseParams } from '../../src/kit/params';
import type { PagePart } from '../../src/kit/lesson';
import lesson, { type CoordinatesModel } from './lesson';
import { mountEditors } from './editors';
import './coordinates.css';

// The spherical and cylindrical editors, right after the kit's controls: they show the model's
// other forms of p and write p back through the kit, with or without the 3D view.
const editors: PagePart<CoordinatesModel, unknown> = (ctx) => {
  const e = mountEditors(ctx.regions.controls, lesson.compute(parseParams(lesson.params, location.search).values), ctx.lang);
  e.connect((p) => ctx.setParams({ p }));
  return { update: (model) => e.show(model), setLang: (lang) => e.setLang(lang) };
};

await mountLesson(lesson, { parts: [editors], scene: startViewportClient });
