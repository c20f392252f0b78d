/**
 * What a lesson's scene module (lessons/<slug>/scene.ts) is to the runtime: `createScene(ctx)`
 * builds the three.js objects once, and the handle it returns keeps them up to date from the
 * model. The scene runs in a Web Worker where the browser can (worker.ts finds it by the
 * lesson's slug), else on the page's thread (host.ts either way), so it touches no DOM. It keeps
 * its meshes to itself: only the model (small plain data) crosses on an update.
 */
import type { Lang } from '../kit/i18n';
import type { Viewport } from '../three/viewport';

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
   * view are drawn by src/three/label.ts). In French the host gives its text French typography
   * (src/kit/typography.ts): the scene writes « Faux : J n » with plain spaces.
   */
  readonly caption: (id: string, caption: Caption | null) => void;
  /**
   * Say how long the scene's last mesh update took (ms, performance.now), for a deformed mesh
   * updated in the worker: the page shows it under the view (« mise à jour du maillage : 3,2 ms »)
   * and as the view's `data-update-ms`.
   */
  readonly reportUpdateTime: (ms: number) => void;
}

export interface SceneHandle<M> {
  /**
   * Bring the three.js objects up to date; `animate` is false under prefers-reduced-motion.
   * The host calls it at most once per frame, with the newest model only.
   * (A property, not a method: a scene's model type is then checked strictly against its lesson's.)
   */
  readonly update: (model: M, step: number, options: { animate: boolean }) => void;
  /**
   * A target task's target is shown (its named numbers: lessons/<slug>/targets.ts) or hidden
   * (null). Given again to a scene made after it was shown. A scene loads what draws it when it is
   * first shown (a dynamic import), so the view's first load does not carry it.
   */
  readonly target?: (target: Readonly<Record<string, number>> | null) => void;
  /** The language changed (labels drawn in the scene). */
  readonly setLang?: (lang: Lang) => void;
  /**
   * The scene goes away (the page is hidden or unloaded, the host stops, or the scene is
   * replaced after a failure): stop its animations and listeners, remove its captions. The
   * viewport then frees the GPU objects left in its scene.
   */
  readonly dispose?: () => void;
}

/** What `createScene` is: the one export of a lesson's scene.ts. */
export type CreateScene<M> = (ctx: SceneContext) => SceneHandle<M>;

export interface SceneModule<M> {
  readonly createScene: CreateScene<M>;
}

/**
 * Tie a scene to its lesson's model type: `update(model)` is checked against `M` (the type the
 * lesson's `compute` returns), and the lesson's `scene: () => import('./scene')` is checked
 * against its own model by the kit.
 * @example export const createScene = defineScene<CameraModel>((ctx) => { …; return { update(model, step) { … } }; });
 */
export function defineScene<M>(create: CreateScene<M>): CreateScene<M> {
  return create;
}
