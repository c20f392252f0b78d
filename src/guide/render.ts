/**
 * The instructors' guide (guide/index.html) for one language, as an HTML string, rendered at build
 * time like the home and course pages (both languages are in the served page; the <head> script
 * shows one). Its text is src/guide/text.<lang>.md, cut into slots and typeset by the lessons'
 * Markdown pipeline (src/kit/build/markdown.ts: French typography included); the embedding tool
 * lists the lessons the build has, from the catalogue. Runs in Node.
 */
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { catalogue } from '../kit/catalogue.ts';
import { parseLessonText, type Slots } from '../kit/build/markdown.ts';
import { plainText } from '../kit/build/lesson-pages.ts';
import { languages, type Lang } from '../kit/i18n.ts';
import { ui } from '../kit/ui.ts';
import { SECTIONS, words } from './content.ts';
import { embedPath, embedSnippet } from './snippet.ts';
import { frenchTypography } from '../kit/typography.ts';
import type { KeyData } from './answer-key.ts';

/** The guide's text in `lang`, its slots as HTML. */
export function guideText(lang: Lang, dir = import.meta.dirname): Slots {
  const file = resolve(dir, `text.${lang}.md`);
  return parseLessonText(readFileSync(file, 'utf8'), `src/guide/text.${lang}.md`, lang);
}

