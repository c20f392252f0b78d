/**
 * The parameter controls: for a number, a labelled range (name = the parameter) beside a
 * number field; for a choice, a radio group; for a vector or quaternion, one pair a component.
 * A typed value that is not valid is shown as an error next to the field while the last valid
 * value stays in use. A chain is an ordered list: each step has its operation (a select) and its
 * numbers (fields named `<param>-<k>-<field>`, k from 1), buttons to move it up or down and to
 * remove it, and below the list a select and a button to add a step; focus follows the step moved.
 */
import type { Lang } from '../i18n';
import { formatForInput } from '../format';
import { fill } from '../i18n';
import { chainOp, clampValue, type ChainSpec, type ChainStep, type ParamSpec, type ParamValue } from '../params';
import { h } from './html';

export interface Controls {
  readonly element: HTMLElement;
  /** Show these values (without reporting them back); parameters not named keep theirs. */
  set(values: Readonly<Record<string, ParamValue>>): void;
  setLang(lang: Lang): void;
}

type Scalar = { min: number; max: number; step: number };

const unitOf = (spec: ParamSpec): string => (spec.kind === 'angle' ? '°' : spec.kind === 'length' ? spec.unit : '');

function scalarRange(spec: ParamSpec, k: number): Scalar {
  switch (spec.kind) {
    case 'angle':
    case 'length':
      return { min: spec.min, max: spec.max, step: spec.step };
    case 'integer':
      return { min: spec.min, max: spec.max, step: 1 };
    case 'vec3':
    case 'quaternion':
      return { min: spec.min[k]!, max: spec.max[k]!, step: spec.step };
    default:
      throw new Error('not a numeric parameter');
  }
}

const componentNames = { vec3: ['x', 'y', 'z'], quaternion: ['q0', 'q1', 'q2', 'q3'] } as const;

