/**
 * What a seed may be (`seed=` in a lesson's URL, a learner's own kept seed, the guide's answer
 * key): letters, digits, - and _, 1 to 32 of them, so it goes into a URL as it is and cannot
 * carry markup. Its own module, with no import: the page's first JavaScript checks it without
 * the PRNG (answers/seed.ts), which loads with the exercises.
 */
export const SEED_PATTERN = /^[A-Za-z0-9_-]{1,32}$/;

/** Whether a text is a seed as `SEED_PATTERN` says. */
export function isSeed(text: unknown): text is string {
  return typeof text === 'string' && SEED_PATTERN.test(text);
}
