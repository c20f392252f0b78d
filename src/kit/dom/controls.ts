/**
 * The parameter controls, one a parameter, in declaration order: each is built by its kind's
 * module (params/registry.ts): a labelled range beside a number field for a number, one pair a
 * component for a vector or quaternion, a radio group for a choice, an editable list for a chain.
 */
import type { Lang } from '../i18n';
import type { ParamSpec, ParamValue } from '../params';
import type { ParamControl } from '../params/kind';
import { kindOf } from '../params/registry';
import { h } from './html';

export interface Controls {
  readonly element: HTMLElement;
  /** Show these values (without reporting them back); parameters not named keep theirs. */
  set(values: Readonly<Record<string, ParamValue>>): void;
  setLang(lang: Lang): void;
}

/** Build every parameter's control; `onChange(name, value)` reports a valid value the learner chose. */
export function buildControls(
  specs: readonly ParamSpec[],
  initial: Readonly<Record<string, ParamValue>>,
  lang: Lang,
  onChange: (name: string, value: ParamValue) => void,
): Controls {
  const element = h('div', { class: 'controls__list' });
  const controls = new Map<string, ParamControl<ParamValue>>();
  for (const spec of specs) {
    const control = kindOf(spec).control(spec as never, {
      initial: initial[spec.name] as never,
      lang,
      onChange: (value: ParamValue) => onChange(spec.name, value),
    }) as ParamControl<ParamValue>;
    controls.set(spec.name, control);
    element.append(control.element);
  }
  return {
    element,
    set(values) {
      for (const [name, value] of Object.entries(values)) controls.get(name)?.set(value);
    },
    setLang(l) {
      for (const c of controls.values()) c.setLang(l);
    },
  };
}