export function buildControls(
  specs: readonly ParamSpec[],
  initial: Readonly<Record<string, ParamValue>>,
  lang: Lang,
  onChange: (name: string, value: ParamValue) => void,
  invalidText: (lang: Lang) => string,
): Controls {
  const element = h('div', { class: 'controls__list' });
  const setters: ((v: ParamValue) => void)[] = [];
  const labelSetters: ((lang: Lang) => void)[] = [];
  let current = { ...initial };

  for (const spec of specs) {
    const id = `param-${spec.name}`;
    if (spec.kind === 'chain') {
      const chainControl = buildChainControl(spec, initial[spec.name] as readonly ChainStep[], lang, (v) => {
        current = { ...current, [spec.name]: v };
        onChange(spec.name, v);
      }, invalidText);
      setters.push((v) => chainControl.set(v as readonly ChainStep[]));
      labelSetters.push(chainControl.setLang);
      element.append(chainControl.element);
      continue;
    }
    if (spec.kind === 'choice') {
      const legend = h('legend', { class: 'control__label' });
      const fieldset = h('fieldset', { class: 'control control--choice', 'data-param': spec.name }, legend);
      const radios = spec.options.map((opt) => {
        const input = h('input', { type: 'radio', name: spec.name, value: opt.value, id: `${id}-${opt.value}` });
        input.addEventListener('change', () => input.checked && onChange(spec.name, opt.value));
        const text = h('span');
        fieldset.append(h('label', { class: 'control__radio', for: input.id }, input, text));
        labelSetters.push((l) => (text.textContent = opt.label[l]));
        return input;
      });
      labelSetters.push((l) => (legend.textContent = spec.label[l]));
      setters.push((v) => radios.forEach((r) => (r.checked = r.value === v)));
      element.append(fieldset);
      continue;
    }

    const components = spec.kind === 'vec3' || spec.kind === 'quaternion' ? componentNames[spec.kind] : [null];
    const wrapper =
      components.length > 1
        ? h('fieldset', { class: 'control control--vector', 'data-param': spec.name })
        : h('div', { class: 'control', 'data-param': spec.name });
    const title = components.length > 1 ? h('legend', { class: 'control__label' }) : h('label', { class: 'control__label', for: id });
    wrapper.append(title);
    labelSetters.push((l) => (title.textContent = spec.label[l]));

    const pairs = components.map((component, k) => {
      // what the learner reads: a quaternion's own letter with a subscript (p₀ … p₃); `name=` keeps p-q0 …
      const shown = component && spec.kind === 'quaternion' ? `${spec.name}${'₀₁₂₃'[k]}` : component;
      const r = scalarRange(spec, k);
      const rangeId = component ? `${id}-${component}` : id;
      const range = h('input', {
        type: 'range', id: rangeId, name: component ? `${spec.name}-${component}` : spec.name,
        min: r.min, max: r.max, step: r.step, class: 'control__range',
      });
      const number = h('input', {
        type: 'number', min: r.min, max: r.max, step: r.step, class: 'control__number', inputmode: 'decimal',
        'data-param-number': spec.name,
      });
      const error = h('span', { class: 'control__error', 'aria-live': 'polite' });
      const row = h('div', { class: 'control__inputs' });
      if (component) {
        const compLabel = h('label', { class: 'control__component', for: rangeId }, shown!);
        row.append(compLabel);
      }
      row.append(range, number);
      if (unitOf(spec)) row.append(h('span', { class: 'control__unit', 'aria-hidden': 'true' }, unitOf(spec)));
      row.append(error);
      wrapper.append(row);
      labelSetters.push((l) => {
        const base = spec.label[l] + (shown ? ` ${shown}` : '');
        number.setAttribute('aria-label', `${base}${unitOf(spec) ? ` (${unitOf(spec)})` : ''}`);
      });

      const commit = (x: number, from: 'range' | 'number', final: boolean) => {
        const cur = current[spec.name]!;
        let next: ParamValue;
        if (component) {
          const arr = [...(cur as readonly number[])];
          arr[k] = x;
          next = arr as unknown as ParamValue;
        } else next = x;
        const clamped = clampValue(spec, next as never) as ParamValue;
        const outOfRange = JSON.stringify(clamped) !== JSON.stringify(next);
        if (from === 'number' && outOfRange && !final) return; // wait until the learner finishes typing
        error.textContent = '';
        number.removeAttribute('aria-invalid');
        current = { ...current, [spec.name]: clamped };
        onChange(spec.name, clamped);
        if (final || from === 'range') show(clamped);
      };

      range.addEventListener('input', () => commit(Number(range.value), 'range', false));
      number.addEventListener('input', () => {
        const x = number.value.trim() === '' ? NaN : Number(number.value);
        if (Number.isFinite(x)) commit(x, 'number', false);
      });
      number.addEventListener('change', () => {
        const x = number.value.trim() === '' ? NaN : Number(number.value);
        if (Number.isFinite(x)) commit(x, 'number', true);
        else {
          // keep the last valid value, say why, and leave the text for the learner to fix
          error.textContent = invalidText(currentLang);
          number.setAttribute('aria-invalid', 'true');
        }
      });
      number.addEventListener('blur', () => {
        if (number.getAttribute('aria-invalid') !== 'true') show(current[spec.name]!);
      });

      const show = (v: ParamValue) => {
        const x = component ? (v as readonly number[])[k]! : (v as number);
        range.value = String(x);
        if (document.activeElement !== number || number.getAttribute('aria-invalid') !== 'true') number.value = formatForInput(x);
      };
      return show;
    });
    setters.push((v) => pairs.forEach((show) => show(v)));
    element.append(wrapper);
  }

  let currentLang = lang;
  const setLang = (l: Lang) => {
    currentLang = l;
    labelSetters.forEach((f) => f(l));
  };
  const set = (values: Readonly<Record<string, ParamValue>>) => {
    current = { ...current, ...values };
    specs.forEach((spec, k) => {
      if (spec.name in values) setters[k]!(values[spec.name]!);
    });
  };
  setLang(lang);
  set(initial);
  return { element, set, setLang };
}

// ---------------------------------------------------------------------------------------
// The chain control

/** The chain control's own words (the kit's dictionary, i18n.ts, holds the page's). */
const chainWords = {
  fr: {
    op: 'Type de {item}', up: 'Monter {item}', down: 'Descendre {item}', remove: 'Retirer {item}',
    newStep: 'Nouvelle étape', add: 'Ajouter', empty: 'Aucune étape.', full: 'Au plus {max} étapes.',
    moved: '{item} est maintenant {to}.', added: '{item} ajoutée.', removed: '{item} retirée.',
  },
  en: {
    op: 'Kind of {item}', up: 'Move {item} up', down: 'Move {item} down', remove: 'Remove {item}',
    newStep: 'New step', add: 'Add', empty: 'No step.', full: 'At most {max} steps.',
    moved: '{item} is now {to}.', added: '{item} added.', removed: '{item} removed.',
  },
} as const satisfies Record<Lang, Record<string, string>>;

