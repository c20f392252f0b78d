import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { chooseLang, fill, langBootScript } from '../../../src/kit/i18n';
import { ui } from '../../../src/kit/ui';

/** Run the inline <head> script against a stub page and return the language it set. */
function runBoot(search: string, stored: string | null, languages: string[], storageThrows = false): { lang: string; data: string | null } {
  const html = { lang: '', attrs: {} as Record<string, string>, setAttribute(k: string, v: string) { this.attrs[k] = v; } };
  const storage = { getItem: () => { if (storageThrows) throw new Error('denied'); return stored; } };
  new Function('location', 'localStorage', 'navigator', 'document', langBootScript())({ search }, storage, { languages }, { documentElement: html });
  return { lang: html.lang, data: html.attrs['data-lang'] ?? null };
}

describe('languages', () => {
  it('both dictionaries have the same keys, none empty', () => {
    expect(Object.keys(ui.en).sort()).toEqual(Object.keys(ui.fr).sort());
    for (const lang of ['fr', 'en'] as const) for (const [k, v] of Object.entries(ui[lang])) expect(v.trim(), `${lang}.${k}`).not.toBe('');
  });

  it('chooses ?lang= first, then the stored choice, then the browser, then French', () => {
    expect(chooseLang('?lang=en', 'fr', ['fr-FR'])).toBe('en');
    expect(chooseLang('?lang=de', 'en', ['fr-FR'])).toBe('en');
    expect(chooseLang('', null, ['de-DE', 'en-GB'])).toBe('en');
    expect(chooseLang(null, 'xx', ['de'])).toBe('fr');
  });

  it('the inline <head> script follows exactly the same rule', () => {
    const tag = fc.constantFrom('fr', 'en', 'de', 'FR-ca', 'en-US', '', 'e');
    fc.assert(
      fc.property(fc.option(tag), fc.option(tag), fc.array(tag, { maxLength: 3 }), fc.boolean(), (q, stored, browser, throws) => {
        const search = q === null ? '' : `?lang=${q}`;
        const expected = chooseLang(search, throws ? null : stored, browser);
        const got = runBoot(search, stored, browser, throws);
        expect(got).toEqual({ lang: expected, data: expected });
      }),
    );
  });

  it('fill puts values in {placeholders} and leaves unknown ones', () => {
    expect(fill('Step {n} of {total}', { n: 2, total: 5 })).toBe('Step 2 of 5');
    expect(fill('{a} {b}', { a: 'x' })).toBe('x {b}');
  });
});
