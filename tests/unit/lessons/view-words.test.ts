// The 3D view in words (lesson.ts `describeView`, src/kit/view-words.ts), over every lesson found:
// for the default state at every step and for random states (fast-check over the lesson's
// parameters, opened as its page opens them: readUrl → the store, derive and all), both languages
// say something, nothing reads NaN, Infinity, undefined or an unfilled {{slot}}, numbers are written
// as the page writes them (a decimal comma in French, a point in English), the French is printed
// as French (the typography checker the texts' tests use), and the words follow the model: a
// value each lesson's view shows, formatted from the model, is in its description.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import type { LessonSpec } from '../../../src/kit/lesson';
import { defaults, type ParamSpec } from '../../../src/kit/params';
import { createStore } from '../../../src/kit/store';
import { readUrl } from '../../../src/kit/url-sync';
import { formatDegrees, formatVector } from '../../../src/kit/format';
import type { Lang } from '../../../src/kit/i18n';
import { frenchTypographyFaults } from '../../../src/kit/typography';
import { viewText } from '../../../src/kit/view-words';
import { rotatePoint } from '../../../src/math/quaternion';

type AnyLesson = LessonSpec<readonly ParamSpec[], unknown, unknown>;
const lessons = Object.fromEntries(
  Object.values(import.meta.glob<{ default: AnyLesson }>('../../../lessons/*/lesson.ts', { eager: true })).map((m) => [m.default.slug, m.default]),
);
const LANGS: readonly Lang[] = ['fr', 'en'];
const RUNS = 150;

/** The words as the page shows them (the kit's viewText: French printed as French). */
const words = (spec: AnyLesson, model: unknown, lang: Lang, step: number) => viewText(spec.describeView, model, lang, step);

/** What is wrong with a description, or [] (NaN, undefined, an unfilled slot, the other language's numbers, French typography). */
function faults(text: string, lang: Lang): string[] {
  const out: string[] = [];
  if (!text.trim()) out.push('empty');
  for (const bad of ['NaN', 'Infinity', 'undefined', 'null', '{{', '}}', '[object']) if (text.includes(bad)) out.push(`reads ${bad}`);
  if (/-\d/.test(text)) out.push('a hyphen for a minus (the page writes U+2212)');
  if (lang === 'fr') {
    if (/\d\.\d/.test(text)) out.push('a decimal point in French');
    out.push(...frenchTypographyFaults(text));
  } else {
    // a node's name (EFFD's P0,2,2) is not a number
    if (/\d,\d/.test(text.replace(/P\d+(,\d+)+/g, 'P'))) out.push('a decimal comma in English');
    if (text.includes('\u202f')) out.push('a French narrow space in English');
  }
  return out;
}

/** A value's text for one parameter, in its range (readUrl brings it onto its grid). */
function valueText(spec: ParamSpec): fc.Arbitrary<string> {
  const s = spec as ParamSpec & Record<string, unknown>;
  const num = (min: number, max: number) => fc.double({ min, max, noNaN: true }).map((x) => String(Number(x.toFixed(3))));
  const list = (min: readonly number[], max: readonly number[]) => fc.tuple(...min.map((a, k) => num(a, max[k]!))).map((xs) => xs.join(','));
  switch (spec.kind) {
    case 'choice':
      return fc.constantFrom(...(s.options as { value: string }[]).map((o) => o.value));
    case 'integer':
      return fc.integer({ min: s.min as number, max: s.max as number }).map(String);
    case 'vec3':
    case 'quaternion':
      return list(s.min as number[], s.max as number[]);
    case 'chain': {
      const ops = s.ops as { id: string; fields: { min: number; max: number }[] }[];
      const step = fc.constantFrom(...ops).chain((op) => fc.tuple(...op.fields.map((f) => num(f.min, f.max))).map((a) => `${op.id}(${a.join(',')})`));
      return fc.array(step, { maxLength: s.max as number }).map((a) => a.join(';'));
    }
    case 'lattice': {
      const [li, lj, lk] = s.maxIndex as [number, number, number];
      const r = s.range as number;
      const move = fc.tuple(fc.integer({ min: 0, max: li }), fc.integer({ min: 0, max: lj }), fc.integer({ min: 0, max: lk }), num(-r, r), num(-r, r), num(-r, r));
      return fc.array(move, { maxLength: 5 }).map((a) => a.map((m) => m.join(',')).join(';'));
    }
    default:
      return num(s.min as number, s.max as number);
  }
}

/** The state a page opens on for some of the lesson's parameters (the others at their defaults), at a step. */
function open(spec: AnyLesson, query: string) {
  const opened = readUrl(spec.params, query, spec.steps.length);
  return createStore({
    specs: spec.params, compute: spec.compute, params: opened.params, given: opened.given, step: opened.step, steps: spec.steps.length,
    lang: 'fr', derive: spec.derive, stepsFollow: spec.stepsFollow, schedule: () => {},
  }).get();
}

