/**
 * What the lesson header's "copy link" says, loaded at its first press (the page's JavaScript
 * budget keeps what waits for a click out of the first load; the copy itself is asked for during
 * the press, page/chrome.ts): the address of the state shown went to the clipboard, and a polite
 * status says so for a moment. The address is made at the press from the
 * page's state (every parameter, the step, the language, the mode: what its URL holds), not read
 * from the address bar, which the URL writer brings up to date a moment after a change. Where the
 * browser refuses the clipboard (no permission, a page not served over HTTPS, an old browser), the
 * link is shown in a field, selected, to be copied by hand; Escape or the field's button closes it.
 * The button and its status (a polite live region, in the page from the start so that what it says
 * is read; not role="status", which is the lesson's own status) are dom/layout.ts's.
 */
import type { UiStrings } from '../i18n';

/** How long the "copied" sentence stays (ms). */
const SAID_FOR = 4000;

const timers = new WeakMap<Element, ReturnType<typeof setTimeout>>();

/** The field to copy by hand, made the first time the clipboard is refused. */
function manualField(box: HTMLElement, button: HTMLElement): { manual: HTMLElement; field: HTMLInputElement; label: HTMLElement; close: HTMLElement } {
  const found = box.querySelector<HTMLElement>('.copy-link__manual');
  if (found) return { manual: found, field: found.querySelector('input')!, label: found.querySelector('label')!, close: found.querySelector('button')! };
  // made with the DOM's own calls, not html.ts's h(): importing it would split it off the page's chunk
  const make = <K extends keyof HTMLElementTagNameMap>(tag: K, attrs: Record<string, string>): HTMLElementTagNameMap[K] => {
    const e = document.createElement(tag);
    for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
    return e;
  };
  const label = make('label', { for: 'copy-link-field', class: 'copy-link__label' });
  const field = make('input', { type: 'text', id: 'copy-link-field', class: 'copy-link__field', readonly: '', spellcheck: 'false', autocomplete: 'off' });
  const close = make('button', { type: 'button', class: 'button copy-link__close' });
  const manual = make('div', { class: 'copy-link__manual' });
  manual.append(label, field, close);
  const hide = () => {
    manual.hidden = true;
    box.querySelector('.copy-link__status')!.textContent = '';
    button.focus();
  };
  close.addEventListener('click', hide);
  field.addEventListener('keydown', (e) => {
    if (e.key !== 'Escape') return;
    e.preventDefault();
    hide();
  });
  box.append(manual);
  return { manual, field, label, close };
}

/**
 * Say that `href` was copied, in the box's status, or, where `copied` rejects, show it in the box's
 * field to copy by hand.
 * @param copied the clipboard's answer to the copy asked for during the press
 */
export async function copiedLink(button: HTMLElement, box: HTMLElement, href: string, copied: Promise<void>, words: () => UiStrings): Promise<void> {
  const status = box.querySelector('.copy-link__status')!;
  clearTimeout(timers.get(box));
  try {
    await copied;
  } catch {
    // refused (or no clipboard at all: navigator.clipboard is undefined off HTTPS): the link, selected, to copy by hand
    const m = manualField(box, button);
    const s = words();
    m.label.textContent = s.linkField;
    m.close.textContent = s.close;
    m.field.value = href;
    m.manual.hidden = false;
    status.textContent = s.linkCopyFailed;
    m.field.focus();
    m.field.select();
    return;
  }
  const manual = box.querySelector<HTMLElement>('.copy-link__manual');
  if (manual) manual.hidden = true;
  status.textContent = words().linkCopied;
  timers.set(box, setTimeout(() => (status.textContent = ''), SAID_FOR));
}
