/**
 * Mounts the quaternion-algebra lesson, then the page's own parts (page.ts: examples, Hamilton's
 * table, the annex's console). They follow the model through the lesson's `live` hook, which
 * the kit calls after every compute and language switch, on the main thread.
 */
import { mountLesson } from '../../src/kit/mount';
import { startViewportClient } from '../../src/runtime/viewport-client';
import type { Lang } from '../../src/kit/i18n';
import lesson, { type AlgebraModel } from './lesson';
import { mountExtras, type Extras } from './page';
import './quaternion-algebra.css';

let extras: Extras | null = null;
const latest: { current: { model: AlgebraModel; lang: Lang } | null } = { current: null };

await mountLesson({
  ...lesson,
  live: (model, p, lang) => {
    latest.current = { model, lang };
    extras?.update(model, lang);
    return lesson.live!(model, p, lang);
  },
}, { scene: startViewportClient });

// The kit has built the page and run its first update: add ours with that model, at once.
extras = mountExtras();
if (latest.current) extras?.update(latest.current.model, latest.current.lang);
