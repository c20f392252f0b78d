/**
 * What the page shows inside the lesson's text once it is written: the `{{live}}` values (spans
 * with `data-live`) and the links page parts point (`setLink`). Each writer of a region of slot
 * HTML (the prose, the step's text, the status, an exercise's feedback, a part's element) tells
 * the renderer what it wrote there (`wrote(region, key)`, the key being what decides that HTML:
 * the language's text, the step, the feedback itself). Only a region written with a new key makes
 * the spans and links be looked for again; between such writes an update reads no DOM. The live
 * values are computed again only for another model, other parameters or another language, and a
 * span is written only when its value changes.
 */
import type { Lang } from '../i18n';

/** A span of the text that shows a live value: `data-live` names it. */
export interface LiveSpan {
  readonly dataset: { readonly live?: string };
  textContent: string | null;
}

/** A link of the text. */
export interface TextLink {
  getAttribute(name: 'href'): string | null;
  setAttribute(name: 'href', value: string): void;
}

export interface SlotRendererInputs<M, P> {
  /** Every span of the page with `data-live`. */
  readonly findLive: () => Iterable<LiveSpan>;
  /** Every link of the lesson's text whose href begins with `prefix`. */
  readonly findLinks: (prefix: string) => Iterable<TextLink>;
  /** The lesson's live values for a state (lesson.ts, `live`); absent: it has none. */
  readonly live?: (model: M, params: P, lang: Lang) => Readonly<Record<string, string>>;
}

export interface SlotRenderer<M, P> {
  /** Region `region` of the page now holds the HTML decided by `key` (compared item by item with the last one). */
  wrote(region: string, key: readonly unknown[]): void;
  /** Point every link whose href begins with `prefix` at `href`, now and after every rewrite. */
  setLink(prefix: string, href: string): void;
  /** Show the live values of this state and keep the links pointed. */
  render(model: M, params: P, lang: Lang): void;
}

const same = (a: readonly unknown[], b: readonly unknown[]) => a.length === b.length && a.every((x, i) => Object.is(x, b[i]));

export function createSlotRenderer<M, P>(inputs: SlotRendererInputs<M, P>): SlotRenderer<M, P> {
  const regions = new Map<string, readonly unknown[]>();
  // each span with its name and the text last written in it; null: to be looked for
  let spans: { el: LiveSpan; key: string; shown: string | null }[] | null = null;
  let valuesOf: readonly unknown[] = [];
  const links = new Map<string, string>();
  const anchors = new Map<string, TextLink[]>();

  const applyLinks = () => {
    for (const [prefix, href] of links) {
      let list = anchors.get(prefix);
      if (!list) anchors.set(prefix, (list = [...inputs.findLinks(prefix)]));
      for (const a of list) if (a.getAttribute('href') !== href) a.setAttribute('href', href);
    }
  };

  return {
    wrote(region, key) {
      const last = regions.get(region);
      if (last && same(last, key)) return;
      regions.set(region, key);
      spans = null;
      anchors.clear();
    },
    setLink(prefix, href) {
      links.set(prefix, href);
      applyLinks();
    },
    render(model, params, lang) {
      if (inputs.live) {
        const found = spans === null;
        if (found) spans = [...inputs.findLive()].map((el) => ({ el, key: el.dataset.live!, shown: null }));
        const key = [model, params, lang];
        if (found || !same(valuesOf, key)) {
          valuesOf = key;
          const values = inputs.live(model, params, lang);
          for (const span of spans!) {
            const v = values[span.key];
            if (v !== undefined && span.shown !== v) span.el.textContent = span.shown = v;
          }
        }
      }
      applyLinks();
    },
  };
}
