/**
 * A lesson on paper (the rules are src/styles/print.css). Two things need the page's help:
 * - the 3D view: a WebGL canvas prints blank, and the page cannot read a canvas a worker draws on.
 *   A view drawn in a worker keeps sending a recent still instead (a PNG at the canvas's backing
 *   size, once the view has stopped moving, while the page is visible: src/runtime/host.ts); the
 *   newest, already decoded, takes the canvas's place in the view's box while the page is printed.
 *   A print handler cannot wait for a worker, hence the still kept ready. A view drawn on the
 *   page's thread gives a copy of a frame drawn as the print starts (`printFrame`), put there the
 *   same way. Without either (no WebGL) the print has no view: the text and the matrices are all
 *   it holds.
 * - the parameters' values: a text field prints as a box that cuts its text (a lattice's `P` is
 *   long), so each field's value is written beside it as text, which wraps.
 * Both happen at `beforeprint` and go at `afterprint`, and also when the print media query starts
 * and stops matching (Playwright's print emulation fires only that). The view's box carries
 * `data-still-rev`, the revision of the model the kept still shows.
 */
import type { Still } from '../scene-port';
import { h } from '../dom/html';

export interface PrintInputs {
  /** The view's box: the printed still goes in it, in the canvas's place. */
  readonly box: HTMLElement;
  /** Where the parameters' fields are (the page's root: presenting, they are in the drawer). */
  readonly root: HTMLElement;
  /** The printed still's text alternative (the view's description, in the page's language). */
  readonly label: () => string;
  /** Without a still: a view on the page's thread gives a copy of a frame drawn now (else null). */
  readonly printFrame: () => HTMLCanvasElement | null;
}

export interface Printing {
  /** A still to print, newer than the last one. */
  keep(still: Still): void;
  /** Stop following the prints (the page is torn down). */
  dispose(): void;
}

/** The class the box has while a still stands in for its canvas (print.css). */
export const STILL_SHOWN = 'viewport--still';
/** The fields whose values are printed as text. */
const FIELDS = '.control__number, .control__text';

interface Kept {
  readonly url: string;
  readonly img: HTMLImageElement;
}

export function printing(inputs: PrintInputs): Printing {
  const { box } = inputs;
  let kept: Kept | null = null;
  let shown: Kept | null = null; // in the box, while printing
  let copy: HTMLCanvasElement | null = null; // or this frame of a view on the page's thread
  let on = false;
  let values: HTMLElement[] = [];
  let taken = 0; // stills given to decode, and the newest one decoded
  let newest = 0;
  const free = (k: Kept | null) => {
    if (k && k !== kept && k !== shown) URL.revokeObjectURL(k.url);
  };
  const show = (still: HTMLImageElement | HTMLCanvasElement) => {
    still.classList.add('viewport__still');
    if (still instanceof HTMLImageElement) still.alt = inputs.label();
    else {
      still.setAttribute('role', 'img');
      still.setAttribute('aria-label', inputs.label());
    }
    box.append(still);
    box.classList.add(STILL_SHOWN);
  };

  const start = () => {
    if (on) return;
    on = true;
    values = [...inputs.root.querySelectorAll<HTMLInputElement | HTMLTextAreaElement>(FIELDS)].map((field) => {
      const text = h('span', { class: 'print-value' }, field.value);
      field.after(text);
      return text;
    });
    if (kept) show((shown = kept).img);
    else if ((copy = inputs.printFrame())) show(copy);
  };
  const end = () => {
    if (!on) return;
    on = false;
    values.forEach((v) => v.remove());
    values = [];
    const gone = shown;
    shown = null;
    gone?.img.remove();
    copy?.remove();
    copy = null;
    box.classList.remove(STILL_SHOWN);
    free(gone);
  };
  const media = matchMedia('print');
  const onMedia = (e: MediaQueryListEvent) => (e.matches ? start() : end());
  addEventListener('beforeprint', start);
  addEventListener('afterprint', end);
  media.addEventListener('change', onMedia);

  return {
    keep(still) {
      const n = ++taken;
      const img = new Image(still.width, still.height);
      const next = { url: URL.createObjectURL(still.blob), img };
      img.src = next.url;
      // decoded before it is needed: a print lays the page out at once, it does not wait for images
      img.decode().then(
        () => {
          if (n < newest) return free(next);
          newest = n;
          const old = kept;
          kept = next;
          free(old);
          box.dataset.stillRev = String(still.rev);
        },
        () => free(next),
      );
    },
    dispose() {
      end();
      removeEventListener('beforeprint', start);
      removeEventListener('afterprint', end);
      media.removeEventListener('change', onMedia);
    },
  };
}
