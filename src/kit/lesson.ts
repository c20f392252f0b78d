/**
 * A lesson is data: its parameters, steps, a pure `compute`, the panels that show the model,
 * its exercises, a lazily loaded three.js scene and its text in two languages.
 * `defineLesson` checks the declaration and keeps its types; `mountLesson` (mount.ts) runs it.
 * Everything here is pure and runs in Node, so a lesson's compute is unit-tested without a browser.
 */
import type { Mat3, Mat4 } from '../math/types';
import type { Lang } from './i18n';
import { catalogueEntry } from './catalogue';
import type { Label, ParamSpec, ParamValues } from './params';
import type { Viewport } from '../three/viewport';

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

export type ExerciseSpec<P, M> =
  | {
      /** Slots: `exercise-<id>` (the question), `exercise-<id>-done` (shown once it is met). */
      readonly id: string;
      readonly kind: 'state';
      /** Met by the current state of the controls. */
      readonly check: (params: P, model: M) => boolean;
    }
  | {
      /** Slots: `exercise-<id>`, `exercise-<id>-<option>` per option, `exercise-<id>-right`, `exercise-<id>-wrong`. */
      readonly id: string;
      readonly kind: 'choice';
      readonly options: readonly string[];
      readonly answer: string;
    };

/** What the page says about the current model, in role="status": a text slot id. */
export interface LessonStatus {
  /** 'degenerate': the model has no answer here and the scene keeps its last valid picture. */
  readonly kind: 'degenerate' | 'info';
  readonly slot: string;
}

/**
 * A caption over the 3D view (a short text naming an inset), drawn by the page as HTML over the
 * canvas with aria-hidden (the canvas's label says what the view shows).
 */
export interface Caption {
  readonly text: string;
  /** Where: the view rectangle it names, in CSS px from the canvas's BOTTOM-left (a View's rect); the caption sits on its top edge. Without it the class's CSS places it. */
  readonly rect?: { readonly x: number; readonly y: number; readonly w: number; readonly h: number };
  /** Extra class names (the lesson's CSS, loaded by its page). */
  readonly className?: string;
}

export interface SceneContext {
  readonly viewport: Viewport;
  readonly lang: Lang;
  /** Ask for one frame (the viewport renders on demand). */
  readonly requestRender: () => void;
  /**
   * Change parameters from the scene (a dragged point): they are validated and clamped like any
   * input, the controls and the URL follow, and the model is recomputed.
   */
  readonly setParams: (values: Readonly<Record<string, unknown>>) => void;
  /**
   * Show, change or (with null) remove the caption `id` over the view. The scene may run in a
   * worker, with no DOM: this is its only way to put text on the page (labels inside the 3D
   * view are drawn by src/three/label.ts).
   */
  readonly caption: (id: string, caption: Caption | null) => void;
}

/**
 * A page part: a lesson's own main-thread DOM beyond the kit's (editors, a 2D figure, links),
 * that follows the model and may set parameters. Given to `mountLesson(spec, { parts })` by
 * the lesson's main.ts (lesson.ts stays pure), built right after the kit's layout, with or
 * without WebGL.
 */
export interface PageContext {
  readonly lang: Lang;
  /** The page's main regions, for a part to place its DOM (the prose is filled once its column is first shown; parts get an `update` then). */
  readonly regions: { readonly viewport: HTMLElement; readonly controls: HTMLElement; readonly panels: HTMLElement; readonly prose: HTMLElement };
  /** Change parameters (validated and clamped; the controls, the URL and the model follow). */
  readonly setParams: (values: Readonly<Record<string, unknown>>) => void;
}

export interface PagePartHandle<M, P> {
  /** After every change of the model (the current one, degenerate or not). */
  update?(model: M, params: P, step: number): void;
  setLang?(lang: Lang): void;
}

export type PagePart<M, P> = (ctx: PageContext) => PagePartHandle<M, P>;

export interface SceneHandle<M> {
  /** Bring the three.js objects up to date; `animate` is false under prefers-reduced-motion. */
  update(model: M, step: number, options: { animate: boolean }): void;
  /** The language changed (labels drawn in the scene). */
  setLang?(lang: Lang): void;
  dispose?(): void;
}

export interface SceneModule<M> {
  createScene(ctx: SceneContext): SceneHandle<M>;
}

