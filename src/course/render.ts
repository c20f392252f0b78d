/**
 * The course page's content for one language, as an HTML string, rendered at build time like the
 * home page (both languages are in the served page; the <head> script shows one). Lessons are
 * taken from the catalogue by slug and by part: a lesson the build has is a link, one that the
 * catalogue lists but the build lacks is named with "in preparation", a slug the catalogue does
 * not have is left out. Pure: no DOM.
 */
import { catalogue, type CatalogueEntry } from '../kit/catalogue';
import { type Lang } from '../kit/i18n';
import { ui } from '../kit/ui';
import { addresses, annexSource, articles, books, conclusion, words, type ConclusionPart, type Reference } from './content';

function escapeHtml(s: string): string {
  return s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');
}

/** A lesson's title (catalogue titles may hold <sub>), its number in the slides' order, and a link when built. */
function lessonLink(entry: CatalogueEntry, lang: Lang, built: readonly string[]): string {
  const number = catalogue.indexOf(entry) + 1;
  const available = built.includes(entry.slug);
  const soon = available ? '' : ` <span class="course-lesson__soon">(${words[lang].soon})</span>`;
  const label = `<span class="course-lesson__number" aria-hidden="true">${number}</span> <span class="course-lesson__title">${entry.title[lang]}${soon}</span>`;
  return available
    ? `<a class="course-lesson" href="../lessons/${entry.slug}/?lang=${lang}" data-slug="${entry.slug}">${label}</a>`
    : `<span class="course-lesson course-lesson--soon" data-slug="${entry.slug}">${label}</span>`;
}

/** The catalogue's entries of these slugs, in the catalogue's order; unknown slugs are left out. */
function entriesOf(slugs: readonly string[]): CatalogueEntry[] {
  return catalogue.filter((e) => slugs.includes(e.slug));
}

function part(p: ConclusionPart, lang: Lang, built: readonly string[]): string {
  const w = words[lang];
  const points = p.points
    .map((point) => {
      const lessons = entriesOf(point.slugs);
      const links = lessons.length
        ? ` <span class="course-point__lessons"><span class="visually-hidden">${w.taughtIn}${lang === 'fr' ? '\u202f: ' : ': '}</span>${lessons.map((e) => lessonLink(e, lang, built)).join(' ')}</span>`
        : '';
      const note = point.note ? ` <span class="course-point__note">${point.note[lang]}</span>` : '';
      return `<li class="course-point"><span class="course-point__text">${point.text[lang]}</span>${note}${links}</li>`;
    })
    .join('');
  const lessons = catalogue.filter((e) => p.parts.includes(e.part));
  const headingId = `course-part-${p.id}-${lang}`;
  return `<section class="course-part" data-part="${p.id}" aria-labelledby="${headingId}"><h3 id="${headingId}" class="course-part__title">${p.title[lang]}</h3>
<ul class="course-points">${points}</ul>
<h4 class="course-part__lessons-heading">${w.lessonsOfPart}</h4>
<ol class="course-lessons">${lessons.map((e) => `<li>${lessonLink(e, lang, built)}</li>`).join('')}</ol></section>`;
}

function reference(r: Reference, lang: Lang, built: readonly string[]): string {
  const w = words[lang];
  const quoted = lang === 'fr' ? `«\u202f${r.title}\u202f»` : `“${r.title}”`;
  const title = r.titleLang === lang ? `<cite>${quoted}</cite>` : `<cite lang="${r.titleLang}">${quoted}</cite>`;
  const lessons = entriesOf(r.slugs);
  const used = lessons.length ? ` <span class="course-ref__lessons">(${w.usedIn} ${lessons.map((e) => lessonLink(e, lang, built)).join(', ')})</span>` : '';
  return `<li class="course-ref"><span class="course-ref__authors">${r.authors}</span>, ${title}, ${r.where}.${used}</li>`;
}

/** The whole visible page in one language: header, the conclusion's parts, bibliography, addresses, footer. */
export function renderCourse(lang: Lang, built: readonly string[]): string {
  const s = ui[lang];
  const w = words[lang];
  const other: Lang = lang === 'fr' ? 'en' : 'fr';
  const links = addresses
    .map((a) => `<li class="course-address"><a href="${escapeHtml(a.href)}">${escapeHtml(a.label)}</a>${a.note ? ` — ${a.note[lang]}` : ''}</li>`)
    .join('');
  return `<div class="lang-block" data-lang-block="${lang}" lang="${lang}">
<header class="site-header"><div class="site-header__inner"><div><p class="site-title"><a href="../?lang=${lang}">${s.siteTitle}</a></p><p class="site-subtitle">${s.siteSubtitle}</p></div>
<button type="button" class="lang-switch" data-switch-to="${other}" lang="${other}">${s.switchTo}</button></div></header>
<main class="course"><nav class="course__back" aria-label="${s.home}"><a href="../?lang=${lang}">← ${w.home}</a></nav>
<h1 class="course__heading">${w.heading}</h1><p class="course__intro">${w.intro}</p>
<section class="course-section" aria-labelledby="course-conclusion-${lang}"><h2 id="course-conclusion-${lang}">${w.conclusionHeading}</h2><p class="course__note">${w.conclusionNote}</p>
<div class="course-parts">${conclusion.map((p) => part(p, lang, built)).join('')}</div></section>
<section class="course-section" aria-labelledby="course-bibliography-${lang}"><h2 id="course-bibliography-${lang}">${w.bibliographyHeading}</h2>
<h3>${w.booksHeading}</h3><ul class="course-refs">${books.map((r) => reference(r, lang, built)).join('')}</ul>
<h3>${w.articlesHeading}</h3><ul class="course-refs">${articles.map((r) => reference(r, lang, built)).join('')}</ul>
<h3>${w.annexHeading}</h3><ul class="course-refs">${reference(annexSource, lang, built)}</ul></section>
<section class="course-section" aria-labelledby="course-addresses-${lang}"><h2 id="course-addresses-${lang}">${w.addressesHeading}</h2><p class="course__note">${w.addressesNote}</p>
<ul class="course-addresses">${links}</ul></section></main>
<footer class="site-footer"><p>${s.footer}</p></footer></div>`;
}
