/**
 * Status and notices: the sentences role="status" shows, as data. A notice says why a URL value
 * was not used as given; the lesson's status names a text slot about the model. Pure;
 * src/kit/dom/status.ts draws them (the raw URL text only ever as text, never as HTML).
 */
import { fill, type Lang, type UiStrings } from './i18n';
import type { Notice, ParamSpec } from './params';

/** One notice as the page says it, in the page's language. */
export function noticeText(notice: Notice, specs: readonly ParamSpec[], lang: Lang, strings: UiStrings): string {
  const kit = notice.param === 'present' ? strings.presentParam : notice.param === 'embed' ? strings.embedParam : notice.param;
  const name = specs.find((p) => p.name === notice.param)?.label[lang] ?? kit;
  const template = notice.param === 'lang' ? strings.noticeLang : notice.kind === 'clamped' ? strings.noticeClamped : strings.noticeInvalid;
  return fill(template, { param: name, given: notice.given, used: notice.used ?? '' });
}
