/**
 * Languages of the interface. The French dictionary defines the keys; the English one is typed
 * against it, so a key missing in either language fails the type check.
 */

export type Lang = 'fr' | 'en';
export const languages: readonly Lang[] = ['fr', 'en'];


// The words themselves are one module per language (ui-fr.ts, ui-en.ts): a lesson page loads the
// one it shows (ui-load.ts); the pages that show both, and the build, import ./ui.ts.
export type { UiKey, UiStrings } from './ui-fr';



export function isLang(x: unknown): x is Lang {
  return x === 'fr' || x === 'en';
}

/** The language to show: ?lang= first, then the last choice, then the browser's, then French (the course's). */
export function chooseLang(query: string | null, stored: string | null, browser: readonly string[]): Lang {
  return langRule(query, stored, browser) as Lang;
}

/**
 * The rule itself, written as self-contained plain JavaScript (no imports, no TypeScript-only
 * syntax inside) so the very same function text can run inline in a page's <head>, before the
 * first paint (`langBootScript`): a page that has both languages in its HTML shows the right one
 * at once, and nothing moves when the rest of the scripts arrive.
 */
function langRule(query: string | null, stored: string | null, browser: readonly string[]): string {
  const ok = function (x: unknown) {
    return x === 'fr' || x === 'en';
  };
  const fromQuery = query === null ? null : new URLSearchParams(query).get('lang');
  if (ok(fromQuery)) return fromQuery as string;
  if (ok(stored)) return stored as string;
  for (let k = 0; k < browser.length; k++) {
    const base = String(browser[k]).toLowerCase().slice(0, 2);
    if (ok(base)) return base;
  }
  return 'fr';
}

/** A page's <title> and <meta name="description"> in one language. */
export interface PageHead {
  readonly title: string;
  readonly description: string;
}

/**
 * An inline <head> script: sets <html lang> and data-lang from the same rule before the body is
 * painted, and, given the page's head in each language, its title and description (the page is
 * served with the French ones). It must come after the <title> and <meta name="description">.
 * (The function's source is compiled JavaScript by the time this runs, at build time.)
 * @param heads the page's title and description per language; none leaves them as served
 */
export function langBootScript(heads?: Readonly<Record<Lang, PageHead>>): string {
  const setHead = heads
    ? `var h=${scriptJson(heads)}[l];document.title=h.title;` +
      `var d=document.querySelector('meta[name="description"]');if(d)d.setAttribute('content',h.description);`
    : '';
  return `(function(){var rule=${langRule.toString()};var stored=null;try{stored=localStorage.getItem('lang')}catch(e){}` +
    `var l=rule(location.search,stored,navigator.languages||[navigator.language||'']);` +
    `document.documentElement.lang=l;document.documentElement.setAttribute('data-lang',l);${setHead}})()`;
}

/** JSON that is safe inside an inline <script>: no `</script>` or `<!--` can appear in it. */
function scriptJson(value: unknown): string {
  return JSON.stringify(value).replace(/</g, '\\u003c');
}

/** A UI string with `{name}` placeholders filled in (values are inserted as text by the caller). */
export function fill(template: string, values: Record<string, string | number>): string {
  return template.replace(/\{(\w+)\}/g, (m, k: string) => (k in values ? String(values[k]) : m));
}
