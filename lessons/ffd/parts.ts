/**
 * The FFD lesson's page parts (main-thread DOM, given the store by the kit):
 * - `bernsteinBars`: the probe's Bernstein weights B_l,i(r), B_m,j(s), B_n,k(t) as three rows of
 *   bars (data-matrix "Br", "Bs", "Bt" with their data-values), the selected point's bars marked;
 * - `pointKeys`: the keyboard's way to edit the lattice: choose the point (previous / next) and
 *   move it by a step along x, y, z, with buttons or, while the toolbar has focus, with keys
 *   (← → x, ↑ ↓ y, Page Up / Page Down z, [ ] the point). The keys it uses do not reach the
 *   kit's step keys (they are handled here first);
 * - `degreeNote`: when a degree changes, what became of the moved points (kept, or beyond the
 *   new degrees and ignored, or a preset recomputed), said in a polite live region.
 * All of them only read the model and write parameters through the store.
 */
import type { PageContext, PagePart } from '../../src/kit/lesson';
import { h, setAttr, setText } from '../../src/kit/dom/html';
import { formatNumber, listSeparator } from '../../src/kit/format';
import type { Lang } from '../../src/kit/i18n';
import type { FfdModel, FfdParams } from './lesson';
import { moveAt, onGrid, withMove } from './lattice';

type Ctx = PageContext<FfdModel, FfdParams>;

const SUB = '₀₁₂₃₄₅₆₇₈₉';

const sub = (s: string) => s.replace(/\d/g, (d) => SUB[Number(d)]!);

// ---------------------------------------------------------------- Bernstein bars

export const bernsteinBars: PagePart<FfdModel, FfdParams> = (ctx: Ctx) => {
  const title = h('h3', { class: 'ffd-bars__title', id: 'ffd-bars-title' });
  const rows = (['r', 's', 't'] as const).map((axis) => {
    const label = h('p', { class: 'ffd-bars__label' });
    const bars = h('div', { class: 'ffd-bars__bars', 'data-matrix': `B${axis}`, role: 'img' });
    return { axis, label, bars, row: h('div', { class: 'ffd-bars__row' }, label, bars) };
  });
  const element = h('section', { class: 'ffd-bars', 'aria-labelledby': 'ffd-bars-title' }, title, ...rows.map((r) => r.row));
  ctx.place(element, { afterPanel: 'rst' });
  let lang = ctx.lang;

  // what the bars were drawn from: a change that moves none of it (a step, the mesh) draws nothing
  let drawn = '';
  const show = (m: FfdModel) => {
    const from = JSON.stringify([lang, m.frame.l, m.frame.m, m.frame.n, m.rst, m.weights, m.selected]);
    if (from === drawn) return;
    drawn = from;
    setText(title, ctx.words('bars-title'));
    const degree = { r: m.frame.l, s: m.frame.m, t: m.frame.n };
    const index = { r: 'i', s: 'j', t: 'k' } as const;
    const selected = { r: m.selected[0], s: m.selected[1], t: m.selected[2] };
    const u = m.rst ? { r: m.rst[0], s: m.rst[1], t: m.rst[2] } : null;
    for (const row of rows) {
      const d = degree[row.axis];
      const w = m.weights ? m.weights[row.axis] : null;
      const at = u ? formatNumber(u[row.axis], 2, lang) : '—';
      setText(row.label, `${ctx.words(`bars-${row.axis}`)} B${sub(`${d}`)},${index[row.axis]}(${row.axis} = ${at})`);
      setAttr(row.bars, 'data-values', JSON.stringify(w ?? null));
      setAttr(row.bars, 'aria-label', w ? w.map((x, q) => `B${sub(`${d},${q}`)} = ${formatNumber(x, 2, lang)}`).join(', ') : '—');
      const count = d + 1;
      while (row.bars.children.length > count) row.bars.lastElementChild!.remove();
      while (row.bars.children.length < count) {
        row.bars.append(h('div', { class: 'ffd-bar' }, h('div', { class: 'ffd-bar__fill' }), h('span', { class: 'ffd-bar__value' }), h('span', { class: 'ffd-bar__index' })));
      }
      [...row.bars.children].forEach((bar, q) => {
        const x = w ? w[q]! : 0;
        const [fill, value, idx] = [...bar.children] as HTMLElement[];
        setAttr(fill!, 'style', `height: ${Math.round(x * 100)}%`);
        setText(value!, w ? formatNumber(x, 2, lang) : '—');
        setText(idx!, `${index[row.axis]} = ${q}`);
        setAttr(bar, 'class', q === selected[row.axis] ? 'ffd-bar is-selected' : 'ffd-bar');
      });
    }
  };
  show(ctx.model);
  return {
    update: (m) => show(m),
    setLang: (next: Lang) => {
      lang = next;
      show(ctx.store.get().model);
    },
  };
};

