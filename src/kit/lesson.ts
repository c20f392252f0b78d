/**
 * A lesson is data: its parameters, steps, a pure `compute`, the panels that show the model,
 * its exercises, a lazily loaded three.js scene and its text in two languages.
 * `defineLesson` checks the declaration and keeps its types; `mountLesson` (mount.ts) runs it.
 * Everything here is pure and runs in Node, so a lesson's compute is unit-tested without a browser.
 */
import type { Mat3, Mat4 } from '../math/types';
import type { Lang } from './i18n';
import type { Label, ParamSpec, ParamValues } from './params';
import type { Derive, LessonStore } from './store';
import { exerciseSlots, type ExerciseSpec, type LessonEntries, type LessonTargets } from './exercises';
import { frenchTypography } from './typography';
import type { DescribeView } from './view-words';

/** The lesson's text in one language: named slots of HTML, typeset at build time. */
export interface LessonText {
  readonly slots: Readonly<Record<string, string>>;
}

/**
 * One language's text, loaded on demand (`() => import('./text.fr.md')`): a page downloads only
 * the language it shows, and the other one when the learner switches.
 */
export type LessonTextLoader = () => Promise<{ readonly default: LessonText }>;

/** Typeset formulas of a lesson (`import formulas from './formulas.ts?tex'`). */
export type Formulas = Readonly<Record<string, { html: string; rows?: number; cols?: number }>>;

/** What a panel shows: a matrix (rows as on the slide), a vector or quaternion, or one number. */
export type PanelValue = Mat4 | Mat3 | readonly number[] | number | null;

export interface PanelSpec<M> {
  /** The name the slide writes (`C`, `T`, `Rz`…): the `data-matrix` attribute. */
  readonly name: string;
  readonly kind: 'matrix' | 'vector' | 'scalar';
  /** The live value; null where the model has none (shown as —, never NaN). */
  readonly value: (model: M) => PanelValue;
  /** Key of the symbolic formula in the lesson's formulas (for a matrix: its entries are linked). */
  readonly formula?: string;
  /** The steps (indices) at which this panel is the one being explained; highlighted then. */
  readonly steps?: readonly number[];
  /** Offer "copy as code" (matrices only). */
  readonly code?: boolean;
}

export interface StepSpec {
  /** Stable id: the text slot `step-<id>` explains the step. */
  readonly id: string;
}

export type { ExerciseSpec, EntryExerciseSpec, LessonEntries, LessonTargets, TargetTaskSpec } from './exercises';

/** What the page says about the current model, in role="status": a text slot id. */
export interface LessonStatus {
  /** 'degenerate': the model has no answer here and the scene keeps its last valid picture. */
  readonly kind: 'degenerate' | 'info';
  readonly slot: string;
}

/**
 * Where a page part puts its element: under the 3D view, after the controls, after the panels,
 * or right after one panel. Several parts placed at one spot follow each other in order.
 */
export type PartPlace = 'below-viewport' | 'after-controls' | 'after-panels' | { readonly afterPanel: string };

/**
 * How a part is shown while presenting (DESIGN.md, "The lecture hall"): by default, a part placed
 * under the view or after the controls is a tool (an editor, a preset list) and waits in the
 * drawer; one placed after a panel is shown with that panel; one after the panels stays beside the
 * view. Given `steps`, the part is a figure of those steps: beside the view, shown only at them.
 */
export interface PlaceOptions {
  readonly steps?: readonly number[];
}

/**
 * A page part: a lesson's own main-thread DOM beyond the kit's (editors, a 2D figure), that
 * follows the model and may set parameters. Given to `mountLesson(spec, { parts })` by the
 * lesson's main.ts (lesson.ts stays pure), built right after the kit's layout, with or without
 * WebGL. It gets the store and the first model, never the kit's DOM: it places its own element,
 * reads its words from the lesson's text (`partSlots`), and asks the kit for what it shows. What it
 * sets up beyond its element it undoes in its handle's `dispose` (PagePartHandle).
 */
export interface PageContext<M = unknown, P = unknown> {
  /** The lesson's store: `setParams` to change parameters, `subscribe` to follow them. */
  readonly store: LessonStore<P, M>;
  /** The model the page opens with. */
  readonly model: M;
  readonly lang: Lang;
  /** A slot of the lesson's text (HTML) in the language shown; list it in the lesson's `partSlots`. */
  text(slot: string): string;
  /** The same slot as plain text (its HTML's text): for a label, a heading, an aria-label. */
  words(slot: string): string;
  /** Put the part's element on the page (and say how it is shown while presenting). */
  place(element: HTMLElement, where: PartPlace, options?: PlaceOptions): void;
  /** Mark these cells (data-entry, 1-based) of a live panel with a class of the lesson's CSS; [] clears. */
  markEntries(panel: string, entries: readonly number[], className: string): void;
  /** Point every link of the lesson's text whose href begins with `prefix` at `href` (kept on every redraw of the text). */
  setLinks(prefix: string, href: string): void;
}

