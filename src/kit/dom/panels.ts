/**
 * Live formula panels. Each panel pairs the slide's symbolic formula (typeset at build time) with
 * a DOM grid of the live numbers: `data-matrix="<name>"`, `data-values` = the rows as written,
 * full precision, kept current. The grid is shown in one of three readings — as written, transposed
 * (row-vector convention) or memory order — and focusing or hovering a number lights up the
 * symbolic entry it comes from. Cells are updated in place (textContent only when it changes).
 * Numbers follow the page's language (a decimal comma in French) with one format per matrix or
 * vector (src/kit/format.ts, `formatEntries`); data-values and copy-as-code keep the point.
 */
import { focusableWhileOverflowing } from './scrollable';
import type { Lang, UiStrings } from '../i18n';
import { fill } from '../i18n';
import { formatEntries, type Decimals } from '../format';
import { dataValues, entryAt, vectorDataValues } from '../matrix-views';
import { buildPanelCode } from './panel-code';
import type { Formulas, PanelSpec, PanelValue } from '../lesson';
import { h, trustedHtml } from './html';

export type MatrixView = 'written' | 'transposed' | 'memory';

export interface PanelSet<M> {
  readonly element: HTMLElement;
  update(model: M, decimals: Decimals, view: MatrixView): void;
  setStep(step: number): void;
  /** Mark the cells of panel `name` whose data-entry is in `entries` with `className` (kept when its grid is rebuilt). */
  mark(name: string, entries: readonly number[], className: string): void;
  setLang(lang: Lang, strings: UiStrings, captions: Readonly<Record<string, string>>): void;
  /** Their column changed width (presenting, the side's share): every panel gets a new chance to fit one column. */
  unwiden(): void;
  /**
   * Hide these panels' live values (and their copy-as-code) behind a cover saying `cover`, out of
   * sight and of the accessibility tree; null shows every panel again (an entry exercise's predict mode).
   */
  conceal(names: readonly string[] | null, cover: string): void;
}

interface Cell {
  td: HTMLTableCellElement;
  text: string;
  undefined: boolean;
  exact: boolean;
}

function isMatrix(v: PanelValue): v is Float64Array {
  return v instanceof Float64Array && (v.length === 16 || v.length === 9);
}

/** Whether a panel's value is the one it last drew (same numbers, bit for bit but for NaN's payload). */
function sameValue(a: PanelValue, b: readonly number[] | number | null): boolean {
  if (a === null || typeof a === 'number') return Object.is(a, b);
  if (b === null || typeof b === 'number' || a.length !== b.length) return false;
  for (let k = 0; k < a.length; k++) if (!Object.is(a[k], b[k])) return false;
  return true;
}

