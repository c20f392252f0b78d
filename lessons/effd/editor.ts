/**
 * The EFFD lesson's page parts: the control-point editor (choose i, j, k; move the point along
 * x, y, z by 0.05; put it back; the same from the keyboard while the editor has focus) and the
 * `twins` panel (data-matrix="twins", data-values the JSON list of the selected point's nodes
 * [i, j, k], itself included). They act only through the store: `select` and `P`.
 */
import type { PageContext, PagePartHandle } from '../../src/kit/lesson';
import { latticeMoveAt, withLatticeMove } from '../../src/kit/params';
import type { Vec3 } from '../../src/math/types';
import { setAttr, setText } from '../../src/kit/dom/html';
import { L, M, N } from './model';
import type { EffdModel, EffdParams } from './compute';

/** The size of one move from the editor (world units). */
export const EDITOR_STEP = 0.05;
const MAX: Vec3 = [L, M, N];
const AXES = ['i', 'j', 'k'] as const;
const COORDS = ['x', 'y', 'z'] as const;

const round = (x: number) => Math.round(x * 1000) / 1000 + 0;

function el<K extends keyof HTMLElementTagNameMap>(tag: K, attrs: Record<string, string> = {}, text?: string): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text !== undefined) e.textContent = text;
  return e;
}

/** The new selection after stepping index `axis` by ±1 (wrapping around its range). */
export function stepSelection(select: Vec3, axis: 0 | 1 | 2, by: 1 | -1): Vec3 {
  const s: [number, number, number] = [select[0], select[1], select[2]];
  s[axis] = (s[axis] + by + MAX[axis] + 1) % (MAX[axis] + 1);
  return s;
}

/** P after moving the selected point's handle by ±EDITOR_STEP along coordinate c (under its canonical node). */
export function movedBy(model: EffdModel, P: EffdParams['P'], c: 0 | 1 | 2, by: 1 | -1): EffdParams['P'] {
  const [i, j, k] = model.twins[0]!;
  const d = [...(latticeMoveAt(P, i, j, k) ?? [0, 0, 0])] as [number, number, number];
  d[c] = round(d[c] + by * EDITOR_STEP);
  return withLatticeMove(P, i, j, k, d);
}