const stateArb = (spec: AnyLesson) =>
  fc.tuple(...spec.params.map((p) => fc.option(valueText(p).map((v) => `${p.name}=${encodeURIComponent(v)}`), { nil: null })), fc.integer({ min: 0, max: spec.steps.length - 1 }))
    .map((parts) => {
      const step = parts[parts.length - 1] as number;
      return [...(parts.slice(0, -1) as (string | null)[]).filter((x) => x !== null), `step=${step}`].join('&');
    });

/**
 * For each lesson, what its view shows of a model, formatted from the model as the page writes it:
 * the description must hold it (at the step given, a step that draws it).
 */
type Shown = { step: number; params: string; value: (model: never, lang: Lang) => string };
const v2 = (x: readonly number[], lang: Lang) => formatVector(x, 2, lang);
const SHOWN: Record<string, Shown> = {
  camera: { step: 0, params: 'theta=75&phi=40&rho=6', value: (m: { position: number[] }, l) => v2(m.position, l) },
  'look-at': { step: 2, params: 'eye=3,-4,2.5', value: (m: { V: number[] }, l) => v2(m.V, l) },
  coordinates: { step: 2, params: 'p=1,-2,0.5', value: (m: { spherical: { phi: number } }, l) => formatDegrees((m.spherical.phi * 180) / Math.PI, 2, l) },
  homogeneous: { step: 2, params: 'chain=Rz(30);T(1,0.5,0)', value: (m: { point: number[] }, l) => v2(m.point, l) },
  pipeline: { step: 5, params: 'P=0.5,1,1.5&W=800&H=600', value: (m: { pointWorld: number[] }, l) => v2(m.pointWorld, l) },
  frames: { step: 3, params: 'p=0.5,2,1', value: (m: { pObject: number[] }, l) => v2(m.pObject, l) },
  projection: { step: 1, params: 'd=2&p=1,-1,4', value: (m: { Pd: number[] }, l) => v2(m.Pd, l) },
  'quaternion-algebra': { step: 1, params: 'p=0,1,0.5,0&q=0.5,0,1,0', value: (m: { pq: number[] }, l) => v2(m.pq.slice(1), l) },
  'quaternion-rotation': { step: 1, params: 'section=point&angle=60&point=1,0.5,0', value: (m: { pPrime: number[] }, l) => v2(m.pPrime, l) },
  'quaternion-matrix': { step: 1, params: 'mode=axis&axis=1,1,0&theta=70', value: (m: { R: Float64Array }, l) => v2([m.R[4]!, m.R[5]!, m.R[6]!], l) },
  barr: { step: 0, params: 'deformation=twist&amountTwist=22.5', value: (m: { top: number }, l) => `${formatDegrees(m.top, 2, l)}` },
  ffd: { step: 4, params: 'probe=0.5,0,0.9', value: (m: { Xdef: number[] }, l) => v2(m.Xdef, l) },
  effd: { step: 3, params: 'probe=0.5,0.3,1.2', value: (m: { Xdef: number[] }, l) => v2(m.Xdef, l) },
};

describe('the 3D view in words: every lesson says what its view shows, in both languages, from its model', () => {
  it('finds every lesson, and each has its words and a value checked here', () => {
    expect(Object.keys(lessons).length).toBeGreaterThanOrEqual(12);
    for (const spec of Object.values(lessons)) {
      expect(typeof spec.describeView, spec.slug).toBe('function');
      expect(SHOWN[spec.slug], `${spec.slug}: a value of its view to check (SHOWN in this file)`).toBeDefined();
    }
  });

  for (const spec of Object.values(lessons)) {
    describe(spec.slug, () => {
      it('the default state, at every step: words in both languages, as the page prints them', () => {
        const model = spec.compute(defaults(spec.params) as never);
        for (let step = 0; step < spec.steps.length; step++) {
          for (const lang of LANGS) {
            const text = words(spec, model, lang, step);
            expect(faults(text, lang), `step ${step}, ${lang}: ${text}`).toEqual([]);
          }
          expect(words(spec, model, 'fr', step), `step ${step}: the two languages differ`).not.toBe(words(spec, model, 'en', step));
        }
      });

      it(`${RUNS} random states: words in both languages, as the page prints them`, () => {
        fc.assert(
          fc.property(stateArb(spec), (query) => {
            const s = open(spec, query);
            for (const lang of LANGS) {
              const text = words(spec, s.model, lang, s.step);
              expect(faults(text, lang), `?${query} (${lang}): ${text}`).toEqual([]);
            }
          }),
          { numRuns: RUNS },
        );
      });

      it('the words follow the model: a value the view shows, from the model, is in them, and moves with it', () => {
        const shown = SHOWN[spec.slug]!;
        const before = open(spec, `step=${shown.step}`);
        const after = open(spec, `${shown.params}&step=${shown.step}`);
        for (const lang of LANGS) {
          const value = shown.value(after.model as never, lang);
          const text = words(spec, after.model, lang, after.step);
          expect(text, lang).toContain(value);
          // the value as the defaults show it is another one, and the words changed with it
          expect(shown.value(before.model as never, lang), `${lang}: the change moves the value`).not.toBe(value);
          expect(words(spec, before.model, lang, before.step)).not.toBe(text);
        }
      });
    });
  }
});

