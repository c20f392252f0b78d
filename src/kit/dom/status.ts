/**
 * The role="status" region: the URL notices (the raw URL text inserted as text, never as HTML)
 * and the lesson's word on the current model (a slot of its text).
 */
import type { Lang, UiStrings } from '../i18n';
import type { LessonStatus } from '../lesson';
import type { Notice, ParamSpec } from '../params';
import { noticeText } from '../status';
import { h, trustedHtml } from './html';

const shownKey = new WeakMap<HTMLElement, readonly unknown[]>();

/** Redraw `box` with these notices and this model status; hidden when it says nothing. Returns whether it was redrawn. */
export function renderStatus(
  box: HTMLElement,
  notices: readonly Notice[],
  status: LessonStatus | null | undefined,
  specs: readonly ParamSpec[],
  lang: Lang,
  strings: UiStrings,
  text: Readonly<Record<string, string>>,
  /** A sentence of the kit's after the lesson's (the view shows the defaults: no valid picture yet). */
  note: string | null = null,
): boolean {
  // the same words are not written again: role="status" would announce them, and the update pays for it
  const key = [notices, status?.kind, status?.slot, lang, strings, text, note] as const;
  const last = shownKey.get(box);
  if (last && last.every((x, i) => x === key[i])) return false;
  shownKey.set(box, key);
  box.replaceChildren(...notices.map((n) => h('p', { class: 'status__notice' }, noticeText(n, specs, lang, strings))));
  if (status) box.append(trustedHtml('div', { class: `status__model status__model--${status.kind}`, 'data-status': status.kind }, text[status.slot] ?? status.slot));
  if (note) box.append(h('p', { class: 'status__notice', 'data-status-note': '' }, note));
  box.hidden = box.childElementCount === 0;
  return true;
}
