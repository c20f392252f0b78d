// A lesson page's interface words, one language at a time (ui-load.ts), the same as both at once (ui.ts).
import { describe, expect, it } from 'vitest';
import { ui } from '../../../src/kit/ui';

describe('loadUi and uiWords', () => {
  it('refuse a language not loaded yet, then give the same words as ui.ts once loaded', async () => {
    const { loadUi, uiWords } = await import('../../../src/kit/ui-load');
    expect(() => uiWords('en')).toThrow(/not loaded/);
    expect(await loadUi('en')).toEqual(ui.en);
    expect(uiWords('en')).toBe(uiWords('en'));
    expect(() => uiWords('fr')).toThrow(/not loaded/);
    await loadUi('fr');
    expect(uiWords('fr')).toEqual(ui.fr);
    expect(Object.keys(ui.fr).sort()).toEqual(Object.keys(ui.en).sort());
  });
});
