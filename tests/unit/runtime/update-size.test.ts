// Nothing large crosses on an update: a scene keeps its meshes (they are built once, in the
// worker) and the model a lesson sends on every change is small plain data. Measured with
// Node's v8 serializer, the structured-clone format postMessage uses.
import { serialize } from 'node:v8';
import { describe, expect, it } from 'vitest';
import { defaults, type ParamSpec } from '../../../src/kit/params';
import type { LessonSpec } from '../../../src/kit/lesson';
import type { ToHost } from '../../../src/runtime/host';

const lessons = import.meta.glob<{ default: LessonSpec<readonly ParamSpec[], unknown> }>('../../../lessons/*/lesson.ts', { eager: true });

/** The most an update message may weigh, structured-cloned. */
const MAX_UPDATE_BYTES = 16 * 1024;

describe('what crosses to the scene on an update', () => {
  it('finds the lessons', () => expect(Object.keys(lessons).length).toBeGreaterThanOrEqual(9));

  for (const mod of Object.values(lessons)) {
    const spec = mod.default;
    it(`${spec.slug}: the default model's update weighs at most 16 KB, as structured clone and as JSON`, () => {
      const computed = spec.compute(defaults(spec.params) as never);
      // what crosses: the scene's part of the model where the lesson declares one
      const model = spec.sceneModel ? spec.sceneModel(computed) : computed;
      const update: ToHost<unknown> = { type: 'update', model, step: spec.steps.length - 1, animate: true, rev: 1 };
      expect(serialize(update).byteLength).toBeLessThanOrEqual(MAX_UPDATE_BYTES);
      // (typed arrays spell out every index in JSON: an upper bound on any text form)
      expect(JSON.stringify(update).length).toBeLessThanOrEqual(MAX_UPDATE_BYTES);
    });
  }

  it('the measure sees a mesh-sized model', () => {
    const mesh = { positions: new Float32Array(3 * 2000) };
    expect(serialize({ type: 'update', model: mesh }).byteLength).toBeGreaterThan(MAX_UPDATE_BYTES);
  });
});
