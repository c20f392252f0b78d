/**
 * Mounts the look-at lesson, with one page part of its own: the links to the camera lesson carry
 * the current position (ρ, θ, φ of C − O′), so the kit points them at `cameraHref` on every
 * update and language switch.
 */
import { mountLesson } from '../../src/kit/mount';
import { startViewportClient } from '../../src/runtime/viewport-client';
import type { PagePart } from '../../src/kit/lesson';
import lesson, { cameraHref, type LookAtModel } from './lesson';

const cameraLinks: PagePart<LookAtModel> = (ctx) => {
  let lang = ctx.lang;
  let latest = ctx.model;
  const sync = () => ctx.setLinks('../camera/', cameraHref(latest, lang));
  sync();
  return {
    update(model) {
      latest = model;
      sync();
    },
    setLang(l) {
      lang = l;
      sync();
    },
  };
};

await mountLesson(lesson, { parts: [cameraLinks], scene: startViewportClient });