/** What a page part gives back to the kit: what it does on an update, a new language, the page's end. */
export interface PagePartHandle<M, P> {
  /** After every change of the model (the current one, degenerate or not). */
  update?(model: M, params: P, step: number): void;
  setLang?(lang: Lang): void;
  /**
   * The page is torn down (it is left for good, or `mountLesson`'s `signal` aborts): undo what the
   * part set up outside its element (store subscriptions, listeners on the window or document,
   * timers, observers). Called once, after the last update; the part's element is not used again.
   */
  dispose?(): void;
}

export type PagePart<M, P = unknown> = (ctx: PageContext<M, P>) => PagePartHandle<M, P>;

/**
 * A lesson's scene module as the kit sees it: only that its scene takes this lesson's model
 * (the runtime runs it: src/runtime/scene.ts, `defineScene`). Structural, so the kit needs no
 * three.js; `update` is a property, so a scene written for another model type does not fit.
 */
export interface LessonSceneModule<M> {
  readonly createScene: (ctx: never) => { readonly update: (model: M, step: number, options: { animate: boolean }) => void };
}

export interface LessonSpec<S extends readonly ParamSpec[], M, V = M> {
  /** The lesson's folder under lessons/; its title, summary and slides are its entry.ts (catalogue.ts lists them). */
  readonly slug: string;
  readonly params: S;
  readonly steps: readonly StepSpec[];
  readonly compute: (params: ParamValues<S>) => M;
  readonly status?: (model: M, params: ParamValues<S>) => LessonStatus | null;
  /** Every slot `status` may name, so the text files are checked for them. */
  readonly statusSlots?: readonly string[];
  readonly panels: readonly PanelSpec<M>[];
  readonly formulas: Formulas;
  /** Prose slots shown in order after `intro` (hidden in presentation mode). */
  readonly prose: readonly string[];
  readonly exercises: readonly ExerciseSpec<ParamValues<S>, M>[];
  /**
   * The lesson's entry exercises (entries.ts: typed answers, their givens and likely mistakes),
   * loaded with the text; required when `exercises` lists one (`{ id, kind: 'entry' }`), and
   * every one listed must be there (tests/unit/lessons/entry-exercises.test.ts).
   */
  readonly entries?: () => Promise<LessonEntries>;
  /**
   * The lesson's target tasks (targets.ts: each target's draw and check), loaded when the learner
   * shows a target; required when `exercises` lists one (`{ id, kind: 'target' }`).
   */
  readonly targets?: () => Promise<LessonTargets<ParamValues<S>, M>>;
  /** Short live values for `{{name}}` placeholders in the text. */
  readonly live?: (model: M, params: ParamValues<S>, lang: Lang) => Readonly<Record<string, string>>;
  /**
   * The lesson's three.js scene (scene.ts). It runs in a Web Worker where the browser can
   * (src/runtime/worker.ts finds it by the lesson's slug), else on the page through this import,
   * so it must not touch the DOM, and the model must be plain data (structured-cloneable).
   */
  readonly scene: () => Promise<LessonSceneModule<V>>;
  /**
   * What of the model the scene reads, when that is less than the model: what crosses to the
   * worker on each update (a structured clone costs by what it copies; a study table the scene
   * never draws need not cross). Its type is the scene's model. Default: the model itself.
   */
  readonly sceneModel?: (model: M) => V;
  /**
   * What the scene is given when the status is 'degenerate': by default the last valid model
   * (the picture stays); 'current' for a lesson whose scene draws the degenerate case itself.
   */
  readonly degenerateScene?: 'last-valid' | 'current';

  /** Parameters that set others (a preset sets vectors, vectors select the preset): store.ts. */
  readonly derive?: Derive<ParamValues<S>>;
  /** Parts of the page shown only for some values of a choice parameter (a mode's inputs). */
  readonly groups?: LessonGroups;
  /** A choice parameter whose k-th option is step k: choosing it moves to its step, stepping chooses it. */
  readonly stepsFollow?: S[number]['name'];
  /** The slots the lesson's page parts read (`ctx.text`), checked in both languages like the kit's. */
  readonly partSlots?: readonly string[];
  /** Lines of the `?` dialog, per language: the keys of the lesson's editors (they act only while the editor has the focus). */
  readonly shortcuts?: Readonly<Record<Lang, readonly string[]>>;

  readonly text: Readonly<Record<Lang, LessonTextLoader>>;
  /** The view's accessible name, per language: what it is, whatever the state (the canvas's aria-label). */
  readonly viewLabel: Label;
  /**
   * The view in words: what the 3D view shows of the model it draws (the last valid one while the
   * state is degenerate, unless `degenerateScene` is 'current') at a step, in `lang`, 1 to 3
   * sentences with the numbers as the page writes them (view-words.ts). The canvas's accessible
   * description, said again in a polite live region after the parameters move. Required: a lesson
   * without it does not type-check, and the build stops on it (build/text-check.ts).
   */
  readonly describeView: DescribeView<M>;
}

