// The course page's HTML (src/course/render.ts): lessons come from the catalogue by part and by
// slug, a lesson the build lacks is named without a link, and the French text keeps its spaces.
import { describe, expect, it } from 'vitest';
import { catalogue } from '../../../src/kit/catalogue';
import { conclusion, words } from '../../../src/course/content';
import { renderCourse } from '../../../src/course/render';

const slugsIn = (html: string, cls: string) => [...html.matchAll(new RegExp(`class="${cls}[^"]*"[^>]*data-slug="([a-z-]+)"`, 'g'))].map((m) => m[1]);

describe('renderCourse', () => {
  it('lists every catalogue lesson once under the parts, each part in the catalogue’s order, linked only when built', () => {
    const built = ['camera', 'barr'];
    const html = renderCourse('fr', built);
    const lists = [...html.matchAll(/<ol class="course-lessons">(.*?)<\/ol>/g)].map((m) => m[1]!);
    expect(lists).toHaveLength(conclusion.length);
    // each part lists its catalogue parts' lessons in the catalogue's order (the synthesis closes « Calcul matriciel »)
    const listed = lists.map((l) => [...l.matchAll(/data-slug="([a-z-]+)"/g)].map((m) => m[1]));
    expect(listed).toEqual(conclusion.map((p) => catalogue.filter((e) => p.parts.includes(e.part)).map((e) => e.slug)));
    expect(listed.flat().sort()).toEqual(catalogue.map((e) => e.slug).sort());
    const links = [...html.matchAll(/<a class="course-lesson" href="([^"]+)"/g)].map((m) => m[1]);
    expect(new Set(links)).toEqual(new Set(['../lessons/camera/?lang=fr', '../lessons/barr/?lang=fr']));
    expect(slugsIn(html, 'course-lesson course-lesson--soon')).toContain('ffd');
  });

  it('a point’s slug the catalogue does not have is left out, not a broken link', () => {
    const part = conclusion[2]!;
    const saved = part.points[0]!.slugs;
    (part.points[0] as { slugs: readonly string[] }).slugs = [...saved, 'not-a-lesson'];
    try {
      const html = renderCourse('en', catalogue.map((e) => e.slug));
      expect(html).not.toContain('not-a-lesson');
    } finally {
      (part.points[0] as { slugs: readonly string[] }).slugs = saved;
    }
  });

  it('the deformations’ first point calls Barr’s models global, not rigid, and says what the slide writes', () => {
    for (const lang of ['fr', 'en'] as const) {
      const html = renderCourse(lang, []);
      const part = /<section class="course-part" data-part="deformations".*?<\/section>/s.exec(html)![0];
      const texts = [...part.matchAll(/<span class="course-point__text">(.*?)<\/span>/g)].map((m) => m[1]!);
      expect(texts[0]).toBe(lang === 'fr' ? 'globales (Barr), souples (Sederberg)' : 'global (Barr), free-form (Sederberg)');
      expect(texts.join(' ')).not.toMatch(/rigid/i);
      const note = /<span class="course-point__note">(.*?)<\/span>/.exec(part)![1]!;
      expect(note).toContain(lang === 'fr' ? '«\u202fRigides (Barr)\u202f»' : '“Rigides (Barr)”');
      expect(note).toMatch(lang === 'fr' ? /torsion ou un effilement n’est pas rigide/ : /twist or a taper is not rigid/);
    }
  });

  it('French: the page’s text has a narrow no-break space before : ; ! ? and inside « », never an ordinary one', () => {
    const html = renderCourse('fr', []);
    // the page's own text (the header and footer are the site's, from i18n.ts)
    const main = /<main[^>]*>(.*)<\/main>/s.exec(html)![1]!;
    const text = main.replace(/<[^>]*>/g, '');
    expect(text).not.toMatch(/ [:;!?]/);
    expect(text).not.toMatch(/« | »/);
    expect(html).toContain(`${words.fr.addressesHeading}`);
    expect(words.fr.addressesHeading).toBe('Adresses «\u202fau Net\u202f»');
  });
});
