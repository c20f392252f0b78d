// The choice kind: only the options offered are values.
import { describe, expect, it } from 'vitest';
import { choice, choiceKind, choiceSpec } from '../../../../src/kit/params/choice';
import { paramOptions } from '../../../../src/kit/params';

const mode = choiceSpec('mode', { fr: 'mode', en: 'mode' }, {
  options: [{ value: 'parallel', label: { fr: 'p', en: 'p' } }, { value: 'perspective', label: { fr: 'q', en: 'q' } }],
  default: 'perspective',
});

describe('choiceKind', () => {
  it('reads and fits offered values, gives the default for others', () => {
    expect(choiceKind.read(mode, 'parallel')).toBe('parallel');
    expect(choiceKind.read(mode, 'Parallel')).toBeUndefined();
    expect(choiceKind.fit(mode, 'other')).toEqual({ value: 'perspective', status: 'invalid' });
    for (const o of mode.options) expect(choiceKind.fit(mode, choiceKind.read(mode, choiceKind.write(mode, o.value)))).toEqual({ value: o.value, status: 'ok' });
  });

  it('offers its options, in order, to whoever asks the kind (the store’s stepsFollow)', () => {
    expect(choiceKind.options!(mode)).toEqual(['parallel', 'perspective']);
    expect(paramOptions(choice('m', { fr: 'm', en: 'm' }, { options: mode.options, default: 'parallel' }))).toEqual(['parallel', 'perspective']);
  });

  it('prints its options’ French labels, as its own (the builder)', () => {
    const m = choice('m', { fr: 'mode :', en: 'mode:' }, { options: [{ value: 'a', label: { fr: "l'axe : x", en: 'axis: x' } }], default: 'a' });
    expect(m.label.fr).toBe('mode :');
    expect(m.options[0]!.label).toEqual({ fr: 'l’axe : x', en: 'axis: x' });
    expect(Object.isFrozen(m.options[0])).toBe(true);
  });

  it('refuses no options, empty or duplicate values', () => {
    expect(choiceKind.check({ ...mode, options: [] })).toMatch(/options/);
    expect(choiceKind.check({ ...mode, options: [mode.options[0]!, mode.options[0]!] })).toMatch(/distinct/);
    expect(choiceKind.check(mode)).toBeNull();
  });
});
