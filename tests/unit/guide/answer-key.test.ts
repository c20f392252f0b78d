// The answer key of a seed (src/guide/answer-key.ts), with the data the guide's page gives it
// (render.ts, from the catalogue and the lessons' texts): every lessons/*/entries.ts is found by
// the glob, each exercise's givens are the page's (seededGivens for that seed and id), its answer
// is its right answer written as the page writes numbers, a matrix row by row, and each lesson's
// link carries the seed.
import { readdirSync, existsSync } from 'node:fs';
import { resolve } from 'node:path';
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { LessonEntries } from '../../../src/kit/exercises';
import { catalogue } from '../../../src/kit/catalogue';
import { seededGivens } from '../../../src/kit/answers/seed';
import { pageSeed } from '../../../src/kit/dom/entry-exercise';
import { matrixSide } from '../../../src/kit/answers/check';
import { answerKey, type KeyData } from '../../../src/guide/answer-key';
import { exerciseNames, renderGuide } from '../../../src/guide/render';

const root = resolve(import.meta.dirname, '../../..');
const all = catalogue.map((e) => e.slug);
const entries = import.meta.glob<LessonEntries>('../../../lessons/*/entries.ts', { eager: true });
const bySlug = new Map(Object.entries(entries).map(([p, m]) => [/lessons\/([^/]+)\/entries\.ts$/.exec(p)![1]!, m.entries]));
const unescape = (s: string) => s.replace(/&quot;/g, '"').replace(/&lt;/g, '<').replace(/&gt;/g, '>').replace(/&amp;/g, '&');
/** The tool's data as the guide's page in `lang` carries it. */
const dataOf = (lang: 'fr' | 'en'): KeyData => JSON.parse(unescape(/data-key="([^"]*)"/.exec(renderGuide(lang, all))![1]!)) as KeyData;
/** A number as the page writes it, read back. */
const read = (text: string) => Number(text.replace('−', '-').replace(',', '.'));
const seedArb = fc.stringMatching(/^[A-Za-z0-9_-]{1,32}$/);

describe('the answer key of a seed', () => {
  it('lists every lesson that has an entries module (found on disk here, by the glob there), in the catalogue’s order', async () => {
    const onDisk = readdirSync(resolve(root, 'lessons')).filter((slug) => existsSync(resolve(root, 'lessons', slug, 'entries.ts')));
    const withEntries = onDisk.filter((slug) => (bySlug.get(slug) ?? []).length > 0);
    const key = await answerKey('td3', dataOf('en'));
    expect(key.map((l) => l.slug)).toEqual(all.filter((s) => withEntries.includes(s)));
    for (const l of key) expect(l.exercises.map((e) => e.id), l.slug).toEqual(bySlug.get(l.slug)!.map((e) => e.id));
  });

  it('for any seed, each exercise’s givens are the page’s (seededGivens, as pageSeed takes the URL’s seed=), its answer the right one, row by row, in French', async () => {
    const data = dataOf('fr');
    await fc.assert(
      fc.asyncProperty(seedArb, async (seed) => {
        expect(pageSeed(`?seed=${seed}`, null, () => 'other')).toBe(seed);
        const key = await answerKey(seed, data);
        for (const l of key) {
          expect(l.href).toBe(`../lessons/${l.slug}/?lang=fr&seed=${seed}`);
          for (const e of l.exercises) {
            const ex = bySlug.get(l.slug)!.find((x) => x.id === e.id)!;
            const given = seededGivens(seed, ex.id, ex.given);
            expect(e.given).toEqual(given);
            const right = ex.right(given);
            const n = matrixSide(ex.answer);
            expect(e.rows.length).toBe(n || 1);
            e.rows.forEach((row, r) => row.forEach((text, c) => {
              // French: a decimal comma, never a point
              expect(text).not.toContain('.');
              expect(read(text)).toBeCloseTo(right[n ? c * n + r : c]!, 4);
            }));
            expect(e.givens.startsWith('Données\u202f: ')).toBe(true);
          }
        }
      }),
      { numRuns: 20 },
    );
  });

  it('names each exercise by the bold words its question opens on, in each language', async () => {
    expect(exerciseNames('<!-- slot: exercise-x -->\n**Exercise 3 (by hand).** Write…', 'en')).toEqual({ x: 'Exercise 3 (by hand)' });
    for (const lang of ['fr', 'en'] as const) {
      const key = await answerKey('s1', dataOf(lang));
      const unnamed = key.flatMap((l) => l.exercises.filter((e) => e.name === e.quantity).map((e) => `${l.slug}/${e.id}`));
      expect(unnamed, lang).toEqual([]);
      expect(key.flatMap((l) => l.exercises.map((e) => e.name)).every((name) => (lang === 'fr' ? /^Exercice/ : /^Exercise/).test(name))).toBe(true);
    }
  });

  it('English numbers have a decimal point; a seed that breaks the rule of seed= is refused', async () => {
    const key = await answerKey('td3-2027', dataOf('en'));
    const texts = key.flatMap((l) => l.exercises.flatMap((e) => e.rows.flat()));
    expect(texts.some((t) => t.includes('.'))).toBe(true);
    expect(texts.some((t) => t.includes(','))).toBe(false);
    for (const bad of ['', 'a b', 'é', 'x'.repeat(33), 'a/b']) await expect(answerKey(bad, dataOf('en'))).rejects.toThrow();
  });
});
