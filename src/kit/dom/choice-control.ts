/** The control of a choice: a radio group (name = the parameter), one radio an option. */
import type { ControlContext, Label, ParamControl } from '../params/kind';
import { h } from './html';

/** Build a radio group for these options. */
export function buildChoiceControl<V extends string>(
  spec: { readonly name: string; readonly label: Label; readonly options: readonly { readonly value: V; readonly label: Label }[] },
  ctx: ControlContext<V>,
): ParamControl<V> {
  const legend = h('legend', { class: 'control__label' });
  const fieldset = h('fieldset', { class: 'control control--choice', 'data-param': spec.name }, legend);
  const texts: { text: HTMLElement; label: Label }[] = [];
  const radios = spec.options.map((opt) => {
    const input = h('input', { type: 'radio', name: spec.name, value: opt.value, id: `param-${spec.name}-${opt.value}` });
    input.addEventListener('change', () => input.checked && ctx.onChange(opt.value));
    const text = h('span');
    fieldset.append(h('label', { class: 'control__radio', for: input.id }, input, text));
    texts.push({ text, label: opt.label });
    return input;
  });
  const control: ParamControl<V> = {
    element: fieldset,
    set: (v) => radios.forEach((r) => (r.checked = r.value === v)),
    setLang(l) {
      legend.textContent = spec.label[l];
      for (const t of texts) t.text.textContent = t.label[l];
    },
  };
  control.setLang(ctx.lang);
  control.set(ctx.initial);
  return control;
}