export function editorPart(ctx: PageContext<EffdModel, EffdParams>): PagePartHandle<EffdModel, EffdParams> {
  const root = el('section', { class: 'effd-editor', tabindex: '0', 'aria-labelledby': 'effd-editor-title', 'aria-describedby': 'effd-editor-keys' });
  const title = el('h2', { id: 'effd-editor-title', class: 'effd-editor__title' });
  const name = el('span', { class: 'effd-editor__name', 'data-selected': '' });
  const selectGroup = el('div', { role: 'group', class: 'effd-editor__row' });
  const selectLabel = el('span', { class: 'effd-editor__label' });
  const moveGroup = el('div', { role: 'group', class: 'effd-editor__row' });
  const moveLabel = el('span', { class: 'effd-editor__label' });
  const reset = el('button', { type: 'button', class: 'effd-editor__reset', 'data-action': 'reset' });
  const keys = el('p', { id: 'effd-editor-keys', class: 'effd-editor__keys' });
  selectGroup.append(selectLabel);
  moveGroup.append(moveLabel);

  const state = () => ctx.store.get();
  // what this part asked for and the store has not drawn yet: two key presses within a frame add up
  let pending: { select?: Vec3; P?: EffdParams['P'] } = {};
  const select = (axis: 0 | 1 | 2, by: 1 | -1) => {
    pending.select = stepSelection(pending.select ?? state().params.select, axis, by);
    ctx.store.setParams({ select: pending.select });
  };
  const move = (c: 0 | 1 | 2, by: 1 | -1) => {
    pending.P = movedBy(state().model, pending.P ?? state().params.P, c, by);
    ctx.store.setParams({ P: pending.P });
  };
  const button = (text: string, action: string, label: string, run: () => void) => {
    const b = el('button', { type: 'button', 'data-action': action, 'aria-label': label }, text);
    b.addEventListener('click', run);
    return b;
  };
  const buttons: { b: HTMLButtonElement; label: () => string }[] = [];
  AXES.forEach((a, axis) => {
    for (const by of [-1, 1] as const) {
      const label = () => `${ctx.words('editor-select')} ${a} ${by < 0 ? '−' : '+'}1`;
      const b = button(`${a}${by < 0 ? '−' : '+'}`, `select-${a}${by < 0 ? '-' : '+'}`, label(), () => select(axis as 0 | 1 | 2, by));
      buttons.push({ b, label });
      selectGroup.append(b);
    }
  });
  COORDS.forEach((x, c) => {
    for (const by of [-1, 1] as const) {
      const label = () => `${ctx.words('editor-move')} ${x} ${by < 0 ? '−' : '+'}`;
      const b = button(`${x}${by < 0 ? '−' : '+'}`, `move-${x}${by < 0 ? '-' : '+'}`, label(), () => move(c as 0 | 1 | 2, by));
      buttons.push({ b, label });
      moveGroup.append(b);
    }
  });
  reset.addEventListener('click', () => {
    const [i, j, k] = state().model.twins[0]!;
    pending.P = withLatticeMove(pending.P ?? state().params.P, i, j, k, [0, 0, 0]);
    ctx.store.setParams({ P: pending.P });
  });
  root.addEventListener('keydown', (e) => {
    if (e.ctrlKey || e.metaKey || e.altKey || e.target !== root) return;
    const key = e.key.toLowerCase();
    const by = e.shiftKey ? -1 : 1;
    const s = AXES.indexOf(key as never), m = COORDS.indexOf(key as never);
    if (s >= 0) select(s as 0 | 1 | 2, by);
    else if (m >= 0) move(m as 0 | 1 | 2, by);
    else return;
    e.preventDefault();
  });
  title.append(document.createTextNode(''), name);
  root.append(title, selectGroup, moveGroup, reset, keys);

  // the twins panel
  const twins = el('section', { class: 'effd-twins', 'aria-labelledby': 'effd-twins-title' });
  const twinsTitle = el('h2', { id: 'effd-twins-title', class: 'effd-twins__title' });
  const list = el('ul', { class: 'effd-twins__list', 'data-matrix': 'twins' });
  twins.append(twinsTitle, list);

  const setWords = () => {
    title.firstChild!.textContent = `${ctx.words('editor-title')} `;
    selectLabel.textContent = ctx.words('editor-select');
    moveLabel.textContent = ctx.words('editor-move');
    reset.textContent = ctx.words('editor-reset');
    keys.textContent = ctx.words('editor-keys');
    twinsTitle.textContent = ctx.words('twins-title');
    for (const { b, label } of buttons) b.setAttribute('aria-label', label());
  };
  // written when the selection changes (not on every update: each write invalidates the page's style)
  let shownTwins: readonly (readonly [number, number, number])[] | null = null;
  const show = (model: EffdModel) => {
    const [i, j, k] = model.select;
    setText(name, `P${i},${j},${k}`);
    setAttr(name, 'data-selected', `${i},${j},${k}`);
    if (model.twins === shownTwins) return; // nodesOf gives the same list for the same handle
    shownTwins = model.twins;
    const values = JSON.stringify(model.twins);
    if (list.dataset.values !== values) {
      list.dataset.values = values;
      list.replaceChildren(...model.twins.map((n) => el('li', {}, `P${n[0]},${n[1]},${n[2]}`)));
    }
  };
  setWords();
  show(ctx.model);
  ctx.place(root, 'below-viewport');
  ctx.place(twins, { afterPanel: 'dPsel' });
  return {
    update: (model) => {
      pending = {};
      show(model);
    },
    setLang: () => setWords(),
  };
}