// ---------------------------------------------------------------- keyboard editing

/** How far one press moves the selected point (world units). */
export const KEY_STEP = 0.1;

export type KeyAction = 'x-' | 'x+' | 'y-' | 'y+' | 'z-' | 'z+' | 'previous' | 'next';

/** The key that does an action while the toolbar has focus, or null. */
export function keyToAction(key: string): KeyAction | null {
  const map: Record<string, KeyAction> = {
    ArrowLeft: 'x-', ArrowRight: 'x+', ArrowDown: 'y-', ArrowUp: 'y+', PageDown: 'z-', PageUp: 'z+', '[': 'previous', ']': 'next',
  };
  return map[key] ?? null;
}

/**
 * What an action changes: a move of the selected point by ±KEY_STEP along an axis (P), or the
 * previous / next point in the lattice's order, k fastest (select). Pure, for the tests.
 */
export function applyKeyAction(action: KeyAction, p: FfdParams): { P?: FfdParams['P']; select: [number, number, number] } {
  // the selected point, brought inside the degrees (as compute does)
  const [i, j, k] = [Math.min(p.select[0], p.l), Math.min(p.select[1], p.m), Math.min(p.select[2], p.n)];
  if (action === 'previous' || action === 'next') {
    const { l, n } = p, mm = p.m;
    const count = (l + 1) * (mm + 1) * (n + 1);
    const h0 = (i * (mm + 1) + j) * (n + 1) + k;
    const h1 = (h0 + (action === 'next' ? 1 : count - 1)) % count;
    const kk = h1 % (n + 1), ij = (h1 - kk) / (n + 1), jj = ij % (mm + 1);
    return { select: [(ij - jj) / (mm + 1), jj, kk] };
  }
  const axis = 'xyz'.indexOf(action[0]!);
  const d = [...moveAt(p.P, i, j, k)] as [number, number, number];
  d[axis] += action[1] === '+' ? KEY_STEP : -KEY_STEP;
  return { P: withMove(p.P, i, j, k, onGrid(d)), select: [i, j, k] };
}

