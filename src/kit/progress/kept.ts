/**
 * An entry exercise's typed answer kept in the browser (progress.ts `keptTexts`), read from
 * storage for the form to put back after a reload; loaded with the exercises' forms, never with
 * the page. Null where nothing fits or storage is refused or unreadable (the form stays empty).
 */
import type { Givens } from '../exercises';
import { keptTexts, parseProgress } from './progress';
import { PROGRESS_KEY, browserStorage } from './storage';

export function keptAnswer(slug: string, exercise: string, seed: string, given: Givens, fields: number): string[] | null {
  try {
    const text = browserStorage()?.getItem(PROGRESS_KEY);
    if (!text) return null;
    const read = parseProgress(text);
    return read.ok ? keptTexts(read.progress, slug, exercise, seed, given, fields) : null;
  } catch {
    return null;
  }
}
