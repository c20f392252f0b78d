/**
 * The page's chrome around the lesson: the header's buttons (presentation, copy link, language,
 * the `?` dialog), the controls' tools (reset, precision, the matrices' reading), the view's scroll toggle,
 * and the keys (dom/keys.ts; what each does is steps.ts's). Presenting itself is dom/present.ts.
 */
import type { UiStrings } from '../i18n';
import type { Decimals } from '../format';
import type { Layout } from '../dom/layout';
import type { MatrixView } from '../dom/panels';
import type { Presenting } from '../dom/present';
import { listenForKeys } from '../dom/keys';
import { VIEW_TEXT } from './lang-text';

export interface ChromeInputs {
  readonly layout: Layout;
  readonly presenting: Presenting;
  /** The lesson's number of steps. */
  readonly steps: number;
  /** Whether the page opens presenting, with these decimals and this reading of the matrices. */
  readonly present: boolean;
  readonly decimals: Decimals;
  readonly view: MatrixView;
  /** The words of the language the page opens in. */
  readonly strings: UiStrings;
  readonly setStep: (k: number) => void;
  readonly moveStep: (delta: number) => void;
  /** The language button: switch to the other language. */
  readonly switchLang: () => void;
  /** The reset button: back to the defaults. */
  readonly reset: () => void;
  /** The decimals or the reading changed: the panels are drawn again. */
  readonly redraw: () => void;
  /** Presenting was switched (the URL records it). */
  readonly presented: () => void;
  /** The address of the state shown (the copy link button's). */
  readonly link: () => string;
}

export interface Chrome {
  readonly present: boolean;
  readonly decimals: Decimals;
  readonly view: MatrixView;
  setPresent(on: boolean): void;
  /** The chrome's words that depend on its state (the presentation button, the reading's help). */
  setLang(strings: UiStrings): void;
}

export function buildChrome(inputs: ChromeInputs): Chrome {
  const { layout: L, presenting } = inputs;
  let present = inputs.present;
  let decimals = inputs.decimals;
  let view = inputs.view;
  let strings = inputs.strings;

  const renderPresentButton = () => (L.presentButton.textContent = present ? strings.presentOff : strings.presentOn);
  const renderViewHelp = () => (L.viewHelp.textContent = strings[VIEW_TEXT[view].help]);
  const setPresent = (on: boolean) => {
    present = on;
    presenting.set(on);
    L.presentButton.setAttribute('aria-pressed', String(on));
    renderPresentButton();
    inputs.presented();
  };

  L.presentButton.addEventListener('click', () => setPresent(!present));
  L.langButton.addEventListener('click', () => inputs.switchLang());
  L.resetButton.addEventListener('click', () => inputs.reset());
  L.precision.addEventListener('change', () => {
    decimals = Number(L.precision.value) as Decimals;
    inputs.redraw();
  });
  L.viewRadios.forEach((r) =>
    r.input.addEventListener('change', () => {
      if (!r.input.checked) return;
      view = r.v;
      renderViewHelp();
      inputs.redraw();
    }),
  );
  // on a touch screen a swipe on the view turns it; pressed, a swipe scrolls the page instead
  L.scrollToggle.addEventListener('click', () => {
    const on = L.scrollToggle.getAttribute('aria-pressed') !== 'true';
    L.scrollToggle.setAttribute('aria-pressed', String(on));
    L.viewportBox.classList.toggle('viewport--scrolls', on);
  });
  // the address made and the copy asked for during the press (a browser may allow the clipboard
  // only then); what the page says of it (dom/copy-link.ts) loads at the first press
  L.copyLinkButton.addEventListener('click', () => {
    const href = inputs.link();
    const copied = (async () => navigator.clipboard.writeText(href))();
    copied.catch(() => undefined); // handled now: a refusal is answered once the module is in (no unhandled rejection meanwhile)
    void import('../dom/copy-link').then((m) => m.copiedLink(L.copyLinkButton, L.copyLinkBox, href, copied, () => strings));
  });
  L.helpButton.addEventListener('click', () => L.dialog.showModal());
  L.dialogClose.addEventListener('click', () => L.dialog.close());

  listenForKeys(window, {
    steps: inputs.steps,
    dialogOpen: () => L.dialog.open,
    blanked: () => presenting.blanked,
    presenting: () => presenting.on,
    drawerOpen: () => presenting.drawerOpen,
    act: (action) => {
      if (action === 'present') setPresent(!present);
      else if (action === 'next' || action === 'previous') inputs.moveStep(action === 'next' ? 1 : -1);
      else if (action === 'first' || action === 'last') inputs.setStep(action === 'first' ? 0 : inputs.steps - 1);
      else if (action === 'blank') presenting.blank(!presenting.blanked);
      else if (action === 'drawer') presenting.drawer(!presenting.drawerOpen);
      else if (action === 'fullscreen') {
        if (document.fullscreenElement) void document.exitFullscreen();
        else void document.documentElement.requestFullscreen?.().catch(() => undefined);
      } else L.dialog.showModal();
    },
  });

  return {
    get present() {
      return present;
    },
    get decimals() {
      return decimals;
    },
    get view() {
      return view;
    },
    setPresent,
    setLang(s) {
      strings = s;
      renderPresentButton();
      renderViewHelp();
      // what the copy link box said (its status, its field) was in the other language: gone with it
      L.copyLinkBox.firstElementChild!.textContent = '';
      L.copyLinkBox.lastElementChild!.toggleAttribute('hidden', L.copyLinkBox.childElementCount > 1);
    },
  };
}
