/**
 * Hamilton's multiplication table as a keyboard-operable grid (page DOM, main thread).
 * Row = left factor, column = right factor; each cell shows e_r e_c (from hamilton.ts) and the
 * term p_r q_c it adds to pq with the current numbers. Picking a cell (click, or the arrow keys,
 * Home and End inside the grid) shows its rule, lights up the four cells that land on the same
 * unit, outlines the mirror cell (e_c e_r, which is what qp uses), and writes that component of
 * pq and of qp as sums of those cells.
 * It holds no lesson state: it reads p, q, pq and qp from the model the kit computed.
 */
import { formatNumber, MINUS } from '../../src/kit/format';
import { fill, type Lang } from '../../src/kit/i18n';
import { h } from '../../src/kit/dom/html';
import type { Quat } from '../../src/math/types';
import { cellsOf, ruleOf, TABLE, term, UNIT_NAMES, unitText, type Unit, type UnitProduct } from './hamilton';

export interface HamiltonTable {
  readonly element: HTMLElement;
  update(p: Quat, q: Quat, pq: Quat, qp: Quat, lang: Lang): void;
}

// The table's words are slots of the lesson's text (`table-…`, listed in lesson.ts's `partSlots`).

const SUB = ['₀', '₁', '₂', '₃'];
/** A term in a cell of the grid, with its sign: written as the live panels write numbers (a decimal comma in French). */
const signed = (x: number, lang: Lang | null) => (x < 0 ? formatNumber(x, 2, lang ?? undefined) : `+${formatNumber(x, 2, lang ?? undefined)}`);

/** In the order of the cycle i → j → k: ij, jk, ki. */
const inCycle = (r: Unit, c: Unit) => (c - r + 3) % 3 === 1;

/** The terms of one component as a sum: `+p₀q₃ + p₃q₀ + p₁q₂ − p₂q₁` with their values. */
function sumText(a: Quat, b: Quat, unit: Unit, la: string, lb: string, num: (x: number) => string): { terms: string; values: string; total: number } {
  const cells = cellsOf(unit);
  let total = 0;
  const names: string[] = [];
  const values: string[] = [];
  cells.forEach(([r, c], k) => {
    const t = term(a, b, r, c);
    total += t.value;
    const sign = TABLE[r]![c]!.sign;
    const name = `${la}${SUB[r]}${lb}${SUB[c]}`;
    names.push(k === 0 ? (sign < 0 ? `${MINUS}${name}` : name) : `${sign < 0 ? MINUS : '+'} ${name}`);
    values.push(k === 0 ? num(t.value) : `${t.value < 0 ? MINUS : '+'} ${num(Math.abs(t.value))}`);
  });
  return { terms: names.join(' '), values: values.join(' '), total };
}

/**
 * Build the table; `words(slot)` reads a slot of the lesson's text in the language shown (the
 * page part's context), `markComponent(entries)` marks the component a cell lands on (data-entry,
 * 1-based) in the live pq and qp panels, through the kit.
 */
