/**
 * Mounts the look-at lesson, with two additions the kit does not offer (both kept here, in the
 * page's glue, so lesson.ts stays pure data and functions):
 * 1. For a 'degenerate' status the kit hands the scene the last valid model. This lesson's
 *    degenerate cases (N ∥ k; C = O′) are drawn as what they are — N without U, the ring of
 *    horizontal directions, no picture — so the scene is given the current model instead.
 * 2. The link to the camera lesson carries the current position (ρ, θ, φ of C − O′): its href
 *    follows the model on every update and language switch.
 */
import { mountLesson } from '../../src/kit/mount';
import type { Lang } from '../../src/kit/i18n';
import lesson, { cameraHref, type LookAtModel } from './lesson';

let latest: LookAtModel | null = null;

function syncCameraLinks(model: LookAtModel, lang: Lang): void {
  const href = cameraHref(model, lang);
  for (const a of document.querySelectorAll<HTMLAnchorElement>('a[href^="../camera/"]')) {
    if (a.getAttribute('href') !== href) a.setAttribute('href', href);
  }
}

/** The step the kit starts on: `?step=k` when valid, else the last (as src/kit/mount.ts reads it). */
function initialStep(): number {
  const text = new URLSearchParams(location.search).get('step');
  const k = text === null || text.trim() === '' ? NaN : Number(text);
  return Number.isInteger(k) && k >= 0 && k < lesson.steps.length ? k : lesson.steps.length - 1;
}

mountLesson({
  ...lesson,
  compute: (p) => (latest = lesson.compute(p)),
  live: (model, p, lang) => {
    syncCameraLinks(model, lang);
    return lesson.live!(model, p, lang);
  },
  scene: async () => {
    const module = await lesson.scene();
    return {
      createScene(ctx) {
        const handle = module.createScene(ctx);
        // The kit skips the scene while it has no valid model (a degenerate URL): draw it now.
        if (latest?.degenerate) handle.update(latest, initialStep(), { animate: false });
        return { ...handle, update: (model, step, options) => handle.update(latest ?? model, step, options) };
      },
    };
  },
});
