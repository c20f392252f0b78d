// The words of progress (written at run time, so their French typography is written out, not added by the build).
import { describe, expect, it } from 'vitest';
import { frenchTypographyFaults } from '../../../../src/kit/typography';
import { countWords, progressWords, setAsideNotice } from '../../../../src/kit/progress/words';
import { pageWords } from '../../../../src/kit/progress/page-words';

const strings = (o: unknown): string[] => (typeof o === 'string' ? [o] : Object.values(o as Record<string, unknown>).flatMap(strings));
const keys = (o: unknown, at = ''): string[] => (typeof o === 'string' ? [at] : Object.entries(o as Record<string, unknown>).flatMap(([k, v]) => keys(v, `${at}.${k}`)));

describe('progress words', () => {
  it('French is printed as French is, in every string and every notice', () => {
    const fr = [...strings(progressWords.fr), ...strings(pageWords.fr)];
    for (const why of ['json', 'schema', 'version', 'shape'] as const) fr.push(setAsideNotice('fr', why, 'transformations:progress:aside:2026-12-24T12:00:00.000Z'), setAsideNotice('fr', why, null));
    expect(fr.flatMap((s) => frenchTypographyFaults(s.replace(/\{\w+\}/g, '1')))).toEqual([]);
  });

  it('both languages have the same words', () => {
    expect(keys(progressWords.en)).toEqual(keys(progressWords.fr));
    expect(keys(pageWords.en)).toEqual(keys(pageWords.fr));
  });

  it('a card’s count says done of total, and “all” once all are done', () => {
    expect(countWords('fr', 1, 4)).toBe('Exercices réussis\u202f: 1 sur 4');
    expect(countWords('en', 4, 4)).toBe('Exercises done: 4 of 4, all');
    expect(countWords('en', 0, 0)).toBe('Exercises done: 0 of 0');
  });
});
