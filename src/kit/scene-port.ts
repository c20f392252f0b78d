/**
 * What the kit needs of the 3D view, as types only: the page's entry hands the kit a
 * `StartSceneClient` (src/runtime/viewport-client.ts), so the kit never imports the runtime,
 * three.js or src/three (the layering is checked in `npm test`).
 */
import type { Lang } from './i18n';

/** Where the scene stands, as the runtime reports it. */
export type SceneStatus = 'noWebGL' | 'ready' | 'failed' | 'contextLost' | 'contextRestored';

/** Page → scene: what the kit sends. The model is plain data (structured-cloneable). */
export type ToScene<M = unknown> =
  /** `rev`: the store's revision of this model; the runtime answers `onDrawn(rev)` once a frame shows it. */
  | { readonly type: 'update'; readonly model: M; readonly step: number; readonly animate: boolean; readonly rev: number }
  | { readonly type: 'lang'; readonly lang: Lang }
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
}

/** Start the scene client; `M`: the lesson's model type (what `send` takes in an update). */
export type StartSceneClient = <M = unknown>(options: SceneClientOptions) => SceneClient<M>;