export const pointKeys: PagePart<FfdModel, FfdParams> = (ctx: Ctx) => {
  const title = h('h2', { class: 'ffd-keys__title', id: 'ffd-keys-title' });
  const current = h('p', { class: 'ffd-keys__current', 'aria-live': 'polite' });
  const help = h('p', { class: 'ffd-keys__help', id: 'ffd-keys-help' });
  const button = (action: KeyAction) => h('button', { type: 'button', class: 'button ffd-keys__button', 'data-action': action });
  const buttons = (['previous', 'next', 'x-', 'x+', 'y-', 'y+', 'z-', 'z+'] as const).map(button);
  const toolbar = h('div', { class: 'ffd-keys__toolbar', role: 'toolbar', 'aria-labelledby': 'ffd-keys-title', 'aria-describedby': 'ffd-keys-help' }, ...buttons);
  const element = h('section', { class: 'ffd-keys', 'aria-labelledby': 'ffd-keys-title' }, title, current, toolbar, help);
  ctx.place(element, 'below-viewport');

  // What this part has set and the page has not drawn yet: keys pressed faster than the frames
  // build on it, not on the last drawn state (or a press would undo the one before it).
  let pending: Partial<FfdParams> | null = null;
  const act = (action: KeyAction) => {
    const patch = applyKeyAction(action, { ...ctx.store.get().params, ...pending });
    pending = { ...pending, ...patch } as Partial<FfdParams>;
    ctx.store.setParams(patch);
  };
  for (const b of buttons) b.addEventListener('click', () => act(b.dataset.action as KeyAction));
  toolbar.addEventListener('keydown', (e) => {
    if (e.ctrlKey || e.metaKey || e.altKey) return;
    const action = keyToAction(e.key);
    if (action === null) return;
    e.preventDefault(); // the kit's ← → (steps) leave a handled key alone
    act(action);
  });

  const words = () => {
    title.textContent = ctx.words('keys-title');
    help.textContent = ctx.words('keys-help');
    const step = formatNumber(KEY_STEP, 2, ctx.store.get().lang);
    for (const b of buttons) {
      const a = b.dataset.action as KeyAction;
      if (a === 'previous' || a === 'next') {
        b.textContent = ctx.words(`keys-${a}`);
      } else {
        b.textContent = `${a[0]} ${a[1] === '+' ? '+' : '−'}${step}`;
        b.setAttribute('aria-label', `${a[0]} ${a[1] === '+' ? '+' : '−'}${step}`);
      }
    }
  };
  const show = (m: FfdModel) => {
    const [i, j, k] = m.selected;
    const d = moveAt(m.moves, i, j, k);
    const lang = ctx.store.get().lang;
    const colon = lang === 'fr' ? '\u202f: ' : ': ';
    setText(current, `${ctx.words('keys-selected')}${colon}P${sub(`${i}${j}${k}`)}, d = (${d.map((x) => formatNumber(x, 2, lang)).join(listSeparator(lang))})`);
  };
  words();
  show(ctx.model);
  return {
    update: (m) => {
      pending = null; // drawn: the store's params now include it
      show(m);
    },
    setLang: () => (words(), show(ctx.store.get().model)),
  };
};

// ---------------------------------------------------------------- what a degree change did

/** The note a change of degrees deserves (its slot and the values it names), or null when the degrees did not change. */
export function degreeChange(before: { l: number; m: number; n: number }, p: FfdParams, m: FfdModel): { slot: string; values: Record<string, string> }[] | null {
  if (before.l === p.l && before.m === p.m && before.n === p.n) return null;
  const degrees = `l = ${p.l}, m = ${p.m}, n = ${p.n}`;
  if (p.preset !== 'custom') return [{ slot: 'degree-preset', values: { degrees } }];
  const notes: { slot: string; values: Record<string, string> }[] = [];
  if (m.ignored.length) notes.push({ slot: 'degree-ignored', values: { degrees, count: String(m.ignored.length), list: m.ignored.map((mv) => `P${sub(`${mv.i}${mv.j}${mv.k}`)}`).join(', ') } });
  if (m.moves.length) notes.push({ slot: 'degree-kept', values: { degrees, count: String(m.moves.length) } });
  if (!notes.length) notes.push({ slot: 'degree-none', values: { degrees } });
  return notes;
}

export const degreeNote: PagePart<FfdModel, FfdParams> = (ctx: Ctx) => {
  const note = h('p', { class: 'ffd-degree-note', 'aria-live': 'polite', hidden: true });
  ctx.place(note, 'after-controls');
  let before = { l: ctx.model.frame.l, m: ctx.model.frame.m, n: ctx.model.frame.n };
  let last: ReturnType<typeof degreeChange> = null;
  const render = () => {
    note.hidden = last === null;
    note.textContent = last ? last.map(({ slot, values }) => ctx.words(slot).replace(/\{(\w+)\}/g, (all, key: string) => values[key] ?? all)).join(' ') : '';
  };
  return {
    update(m, p) {
      const change = degreeChange(before, p, m);
      before = { l: p.l, m: p.m, n: p.n };
      if (change) {
        last = change;
        render();
      }
    },
    setLang: render,
  };
};
