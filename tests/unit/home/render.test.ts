// The home page's HTML (src/home/render.ts): the French page's text, hidden words for screen
// readers included, is printed as French is (narrow no-break spaces before : ; ! ? and inside « »).
import { describe, expect, it } from 'vitest';
import { catalogue } from '../../../src/kit/catalogue';
import { frenchTypographyFaults } from '../../../src/kit/typography';
import { renderHome } from '../../../src/home/render';

const textOf = (html: string) => /<main[^>]*>(.*)<\/main>/s.exec(html)![1]!.replace(/<[^>]*>/g, '');

describe('renderHome', () => {
  it('French: no plain or missing space before : ; ! ? or inside « », in the cards’ hidden labels too', () => {
    const html = renderHome('fr', catalogue.map((e) => e.slug));
    expect(frenchTypographyFaults(textOf(html))).toEqual([]);
    expect(html).toContain('<span class="visually-hidden">Diapositives\u202f: </span>');
  });

  it('English: the hidden label has no space before its colon', () => {
    const html = renderHome('en', []);
    expect(html).toContain('<span class="visually-hidden">Slides: </span>');
    expect(textOf(html)).not.toMatch(/ :/);
  });
});