/**
 * What a choice parameter shows: for each control, panel, prose slot or exercise listed, the
 * values of `param` where it is shown (anything not listed is always shown).
 */
export interface LessonGroups {
  readonly param: string;
  readonly params?: Readonly<Record<string, readonly string[]>>;
  readonly panels?: Readonly<Record<string, readonly string[]>>;
  readonly prose?: Readonly<Record<string, readonly string[]>>;
  readonly exercises?: Readonly<Record<string, readonly string[]>>;
}

/** Every slot the kit itself reads for this lesson, whatever the language. */
export function requiredSlots(spec: LessonSpec<readonly ParamSpec[], unknown>): string[] {
  const slots = ['intro', ...spec.prose, ...spec.steps.map((s) => `step-${s.id}`), ...spec.panels.map((p) => `panel-${p.name}`)];
  if (spec.status) slots.push(...(spec.statusSlots ?? []));
  for (const e of spec.exercises) slots.push(...exerciseSlots(e));
  slots.push(...(spec.partSlots ?? []));
  return slots;
}

/** The slot ids one language has and the other lacks (empty when the two are in step). */
export function slotDifferences(a: LessonText, b: LessonText): { onlyInFirst: string[]; onlyInSecond: string[] } {
  const ka = Object.keys(a.slots);
  const kb = Object.keys(b.slots);
  return { onlyInFirst: ka.filter((k) => !kb.includes(k)), onlyInSecond: kb.filter((k) => !ka.includes(k)) };
}

/**
 * A missing slot as the build and the page report it: the file to add it to, the slot's name
 * and the marker that opens it, e.g. `lessons/camera/text.fr.md: missing slot "intro" (add "<!-- slot: intro -->")`.
 * @param slug the lesson
 * @param lang the text's language
 * @param slot the slot's name
 * @param why what needs it, when that helps (the other language has it)
 */
export function missingSlotMessage(slug: string, lang: Lang, slot: string, why = ''): string {
  return `lessons/${slug}/text.${lang}.md: missing slot "${slot}" (add "<!-- slot: ${slot} -->"${why ? `; ${why}` : ''})`;
}

/** The slots of `requiredSlots` that one language's text lacks, as messages (`missingSlotMessage`). */
export function missingSlots(spec: LessonSpec<readonly ParamSpec[], unknown>, lang: Lang, text: LessonText): string[] {
  return requiredSlots(spec).filter((slot) => !(slot in text.slots)).map((slot) => missingSlotMessage(spec.slug, lang, slot));
}

/**
 * What keeps a lesson's two texts from being shown: missing slots, or FR/EN out of step, each
 * naming the file to add the slot to (the build runs it on every lesson it builds,
 * build/text-check.ts; the page checks the language it loads with missingSlots).
 */
export function textProblems(spec: LessonSpec<readonly ParamSpec[], unknown>, fr: LessonText, en: LessonText): string[] {
  const problems = [...missingSlots(spec, 'fr', fr), ...missingSlots(spec, 'en', en)];
  const diff = slotDifferences(fr, en);
  const required = requiredSlots(spec);
  for (const s of diff.onlyInSecond) if (!required.includes(s)) problems.push(missingSlotMessage(spec.slug, 'fr', s, 'text.en.md has it'));
  for (const s of diff.onlyInFirst) if (!required.includes(s)) problems.push(missingSlotMessage(spec.slug, 'en', s, 'text.fr.md has it'));
  return problems;
}

/**
 * Declare a lesson. Throws at load time on a declaration the page could not show: a panel
 * formula that does not exist, duplicate names (the texts are checked when they load, and by
 * the build for every lesson it builds: build/text-check.ts). A lesson folder without its
 * entry.ts (the lesson's title and slides) fails the build, which generates the page from that
 * entry (build/lesson-pages.ts), and tests/unit/kit/lesson-pages.test.ts.
 */
export function defineLesson<const S extends readonly ParamSpec[], M, V = M>(spec: LessonSpec<S, M, V>): LessonSpec<S, M, V> {
  const problems: string[] = [];
  for (const p of spec.panels) {
    if (p.formula && !(p.formula in spec.formulas)) problems.push(`panel ${p.name}: no formula "${p.formula}"`);
  }
  const names = spec.panels.map((p) => p.name);
  if (new Set(names).size !== names.length) problems.push('two panels share a name');
  if (problems.length) throw new Error(`lesson ${spec.slug}: ${problems.join('; ')}`);
  // the view's French description as printed, like the controls' labels (lessons type plain text)
  return { ...spec, viewLabel: { ...spec.viewLabel, fr: frenchTypography(spec.viewLabel.fr) } };
}
