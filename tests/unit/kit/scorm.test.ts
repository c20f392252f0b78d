// What a lesson tells an LMS (src/kit/scorm.ts), against an API made here that keeps what it is set
// (the real runtime, scorm-again, is tests/e2e/scorm.test.ts's), and the finder (scorm-find.ts) on
// windows made here: found up the parents or the opener, a cross-origin parent passed, nothing
// found on a window alone.
import { afterEach, beforeEach, describe, expect, it } from 'vitest';
import { interactionOf, readKept, scormDecimal, scormDuration, scormTime, startScorm, type ScormApi } from '../../../src/kit/scorm';
import { findScormApi, FIND_LEVELS } from '../../../src/kit/scorm-find';
import { OUTCOME_EVENT, type OutcomeDetail } from '../../../src/kit/exercises';
import * as scorm2004 from 'scorm-again/scorm2004';

// scorm-again 3.4.3's ESM build exports { Scorm2004API }; its types declare it as the default export
const { Scorm2004API } = scorm2004 as unknown as { Scorm2004API: typeof scorm2004.default };

/** An LMS's API: its data model as a map, every call in `calls`. */
function fakeLms(kept: Record<string, string> = {}) {
  const data = new Map(Object.entries(kept));
  const calls: string[] = [];
  const api: ScormApi = {
    Initialize: () => (calls.push('Initialize'), 'true'),
    Terminate: () => (calls.push('Terminate'), 'true'),
    Commit: () => (calls.push('Commit'), 'true'),
    GetValue: (e) => data.get(e) ?? '',
    SetValue: (e, v) => (calls.push(`${e}=${v}`), data.set(e, v), 'true'),
    GetLastError: () => '0',
  };
  return { api, data, calls };
}

// the page's window, as far as scorm.ts uses it: its events
let target: EventTarget;
beforeEach(() => {
  target = new EventTarget();
  Object.assign(globalThis, { addEventListener: target.addEventListener.bind(target), dispatchEvent: target.dispatchEvent.bind(target) });
});
afterEach(() => {
  delete (globalThis as Partial<typeof globalThis>).addEventListener;
  delete (globalThis as Partial<typeof globalThis>).dispatchEvent;
});

const exercises = ['s', 'c', 'e'];
const outcome = (exercise: string, right: boolean, more: Partial<OutcomeDetail> = {}): OutcomeDetail => ({
  lesson: 'camera', exercises, exercise, right, kind: exercise === 's' ? 'state' : exercise === 'c' ? 'choice' : 'entry',
  response: exercise === 's' ? 'met' : exercise === 'c' ? (right ? 'Mu' : 'T') : '1;0;0', answerKind: exercise === 'e' ? 'vector' : undefined, ...more,
});
const tell = (o: OutcomeDetail) => dispatchEvent(new CustomEvent(OUTCOME_EVENT, { detail: o }));
const clock = (() => { let t = Date.parse('2026-12-24T08:00:00Z'); return () => new Date((t += 1500)); })();