interface ChainControl {
  readonly element: HTMLElement;
  set(value: readonly ChainStep[]): void;
  setLang(lang: Lang): void;
}

/**
 * A chain as a list the keyboard can drive: every action is a button or a field, labelled with
 * the step's name (M1, M2…). A structural change (add, remove, move, change of kind) rebuilds the
 * list and puts the focus back on the same control of the step it concerns; typing a number
 * updates the value in place.
 */
function buildChainControl(
  spec: ChainSpec,
  initial: readonly ChainStep[],
  lang: Lang,
  onChange: (value: readonly ChainStep[]) => void,
  invalidText: (lang: Lang) => string,
): ChainControl {
  let value = initial;
  let currentLang = lang;
  const legend = h('legend', { class: 'control__label' });
  const list = h('ol', { class: 'chain__list' });
  const empty = h('p', { class: 'chain__empty' });
  const announce = h('p', { class: 'visually-hidden', 'aria-live': 'polite' });
  const newOp = h('select', { class: 'chain__select', id: `param-${spec.name}-new`, name: `${spec.name}-new` });
  const newOpLabel = h('label', { class: 'chain__new-label', for: newOp.id });
  const addButton = h('button', { type: 'button', class: 'button button--quiet chain__add', 'data-chain-action': 'add' });
  const full = h('span', { class: 'chain__full' });
  const footer = h('div', { class: 'control__inputs chain__footer' }, newOpLabel, newOp, addButton, full);
  const element = h('fieldset', { class: 'control control--chain', 'data-param': spec.name }, legend, list, empty, footer, announce);
  const itemName = (k: number) => `${spec.prefix}${k + 1}`;
  // The numbers shown per step and field, to update them in place while the structure stays.
  let fields: { input: HTMLInputElement; error: HTMLElement; k: number; f: number }[] = [];

  const commit = (next: readonly ChainStep[]) => {
    value = clampValue(spec, next);
    onChange(value);
  };

  /** Rebuild the list; then focus the control `focus` names (`<action>` of step k), if any. */
  const render = (focus?: { k: number; action: string }) => {
    const words = chainWords[currentLang];
    list.replaceChildren();
    fields = [];
    value.forEach((step, k) => {
      const op = chainOp(spec, step.op)!;
      const name = itemName(k);
      const opSelect = h('select', { class: 'chain__select', name: `${spec.name}-${k + 1}-op`, 'data-chain-action': 'op', 'aria-label': fill(words.op, { item: name }) },
        ...spec.ops.map((o) => h('option', { value: o.id, selected: o.id === step.op }, `${o.id} — ${o.label[currentLang]}`)));
      opSelect.addEventListener('change', () => {
        const chosen = chainOp(spec, opSelect.value)!;
        commit(value.map((s, j) => (j === k ? { op: chosen.id, args: chosen.fields.map((f) => f.default) } : s)));
        render({ k, action: 'op' });
      });
      const row = h('div', { class: 'control__inputs chain__fields' });
      op.fields.forEach((field, f) => {
        const inputId = `param-${spec.name}-${k + 1}-${field.name}`;
        const input = h('input', {
          type: 'number', id: inputId, name: `${spec.name}-${k + 1}-${field.name}`, class: 'control__number chain__number',
          min: field.min, max: field.max, step: field.step, inputmode: 'decimal',
          'aria-label': `${name} ${field.label[currentLang]}${field.unit ? ` (${field.unit})` : ''}`,
        });
        input.value = formatForInput(step.args[f]!);
        const error = h('span', { class: 'control__error', 'aria-live': 'polite' });
        const setArg = (x: number) => value.map((s, j) => (j === k ? { op: s.op, args: s.args.map((a, i) => (i === f ? x : a)) } : s));
        const read = () => (input.value.trim() === '' ? NaN : Number(input.value));
        input.addEventListener('input', () => {
          const x = read();
          if (!Number.isFinite(x)) return;
          const next = setArg(x);
          // wait until the learner finishes typing a value out of range
          if (JSON.stringify(clampValue(spec, next)) !== JSON.stringify(next)) return;
          error.textContent = '';
          input.removeAttribute('aria-invalid');
          commit(next);
        });
        input.addEventListener('change', () => {
          const x = read();
          if (Number.isFinite(x)) {
            error.textContent = '';
            input.removeAttribute('aria-invalid');
            commit(setArg(x));
            input.value = formatForInput(value[k]!.args[f]!);
          } else {
            error.textContent = invalidText(currentLang);
            input.setAttribute('aria-invalid', 'true');
          }
        });
        input.addEventListener('blur', () => {
          if (input.getAttribute('aria-invalid') !== 'true' && value[k]) input.value = formatForInput(value[k]!.args[f]!);
        });
        row.append(h('label', { class: 'control__component chain__field-label', for: inputId }, field.label[currentLang]), input);
        if (field.unit) row.append(h('span', { class: 'control__unit', 'aria-hidden': 'true' }, field.unit));
        row.append(error);
        fields.push({ input, error, k, f });
      });
      const button = (action: 'up' | 'down' | 'remove', glyph: string, disabled: boolean, run: () => { k: number; action: string; say: string }) => {
        const b = h('button', { type: 'button', class: 'button button--quiet chain__button', 'data-chain-action': action, 'aria-label': fill(words[action], { item: name }), title: fill(words[action], { item: name }), disabled }, glyph);
        b.addEventListener('click', () => {
          const target = run();
          render(target);
          announce.textContent = target.say;
        });
        return b;
      };
      const swap = (a: number, b: number) => value.map((s, j) => (j === a ? value[b]! : j === b ? value[a]! : s));
      const tools = h('div', { class: 'chain__tools' },
        button('up', '↑', k === 0, () => {
          commit(swap(k, k - 1));
          return { k: k - 1, action: 'up', say: fill(words.moved, { item: name, to: itemName(k - 1) }) };
        }),
        button('down', '↓', k === value.length - 1, () => {
          commit(swap(k, k + 1));
          return { k: k + 1, action: 'down', say: fill(words.moved, { item: name, to: itemName(k + 1) }) };
        }),
        button('remove', '✕', value.length <= spec.min, () => {
          commit(value.filter((_, j) => j !== k));
          return { k: Math.min(k, value.length - 1), action: 'remove', say: fill(words.removed, { item: name }) };
        }),
      );
      const head = h('div', { class: 'chain__head' }, h('span', { class: 'chain__name', 'aria-hidden': 'true' }, name), opSelect, tools);
      list.append(h('li', { class: 'chain__item', 'data-chain-index': k + 1 }, head, row));
    });
    empty.textContent = value.length === 0 ? words.empty : '';
    empty.hidden = value.length > 0;
    addButton.disabled = value.length >= spec.max;
    full.textContent = value.length >= spec.max ? fill(words.full, { max: spec.max }) : '';
    if (focus) {
      const item = list.children[focus.k] as HTMLElement | undefined;
      const wanted = item?.querySelector<HTMLElement>(`[data-chain-action="${focus.action}"]:not(:disabled)`);
      // a button that became disabled (moved to the end): the step's kind instead; no step left: Add
      (wanted ?? item?.querySelector<HTMLElement>('[data-chain-action="op"]') ?? addButton).focus();
    }
  };

  addButton.addEventListener('click', () => {
    const op = chainOp(spec, newOp.value) ?? spec.ops[0]!;
    commit([...value, { op: op.id, args: op.fields.map((f) => f.default) }]);
    render({ k: value.length - 1, action: 'op' });
    announce.textContent = fill(chainWords[currentLang].added, { item: itemName(value.length - 1) });
  });

  const sameShape = (a: readonly ChainStep[], b: readonly ChainStep[]) => a.length === b.length && a.every((s, k) => s.op === b[k]!.op);

  return {
    element,
    set(next) {
      const rebuild = !sameShape(next, value) || fields.length === 0;
      value = next;
      if (rebuild) render();
      else {
        for (const { input, k, f } of fields) {
          if (document.activeElement === input && input.getAttribute('aria-invalid') === 'true') continue;
          input.value = formatForInput(value[k]!.args[f]!);
        }
      }
    },
    setLang(l) {
      currentLang = l;
      legend.textContent = spec.label[l];
      newOpLabel.textContent = chainWords[l].newStep;
      addButton.textContent = chainWords[l].add;
      const chosen = newOp.value;
      newOp.replaceChildren(...spec.ops.map((o) => h('option', { value: o.id, selected: o.id === chosen }, `${o.id} — ${o.label[l]}`)));
      render();
    },
  };
}
