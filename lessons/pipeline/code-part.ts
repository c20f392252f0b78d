/**
 * The pipeline lesson's "whole chain as code" (main thread): a <details> after the panels with a
 * choice of library (radios `name="codeTarget"`, the page's own state, not a URL parameter), the
 * code of the whole chain under the chosen convention (code.ts) and a copy button. The code's
 * generator and the kit's code-export.ts load when the part is first opened, not with the page.
 * While open, the code follows every model change; the words follow the page's language
 * (code-words.ts). Styled by the kit's classes of a panel's "copy as code" (lesson.css), so it
 * is hidden while presenting and in print, as those are.
 *
 * For tests: the <code> carries `data-target` and `data-conv` of the code it shows once written.
 */
import { CODE_TARGETS, type CodeTarget } from '../../src/kit/code-targets';
import { h, setText } from '../../src/kit/dom/html';
import type { Lang } from '../../src/kit/i18n';
import type { PagePart } from '../../src/kit/lesson';
import { WORDS } from './code-words';
import type { PipelineModel, PipelineParams } from './model';

// code.ts (and code-export.ts with it) is loaded at the first opening
let generator: Promise<typeof import('./code')> | null = null;

export const pipelineCodePart: PagePart<PipelineModel, PipelineParams> = (ctx) => {
  let lang: Lang = ctx.lang;
  let model = ctx.model;
  let target: CodeTarget = 'gl-matrix';
  let renders = 0;
  const words = () => WORDS[lang];

  const summary = h('summary');
  const intro = h('p', { class: 'pipeline-code__intro' });
  const legend = h('legend');
  const radios = CODE_TARGETS.map((t) => {
    const input = h('input', { type: 'radio', name: 'codeTarget', value: t.id, id: `pipeline-code-${t.id}`, checked: t.id === target });
    input.addEventListener('change', () => {
      if (!input.checked) return;
      target = t.id;
      void render();
    });
    return h('label', { for: input.id, class: 'chip chip--radio' }, input, h('span', {}, t.label));
  });
  const code = h('code');
  // focusable: a code wider than the box scrolls, and a keyboard must reach it
  const pre = h('pre', { tabindex: 0 }, code);
  const message = h('p', { class: 'pipeline-code__message', hidden: true });
  const copy = h('button', { type: 'button', class: 'button', 'data-action': 'copy-code' });
  const status = h('span', { class: 'panel__copy-status', role: 'status' });
  const details = h('details', { class: 'panel__code pipeline-code', 'data-part': 'pipeline-code' },
    summary, intro, h('fieldset', { class: 'view-switch' }, legend, ...radios), pre, message, h('p', {}, copy, ' ', status));

  const show = (text: string | null, note: string | null) => {
    if ((text ?? '') !== code.textContent) setText(status, ''); // "copied" was said of another code
    setText(code, text ?? '');
    pre.hidden = text === null;
    copy.disabled = text === null;
    setText(message, note ?? '');
    message.hidden = note === null;
  };

  /** Write the code for the current model and library, if the part is open (the latest call wins). */
  async function render(): Promise<void> {
    if (!details.open) return;
    const ticket = ++renders;
    if (!generator) show(null, words().loading);
    let module: typeof import('./code');
    try {
      module = await (generator ??= import('./code'));
    } catch {
      generator = null; // a later opening tries again
      if (ticket === renders) show(null, words().loadFailed);
      return;
    }
    if (ticket !== renders) return;
    const text = module.pipelineCode(model, target);
    show(text, text === null ? words().noChain : null);
    code.dataset.target = target;
    code.dataset.conv = model.conv;
  }

  copy.addEventListener('click', async () => {
    let ok: boolean;
    try {
      await navigator.clipboard.writeText(code.textContent ?? '');
      ok = true;
    } catch {
      // refused, or no clipboard at all (navigator.clipboard is undefined off HTTPS): select it to copy by hand
      ok = false;
      getSelection()?.selectAllChildren(code);
    }
    setText(status, ok ? words().copied : words().copyFailed);
  });
  details.addEventListener('toggle', () => void render());

  const writeWords = () => {
    const w = words();
    setText(summary, w.summary);
    setText(intro, w.intro.replace('{conv}', w.conventions[model.conv]));
    setText(legend, w.library);
    pre.setAttribute('aria-label', w.codeLabel);
    setText(copy, w.copy);
    setText(status, '');
  };
  writeWords();
  ctx.place(details, 'after-panels');

  return {
    update(m) {
      const convChanged = m.conv !== model.conv;
      model = m;
      if (convChanged) setText(intro, words().intro.replace('{conv}', words().conventions[m.conv]));
      void render();
    },
    setLang(l) {
      lang = l;
      writeWords();
      void render();
    },
  };
};
