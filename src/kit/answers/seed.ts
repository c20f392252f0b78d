/**
 * Seeded givens (issue 21): an exercise's values are drawn from a seeded PRNG (pure-rand's
 * xoroshiro128+), so `seed=` in the URL gives a whole class the same set, and a learner without
 * one keeps their own (the page draws a seed once and stores it). Each exercise draws from its
 * own stream (the seed and the exercise's id hashed together): adding an exercise to a lesson
 * does not change the others' values. Pure: no DOM.
 */
import { uniformInt } from 'pure-rand/distribution/uniformInt';
import { xoroshiro128plus } from 'pure-rand/generator/xoroshiro128plus';

/** What an exercise's `given` function draws with. */
export interface Draw {
  /** An integer in [from, to], both included. */
  int(from: number, to: number): number;
  /** One of the values, each as likely. */
  pick<T>(values: readonly T[]): T;
}

/**
 * A 32-bit hash of a text (FNV-1a), the PRNG's seed: the same text, the same seed, on every
 * browser. Not for security.
 */
export function hashSeed(text: string): number {
  let h = 0x811c9dc5;
  for (let i = 0; i < text.length; i++) {
    h ^= text.charCodeAt(i);
    h = Math.imul(h, 0x01000193);
  }
  return h | 0;
}

/**
 * An exercise's givens for a seed.
 * @param seed the class's or the learner's seed (any text, e.g. `td3-2027`)
 * @param exerciseId the exercise's id, unique in its lesson
 * @param given draws the givens (integers and picks from lists, so every value is one a student can compute by hand)
 */
export function seededGivens<G>(seed: string, exerciseId: string, given: (draw: Draw) => G): G {
  const rng = xoroshiro128plus(hashSeed(`${seed}\u0000${exerciseId}`));
  const draw: Draw = {
    int: (from, to) => {
      if (!Number.isInteger(from) || !Number.isInteger(to) || to < from) throw new Error(`int(${from}, ${to}): integers, from ≤ to`);
      return uniformInt(rng, from, to);
    },
    pick: (values) => {
      if (values.length === 0) throw new Error('pick from an empty list');
      return values[uniformInt(rng, 0, values.length - 1)]!;
    },
  };
  return given(draw);
}

/** A new learner's own seed: 8 letters and digits (kept by the page, shown so it can be shared). */
export function freshSeed(random: () => number = Math.random): string {
  const alphabet = 'abcdefghijkmnpqrstuvwxyz23456789';
  return Array.from({ length: 8 }, () => alphabet[Math.floor(random() * alphabet.length) % alphabet.length]).join('');
}