describe('the report to the LMS', () => {
  it('initialises, says incomplete, and after each outcome an interaction, the score, completion, success and a commit; completed and passed when all are done', () => {
    const { api, data, calls } = fakeLms();
    startScorm(api, [], clock);
    expect(calls).toEqual(['Initialize', 'cmi.completion_status=incomplete', 'Commit']);
    tell(outcome('c', false));
    expect(Object.fromEntries([...data].filter(([k]) => k.startsWith('cmi.interactions.0.')))).toMatchObject({
      'cmi.interactions.0.id': 'urn:transformations:camera:c', 'cmi.interactions.0.type': 'choice', 'cmi.interactions.0.learner_response': 'T', 'cmi.interactions.0.result': 'incorrect',
    });
    expect(data.get('cmi.interactions.0.timestamp')).toMatch(/^2026-12-24T08:00:0\d\.\d\dZ$/);
    expect([data.get('cmi.score.raw'), data.get('cmi.score.max'), data.get('cmi.score.scaled'), data.get('cmi.success_status')]).toEqual(['0', '3', '0', 'unknown']);
    expect(calls.at(-1)).toBe('Commit');
    tell(outcome('c', true));
    tell(outcome('e', false));
    tell(outcome('s', true));
    // all tried, two of three done: below the passing score (1 when the LMS gives none)
    expect([data.get('cmi.score.raw'), data.get('cmi.score.scaled'), data.get('cmi.completion_status'), data.get('cmi.success_status')]).toEqual(['2', '0.6666667', 'incomplete', 'failed']);
    tell(outcome('e', true));
    expect([data.get('cmi.score.raw'), data.get('cmi.score.scaled'), data.get('cmi.completion_status'), data.get('cmi.success_status')]).toEqual(['3', '1', 'completed', 'passed']);
    expect(data.get('cmi.interactions.4.type')).toBe('fill-in');
    expect(calls.filter((c) => c === 'Commit')).toHaveLength(1 + 5);
    dispatchEvent(new Event('pagehide'));
    dispatchEvent(new Event('pagehide'));
    expect(calls.slice(-3)).toEqual(['cmi.exit=normal', expect.stringMatching(/^cmi\.session_time=PT0H0M\d+\.\d\dS$/), 'Terminate']);
    tell(outcome('c', true)); // after Terminate: nothing
    expect(calls.at(-1)).toBe('Terminate');
  });

  it('passes at the LMS’s passing score; resumes what the LMS kept (done, tried, the interactions’ count); the outcomes told before it was loaded come first; suspends when incomplete', () => {
    const { api, data, calls } = fakeLms({
      'cmi.entry': 'resume', 'cmi.scaled_passing_score': '0.6', 'cmi.interactions._count': '2',
      'cmi.suspend_data': JSON.stringify({ v: 1, done: ['c'], tried: ['c', 'e'] }),
    });
    startScorm(api, [outcome('s', true)], clock);
    expect(data.get('cmi.interactions.2.id')).toBe('urn:transformations:camera:s');
    expect(data.get('cmi.interactions.2.type')).toBe('other');
    expect([data.get('cmi.score.raw'), data.get('cmi.success_status'), data.get('cmi.completion_status')]).toEqual(['2', 'passed', 'incomplete']);
    expect(JSON.parse(data.get('cmi.suspend_data')!)).toEqual({ v: 1, done: ['c', 's'], tried: ['c', 'e', 's'] });
    dispatchEvent(new Event('pagehide'));
    expect(calls).toContain('cmi.exit=suspend');
  });

  it('a new attempt ignores suspend data; broken or foreign suspend data is read as nothing; a refused Initialize reports nothing', () => {
    const fresh = fakeLms({ 'cmi.entry': 'ab-initio', 'cmi.suspend_data': JSON.stringify({ v: 1, done: exercises, tried: exercises }) });
    startScorm(fresh.api, [outcome('c', true)], clock);
    expect(fresh.data.get('cmi.score.raw')).toBe('1');
    expect(readKept('{not json')).toEqual({ done: [], tried: [] });
    expect(readKept(JSON.stringify({ v: 2, done: ['x'] }))).toEqual({ done: [], tried: [] });
    expect(readKept(JSON.stringify({ v: 1, done: ['x', 3], tried: 'y' }))).toEqual({ done: ['x'], tried: [] });
    const refused = fakeLms();
    refused.api.Initialize = () => 'false';
    startScorm(refused.api, [outcome('c', true)], clock);
    tell(outcome('c', true));
    expect(refused.calls).toEqual([]);
  });

  it('writes each answer in its interaction type’s format', () => {
    expect(interactionOf(outcome('c', true))).toEqual({ type: 'choice', response: 'Mu' });
    expect(interactionOf(outcome('s', true))).toEqual({ type: 'other', response: 'met' });
    expect(interactionOf(outcome('e', true, { answerKind: 'number', response: 'sqrt(3)/2' }))).toEqual({ type: 'numeric', response: '0.8660254' });
    expect(interactionOf(outcome('e', true, { answerKind: 'number', response: '-0,5' }))).toEqual({ type: 'numeric', response: '-0.5' });
    expect(interactionOf(outcome('e', true, { answerKind: 'quaternion', response: 'cos(15°);0;0;sin(15°)' }))).toEqual({ type: 'fill-in', response: 'cos(15°)[,]0[,]0[,]sin(15°)' });
    const m = Array.from({ length: 16 }, (_, k) => String(k % 5 === 0 ? 1 : 0)).join(';');
    expect(interactionOf(outcome('e', true, { answerKind: 'matrix', response: m }))).toEqual({ type: 'other', response: m });
  });

  it('writes numbers, times and durations as SCORM reads them', () => {
    expect([1e-9, -1e-9, 2 / 3, -12.5, 1e6, 0].map(scormDecimal)).toEqual(['0', '0', '0.6666667', '-12.5', '1000000', '0']);
    expect(scormTime(new Date('2026-12-24T08:09:10.123Z'))).toBe('2026-12-24T08:09:10.12Z');
    expect(scormDuration(3_723_456)).toBe('PT1H2M3.45S');
    expect(scormDuration(-5)).toBe('PT0H0M0.00S');
  });
});

