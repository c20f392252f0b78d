/**
 * What the kit needs of the 3D view, as types only: the page's entry hands the kit a
 * `StartSceneClient` (src/runtime/viewport-client.ts), so the kit never imports the runtime,
 * three.js or src/three (the layering is checked in `npm test`).
 */
import type { Lang } from './i18n';

/** Where the scene stands, as the runtime reports it. */
export type SceneStatus = 'noWebGL' | 'ready' | 'failed' | 'contextLost' | 'contextRestored';

/** A still of the 3D view: a PNG of the canvas at its backing size (device pixels). */
export interface Still {
  readonly blob: Blob;
  readonly width: number;
  readonly height: number;
  /** The revision of the model it shows (as `onDrawn`). */
  readonly rev: number;
}

/** Page → scene: what the kit sends. The model is plain data (structured-cloneable). */
export type ToScene<M = unknown> =
  /** `rev`: the store's revision of this model; the runtime answers `onDrawn(rev)` once a frame shows it. */
  | { readonly type: 'update'; readonly model: M; readonly step: number; readonly animate: boolean; readonly rev: number }
  | { readonly type: 'lang'; readonly lang: Lang }
  /** A target task's target to draw (its named numbers, as the lesson's targets module draws them), or none (null). */
  | { readonly type: 'target'; readonly target: Readonly<Record<string, number>> | null }
  /** What a lost GPU does, on demand (WEBGL_lose_context): lets a test check the page's recovery. */
  | { readonly type: 'simulate'; readonly action: 'lose-context' | 'restore-context' };

export interface SceneClientOptions {
  /** The element the canvas fills (it needs a definite size). */
  readonly box: HTMLElement;
  readonly slug: string;
  readonly lang: Lang;
  readonly label: string;
  /** The id of the element that holds the view's description in words (the canvas's aria-describedby). */
  readonly describedBy?: string;
  /** The lesson's scene module (`lesson.scene`), for a host on the page's thread. */
  readonly loadScene: () => Promise<unknown>;
  readonly onStatus: (status: SceneStatus) => void;
  readonly onSetParams: (values: Readonly<Record<string, unknown>>) => void;
  /**
   * A frame showing the update of revision `rev` (or a later one) has been drawn. The kit writes it
   * on the viewport as `data-rev`, so tests wait for state, not for time.
   */
  readonly onDrawn?: (rev: number) => void;
  /** The scene's last mesh update took `ms` milliseconds (a deformed mesh updated in the worker). */
  readonly onUpdateTime?: (ms: number) => void;
  /**
   * Given, a view drawn in a worker keeps sending a recent still for printing: a PNG of what it
   * shows, taken once the view has not moved for a moment (never while a drag goes on), only while
   * the page is visible. (A view drawn on the page's thread sends none: reading its pixels back
   * would hold that thread at every pause; it copies a frame when the page is printed, `printFrame`.)
   */
  readonly onStill?: (still: Still) => void;
}

export interface SceneClient<M = unknown> {
  /** 'worker' or 'page': where the scene runs. */
  readonly mode: 'worker' | 'page';
  send(message: ToScene<M>): void;
  setLabel(label: string): void;
  /**
   * Put the view's camera back at the scene's starting pose (its home: where the scene placed
   * it), undoing the reader's orbits, pans and zooms; the parameters are not touched. The view's
   * own "recentre" button does the same.
   */
  resetView(): void;
  /** A still of what the view shows now, drawn for it; null when the view has none to give (loading, no WebGL, failed). */
  snapshot(): Promise<Still | null>;
  /**
   * The page is being printed: a view drawn on the page's thread draws a frame now and copies it,
   * in this task (a WebGL canvas keeps no picture between frames), to a canvas that prints it.
   * Null when it cannot: no picture, or drawn in a worker (print a still instead).
   */
  printFrame(): HTMLCanvasElement | null;
}

/** Start the scene client; `M`: the lesson's model type (what `send` takes in an update). */
export type StartSceneClient = <M = unknown>(options: SceneClientOptions) => SceneClient<M>;