function escapeHtml(s: string): string {
  return s.replace(/&/g, '&amp;').replace(/</g, '&lt;').replace(/>/g, '&gt;').replace(/"/g, '&quot;');
}

/** A section's heading: the first <h2> of its slot, given its id. */
function withHeadingId(html: string, id: string, where: string): string {
  if (!html.startsWith('<h2>')) throw new Error(`${where}: a section's text must open on its "## heading"`);
  return html.replace('<h2>', `<h2 id="${id}">`);
}

/** The plain text of a section's heading, for the table of contents. */
function headingText(html: string): string {
  return plainText(/<h2[^>]*>(.*?)<\/h2>/s.exec(html)?.[1] ?? '');
}

/**
 * The embedding tool: a lesson and its language, the iframe's code (the site's address is written
 * in by the page's script; without it, the code holds the address relative to this page), a copy
 * button, its status, and a link to the lesson as the frame will show it.
 */
function embedTool(lang: Lang, built: readonly string[]): string {
  const w = words[lang];
  const lessons = catalogue.filter((e) => built.includes(e.slug));
  if (!lessons.length) return '';
  const first = lessons[0]!;
  const options = lessons
    .map((e, k) => {
      const titles = languages.map((l) => ` data-title-${l}="${escapeHtml(plainText(e.title[l]))}"`).join('');
      return `<option value="${e.slug}"${titles}${k === 0 ? ' selected' : ''}>${escapeHtml(plainText(e.title[lang]))}</option>`;
    })
    .join('');
  const langs = languages.map((l) => `<option value="${l}" lang="${l}"${l === lang ? ' selected' : ''}>${l === 'fr' ? 'Français' : 'English'}</option>`).join('');
  const id = (name: string) => `embed-${name}-${lang}`;
  const code = embedSnippet(embedPath(first.slug, lang), plainText(first.title[lang]));
  return `<div class="embed-tool" data-embed-tool data-copied="${escapeHtml(w.copied)}" data-copy-failed="${escapeHtml(w.copyFailed)}">
<h3 class="embed-tool__heading">${w.toolHeading}</h3>
<div class="embed-tool__choices"><p class="embed-tool__choice"><label for="${id('lesson')}">${w.lessonLabel}</label> <select id="${id('lesson')}" data-embed-lesson>${options}</select></p>
<p class="embed-tool__choice"><label for="${id('lang')}">${w.langLabel}</label> <select id="${id('lang')}" data-embed-lang>${langs}</select></p></div>
<label class="embed-tool__code-label" for="${id('code')}">${w.codeLabel}</label>
<textarea class="embed-tool__code" id="${id('code')}" data-embed-code readonly rows="4" spellcheck="false">${escapeHtml(code)}</textarea>
<p class="embed-tool__actions"><button type="button" class="button embed-tool__copy" data-embed-copy>${w.copy}</button> <a class="embed-tool__open" data-embed-open href="${escapeHtml(embedPath(first.slug, lang))}">${w.preview}</a></p>
<p class="embed-tool__status" role="status" data-embed-status></p></div>`;
}

/**
 * Each exercise's short name in a lesson's text: the bold words its question opens on
 * (`**Exercise 3 (by hand).**` gives "Exercise 3 (by hand)"), by exercise id.
 */
export function exerciseNames(markdown: string, lang: Lang): Record<string, string> {
  const names: Record<string, string> = {};
  for (const m of markdown.matchAll(/<!-- slot: exercise-([\w-]+) -->\s*\*\*(.+?)\*\*/g)) {
    const name = m[2]!.replace(/[.:]\s*$/, '').trim();
    names[m[1]!] = lang === 'fr' ? frenchTypography(name) : name;
  }
  return names;
}

/**
 * The answer key's tool: a seed (the rule of `seed=`), a button, and where the key goes. The
 * lessons built (in the catalogue's order, with their titles and their exercises' short names)
 * and the words are data for the page's script, which loads the lessons' entries modules only
 * when the tool is used (answer-key.ts).
 */
function keyTool(lang: Lang, built: readonly string[], lessonsDir: string): string {
  const w = words[lang];
  const lessons = catalogue
    .filter((e) => built.includes(e.slug))
    .map((e) => {
      let md = '';
      try {
        md = readFileSync(resolve(lessonsDir, e.slug, `text.${lang}.md`), 'utf8');
      } catch {
        // a lesson without text in this language has no names: its exercises are named by what they ask
      }
      return { slug: e.slug, title: plainText(e.title[lang]), names: exerciseNames(md, lang) };
    });
  const data: KeyData = { lang, lessons, words: { invalid: w.keyInvalid, loading: w.keyLoading, done: w.keyDone, answer: w.keyAnswer, link: w.keyLink } };
  const id = `key-seed-${lang}`;
  return `<form class="key-tool" data-key-tool data-key="${escapeHtml(JSON.stringify(data))}" novalidate>
<h3 class="key-tool__heading">${w.keyHeading}</h3>
<p class="key-tool__choice"><label for="${id}">${w.keySeedLabel}</label> <input id="${id}" name="seed" class="key-tool__seed" type="text" required maxlength="32" autocomplete="off" autocapitalize="off" spellcheck="false" aria-describedby="${id}-status"> <button type="submit" class="button key-tool__show">${w.keyShow}</button></p>
<p class="key-tool__status" id="${id}-status" role="status" data-key-status></p>
<div class="key-tool__key" data-key-results></div></form>`;
}

/**
 * The whole visible page in one language: header, the introduction and a table of contents, the
 * sections (the embedding tool after its section's text), footer.
 * @param text the guide's slots in `lang` (guideText)
 */
export function renderGuide(lang: Lang, built: readonly string[], text: Slots = guideText(lang), lessonsDir = resolve(import.meta.dirname, '../../lessons')): string {
  const s = ui[lang];
  const w = words[lang];
  const other: Lang = lang === 'fr' ? 'en' : 'fr';
  const sectionId = (slot: string) => `guide-${slot}-${lang}`;
  const sections = SECTIONS.map((slot) => {
    const html = text[slot];
    if (html === undefined) throw new Error(`src/guide/text.${lang}.md: no slot "${slot}"`);
    const headingId = `${sectionId(slot)}-heading`;
    const tool = slot === 'embed' ? embedTool(lang, built) : slot === 'seeds' ? keyTool(lang, built, lessonsDir) : '';
    return `<section class="guide-section" id="${sectionId(slot)}" data-section="${slot}" aria-labelledby="${headingId}">${withHeadingId(html, headingId, `src/guide/text.${lang}.md#${slot}`)}${tool}</section>`;
  }).join('\n');
  const contents = SECTIONS.map((slot) => `<li><a href="#${sectionId(slot)}">${escapeHtml(headingText(text[slot]!))}</a></li>`).join('');
  return `<div class="lang-block" data-lang-block="${lang}" lang="${lang}">
<header class="site-header"><div class="site-header__inner"><div><p class="site-title"><a href="../?lang=${lang}">${s.siteTitle}</a></p><p class="site-subtitle">${s.siteSubtitle}</p></div>
<button type="button" class="lang-switch" data-switch-to="${other}" lang="${other}">${s.switchTo}</button></div></header>
<main class="guide"><nav class="guide__back" aria-label="${s.home}"><a href="../?lang=${lang}">← ${w.home}</a></nav>
<h1 class="guide__heading">${w.heading}</h1><div class="guide__intro">${text.intro ?? ''}</div>
<nav class="guide__contents" aria-labelledby="guide-contents-${lang}"><h2 id="guide-contents-${lang}" class="guide__contents-heading">${w.contents}</h2><ol>${contents}</ol></nav>
${sections}</main>
<footer class="site-footer"><p>${s.footer}</p></footer></div>`;
}