export function buildPanels<M>(panels: readonly PanelSpec<M>[], formulas: Formulas, onCopy: (text: string) => Promise<boolean>): PanelSet<M> {
  const element = h('div', { class: 'panels__list' });
  let strings: UiStrings | null = null;
  let lang: Lang | undefined;
  const views = panels.map((spec) => {
    const caption = h('figcaption', { class: 'panel__caption' });
    const figure = h('figure', { class: `panel panel--${spec.kind}`, 'data-panel': spec.name, id: `panel-${spec.name}` }, caption);
    const formula = spec.formula ? trustedHtml('div', { class: 'panel__formula' }, formulas[spec.formula]!.html) : null;
    if (formula) figure.append(formula);
    const table = h('table', { class: 'matrix', 'data-matrix': spec.name, 'data-values': '[]' });
    const tbody = h('tbody');
    table.append(tbody);
    const live = h('div', { class: 'panel__live' }, table);
    figure.append(live);
    let cells: Cell[] = [];
    let layout = '';
    // what the grid shows: an update with the same numbers, decimals, reading and language writes nothing
    let drawn: { value: readonly number[] | number | null; decimals: Decimals; view: MatrixView; lang: Lang | undefined } | null = null;
    // the lesson's marks on entries (className → data-entry values), applied again to a rebuilt grid
    const marks = new Map<string, readonly number[]>();
    const applyMark = (className: string, entries: readonly number[]) => {
      for (const { td } of cells) td.classList.toggle(className, entries.includes(Number(td.dataset.entry)));
    };

    // copy as code (matrices only)
    const code = spec.code && spec.kind === 'matrix' ? buildPanelCode(spec.name, onCopy, () => strings) : null;
    if (code) figure.append(code.element);

    // Light up the symbolic entry a live number comes from.
    const link = (entry: string | undefined, on: boolean) => {
      if (!formula || !entry) return;
      formula.querySelectorAll(`[data-entry="${entry}"]`).forEach((e) => e.classList.toggle('is-linked', on));
    };
    for (const type of ['focusin', 'mouseover'] as const) table.addEventListener(type, (e) => link((e.target as HTMLElement).closest<HTMLElement>('td')?.dataset.entry, true));
    for (const type of ['focusout', 'mouseout'] as const) table.addEventListener(type, (e) => link((e.target as HTMLElement).closest<HTMLElement>('td')?.dataset.entry, false));

    /** Rebuild the grid when its shape or reading changes; otherwise keep the cells. */
    const ensureLayout = (shape: string, rows: number, cols: number, entryOf: (r: number, c: number) => string, label?: (r: number, c: number) => string) => {
      if (shape === layout) return;
      layout = shape;
      tbody.replaceChildren();
      cells = [];
      for (let r = 0; r < rows; r++) {
        const tr = h('tr');
        for (let c = 0; c < cols; c++) {
          const entry = entryOf(r, c);
          const td = h('td', { tabindex: 0, 'data-entry': entry });
          if (label) td.dataset.label = label(r, c);
          const title = strings ? fill(strings.entryFrom, { entry: label ? label(r, c) : `M${entry.replace('-', '')}` }) : '';
          if (title) td.title = title;
          tr.append(td);
          cells.push({ td, text: '', undefined: false, exact: false });
        }
        tbody.append(tr);
      }
      for (const [className, entries] of marks) applyMark(className, entries);
    };

    const write = (k: number, x: number, text: string) => {
      const cell = cells[k]!;
      if (cell.text !== text) {
        cell.text = text;
        // the text node is rewritten in place (no node made per write); classes only when they change
        const node = cell.td.firstChild;
        if (node && node.nodeType === Node.TEXT_NODE && !node.nextSibling) (node as Text).data = text;
        else cell.td.textContent = text;
        const undef = !Number.isFinite(x), exact = Number.isInteger(x);
        if (cell.undefined !== undef) cell.td.classList.toggle('is-undefined', (cell.undefined = undef));
        if (cell.exact !== exact) cell.td.classList.toggle('is-exact', (cell.exact = exact));
      }
    };

    let shownValues = '[]';
    // an attribute written only when it changes: each write invalidates the page's style
    const setValues = (json: string) => {
      if (json !== shownValues) table.dataset.values = shownValues = json;
    };
    let shownView: MatrixView | null = null;
    let shownUndefined: boolean | null = null;
    const update = (model: M, decimals: Decimals, view: MatrixView) => {
      const value = spec.value(model);
      code?.setValue(value);
      if (drawn && drawn.decimals === decimals && drawn.view === view && drawn.lang === lang && layout !== '' && sameValue(value, drawn.value)) return;
      drawn = { value: value === null || typeof value === 'number' ? value : Array.from(value), decimals, view, lang };
      if (isMatrix(value)) {
        const n = value.length === 16 ? 4 : 3;
        setValues(dataValues(value));
        // one format for the whole matrix: the texts of its entries in memory order
        const texts = formatEntries(value, decimals, lang);
        const textAt = (i: number, j: number) => texts[(j - 1) * n + (i - 1)]!;
        if (view === 'memory') {
          ensureLayout(`memory${n}`, n, n, (r, c) => {
            const { i, j } = entryAt(r * n + c, n);
            return `${i}-${j}`;
          }, (r, c) => `m[${r * n + c}]`);
          for (let k = 0; k < n * n; k++) write(k, value[k]!, texts[k]!);
        } else {
          const t = view === 'transposed';
          ensureLayout(`${view}${n}`, n, n, (r, c) => (t ? `${c + 1}-${r + 1}` : `${r + 1}-${c + 1}`));
          // M_ij is value[(j − 1)n + (i − 1)] (column-major): row r, column c shows M_(r+1)(c+1), or its transpose's
          for (let r = 0; r < n; r++) for (let c = 0; c < n; c++) write(r * n + c, t ? value[r * n + c]! : value[c * n + r]!, t ? textAt(c + 1, r + 1) : textAt(r + 1, c + 1));
        }
        if (shownView !== view) {
          shownView = view;
          table.classList.toggle('matrix--memory', view === 'memory');
          table.classList.toggle('matrix--transposed', view === 'transposed');
        }
        code?.refresh();
      } else if (value === null) {
        setValues('null');
        ensureLayout('undefined', 1, 1, () => '');
        write(0, NaN, formatEntries([NaN], decimals, lang)[0]!);
      } else if (typeof value === 'number') {
        setValues(vectorDataValues([value]));
        ensureLayout('scalar', 1, 1, () => '');
        write(0, value, formatEntries([value], decimals, lang)[0]!);
      } else {
        setValues(vectorDataValues(value));
        ensureLayout(`vector${value.length}`, value.length, 1, (r) => `${r + 1}`);
        const texts = formatEntries(value, decimals, lang);
        value.forEach((x, r) => write(r, x, texts[r]!));
      }
      if (shownUndefined !== (value === null)) figure.classList.toggle('is-undefined', (shownUndefined = value === null));
    };

    return {
      spec,
      figure,
      update,
      conceal(on: boolean, cover: string) {
        let box = figure.querySelector<HTMLElement>(':scope > .panel__cover');
        if (on && !box) figure.insertBefore((box = h('p', { class: 'panel__cover' })), live);
        if (box) {
          box.hidden = !on;
          box.textContent = on ? cover : '';
        }
        live.hidden = on;
        if (code) code.element.hidden = on;
        figure.classList.toggle('is-concealed', on);
      },
      mark(className: string, entries: readonly number[]) {
        const before = marks.get(className);
        if (before && before.length === entries.length && before.every((e, k) => e === entries[k])) return;
        marks.set(className, [...entries]);
        applyMark(className, entries);
      },
      setLang(s: UiStrings, captions: Readonly<Record<string, string>>) {
        caption.innerHTML = captions[`panel-${spec.name}`] ?? spec.name;
        code?.setLang(s);
        table.setAttribute('aria-label', spec.name);
        layout = ''; // entry titles are translated: rebuild on next update
      },
    };
  });
  views.forEach((v) => element.append(v.figure));

  // Fit: a live matrix stays readable (18 px presenting, 14 px elsewhere), a formula's main text too;
  // a panel whose content does not fit its column takes two, then the whole row; presenting, nothing is cut.
  const presenting = () => document.body.classList.contains('present');
  const isLive = (el: HTMLElement) => el.classList.contains('panel__live');
  // the columns change with the window and with presentation mode: every panel then gets a new
  // chance to fit its column (the boxes, resized, are checked again)
  const unwiden = () => element.querySelectorAll('.panel--fit-span').forEach((p) => p.classList.remove('panel--fit-span', 'panel--fit-wide'));
  if (typeof window !== 'undefined') window.addEventListener('resize', unwiden);
  if (typeof MutationObserver !== 'undefined') {
    let wasPresenting = presenting();
    new MutationObserver(() => {
      if (presenting() === wasPresenting) return;
      wasPresenting = presenting();
      unwiden();
    }).observe(document.body, { attributes: true, attributeFilter: ['class'] });
  }
  focusableWhileOverflowing(element.querySelectorAll<HTMLElement>('.panel__formula, .panel__live'), (el) => el.closest('figure')?.querySelector('figcaption')?.textContent ?? '', {
    // KaTeX sets its text at 1.21 times the box's font
    minFont: (el) => (presenting() ? 18 : 14) / (isLive(el) ? 1 : 1.21),
    widen: (el) => {
      const figure = el.closest<HTMLElement>('.panel');
      if (!figure || figure.offsetWidth >= element.clientWidth - 2) return false;
      // first two columns, then the whole row
      figure.classList.add(figure.classList.contains('panel--fit-span') ? 'panel--fit-wide' : 'panel--fit-span');
      return true;
    },
    mustFit: presenting,
  });

  return {
    element,
    update(model, decimals, view) {
      for (const v of views) v.update(model, decimals, view);
    },
    mark(name, entries, className) {
      for (const v of views) if (v.spec.name === name) v.mark(className, entries);
    },
    setStep(step) {
      for (const v of views) v.figure.classList.toggle('is-current', v.spec.steps?.includes(step) ?? false);
    },
    unwiden,
    conceal(names, cover) {
      for (const v of views) v.conceal(names?.includes(v.spec.name) ?? false, cover);
    },
    setLang(l, s, captions) {
      lang = l;
      strings = s;
      for (const v of views) v.setLang(s, captions);
    },
  };
}
