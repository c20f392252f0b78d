/**
 * The quaternion ⇄ matrix lesson's page part, on the main thread (main.ts places it after the
 * panels and shows every update in it):
 * - the "case taken" box: max(Trace, M11, M22, M33) with its numbers, the chosen case's four
 *   formulas with the numbers substituted, the round trip (+q or −q), and the half-turn table
 *   (θ = 180° − δ about the current axis: the Trace case alone against the pivot);
 * - the largest candidate marked in the `pivot` panel (through the kit: `markPivot`).
 * Everything shown is read from the model (lesson.ts, cases.ts): no state, no maths of its own.
 */
import { formatList, formatNumber, shortest } from '../../src/kit/format';
import { fill, type Lang } from '../../src/kit/i18n';
import { h, setAttr, setText } from '../../src/kit/dom/html';
import { caseLines, CASES } from './cases';
import { formatError, pivotText } from './lesson';
import type { QuaternionMatrixModel } from './model';

const SUB = ['₀', '₁', '₂', '₃'];

// The card's words are slots of the lesson's text (`card-…`, listed in lesson.ts's `partSlots`).

/** The slots of the study table's column heads, in order. */
const COLUMN_SLOTS = ['card-col-delta', 'card-col-q0', 'card-col-trace', 'card-col-pivot', 'card-col-case'] as const;

/** What a cell says where the formula divides by zero (a symbol, the same in every language). */
const DIVIDES = '÷ 0';

/**
 * δ written short: 10°, 1°, 0.1°, 0.01° (0,1° and 0,01° in French, the page's decimal mark),
 * then powers of ten (10⁻³°), and 0.
 */
export function deltaText(delta: number, lang: Lang): string {
  if (delta === 0) return '0';
  const k = Math.round(Math.log10(delta));
  if (k >= -2) return `${lang === 'fr' ? shortest(delta).replace('.', ',') : shortest(delta)}°`;
  const sup = String(-k).replace(/\d/g, (d) => '⁰¹²³⁴⁵⁶⁷⁸⁹'[Number(d)]!);
  return `10⁻${sup}°`;
}

/**
 * Width of an error's bar: log scale from 10⁻¹⁷ (empty) to 1 (full), to a 500th of the bar (under
 * a pixel): rounding noise that moves no pixel rewrites no style.
 */
const barWidth = (e: number | null) => (e === null ? 1 : e === 0 ? 0 : Math.round(500 * Math.min(1, Math.max(0, (17 + Math.log10(e)) / 17))) / 500);


/**
 * The card is four boxes, one after the other on the page; presenting, each goes with its own step
 * (main.ts): the largest candidate with the four candidates, the case's formulas with M → q, the
 * round trip with q back, the study table at its step.
 */
export interface Card {
  /** The title and max(Trace, M₁₁, M₂₂, M₃₃) with its numbers: the case taken. */
  readonly element: HTMLElement;
  /** The chosen case's four formulas, the numbers substituted. */
  readonly cases: HTMLElement;
  /** The round trip, +q or −q. */
  readonly trip: HTMLElement;
  /** The half-turn study table. */
  readonly study: HTMLElement;
  show(model: QuaternionMatrixModel, lang: Lang): void;
}

/**
 * Build the card; `words(slot)` reads a slot of the lesson's text in the language shown (the
 * page part's context), `markPivot(entries)` marks the `pivot` panel's cells (data-entry, 1-based)
 * of the largest candidate ([] for none).
 */
