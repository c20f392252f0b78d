/**
 * A matrix panel's "copy as code": a menu of targets (code-export.ts) and the code itself, visible
 * so it can be selected by hand; choosing a target copies it and says whether that worked.
 */
import type { UiStrings } from '../i18n';
import type { PanelValue } from '../lesson';
import { CODE_TARGETS, type CodeTarget } from '../code-targets';
import { h } from './html';

export interface PanelCode {
  readonly element: HTMLDetailsElement;
  /** The panel's value now (the code shows it once opened). */
  setValue(value: PanelValue): void;
  /** Write the code again while it is shown (it is written when it opens, not on every update). */
  refresh(): void;
  setLang(strings: UiStrings): void;
}

// code-export.ts is loaded when a panel's code is first opened
let codeExport: Promise<typeof import('../code-export')> | null = null;

const isMatrix = (v: PanelValue): v is Float64Array => v instanceof Float64Array && (v.length === 16 || v.length === 9);

/** `name`: the matrix's name in the code; `onCopy`: put the text on the clipboard (true when it could). */
export function buildPanelCode(name: string, onCopy: (text: string) => Promise<boolean>, strings: () => UiStrings | null): PanelCode {
  let target: CodeTarget = 'gl-matrix';
  let value: PanelValue = null;
  const codeBlock = h('code');
  const copyStatus = h('span', { class: 'panel__copy-status', role: 'status' });
  const summary = h('summary');
  const render = async () => {
    const { matrixCode } = await (codeExport ??= import('../code-export'));
    // matrixCode refuses non-finite entries (no language can spell them): show nothing then
    codeBlock.textContent = isMatrix(value) && value.every(Number.isFinite) ? matrixCode(value, target, name) : '';
  };
  const buttons = CODE_TARGETS.map((t) => {
    const b = h('button', { type: 'button', class: 'chip', 'data-target': t.id, 'aria-pressed': String(t.id === target) }, t.label);
    b.addEventListener('click', async () => {
      target = t.id;
      buttons.forEach((x) => x.setAttribute('aria-pressed', String(x.dataset.target === target)));
      await render();
      const ok = await onCopy(codeBlock.textContent ?? '');
      const s = strings();
      copyStatus.textContent = s ? (ok ? s.copied : s.copyFailed) : '';
    });
    return b;
  });
  const element = h('details', { class: 'panel__code' }, summary, h('div', { class: 'panel__targets' }, ...buttons), h('pre', {}, codeBlock), copyStatus);
  element.addEventListener('toggle', () => {
    if (element.open) void render();
  });
  return {
    element,
    setValue: (v) => (value = v),
    refresh() {
      if (element.open) void render();
    },
    setLang(s) {
      summary.textContent = s.copyAsCode;
      copyStatus.textContent = '';
    },
  };
}
