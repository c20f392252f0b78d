// Every lesson's URL is a door anyone may open with anything behind it. For each lesson found,
// fast-check opens RUNS random and hostile query strings as its page does (readUrl → the store:
// parse, derive, compute), then reads what the page would show: every panel's value formatted in
// both languages, the status, the live values of the text, the 3D view in words. Nothing may throw, nothing shown may
// read NaN, Infinity or undefined, and the URL the page then writes is a fixed point: opened
// again, it gives the same state and writes itself.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { LessonSpec } from '../../../src/kit/lesson';
import type { ParamSpec } from '../../../src/kit/params';
import { createStore } from '../../../src/kit/store';
import { readUrl, urlQuery } from '../../../src/kit/url-sync';
import { formatEntries } from '../../../src/kit/format';
import type { Lang } from '../../../src/kit/i18n';

type AnyLesson = LessonSpec<readonly ParamSpec[], unknown, unknown>;
const lessons = import.meta.glob<{ default: AnyLesson }>('../../../lessons/*/lesson.ts', { eager: true });

/** Queries per lesson (the issue asks for at least 2,000). */
const RUNS = 2000;
const LANGS: readonly Lang[] = ['fr', 'en'];
/** What a page must never print. */
const BROKEN = /NaN|Infinity|undefined/;

/** Texts that have broken parsers before, or might: numbers at the edges, other marks, markup, bad encodings. */
const NASTY = [
  '', ' ', 'NaN', 'Infinity', '-Infinity', 'inf', '-inf', '∞', '1e309', '-1e309', '1e-320', '-0', '0x10', '0b1', '1_000',
  '0,5', '-0,3', '1,2,3', '1.2.3', '..', '-', '+', 'e', '١٢', '１２', 'null', 'undefined', 'true', '[]', '{}',
  '<img src=x onerror=alert(1)>', '"><script>alert(1)</script>', '%', '%E0%A4%A', '%00', '\u202e12', ';;;', ';',
  'T(1,0,0);Rz(30)', 'Rz(1e309)', 'S(0,0,0)', 'T(NaN,0,0)', 'P(1,1,1,0)', '0,0,1,-0.7,0,0', '9,9,9,1,1,1', '3,3,3', '0,0,0', '0,0,0,0',
  '1,0,0,0', 'a'.repeat(5000), '1,'.repeat(3000),
];

/** A value's text for one parameter: in its range, one of its options, near its edges, or anything at all. */
function valueText(spec: ParamSpec): fc.Arbitrary<string> {
  const own: fc.Arbitrary<string>[] = [];
  if ('min' in spec && typeof spec.min === 'number' && typeof spec.max === 'number') {
    const { min, max } = spec;
    own.push(fc.double({ min, max, noNaN: true }).map(String), fc.integer({ min: Math.ceil(min) - 3, max: Math.floor(max) + 3 }).map(String));
  }
  if ('options' in spec) own.push(fc.constantFrom(...spec.options.map((o) => o.value)));
  const number = fc.oneof(fc.double().map(String), fc.integer({ min: -1000, max: 1000 }).map(String));
  return fc.oneof(
    { arbitrary: own.length ? fc.oneof(...own) : number, weight: 4 },
    { arbitrary: fc.array(number, { minLength: 1, maxLength: 7 }).map((a) => a.join(',')), weight: 2 },
    { arbitrary: fc.constantFrom(...NASTY), weight: 2 },
    { arbitrary: fc.string({ unit: 'grapheme', maxLength: 30 }), weight: 1 },
  );
}

