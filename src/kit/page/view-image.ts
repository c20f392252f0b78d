/**
 * The 3D view as a file: the image button over the view saves a still of it, drawn for the
 * occasion by the scene's host (a PNG at the canvas's backing size, in device pixels: the page
 * cannot read a canvas a worker draws on), as `<slug>-<step>.png`, the step as the page numbers
 * it (from 1). The button is disabled while the view has no picture (loading, no WebGL, a failed
 * scene, a lost context), the view's message saying why. (Printing the view: print.ts.)
 */
import type { UiStrings } from '../i18n';
import type { Still } from '../scene-port';

export interface ViewImageInputs {
  readonly button: HTMLButtonElement;
  /** The view's message (it says why the view has no picture); it needs an id. */
  readonly message: HTMLElement;
  readonly strings: UiStrings;
  /** The file's name, when the button is pressed. */
  readonly fileName: () => string;
  readonly snapshot: () => Promise<Still | null>;
}

export interface ViewImage {
  /** Whether the view has a picture to give (the button's state). */
  available(on: boolean): void;
  setLang(strings: UiStrings): void;
}

/** Download `blob` as the file `name` (an object URL, freed once the download has surely started). */
export function download(blob: Blob, name: string): void {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.hidden = true;
  document.body.append(a); // (some browsers follow a link's download only from the document)
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 60_000);
}

export function viewImage(inputs: ViewImageInputs): ViewImage {
  const { button, message } = inputs;
  let strings = inputs.strings;
  let on = false;
  let busy = false;
  let failed = false;

  const render = () => {
    button.disabled = !on; // (not while busy: the focus would leave it)
    button.setAttribute('aria-busy', String(busy));
    const name = on ? (failed ? strings.saveImageFailed : strings.saveImage) : strings.saveImageUnavailable;
    button.setAttribute('aria-label', name);
    button.title = name;
    // without a picture, the view's message says why
    if (on) button.removeAttribute('aria-describedby');
    else button.setAttribute('aria-describedby', message.id);
  };
  button.addEventListener('click', () => {
    if (!on || busy) return;
    busy = true;
    render();
    void inputs.snapshot().then((still) => {
      busy = false;
      failed = still === null;
      if (still) download(still.blob, inputs.fileName());
      render();
    });
  });
  render();

  return {
    available(next) {
      if (next === on) return;
      on = next;
      failed = false;
      render();
    },
    setLang(s) {
      strings = s;
      render();
    },
  };
}
