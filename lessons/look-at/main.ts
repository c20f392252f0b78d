/**
 * Mounts the look-at lesson, with one page part of its own: the link to the camera lesson
 * carries the current position (ρ, θ, φ of C − O′), so its href follows the model on every
 * update and language switch.
 */
import { mountLesson } from '../../src/kit/mount';
import { startViewportClient } from '../../src/runtime/viewport-client';
import type { PagePart } from '../../src/kit/lesson';
import lesson, { cameraHref, type LookAtModel } from './lesson';

const cameraLinks: PagePart<LookAtModel, unknown> = (ctx) => {
  let lang = ctx.lang;
  let latest: LookAtModel | null = null;
  const sync = () => {
    if (!latest) return;
    const href = cameraHref(latest, lang);
    for (const a of document.querySelectorAll<HTMLAnchorElement>('a[href^="../camera/"]')) {
      if (a.getAttribute('href') !== href) a.setAttribute('href', href);
    }
  };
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