export function createCard(words: (slot: string) => string, markPivot: (entries: readonly number[]) => void): Card {
  const title = h('h2', { class: 'section-title', id: 'qm-card-title' });
  const note = h('p', { class: 'qm-card__note' });
  const maxLine = h('p', { class: 'qm-card__max' });
  const lines = h('ol', { class: 'qm-card__lines' });
  const roundTrip = h('p', { class: 'qm-card__round-trip' });
  const studyTitle = h('h3', { class: 'qm-card__study-title', id: 'qm-study-title' });
  const caption = h('caption', { class: 'visually-hidden' });
  const legend = h('p', { class: 'qm-study__legend', 'aria-hidden': 'true' });
  const headRow = h('tr');
  const body = h('tbody');
  const table = h('table', { class: 'qm-study' }, caption, h('thead', {}, headRow), body);
  const element = h(
    'section',
    { class: 'qm-card', id: 'qm-card', 'aria-labelledby': title.id },
    title, note, maxLine,
  );
  // (a box, not a region of its own: the card's title names the one region)
  const cases = h('div', { class: 'qm-card qm-card--cases', id: 'qm-cases' }, lines);
  const trip = h('div', { class: 'qm-card qm-card--trip', id: 'qm-trip' }, roundTrip);
  const study = h('section', { class: 'qm-card qm-card--study', id: 'qm-study', 'aria-labelledby': studyTitle.id }, studyTitle, legend, h('div', { class: 'qm-study__scroll' }, table));
  // A table wider than the column scrolls; a scrolling region must be reachable from the keyboard,
  // so it is focusable exactly while it overflows, and shows the kit's cue (as the kit does for its
  // panels; presenting, the kit then widens the side column until it fits).
  const scroll = study.querySelector<HTMLElement>('.qm-study__scroll')!;
  const checkOverflow = () => {
    const over = scroll.scrollWidth > scroll.clientWidth + 1;
    scroll.classList.toggle('is-overflowing', over);
    if (over) {
      scroll.tabIndex = 0;
      scroll.setAttribute('role', 'group');
      scroll.setAttribute('aria-label', caption.textContent ?? '');
    } else {
      scroll.removeAttribute('tabindex');
      scroll.removeAttribute('role');
      scroll.removeAttribute('aria-label');
    }
  };
  if (typeof ResizeObserver !== 'undefined') new ResizeObserver(checkOverflow).observe(scroll);
  let lastValid: QuaternionMatrixModel | null = null;
  let shownLang: Lang | null = null;

  // The card's rows are made once and rewritten in place: an update changes their words, not their shape.
  const textCell = (tag: 'td' | 'th', attrs: Record<string, string> = {}) => {
    const cell = h(tag, attrs);
    return { cell, set: (text: string) => setText(cell, text) };
  };
  const errorCell = () => {
    const num = h('span', { class: 'qm-study__num' });
    const bar = h('span', { class: 'qm-bar', 'aria-hidden': 'true' });
    return {
      cell: h('td', {}, num, bar),
      set(e: number | null, lang: Lang) {
        setText(num, e === null ? DIVIDES : formatError(e, lang));
        setAttr(bar, 'style', `--w: ${barWidth(e)}`);
        setAttr(bar, 'class', e === null || e > 1e-6 ? 'qm-bar qm-bar--bad' : 'qm-bar');
      },
    };
  };
  const caseRows: { lhs: HTMLElement; rhs: HTMLElement }[] = [];
  const sweepRows: { delta: ReturnType<typeof textCell>; q0: ReturnType<typeof textCell>; trace: ReturnType<typeof errorCell>; pivot: ReturnType<typeof errorCell>; taken: ReturnType<typeof textCell> }[] = [];

  function render(m: QuaternionMatrixModel, lang: Lang): void {
    const R = m.R!;
    const c = m.candidates!;
    const pivot = m.pivot!;
    const fmt = (x: number) => formatNumber(x, 4, lang);
    setText(maxLine, fill(words('card-max'), { values: formatList(c, 4, lang), pivot: pivotText(pivot) }));
    const cases = caseLines(R, pivot, fmt);
    while (caseRows.length < cases.length) {
      const row = { lhs: h('span', { class: 'qm-card__lhs' }), rhs: h('span', { class: 'qm-card__rhs' }) };
      caseRows.push(row);
      lines.append(h('li', { class: 'qm-card__line' }, row.lhs, row.rhs));
    }
    while (lines.childElementCount > cases.length) {
      caseRows.pop();
      lines.lastElementChild!.remove();
    }
    cases.forEach((line, k) => {
      const value = line.value === null ? words('card-no-answer') : fmt(line.value);
      setText(caseRows[k]!.lhs, `q${SUB[line.component]} = ${line.formula}`);
      setText(caseRows[k]!.rhs, `= ${line.numbers} = ${value}`);
    });
    const gap = formatError(m.roundTrip, lang);
    if (m.mode === 'matrix') setText(roundTrip, fill(words('card-back-matrix'), { gap }));
    else setText(roundTrip, fill(words('card-back'), { sign: words(m.sign === -1 ? 'card-minus' : 'card-plus'), gap }));
    setText(studyTitle, words('card-study'));
    setText(caption, words('card-caption'));
    setText(legend, words('card-caption'));
    if (shownLang !== lang) {
      headRow.replaceChildren(...COLUMN_SLOTS.map((slot) => h('th', { scope: 'col' }, words(slot))));
      shownLang = lang;
    }
    while (sweepRows.length < m.sweep.length) {
      const row = { delta: textCell('th', { scope: 'row' }), q0: textCell('td'), trace: errorCell(), pivot: errorCell(), taken: textCell('td') };
      sweepRows.push(row);
      body.append(h('tr', {}, row.delta.cell, row.q0.cell, row.trace.cell, row.pivot.cell, row.taken.cell));
    }
    while (body.childElementCount > m.sweep.length) {
      sweepRows.pop();
      body.lastElementChild!.remove();
    }
    m.sweep.forEach((row, k) => {
      const r = sweepRows[k]!;
      r.delta.set(deltaText(row.delta, lang));
      r.q0.set(row.q0 === null ? '—' : formatError(Math.abs(row.q0), lang));
      r.trace.set(row.errTrace, lang);
      r.pivot.set(row.errPivot, lang);
      r.taken.set(pivotText(row.pivot));
    });
  }

  return {
    element,
    cases,
    trip,
    study,
    show(model, lang) {
      setText(title, words('card-title'));
      if (model.problem === null && model.R && model.candidates && model.pivot) lastValid = model;
      note.hidden = model.problem === null;
      setText(note, words('card-none'));
      if (lastValid) render(lastValid, lang);
      for (const box of [element, cases, trip, study]) box.hidden = lastValid === null;
      const index = model.pivot ? CASES.indexOf(model.pivot) : -1;
      markPivot(index >= 0 ? [index + 1] : []);
    },
  };
}
