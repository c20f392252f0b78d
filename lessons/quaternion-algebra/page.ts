/**
 * The lesson's own page DOM (main thread), beside what the kit draws:
 * - example buttons that set p and q through the lesson's store, so the kit validates, the URL
 *   follows, and nothing here holds lesson state;
 * - Hamilton's table (table.ts);
 * - the annex's console: the lines the slide shows the Python program printing, and the same
 *   lines printed from this page's port of the class (annex.ts), with the largest gap; then the
 *   rest of the class (abs, inverse, /, **) on the controls' p and q, as a Python session prints it.
 */
import { formatExponent } from '../../src/kit/format';
import type { Lang } from '../../src/kit/i18n';
import type { PageContext } from '../../src/kit/lesson';
import { h } from '../../src/kit/dom/html';
import { PRINTED_LINES } from './annex';
import { createHamiltonTable } from './table';
import lesson, { PRESETS, type AlgebraModel } from './lesson';

// The examples (their p and q) are the lesson's, beside its exercises: lesson.ts's PRESETS.
export { PRESETS };

// The words are slots of the lesson's text (`examples-…`, `example-<id>`, `console-…`: lesson.ts's `partSlots`).

/** The step of this id (lesson.ts's steps): the console and the session are figures of theirs. */
const stepOf = (id: string) => lesson.steps.findIndex((s) => s.id === id);

/**
 * A console's text, with a line-break opportunity (<wbr>) after each `+` and `, `: the lines of
 * 80 and more characters wrap between a quaternion's terms where the console wraps (presenting,
 * at 18 px), never inside a number. The text itself is unchanged (textContent is the printed lines).
 */
export function setConsoleText(pre: HTMLElement, text: string): void {
  const parts = text.split(/(?<=\+|, )/);
  pre.replaceChildren(...parts.flatMap((part, k) => (k < parts.length - 1 ? [part, document.createElement('wbr')] : [part])));
}

export interface Extras {
  update(model: AlgebraModel, lang: Lang): void;
}

/**
 * The page's own parts, placed through the kit: the examples and the table after the controls,
 * the console after the annex's panels. An example sets p and q through the store (validated like
 * any input; the controls, panels and URL follow).
 */
export function mountExtras(ctx: PageContext<AlgebraModel>): Extras {
  // ---- examples
  const presetsHeading = h('h2', { class: 'section-title', id: 'qa-presets-heading' });
  const presetsNote = h('p', { class: 'qa-note' });
  const said = h('p', { class: 'visually-hidden', 'aria-live': 'polite' });
  const buttons = PRESETS.map((preset) => {
    const b = h('button', { type: 'button', class: 'chip', 'data-preset': preset.id });
    b.addEventListener('click', () => {
      ctx.store.setParams({ p: preset.p, q: preset.q });
      said.textContent = ctx.words('examples-loaded').replace('{name}', ctx.words(`example-${preset.id}`));
    });
    return { b, preset };
  });
  const presets = h(
    'section',
    { class: 'controls qa-presets', id: 'qa-presets', 'aria-labelledby': presetsHeading.id },
    presetsHeading,
    h('div', { class: 'qa-presets__list' }, ...buttons.map((x) => x.b)),
    presetsNote,
    said,
  );

  // ---- the table
  const table = createHamiltonTable(ctx.words, (entries) => {
    for (const name of ['pq', 'qp']) ctx.markEntries(name, entries, 'qa-from-table');
  });
  ctx.place(presets, 'after-controls');
  ctx.place(table.element, 'after-controls');
  // ---- the annex's console, after the annex panels, in three figures (each of its own step, presenting):
  // what the slide prints, what the port prints with the gap, the rest of the class on the page's p and q
  const consoleTitle = h('figcaption', { class: 'panel__caption' });
  const printedTitle = h('p', { class: 'qa-console__title' });
  const oursTitle = h('figcaption', { class: 'panel__caption' });
  const printed = h('pre', { class: 'qa-console', 'data-console': 'printed' });
  setConsoleText(printed, ['{logname@hostname} python quaternions.py', ...PRINTED_LINES].join('\n'));
  const ours = h('pre', { class: 'qa-console', 'data-console': 'ours' });
  const gapLabel = h('span');
  const gapValue = h('span', { class: 'live', 'data-console': 'gap' });
  const classTitle = h('figcaption', { class: 'panel__caption' });
  const session = h('pre', { class: 'qa-console', 'data-console': 'class' });
  const consoleFigure = h(
    'figure',
    { class: 'panel panel--wide qa-console-panel', id: 'qa-console' },
    consoleTitle,
    printedTitle,
    h('div', { class: 'qa-console__scroll', tabindex: 0, role: 'group', 'aria-label': 'python quaternions.py' }, printed),
  );
  const oursFigure = h(
    'figure',
    { class: 'panel panel--wide qa-console-panel', id: 'qa-console-ours' },
    oursTitle,
    h('div', { class: 'qa-console__scroll', tabindex: 0, role: 'group', 'aria-label': 'JavaScript' }, ours),
    h('p', { class: 'qa-console__gap' }, gapLabel, gapValue),
  );
  const sessionFigure = h(
    'figure',
    { class: 'panel panel--wide qa-console-panel', id: 'qa-class' },
    classTitle,
    h('div', { class: 'qa-console__scroll', tabindex: 0, role: 'group', 'aria-label': 'python' }, session),
  );
  ctx.place(consoleFigure, { afterPanel: 'annexGap' }, { steps: [stepOf('print')] });
  ctx.place(oursFigure, { afterPanel: 'annexGap' }, { steps: [stepOf('ours')] });
  ctx.place(sessionFigure, { afterPanel: 'annexGap' }, { steps: [stepOf('class')] });

  let shownLang: Lang | null = null;
  const shown = { ours: '', session: '', gap: '' };
  return {
    update(model, l) {
      if (shownLang !== l) {
        shownLang = l;
        const w = ctx.words;
        presetsHeading.textContent = w('examples-heading');
        presetsNote.textContent = w('examples-note');
        buttons.forEach(({ b, preset }) => (b.textContent = w(`example-${preset.id}`)));
        consoleTitle.textContent = w('console-title');
        printedTitle.textContent = w('console-printed');
        oursTitle.textContent = w('console-ours');
        gapLabel.textContent = `${w('console-gap')} `;
        classTitle.textContent = w('console-class');
      }
      // written only when they change (each write invalidates the page's style)
      const lines = model.annex.lines.join('\n');
      if (shown.ours !== lines) setConsoleText(ours, (shown.ours = lines));
      const sessionText = model.classLines.join('\n');
      if (shown.session !== sessionText) setConsoleText(session, (shown.session = sessionText));
      const gap = formatExponent(model.annex.gap, l);
      if (shown.gap !== gap) gapValue.textContent = shown.gap = gap;
      table.update(model.p, model.q, model.pq, model.qp, l);
    },
  };
}
