// A lesson folder holds its own catalogue entry (entry.ts), home-page drawing (thumbnail.svg) and
// scene: the catalogue (src/kit/catalogue.ts), the home page and the worker's list of scenes are
// made of the folders found (src/kit/build/lesson-entries.ts, lesson-scenes.ts), and what a
// folder lacks or writes wrong stops the build with the file to fix named.
import { mkdirSync, mkdtempSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, describe, expect, it } from 'vitest';
import { catalogue, catalogueEntry, catalogueOf, checkEntry, partHeading, parts } from '../../../src/kit/catalogue';
import { evaluateEntry, LESSONS_DIR, readLessonEntries, readThumbnail } from '../../../src/kit/build/lesson-entries';
import { discoverLessons } from '../../../src/kit/build/lesson-pages';
import { lessonScenesModule, sceneLessons } from '../../../src/kit/build/lesson-scenes';
import { thumbnail } from '../../../src/home/render';

const entrySource = (part: string, order: number, title = 'Titre') => `import type { LessonEntry } from '../../src/kit/catalogue.ts';
export default {
  part: '${part}',
  order: ${order},
  title: { fr: '${title} : deux', en: 'Title' },
  summary: { fr: 'Résumé ; court.', en: 'Summary.' },
  slides: ['Diapo : une'],
} satisfies LessonEntry;
`;

function withEnv<T>(lessons: string | undefined, run: () => T): T {
  const saved = process.env.LESSONS;
  if (lessons === undefined) delete process.env.LESSONS;
  else process.env.LESSONS = lessons;
  try {
    return run();
  } finally {
    if (saved === undefined) delete process.env.LESSONS;
    else process.env.LESSONS = saved;
  }
}

describe('entry.ts: a lesson’s catalogue entry, read from its folder', () => {
  it('is data: its default export, types imported and erased', () => {
    expect(evaluateEntry(entrySource('camera', 2), 'lessons/x/entry.ts')).toEqual({
      part: 'camera',
      order: 2,
      title: { fr: 'Titre : deux', en: 'Title' },
      summary: { fr: 'Résumé ; court.', en: 'Summary.' },
      slides: ['Diapo : une'],
    });
  });
  it('refuses an entry that imports a value, or exports nothing by default, naming the file', () => {
    expect(() => evaluateEntry(`import { x } from './x.ts';\nexport default { x };`, 'lessons/y/entry.ts')).toThrow(/^lessons\/y\/entry\.ts: an entry is data .*"\.\/x\.ts"/);
    expect(() => evaluateEntry('export const part = 1;', 'lessons/z/entry.ts')).toThrow(/^lessons\/z\/entry\.ts: no default export/);
  });
  it('names every wrong field of an entry and its file', () => {
    const found = { slug: 'w', file: 'lessons/w/entry.ts', data: { part: 'optics', order: '1', title: { fr: 'T' }, summary: { fr: 'S', en: 'S' }, slides: [] } };
    let message = '';
    try {
      checkEntry(found);
    } catch (e) {
      message = (e as Error).message;
    }
    expect(message).toMatch(/^lessons\/w\/entry\.ts: /);
    for (const field of ['part must be one of', 'order must be a number', 'title needs fr and en', 'slides must list']) expect(message).toContain(field);
    expect(message).not.toContain('summary');
  });

  describe('in a lessons folder', () => {
    const dir = mkdtempSync(join(tmpdir(), 'entries-'));
    afterAll(() => rmSync(dir, { recursive: true, force: true }));
    const folder = (name: string, entry?: string) => {
      mkdirSync(join(dir, name));
      if (entry !== undefined) writeFileSync(join(dir, name, 'entry.ts'), entry);
    };
    folder('zeta', entrySource('coordinates', 1, 'Zêta'));
    folder('beta', entrySource('deformations', 1));
    folder('alpha', entrySource('deformations', 2));
    folder('gamma', entrySource('deformations', 1));
    folder('half', entrySource('deformations', 1.5));
    folder('no-entry');

    it('takes each slug from its folder’s name, and skips a folder without entry.ts', () => {
      expect(readLessonEntries(dir).map((f) => [f.slug, f.file])).toEqual([
        ['alpha', 'lessons/alpha/entry.ts'],
        ['beta', 'lessons/beta/entry.ts'],
        ['gamma', 'lessons/gamma/entry.ts'],
        ['half', 'lessons/half/entry.ts'],
        ['zeta', 'lessons/zeta/entry.ts'],
      ]);
    });
    it('sorts by the parts’ order, then by order, a tie by slug (a copied folder is listed next to its original)', () => {
      expect(catalogueOf(readLessonEntries(dir)).map((e) => e.slug)).toEqual(['zeta', 'beta', 'gamma', 'half', 'alpha']);
    });
    it('prints the French of titles, summaries and slides (narrow no-break spaces)', () => {
      const zeta = catalogueOf(readLessonEntries(dir))[0]!;
      expect(zeta.title).toEqual({ fr: 'Zêta\u202f: deux', en: 'Title' });
      expect(zeta.summary.fr).toBe('Résumé\u202f; court.');
      expect(zeta.slides).toEqual(['Diapo\u202f: une']);
      expect(Object.keys(zeta).sort()).toEqual(['part', 'slides', 'slug', 'summary', 'title']);
    });
  });
});