export interface LessonSpec<S extends readonly ParamSpec[], M> {
  /** The lesson's folder under lessons/; its title, summary and slides are its entry in catalogue.ts. */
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
  /** Short live values for `{{name}}` placeholders in the text. */
  readonly live?: (model: M, params: ParamValues<S>, lang: Lang) => Readonly<Record<string, string>>;
  /**
   * The lesson's three.js scene (scene.ts). It runs in a Web Worker where the browser can
   * (src/three/worker.ts finds it by the lesson's slug), else on the page through this import,
   * so it must not touch the DOM, and the model must be plain data (structured-cloneable).
   */
  readonly scene: () => Promise<SceneModule<M>>;
  /**
   * What the scene is given when the status is 'degenerate': by default the last valid model
   * (the picture stays); 'current' for a lesson whose scene draws the degenerate case itself.
   */
  readonly degenerateScene?: 'last-valid' | 'current';

  readonly text: Readonly<Record<Lang, LessonTextLoader>>;
  /** The view's accessible description, per language. */
  readonly viewLabel: Label;
}

/** Every slot the kit itself reads for this lesson, whatever the language. */
export function requiredSlots(spec: LessonSpec<readonly ParamSpec[], unknown>): string[] {
  const slots = ['intro', ...spec.prose, ...spec.steps.map((s) => `step-${s.id}`), ...spec.panels.map((p) => `panel-${p.name}`)];
  if (spec.status) slots.push(...(spec.statusSlots ?? []));
  for (const e of spec.exercises) {
    slots.push(`exercise-${e.id}`);
    if (e.kind === 'state') slots.push(`exercise-${e.id}-done`);
    else slots.push(...e.options.map((o) => `exercise-${e.id}-${o}`), `exercise-${e.id}-right`, `exercise-${e.id}-wrong`);
  }
  return slots;
}

/** The slot ids one language has and the other lacks (empty when the two are in step). */
export function slotDifferences(a: LessonText, b: LessonText): { onlyInFirst: string[]; onlyInSecond: string[] } {
  const ka = Object.keys(a.slots);
  const kb = Object.keys(b.slots);
  return { onlyInFirst: ka.filter((k) => !kb.includes(k)), onlyInSecond: kb.filter((k) => !ka.includes(k)) };
}

/** The slots of `requiredSlots` that one language's text lacks, as messages. */
export function missingSlots(spec: LessonSpec<readonly ParamSpec[], unknown>, lang: Lang, text: LessonText): string[] {
  return requiredSlots(spec).filter((slot) => !(slot in text.slots)).map((slot) => `text.${lang}.md lacks slot "${slot}"`);
}

/**
 * What keeps a lesson's two texts from being shown: missing slots, or FR/EN out of step (the
 * unit tests run it on every lesson; the page checks the language it loads with missingSlots).
 */
export function textProblems(spec: LessonSpec<readonly ParamSpec[], unknown>, fr: LessonText, en: LessonText): string[] {
  const problems = [...missingSlots(spec, 'fr', fr), ...missingSlots(spec, 'en', en)];
  const diff = slotDifferences(fr, en);
  for (const s of diff.onlyInFirst) problems.push(`slot "${s}" is in French only`);
  for (const s of diff.onlyInSecond) problems.push(`slot "${s}" is in English only`);
  return problems;
}

/**
 * Declare a lesson. Throws at load time on a declaration the page could not show: a slug the
 * catalogue does not list (the lesson's title and slides are its catalogue entry), a panel
 * formula that does not exist, duplicate names (the texts are checked when they load, and for
 * every lesson by tests/unit/kit/lesson-text.test.ts).
 */
export function defineLesson<const S extends readonly ParamSpec[], M>(spec: LessonSpec<S, M>): LessonSpec<S, M> {
  catalogueEntry(spec.slug); // throws for a lesson the catalogue does not list: its title and slides are there
  const problems: string[] = [];
  for (const p of spec.panels) {
    if (p.formula && !(p.formula in spec.formulas)) problems.push(`panel ${p.name}: no formula "${p.formula}"`);
  }
  const names = spec.panels.map((p) => p.name);
  if (new Set(names).size !== names.length) problems.push('two panels share a name');
  if (problems.length) throw new Error(`lesson ${spec.slug}: ${problems.join('; ')}`);
  return spec;
}
