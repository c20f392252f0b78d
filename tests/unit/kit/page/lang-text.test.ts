// The kit's words on a lesson page (src/kit/page/lang-text.ts): every string the table, the dialog
// and the readings use exists in French and in English, the table writes each into its element,
// and a lesson's text is loaded once per language and refused when it lacks slots.
import { describe, expect, it } from 'vitest';
import { KIT_SHORTCUTS, lessonTexts, UI_TEXT, VIEW_TEXT, writeUiText, type TextTarget, type TextTargets } from '../../../../src/kit/page/lang-text';
import { languages } from '../../../../src/kit/i18n';
import { ui } from '../../../../src/kit/ui';

const keys = [...UI_TEXT.map((e) => e.key), ...KIT_SHORTCUTS, ...Object.values(VIEW_TEXT).flatMap((v) => [v.name, v.help])];

/** An element that records its text and attributes. */
function target(): TextTarget & { attrs: Record<string, string> } {
  return { textContent: null, attrs: {}, setAttribute(name, value) { this.attrs[name] = value; } };
}

describe('lang-text', () => {
  it('every string the page shows has a French and an English wording', () => {
    for (const key of keys) for (const lang of languages) expect(ui[lang][key]?.trim(), `${lang}.${key}`).toBeTruthy();
  });

  it('no element gets two strings in one place', () => {
    const places = UI_TEXT.map((e) => `${e.target} ${e.place}`);
    expect(new Set(places).size).toBe(places.length);
  });

  it('the table writes each string into its element, in each language', () => {
    for (const lang of languages) {
      const names = [...new Set(UI_TEXT.map((e) => e.target))];
      const targets = Object.fromEntries(names.map((n) => [n, target()])) as Record<keyof TextTargets, ReturnType<typeof target>>;
      writeUiText(targets, ui[lang]);
      for (const { target: name, key, place } of UI_TEXT) {
        const el = targets[name];
        expect(place === 'text' ? el.textContent : el.attrs[place], `${lang} ${name} ${place}`).toBe(ui[lang][key]);
      }
      expect(targets.langButton.textContent).toBe(lang === 'fr' ? 'English' : 'Français');
    }
  });

  it('loads a language once and refuses a text that lacks slots, naming them', async () => {
    let loads = 0;
    const texts = lessonTexts(
      'demo',
      {
        fr: async () => (loads++, { default: { slots: { intro: '<p>Bonjour</p>' } } }),
        en: async () => ({ default: { slots: {} } }),
      },
      (lang, t) => ('intro' in t.slots ? [] : [`text.${lang}.md lacks slot "intro"`]),
    );
    const fr = await texts.load('fr');
    expect(await texts.load('fr')).toBe(fr);
    expect(texts.get('fr')).toBe(fr);
    expect(loads).toBe(1);
    await expect(texts.load('en')).rejects.toThrow('lesson demo: text.en.md lacks slot "intro"');
  });
});
