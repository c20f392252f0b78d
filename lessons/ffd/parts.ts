/**
 * The FFD lesson's page parts (main-thread DOM, given the store by the kit):
 * - `bernsteinBars`: the probe's Bernstein weights B_l,i(r), B_m,j(s), B_n,k(t) as three rows of
 *   bars (data-matrix "Br", "Bs", "Bt" with their data-values), the selected point's bars marked;
 *   under the panel rst, and presenting a figure of the step that explains them;
 * - `pointEditor`: the kit's lattice editor (src/kit/dom/lattice-editor.ts, the same as EFFD's)
 *   on this lattice: every node of the box, in (i, j, k) order;
 * - `degreeNote`: when a degree changes, what became of the moved points (kept, or beyond the
 *   new degrees and ignored, or a preset recomputed), said in a polite live region.
 * All of them only read the model and write parameters through the store.
 */
import type { PageContext, PagePart } from '../../src/kit/lesson';
import { h, setAttr, setText } from '../../src/kit/dom/html';
import { latticeEditor } from '../../src/kit/dom/lattice-editor';
import { boxNodes, type LatticeNode } from '../../src/kit/lattice-keys';
import { formatNumber } from '../../src/kit/format';
import type { Lang } from '../../src/kit/i18n';
import { pluralCategory } from '../../src/kit/plural';
import { BERNSTEIN_STEP, type FfdModel, type FfdParams } from './lesson';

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
  // under the (r, s, t) panel (the prose says so); presenting, a figure of the weights' step, whose text names the bars
  ctx.place(element, { afterPanel: 'rst' }, { steps: [BERNSTEIN_STEP] });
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
      setText(row.label, `${ctx.words(`bars-${row.axis}`)} B${sub(`${d}`)},${index[row.axis]}(${row.axis}\u00a0=\u00a0${at})`);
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

// ---------------------------------------------------------------- the keyboard's editor

// the nodes of the last degrees asked for: the same list while the degrees stay
let nodes: { key: string; list: LatticeNode[] } = { key: '', list: [] };
const nodesOf = (m: FfdModel): LatticeNode[] => {
  const key = `${m.frame.l},${m.frame.m},${m.frame.n}`;
  if (nodes.key !== key) nodes = { key, list: boxNodes(m.frame.l, m.frame.m, m.frame.n) };
  return nodes.list;
};

export const pointEditor: PagePart<FfdModel, FfdParams> = latticeEditor<FfdModel, FfdParams>({
  selected: (m) => m.selected,
  displacement: (m) => m.selectedMove,
  order: nodesOf,
});

// ---------------------------------------------------------------- what a degree change did

/** The note a change of degrees deserves (its slot and the values it names), or null when the degrees did not change. */
export function degreeChange(before: { l: number; m: number; n: number }, p: FfdParams, m: FfdModel): { slot: string; values: Record<string, string> }[] | null {
  if (before.l === p.l && before.m === p.m && before.n === p.n) return null;
  const degrees = `l = ${p.l}, m = ${p.m}, n = ${p.n}`;
  if (p.preset !== 'custom') return [{ slot: 'degree-preset', values: { degrees } }];
  const notes: { slot: string; values: Record<string, string> }[] = [];
  // the slot of the count's plural form (a count ≥ 1 has the same form in French and English)
  const form = (n: number) => pluralCategory('en', n);
  if (m.ignored.length) {
    notes.push({ slot: `degree-ignored-${form(m.ignored.length)}`, values: { degrees, count: String(m.ignored.length), list: m.ignored.map((mv) => `P${sub(`${mv.i}${mv.j}${mv.k}`)}`).join(', ') } });
  }
  if (m.moves.length) notes.push({ slot: `degree-kept-${form(m.moves.length)}`, values: { degrees, count: String(m.moves.length) } });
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
