/**
 * The code an instructor pastes into a course's page (an LMS) to frame a lesson: an iframe of the
 * lesson's address with `embed=1` (the lesson alone, without the site's header). Shared by the
 * guide's build-time HTML (render.ts) and its script (main.ts), which writes the site's real
 * address into it. Pure; no DOM.
 */
import type { Lang } from '../kit/i18n';

/** The lesson's address relative to the guide's page (guide/), with `embed=1` and the language. */
export function embedPath(slug: string, lang: Lang): string {
  return `../lessons/${slug}/?embed=1&lang=${lang}`;
}

function attr(s: string): string {
  return s.replace(/&/g, '&amp;').replace(/"/g, '&quot;').replace(/</g, '&lt;');
}

/**
 * The iframe's code: full width, 720 px high (the lesson scrolls inside), no border, full screen
 * allowed (the lesson's F key: `allow="fullscreen"`; with `allowfullscreen` too, Chromium warns
 * that the first wins), loaded when scrolled near.
 * @param src the lesson's address (absolute, in the course's page)
 * @param title the frame's accessible name: the lesson's title, in the lesson's language
 */
export function embedSnippet(src: string, title: string): string {
  return `<iframe src="${attr(src)}" title="${attr(title)}" width="100%" height="720" style="border: 0;" allow="fullscreen" loading="lazy"></iframe>`;
}