/** A query string: some of the lesson's parameters (some twice), perhaps the kit's own keys, unknown keys, encoded or not. */
function query(spec: AnyLesson): fc.Arbitrary<string> {
  const pair = (name: string, value: fc.Arbitrary<string>) =>
    fc.tuple(value, fc.boolean()).map(([v, raw]) => `${name}=${raw ? v : encodeURIComponent(v)}`);
  const params = spec.params.map((p) => fc.option(pair(p.name, valueText(p)), { freq: 3, nil: null }));
  const kit = [
    fc.option(pair('step', fc.oneof(fc.integer({ min: -2, max: spec.steps.length + 2 }).map(String), fc.constantFrom(...NASTY))), { nil: null }),
    fc.option(pair('lang', fc.constantFrom('fr', 'en', 'FR', 'de', '', '<b>')), { nil: null }),
    fc.option(pair('present', fc.constantFrom('1', '0', 'true', 'yes', '')), { nil: null }),
    fc.option(pair('embed', fc.constantFrom('1', '0', 'true', 'oui', '')), { nil: null }),
    fc.option(
      fc.tuple(fc.constantFrom('x', 'P2', '__proto__', 'constructor', 'toString', 'hasOwnProperty'), fc.string({ maxLength: 10 })).map(([k, v]) => `${k}=${encodeURIComponent(v)}`),
      { nil: null },
    ),
  ];
  return fc
    .tuple(fc.tuple(...params, ...kit), fc.option(fc.constantFrom(...spec.params.map((p) => p.name)), { nil: null }), fc.string({ maxLength: 8 }))
    .map(([pairs, again, junk]) => {
      const parts = pairs.filter((p): p is string => p !== null);
      if (again !== null) parts.push(`${again}=${encodeURIComponent(junk)}`); // a repeated key: the first counts
      return parts.join('&');
    });
}

/** The state a page opens on for this query, in `lang`: what the page's store holds after its first update. */
function open(spec: AnyLesson, search: string, lang: Lang) {
  const opened = readUrl(spec.params, search, spec.steps.length);
  const store = createStore({
    specs: spec.params, compute: spec.compute, params: opened.params, given: opened.given, step: opened.step, steps: spec.steps.length,
    lang, derive: spec.derive, stepsFollow: spec.stepsFollow, schedule: () => {},
  });
  return { ...store.get(), present: opened.present, embed: opened.embed };
}

/** What the page prints of the state: each panel's entries, the status, the live values; the first broken one, or null. */
function brokenOutput(spec: AnyLesson, model: unknown, params: unknown, lang: Lang): string | null {
  for (const panel of spec.panels) {
    const v = panel.value(model);
    if (v === null) continue; // shown as —
    const values = typeof v === 'number' ? [v] : Array.from(v as ArrayLike<number>);
    if (values.some((x) => typeof x !== 'number' || !Number.isFinite(x))) return `panel ${panel.name}: ${values.join(' ')}`;
    const shown = formatEntries(values, 4, lang).join(' ');
    if (BROKEN.test(shown)) return `panel ${panel.name} printed: ${shown}`;
  }
  const status = spec.status?.(model, params as never) ?? null;
  if (status && !(spec.statusSlots ?? []).includes(status.slot)) return `status slot ${status.slot} is not declared`;
  for (const [name, text] of Object.entries(spec.live?.(model, params as never, lang) ?? {})) {
    if (typeof text !== 'string' || BROKEN.test(text)) return `live ${name}: ${String(text)}`;
  }
  // the 3D view in words (the canvas's description), at the first and the last step
  for (const step of [0, spec.steps.length - 1]) {
    const words = spec.describeView(model, lang, step);
    if (typeof words !== 'string' || !words || BROKEN.test(words)) return `describeView at step ${step}: ${String(words)}`;
  }
  return null;
}

describe('every lesson opens any query: nothing throws, nothing shown is NaN, Infinity or undefined, and the URL it writes is a fixed point', () => {
  it('finds the lessons', () => expect(Object.keys(lessons).length).toBeGreaterThanOrEqual(12));

  for (const mod of Object.values(lessons)) {
    const spec = mod.default;
    it(`${spec.slug}: ${RUNS} random and hostile queries`, () => {
      let cases = 0;
      fc.assert(
        fc.property(query(spec), fc.constantFrom(...LANGS), (search, lang) => {
          cases++;
          const state = open(spec, search, lang);
          for (const l of LANGS) expect(brokenOutput(spec, state.model, state.params, l), `?${search}`).toBeNull();
          // the URL the page writes, opened again, is the same state and writes itself
          const written = urlQuery(spec.params, state, spec.steps.length);
          const again = open(spec, written, lang);
          expect(urlQuery(spec.params, again, spec.steps.length), `?${search} wrote ?${written}`).toBe(written);
          expect(again.step).toBe(state.step);
        }),
        { numRuns: RUNS },
      );
      expect(cases).toBe(RUNS);
    });
  }
});