describe('against scorm-again 3.4.3’s runtime', () => {
  it('every value the report sets is accepted (each answer kind’s interaction, the score, the statuses, the times)', () => {
    const runtime = new Scorm2004API({ logLevel: 5 });
    const refused: string[] = [];
    const api: ScormApi = {
      Initialize: (e) => runtime.Initialize(e),
      Terminate: (e) => runtime.Terminate(e),
      Commit: (e) => runtime.Commit(e),
      GetValue: (e) => runtime.GetValue(e),
      SetValue: (e, v) => {
        const r = runtime.SetValue(e, v);
        if (r !== 'true') refused.push(`${e}=${v}: ${runtime.GetLastError()}`);
        return r;
      },
      GetLastError: () => runtime.GetLastError(),
    };
    startScorm(api, [], clock);
    const m = Array.from({ length: 16 }, (_, k) => (k % 5 === 0 ? '1' : '0')).join(';');
    for (const o of [
      outcome('c', false), outcome('c', true), outcome('s', true),
      outcome('e', false, { answerKind: 'number', response: 'sqrt(3)/2' }), outcome('e', false, { answerKind: 'number', response: '1e-9' }),
      outcome('e', false, { answerKind: 'vector', response: '1;-0,5;pi/6' }), outcome('e', false, { answerKind: 'quaternion', response: 'cos(15°);0;0;sin(15°)' }),
      outcome('e', true, { answerKind: 'matrix', response: m }),
    ])
      tell(o);
    dispatchEvent(new Event('pagehide'));
    expect(refused).toEqual([]);
    expect((runtime.cmi.interactions.childArray as unknown as { type: string }[]).map((i) => i.type)).toEqual(['choice', 'choice', 'other', 'numeric', 'numeric', 'fill-in', 'fill-in', 'other']);
    expect([runtime.cmi.completion_status, runtime.cmi.success_status, runtime.cmi.score.scaled]).toEqual(['completed', 'passed', '1']);
    expect(runtime.isTerminated()).toBe(true); // (cmi.exit is write-only: its value was accepted, above)
  });
});

describe('the finder of API_1484_11', () => {
  type Win = { API_1484_11?: ScormApi; parent: Win; opener: Win | null };
  const win = (parent?: Win, api?: ScormApi): Win => {
    const w = { opener: null } as unknown as Win;
    w.parent = parent ?? w;
    if (api) w.API_1484_11 = api;
    return w;
  };
  const api = fakeLms().api;
  it('finds it in the window, up its parents, or up its opener’s; not on a window alone', () => {
    expect(findScormApi(win(undefined, api) as unknown as Window)).toBe(api);
    expect(findScormApi(win(win(win(undefined, api))) as unknown as Window)).toBe(api);
    const popup = win();
    popup.opener = win(win(undefined, api));
    expect(findScormApi(popup as unknown as Window)).toBe(api);
    expect(findScormApi(win(win()) as unknown as Window)).toBeNull();
  });
  it('passes a parent of another origin (reading it throws) and looks above it; stops after a bounded number of levels', () => {
    const lms = win(undefined, api);
    const foreign = win(lms);
    Object.defineProperty(foreign, 'API_1484_11', { get: () => { throw new DOMException('Blocked a frame', 'SecurityError'); } });
    expect(findScormApi(win(foreign) as unknown as Window)).toBe(api);
    let deep = win(undefined, api);
    for (let k = 0; k < FIND_LEVELS + 1; k++) deep = win(deep);
    expect(findScormApi(deep as unknown as Window)).toBeNull();
  });
});