describe('the 3D view in words: particular cases', () => {
  it('camera: moving θ moves the camera’s coordinates in the words, and the pole is said', () => {
    const spec = lessons.camera!;
    const at = (theta: number, phi = 60) => open(spec, `theta=${theta}&phi=${phi}&rho=8`);
    const a = at(0), b = at(90);
    // θ = 0: the camera at ρ(sin φ, 0, cos φ) = (6.93, 0, 4.00) (8 cos 60° is 4 to rounding, written
    // as the panels write a rounded value); θ = 90°: (0.00, 6.93, 4.00) (cos 90° is 6e−17)
    expect(words(spec, a.model, 'en', 0)).toContain('The camera at (6.93, 0, 4.00) looks at O');
    expect(words(spec, b.model, 'en', 0)).toContain('The camera at (0, 6.93, 4.00) looks at O');
    expect(words(spec, b.model, 'fr', 0)).toContain('La caméra en (0\u202f; 6,93\u202f; 4,00) regarde O');
    expect(words(spec, at(30, 0).model, 'en', 0)).toContain('looks at O, straight down');
    // the frame drawn follows the step: the world's at the first, U, V, N at the last
    expect(words(spec, a.model, 'en', 0)).toContain('the world’s, i, j, k at O');
    expect(words(spec, a.model, 'en', 1)).toContain('the one after T, with axes (1, 0, 0), (0, 1, 0), (0, 0, 1)');
    expect(words(spec, a.model, 'en', 5)).toContain('The frame drawn at the camera is U, V, N.');
  });

  it('barr: a twist says how far the top is turned; a sine profile, how far the middle is', () => {
    const spec = lessons.barr!;
    const m = open(spec, 'deformation=twist&amountTwist=22.5').model;
    expect(words(spec, m, 'en', 0)).toContain('twisted about z by θ(z) = a·g(z) (linear profile): its top is turned by 45°');
    expect(words(spec, m, 'fr', 0)).toContain('son sommet est tourné de 45°');
    const sine = open(spec, 'deformation=twist&amountTwist=90&profile=sine').model;
    // θ(H/2) = a·H/π = 180/π ≈ 57.30°, back to 0 at the top
    expect(words(spec, sine, 'en', 0)).toContain('its top is turned by 0° (57.30° at mid-height)');
  });

  it('effd: the moved points are counted and the selected point’s twins named', () => {
    const spec = lessons.effd!;
    const none = open(spec, 'preset=none&select=8,1,2').model;
    expect(words(spec, none, 'en', 0)).toContain('where no control point is moved; the selected point P8,1,2, at rest, is one of 2 nodes merged into one point: P0,1,2, P8,1,2.');
    const one = open(spec, 'P=0,2,1,0.1,0,0&select=0,2,1').model;
    expect(words(spec, one, 'en', 0)).toContain('where 1 control point is moved; the selected point P0,2,1, moved by (0.10, 0, 0), is one of 2 nodes merged into one point: P0,2,1, P8,2,1.');
    expect(words(spec, one, 'fr', 0)).toContain('où 1 point de contrôle est déplacé\u202f; le point choisi P0,2,1, déplacé de (0,10\u202f; 0\u202f; 0), est l’un des 2 nœuds fondus en un seul point\u202f: P0,2,1, P8,2,1.');
    const alone = open(spec, 'select=2,1,1').model;
    expect(words(spec, alone, 'en', 0)).toContain('the selected point P2,1,1, at rest, is merged with no other node.');
  });

  it('quaternion-rotation: the annex while it plays says no angle (the words do not change every frame), stopped it says where the sphere is', () => {
    const spec = lessons['quaternion-rotation']!;
    const playing = [0, 90].map((phase) => words(spec, open(spec, `section=annex&play=play&phase=${phase}`).model, 'en', 7));
    expect(playing[0]).toBe(playing[1]);
    expect(playing[0]).toContain('the animation playing at 40° per second');
    const paused = open(spec, 'section=annex&play=pause&phase=90').model as { annex: { pPrime: number[] } };
    expect(words(spec, paused, 'en', 7)).toContain(`stopped at θ = 90° on its circle about the axis (0.71, −0.71, 0): it is at ${v2(paused.annex.pPrime, 'en')}`);
  });

  it('quaternion-rotation: slerp says where the plane’s nose is at t', () => {
    const spec = lessons['quaternion-rotation']!;
    const m = open(spec, 'section=slerp&t=0.5').model as { slerp: { q: [number, number, number, number] } };
    expect(words(spec, m, 'en', 9)).toContain(`t = 0.50), its nose at ${v2(rotatePoint(m.slerp.q, [1.6, 0, 0])!, 'en')}`);
  });

  it('look-at: looking straight down says U does not exist', () => {
    const spec = lessons['look-at']!;
    const m = open(spec, 'eye=0,0,5&target=0,0,0').model;
    expect(words(spec, m, 'en', 1)).toBe('The eye C at (0, 0, 5) looks straight down at O′ at (0, 0, 0): N = (0, 0, −1) is parallel to k, and U = N∧k/‖N∧k‖ does not exist. A ring at C shows every horizontal direction it could take.');
  });
});