export function createHamiltonTable(words: (slot: string) => string, markComponent: (entries: readonly number[]) => void): HamiltonTable {
  let lang: Lang | null = null;
  let selected: [Unit, Unit] = [1, 2];
  let latest: { p: Quat; q: Quat; pq: Quat; qp: Quat } | null = null;

  const heading = h('h2', { class: 'section-title', id: 'qa-table-heading' });
  const hint = h('p', { class: 'qa-note', id: 'qa-table-hint' });
  const caption = h('caption', { class: 'visually-hidden' });
  const corner = h('th', { scope: 'col', role: 'columnheader', class: 'qa-table__corner' });
  const headRow = h('tr', { role: 'row' }, corner, ...UNIT_NAMES.map((n) => h('th', { scope: 'col', role: 'columnheader' }, n)));
  const cells: HTMLTableCellElement[][] = [];
  const tbody = h('tbody');
  for (let r = 0; r < 4; r++) {
    const row = h('tr', { role: 'row' }, h('th', { scope: 'row', role: 'rowheader' }, UNIT_NAMES[r]!));
    cells.push([]);
    for (let c = 0; c < 4; c++) {
      const product = TABLE[r]![c]!;
      const td = h(
        'td',
        { role: 'gridcell', tabindex: -1, 'aria-selected': 'false', 'data-cell': `${r}-${c}`, 'data-unit': product.unit, class: product.sign < 0 ? 'is-negative' : '' },
        // read aloud as "i × j = k, +0.50": the visible glyphs, with the factors in hidden text
        h('span', { class: 'visually-hidden' }, `${UNIT_NAMES[r]} × ${UNIT_NAMES[c]} = `),
        h('span', { class: 'qa-cell__unit' }, unitText(product)),
        h('span', { class: 'visually-hidden' }, ', '),
        h('span', { class: 'qa-cell__term' }),
      );
      td.addEventListener('click', () => select([r as Unit, c as Unit], true));
      cells[r]!.push(td);
      row.append(td);
    }
    tbody.append(row);
  }
  const grid = h('table', { class: 'qa-table', role: 'grid', 'aria-describedby': hint.id }, caption, h('thead', {}, headRow), tbody);
  grid.addEventListener('keydown', (e) => {
    const [r, c] = selected;
    const moves: Record<string, [number, number]> = {
      ArrowRight: [r, c + 1], ArrowLeft: [r, c - 1], ArrowDown: [r + 1, c], ArrowUp: [r - 1, c],
      Home: [e.ctrlKey ? 0 : r, 0], End: [e.ctrlKey ? 3 : r, 3],
    };
    const to = moves[e.key];
    if (!to) return;
    // inside the grid the arrows move between cells (not the lesson's steps)
    e.preventDefault();
    e.stopPropagation();
    select([Math.max(0, Math.min(3, to[0])) as Unit, Math.max(0, Math.min(3, to[1])) as Unit], true);
  });

  const rule = h('p', { class: 'qa-detail__rule' });
  const contribution = h('p', { class: 'qa-detail__term' });
  const sumPq = h('p', { class: 'qa-detail__sum qa-detail__sum--pq' });
  const sumQp = h('p', { class: 'qa-detail__sum qa-detail__sum--qp' });
  const note = h('p', { class: 'qa-note' });
  const detail = h('div', { class: 'qa-detail', id: 'qa-table-detail' }, rule, contribution, sumPq, sumQp, note);
  // said once per pick (not on every slider tick): the rule and the cell's term
  const announce = h('p', { class: 'visually-hidden', 'aria-live': 'polite' });
  const element = h('section', { class: 'controls qa-hamilton', id: 'qa-hamilton', 'aria-labelledby': heading.id }, heading, hint, h('div', { class: 'qa-table__scroll' }, grid), detail, announce);

  function select(cell: [Unit, Unit], focus: boolean): void {
    selected = cell;
    render();
    if (focus) cells[cell[0]]![cell[1]]!.focus();
    announce.textContent = `${rule.textContent} ${contribution.textContent}`;
  }

  // the grid's marks, the rule and the marked component change with the pick and the language only
  let shownPick: string | null = null;
  function render(): void {
    const [r, c] = selected;
    const product = TABLE[r]![c]!;
    const mirror = TABLE[c]![r]!;
    const pick = `${r}-${c}-${lang}`;
    if (shownPick !== pick) {
      shownPick = pick;
      renderPick(r, c, product, mirror);
    }
    renderNumbers(r, c, product);
  }

  function renderPick(r: Unit, c: Unit, product: UnitProduct, mirror: UnitProduct): void {
    const same = new Set(cellsOf(product.unit).map(([a, b]) => `${a}-${b}`));
    cells.forEach((row, i) =>
      row.forEach((td, j) => {
        const on = i === r && j === c;
        td.setAttribute('aria-selected', String(on));
        td.tabIndex = on ? 0 : -1;
        td.classList.toggle('is-selected', on);
        td.classList.toggle('is-mirror', !on && i === c && j === r);
        td.classList.toggle('is-same-unit', same.has(`${i}-${j}`));
      }),
    );
    const a = UNIT_NAMES[r]!, b = UNIT_NAMES[c]!;
    const kind = ruleOf(r, c);
    rule.textContent =
      kind === 'neutral'
        ? fill(words('table-neutral'), { a, b, r: unitText(product) })
        : kind === 'square'
          ? fill(words('table-square'), { a })
          : fill(words(inCycle(r, c) ? 'table-pair-cycle' : 'table-pair-against'), { a, b, r: unitText(product), m: unitText(mirror) });
    // the component this cell lands on, marked in the live pq and qp panels (page contract:
    // data-matrix, and data-entry = the 1-based index in [q0, q1, q2, q3])
    markComponent([product.unit + 1]);
  }

  function renderNumbers(r: Unit, c: Unit, product: UnitProduct): void {
    if (!latest) return;
    const { p, q } = latest;
    const a = UNIT_NAMES[r]!, b = UNIT_NAMES[c]!;
    const u = UNIT_NAMES[product.unit]!;
    const t = term(p, q, r, c);
    // numbers in the sentences under the grid are written in the page's language
    const num = (x: number) => formatNumber(x, 2, lang ?? undefined);
    const signedInText = (x: number) => (x < 0 ? num(x) : `+${num(x)}`);
    setText(contribution, fill(words('table-in-pq'), { ri: SUB[r]!, ci: SUB[c]!, a, b, pv: num(p[r]), qv: num(q[c]), t: signedInText(t.value), u }));
    const s1 = sumText(p, q, product.unit, 'p', 'q', num);
    // qp = Σ q_r p_c e_r e_c: written with p first, its terms are the mirror cells
    const s2 = sumText(q, p, product.unit, 'q', 'p', num);
    setText(sumPq, fill(words('table-sum-pq'), { u, terms: `${s1.terms} = ${s1.values}`, total: num(s1.total) }));
    setText(sumQp, fill(words('table-sum-qp'), { u, terms: `${s2.terms} = ${s2.values}`, total: num(s2.total) }));
    setText(note, product.unit === 0 ? words('table-same') : fill(words('table-differ'), { d: num(s1.total - s2.total), u }));
  }

  // what each paragraph and cell shows, so that an update reads no DOM and writes only what changed
  const shownText = new WeakMap<Element, string>();
  function setText(el: Element, text: string): void {
    if (shownText.get(el) !== text) {
      shownText.set(el, text);
      el.textContent = text;
    }
  }

  function setTerms(p: Quat, q: Quat): void {
    cells.forEach((row, r) =>
      row.forEach((td, c) => {
        const t = term(p, q, r as Unit, c as Unit);
        setText(td.lastElementChild!, signed(t.value, lang));
      }),
    );
  }

  return {
    element,
    update(p, q, pq, qp, l) {
      if (l !== lang) {
        lang = l;
        heading.textContent = words('table-title');
        hint.textContent = words('table-hint');
        caption.textContent = words('table-caption');
        corner.textContent = '×';
        corner.setAttribute('aria-label', words('table-corner'));
      }
      latest = { p, q, pq, qp };
      setTerms(p, q);
      render();
    },
  };
}
