// Presenting shows only the current step's panels (DESIGN.md, "The lecture hall"; src/kit/dom/present.ts):
// a panel that is current at no step would never be seen on a projector. For every lesson folder
// (the glob finds new ones), each panel names at least one step, every step it names exists, step
// ids are unique, and where the steps follow a choice parameter, its k-th option is step k.
import { describe, expect, it } from 'vitest';
import type { LessonSpec } from '../../../src/kit/lesson';
import type { ParamSpec } from '../../../src/kit/params';

const lessons = import.meta.glob<{ default: LessonSpec<readonly ParamSpec[], unknown> }>('../../../lessons/*/lesson.ts', { eager: true });

describe('every panel is current at some step (presenting shows no other)', () => {
  it('finds the lessons', () => expect(Object.keys(lessons).length).toBeGreaterThan(0));
  for (const { default: spec } of Object.values(lessons)) {
    it(`${spec.slug}: each panel's steps exist, and none is empty`, () => {
      const n = spec.steps.length;
      const never = spec.panels.filter((p) => !p.steps?.length).map((p) => p.name);
      expect(never, 'panels current at no step').toEqual([]);
      const outside = spec.panels.flatMap((p) => (p.steps ?? []).filter((k) => !Number.isInteger(k) || k < 0 || k >= n).map((k) => `${p.name}@${k}`));
      expect(outside, 'steps that do not exist').toEqual([]);
      const ids = spec.steps.map((s) => s.id);
      expect(new Set(ids).size).toBe(ids.length);
    });
    if (spec.stepsFollow) {
      it(`${spec.slug}: the steps are the options of "${spec.stepsFollow}", in order`, () => {
        const param = spec.params.find((p) => p.name === spec.stepsFollow) as { options?: readonly { value: string }[] } | undefined;
        expect(param?.options?.map((o) => o.value)).toEqual(spec.steps.map((s) => s.id));
      });
    }
  }
});
