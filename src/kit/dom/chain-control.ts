/**
 * The chain control: an ordered list. Each step has its operation (a select) and its numbers
 * (fields named `<param>-<k>-<field>`, k from 1), buttons to move it up or down and to remove it,
 * and below the list a select and a button to add a step; focus follows the step moved.
 */
import type { Lang } from '../i18n';
import { fill } from '../i18n';
import { chainOp, type ChainSpec, type ChainStep } from '../params/chain-spec';
import type { ControlContext, ParamControl } from '../params/kind';
import { h } from './html';
import { buildNumberField, type NumberField } from './number-field';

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

/**
 * A chain as a list the keyboard can drive: every action is a button or a field, labelled with
 * the step's name (M1, M2…). A structural change (add, remove, move, change of kind) rebuilds the
 * list and puts the focus back on the same control of the step it concerns; typing a number
 * updates the value in place.
 */
/** `fit` brings a list of steps onto the chain's ranges (the kind's own fit, handed in by chain.ts). */
export function buildChainControl(
  spec: ChainSpec,
  ctx: ControlContext<readonly ChainStep[]>,
  fit: (steps: readonly ChainStep[]) => readonly ChainStep[],
): ParamControl<readonly ChainStep[]> {
  const { onChange } = ctx;
  let value = ctx.initial;
  let currentLang = ctx.lang;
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
  let fields: { field: NumberField; input: HTMLInputElement; error: HTMLElement; k: number; f: number }[] = [];

  const commit = (next: readonly ChainStep[]) => {
    value = fit(next);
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
      op.fields.forEach((field_, f) => {
        const inputId = `param-${spec.name}-${k + 1}-${field_.name}`;
        const setArg = (x: number) => value.map((s, j) => (j === k ? { op: s.op, args: s.args.map((a, i) => (i === f ? x : a)) } : s));
        const field = buildNumberField({
          attrs: {
            id: inputId, name: `${spec.name}-${k + 1}-${field_.name}`, class: 'control__number chain__number',
            'aria-label': `${name} ${field_.label[currentLang]}${field_.unit ? ` (${field_.unit})` : ''}`,
          },
          range: field_,
          lang: currentLang,
          unit: field_.unit === '°' ? '°' : '',
          fit: (x) => fit(setArg(x))[k]!.args[f]!,
          current: () => value[k]?.args[f] ?? field_.default,
          commit: (x) => commit(setArg(x)),
        });
        const input = field.input;
        const error = field.message;
        field.show(step.args[f]!);
        row.append(h('label', { class: 'control__component chain__field-label', for: inputId }, field_.label[currentLang]), input);
        if (field_.unit) row.append(h('span', { class: 'control__unit', 'aria-hidden': 'true' }, field_.unit));
        row.append(error);
        fields.push({ field, input, error, k, f });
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

  const control: ParamControl<readonly ChainStep[]> = {
    element,
    set(next) {
      const rebuild = !sameShape(next, value) || fields.length === 0;
      value = next;
      if (rebuild) render();
      else {
        for (const { field, k, f } of fields) field.show(value[k]!.args[f]!);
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
  control.setLang(ctx.lang);
  control.set(ctx.initial);
  return control;
}
