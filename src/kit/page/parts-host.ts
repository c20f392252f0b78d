/**
 * The lesson's page parts (lesson.ts, PagePart): each is built with its context (the store, the
 * first model, its words, a place on the page), then told of every update and change of language,
 * and disposed of when the page is torn down.
 */
import type { Lang } from '../i18n';
import type { PageContext, PagePart, PagePartHandle, PartPlace, PlaceOptions } from '../lesson';
import type { LessonStore } from '../store';
import type { Presenting } from '../dom/present';
import type { Layout } from '../dom/layout';

/** An element of the page a part is placed after. */
export interface PartAnchor {
  after(element: HTMLElement): void;
}

export interface PartsHostInputs<M, P> {
  readonly store: LessonStore<P, M>;
  readonly model: M;
  readonly lang: Lang;
  /** A slot of the text in the language shown (HTML), and the same as plain text. */
  readonly text: (slot: string) => string;
  readonly words: (slot: string) => string;
  /** The kit's element a part placed at `where` goes after; null: at the end of the panels (`append`). */
  readonly anchor: (where: PartPlace) => PartAnchor | null;
  readonly append: (element: HTMLElement) => void;
  /** How a placed part is shown while presenting (dom/present.ts). */
  readonly presenting: Pick<Presenting, 'addTool' | 'addFigure' | 'addPanelPart'>;
  /** A part's element was put at the spot `key`: it may hold slot HTML (slot-renderer.ts, `wrote`). */
  readonly placed: (key: string, element: HTMLElement) => void;
  readonly markEntries: PageContext<M, P>['markEntries'];
  readonly setLinks: PageContext<M, P>['setLinks'];
}

export interface PartsHost<M, P> {
  update(model: M, params: P, step: number): void;
  setLang(lang: Lang): void;
  /** Dispose of every part, once; later calls do nothing, and no part is updated after. */
  dispose(): void;
}

/** Where the kit's layout puts a part: under the view, after the controls, after the panels, after one panel (in `panels`). */
export function layoutAnchor(L: Pick<Layout, 'viewportBox' | 'controlsSection' | 'panelsSection'>, panels: ParentNode): (where: PartPlace) => PartAnchor | null {
  return (where) =>
    where === 'below-viewport' ? L.viewportBox
      : where === 'after-controls' ? L.controlsSection
        : where === 'after-panels' ? L.panelsSection
          : panels.querySelector(`[data-panel="${CSS.escape(where.afterPanel)}"]`);
}

/** Build the parts, in order. */
export function hostParts<M, P>(parts: readonly PagePart<M, P>[], inputs: PartsHostInputs<M, P>): PartsHost<M, P> {
  // the last element placed at each spot: the next one placed there follows it
  const last = new Map<string, PartAnchor>();
  const place = (element: HTMLElement, where: PartPlace, options: PlaceOptions = {}) => {
    const key = typeof where === 'string' ? where : `panel:${where.afterPanel}`;
    const anchor = last.get(key) ?? inputs.anchor(where);
    inputs.placed(key, element);
    if (anchor) anchor.after(element);
    else inputs.append(element);
    last.set(key, element);
    // presenting: a step's figure beside the view at its steps, a panel's part with its panel, the rest in the drawer
    if (options.steps) inputs.presenting.addFigure(element, options.steps);
    else if (typeof where !== 'string') inputs.presenting.addPanelPart(element, where.afterPanel);
    else if (where !== 'after-panels') inputs.presenting.addTool(element);
  };
  let handles: PagePartHandle<M, P>[] = parts.map((part) =>
    part({ store: inputs.store, model: inputs.model, lang: inputs.lang, text: inputs.text, words: inputs.words, place, markEntries: inputs.markEntries, setLinks: inputs.setLinks }),
  );
  return {
    update(model, params, step) {
      for (const h of handles) h.update?.(model, params, step);
    },
    setLang(lang) {
      for (const h of handles) h.setLang?.(lang);
    },
    dispose() {
      const disposed = handles;
      handles = [];
      for (const h of disposed) h.dispose?.();
    },
  };
}
