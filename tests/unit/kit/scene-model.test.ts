// The 3D view runs in a worker: every lesson's model crosses to it by postMessage, so it must be
// plain data (no functions, no class instances), and what arrives must equal what was sent.
import { describe, expect, it } from 'vitest';
import { defaults, type ParamSpec } from '../../../src/kit/params';
import type { LessonSpec } from '../../../src/kit/lesson';

const lessons = import.meta.glob<{ default: LessonSpec<readonly ParamSpec[], unknown> }>('../../../lessons/*/lesson.ts', { eager: true });

/** The path of the first value in `v` that is not plain data, or null. */
function notPlain(v: unknown, path = 'model'): string | null {
  if (v === null || ['number', 'string', 'boolean', 'undefined'].includes(typeof v)) return null;
  if (typeof v === 'function' || typeof v === 'symbol' || typeof v === 'bigint') return `${path} (${typeof v})`;
  if (ArrayBuffer.isView(v)) return null;
  if (Array.isArray(v)) {
    for (let k = 0; k < v.length; k++) {
      const bad = notPlain(v[k], `${path}[${k}]`);
      if (bad) return bad;
    }
    return null;
  }
  const proto = Object.getPrototypeOf(v);
  if (proto !== Object.prototype && proto !== null) return `${path} (an instance of ${proto?.constructor?.name})`;
  for (const [k, x] of Object.entries(v as object)) {
    const bad = notPlain(x, `${path}.${k}`);
    if (bad) return bad;
  }
  return null;
}

describe('every lesson model is plain data, as the scene worker receives it', () => {
  it('finds the lessons', () => expect(Object.keys(lessons).length).toBeGreaterThanOrEqual(6));
  for (const [path, mod] of Object.entries(lessons)) {
    const spec = mod.default;
    it(`${spec.slug}: the default model survives structuredClone unchanged`, () => {
      const computed = spec.compute(defaults(spec.params) as never);
      const model = spec.sceneModel ? spec.sceneModel(computed) : computed;
      expect(notPlain(model), path).toBeNull();
      expect(structuredClone(model)).toEqual(model);
    });
  }

  it('the check itself refuses functions and class instances', () => {
    expect(notPlain({ a: [1, { f: () => 1 }] })).toBe('model.a[1].f (function)');
    expect(notPlain({ d: new Date(0) })).toBe('model.d (an instance of Date)');
    expect(notPlain({ t: new Float64Array(3), s: 'x', n: null })).toBeNull();
  });
});