describe('the site’s catalogue', () => {
  const folders = discoverLessons(LESSONS_DIR, []);

  it('lists every lesson folder once, by its folder’s name', () => {
    expect(folders.length).toBeGreaterThan(0);
    expect([...catalogue.map((e) => e.slug)].sort()).toEqual(folders);
  });
  it('follows the slides (DESIGN.md, "Lessons"), part by part', () => {
    // the lessons of the first session in their order; a lesson added since goes where its entry says
    const first = ['coordinates', 'homogeneous', 'frames', 'camera', 'look-at', 'projection', 'quaternion-algebra', 'quaternion-rotation', 'quaternion-matrix', 'barr', 'ffd', 'effd'];
    expect(catalogue.map((e) => e.slug).filter((s) => first.includes(s))).toEqual(first);
    const order = catalogue.map((e) => parts.findIndex((p) => p.id === e.part));
    expect(order).toEqual([...order].sort((a, b) => a - b));
  });
  it('a lesson folder without entry.ts: the message names the file to add', () => {
    expect(() => catalogueEntry('no-such-lesson')).toThrow(/^lessons\/no-such-lesson\/entry\.ts: missing\. .*part, order, title, summary, slides/);
  });
  it('writes each part’s heading once, in both languages, French as printed', () => {
    expect(partHeading('camera', 'fr')).toBe('Repères de caméra');
    expect(partHeading('camera', 'en')).toBe('Camera frames');
    for (const p of parts) expect(partHeading(p.id, 'fr')).toBeTruthy();
  });
});

describe('thumbnail.svg: a lesson’s drawing on the home page', () => {
  const dir = mkdtempSync(join(tmpdir(), 'thumbs-'));
  afterAll(() => rmSync(dir, { recursive: true, force: true }));
  const drawing = (slug: string, svg: string) => {
    mkdirSync(join(dir, slug));
    writeFileSync(join(dir, slug, 'thumbnail.svg'), svg);
  };
  drawing('ok', '<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 120 80">\n  <!-- a dot -->\n  <circle cx="1" cy="2" r="3" class="dot"/>\n  <text x="3" y="4" class="label">M₂ M₁</text>\n</svg>\n');
  drawing('wrong-box', '<svg viewBox="0 0 100 100"><path d="M0 0h1"/></svg>');
  drawing('scripted', '<svg viewBox="0 0 120 80"><path d="M0 0h1" onclick="x()"/></svg>');
  drawing('empty', '<svg viewBox="0 0 120 80">\n</svg>');
  mkdirSync(join(dir, 'none'));

  it('every lesson of the catalogue has one, a drawing that is not empty', () => {
    for (const e of catalogue) expect(thumbnail(e.slug)).toMatch(/^<svg viewBox="0 0 120 80" width="120" height="80" focusable="false"><[a-z]/);
  });
  it('is the drawing inside the file’s <svg>, the white space between tags and the comments dropped', () => {
    expect(readThumbnail('ok', dir)).toBe('<circle cx="1" cy="2" r="3" class="dot"/><text x="3" y="4" class="label">M₂ M₁</text>');
    expect(thumbnail('ok', dir)).toBe('<svg viewBox="0 0 120 80" width="120" height="80" focusable="false"><circle cx="1" cy="2" r="3" class="dot"/><text x="3" y="4" class="label">M₂ M₁</text></svg>');
  });
  it('a lesson without one fails with the file to add, never a blank card', () => {
    expect(() => thumbnail('none', dir)).toThrow(/^lessons\/none\/thumbnail\.svg: missing\. .*<svg viewBox="0 0 120 80">/);
  });
  it('refuses another box, a script or event attribute, and an empty drawing, naming the file', () => {
    expect(() => readThumbnail('wrong-box', dir)).toThrow(/^lessons\/wrong-box\/thumbnail\.svg: must be one <svg viewBox="0 0 120 80">/);
    expect(() => readThumbnail('scripted', dir)).toThrow(/^lessons\/scripted\/thumbnail\.svg: a drawing only/);
    expect(() => readThumbnail('empty', dir)).toThrow(/^lessons\/empty\/thumbnail\.svg: the drawing is empty/);
  });
});

describe('virtual:lesson-scenes: the worker’s scenes are the built lessons’', () => {
  it('imports each scene module given, each on demand, and no other', () => {
    const code = lessonScenesModule(['camera', 'look-at']);
    expect([...code.matchAll(/import\("([^"]+)"\)/g)].map((m) => m[1])).toEqual(['/lessons/camera/scene.ts', '/lessons/look-at/scene.ts']);
    expect(code).toContain('"look-at": () => import(');
    expect(lessonScenesModule([])).toBe('export default {\n\n};\n');
  });
  it('LESSONS=camera: only camera’s scene (the build compiles one scene chunk)', () => {
    expect(withEnv('camera', () => sceneLessons(LESSONS_DIR))).toEqual(['camera']);
    expect(withEnv(undefined, () => sceneLessons(LESSONS_DIR))).toEqual(discoverLessons(LESSONS_DIR, []));
  });
});
