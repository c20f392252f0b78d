/**
 * The home page's content for one language, as an HTML string. Used at build time (the page is
 * served with both languages already in it, so nothing moves when the script runs) — see the
 * `home-page` plugin in vite.config.ts. No DOM; reads the lessons' thumbnails from their folders.
 */
import { catalogue, partHeading, type CatalogueEntry } from '../kit/catalogue.ts';
import { readThumbnail } from '../kit/build/lesson-entries.ts';
import { type Lang } from '../kit/i18n.ts';
import { ui } from '../kit/ui.ts';
import { words as courseWords } from '../course/content.ts';
import { words as guideWords } from '../guide/content.ts';
import { lessonExerciseIds } from '../kit/build/exercise-ids.ts';
import { countWords, progressWords } from '../kit/progress/words.ts';

/**
 * The drawing of a lesson's card, from its folder (lessons/<slug>/thumbnail.svg): static SVG,
 * no WebGL context per card.
 * @throws Error naming the file to add when the lesson has none (never a blank card)
 */
export function thumbnail(slug: string, dir?: string): string {
  return `<svg viewBox="0 0 120 80" width="120" height="80" focusable="false">${readThumbnail(slug, dir)}</svg>`;
}

function lessonCard(entry: CatalogueEntry, index: number, lang: Lang, available: boolean): string {
  const s = ui[lang];
  const body =
    `<span class="lesson-card__picture" aria-hidden="true">${thumbnail(entry.slug)}</span>` +
    `<span class="lesson-card__text"><span class="lesson-card__title"><span class="lesson-card__number">${index + 1}</span> ${entry.title[lang]}</span>` +
    `<span class="lesson-card__summary">${entry.summary[lang]}</span>` +
    `<span class="lesson-card__slides"><span class="visually-hidden">${s.slidesLabel}${lang === 'fr' ? '\u202f: ' : ': '}</span>${entry.slides.join(' · ')}</span>` +
    (available ? '' : `<span class="lesson-card__soon">${s.lessonSoon}</span>`) +
    (available ? progressCount(entry.slug, lang) : '') +
    `</span>`;
  const card = available
    ? `<a class="lesson-card__link" href="lessons/${entry.slug}/?lang=${lang}">${body}</a>`
    : `<div class="lesson-card__link lesson-card__link--soon">${body}</div>`;
  return `<li class="lesson-card" data-slug="${entry.slug}">${card}</li>`;
}

/**
 * A card's "done / total" (src/home/progress.ts fills in the done from what the browser keeps):
 * the lesson's exercise ids, read from its lesson.ts at build time (kit/build/exercise-ids.ts).
 */
function progressCount(slug: string, lang: Lang): string {
  const ids = lessonExerciseIds(slug);
  if (!ids.length) return '';
  return `<span class="lesson-card__progress" data-progress-count data-exercises="${ids.join(' ')}">${countWords(lang, 0, ids.length)}</span>`;
}

/** The progress tools: export, import, forget (hidden until the script wires them: src/home/progress.ts). */
function progressTools(lang: Lang): string {
  const w = progressWords[lang];
  return `<section class="home__progress" data-progress-tools hidden aria-labelledby="progress-heading-${lang}"><h2 id="progress-heading-${lang}">${w.heading}</h2>
<p class="home__progress-intro">${w.intro}</p><p class="home__progress-notice" data-progress-notice hidden></p>
<div class="home__progress-actions"><button type="button" class="home__progress-button" data-progress-export>${w.exportButton}</button>
<label class="home__progress-button home__progress-import"><input type="file" class="visually-hidden" accept=".json,application/json" data-progress-import>${w.importLabel}</label>
<button type="button" class="home__progress-button" data-progress-forget aria-expanded="false" aria-controls="progress-confirm-${lang}">${w.forgetButton}</button></div>
<div class="home__progress-confirm" id="progress-confirm-${lang}" data-progress-confirm hidden><p id="progress-question-${lang}">${w.forgetQuestion}</p>
<div class="home__progress-actions" role="group" aria-labelledby="progress-question-${lang}"><button type="button" class="home__progress-button home__progress-button--danger" data-progress-forget-yes>${w.forgetYes}</button>
<button type="button" class="home__progress-button" data-progress-forget-no>${w.forgetNo}</button></div></div>
<p class="home__progress-message" data-progress-message aria-live="polite"></p></section>`;
}

/** The lessons grouped by part of the lecture, numbered in the slides' order. */
function lessonParts(lang: Lang, built: readonly string[]): string {
  const out: string[] = [];
  let part: CatalogueEntry['part'] | null = null;
  catalogue.forEach((entry, i) => {
    if (entry.part !== part) {
      if (part !== null) out.push('</ol></section>');
      part = entry.part;
      out.push(`<section class="lesson-part"><h3 class="lesson-part__title">${partHeading(entry.part, lang)}</h3><ol class="lesson-list" start="${i + 1}">`);
    }
    out.push(lessonCard(entry, i, lang, built.includes(entry.slug)));
  });
  out.push('</ol></section>');
  return out.join('');
}

/** The whole visible page in one language: header, lessons, footer. */
export function renderHome(lang: Lang, built: readonly string[]): string {
  const s = ui[lang];
  const other: Lang = lang === 'fr' ? 'en' : 'fr';
  return `<div class="lang-block" data-lang-block="${lang}" lang="${lang}">
<header class="site-header"><div class="site-header__inner"><div><h1 class="site-title">${s.siteTitle}</h1><p class="site-subtitle">${s.siteSubtitle}</p></div>
<button type="button" class="lang-switch" data-switch-to="${other}" lang="${other}">${s.switchTo}</button></div></header>
<main class="home"><p class="home__intro">${s.homeIntro}</p>
<p class="home__course"><a href="course/?lang=${lang}">${courseWords[lang].homeLink}</a></p>
<p class="home__guide"><a href="guide/?lang=${lang}">${guideWords[lang].homeLink}</a></p>
<aside class="home__conventions" aria-label="${s.conventionsTitle}"><h2>${s.conventionsTitle}</h2><p>${s.conventionsText}</p></aside>
<h2 class="home__heading">${s.lessonsHeading}</h2><div class="lesson-parts">${lessonParts(lang, built)}</div>
${progressTools(lang)}</main>
<footer class="site-footer"><p>${s.footer}</p></footer></div>`;
}
