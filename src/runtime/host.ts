/**
 * The scene host: the half of a lesson page that owns three.js. It makes the viewport, loads
 * the lesson's scene module, builds the scene and keeps it up to date from the messages the page
 * sends (the model, the step, the language, the size, the forwarded pointer events, a reset of
 * the view's camera).
 *
 * It runs in a Web Worker on an OffscreenCanvas (worker.ts), so three.js's start-up, shader
 * compilation and software-rendered frames never block the page; or, where a browser cannot
 * do that, on the main thread with the page's own canvas (src/runtime/viewport-client.ts). The
 * messages are the same either way and are plain data.
 */
import type { Lang } from '../kit/i18n';
import { frenchTypography } from '../kit/typography';
import type { SceneStatus, Still, ToScene } from '../kit/scene-port';
import { createViewport, disposeObject, type Viewport, type ViewportTarget } from '../three/viewport';
import type { ForwardedEvent } from './event-proxy';
import type { Caption, SceneContext, SceneHandle, SceneModule } from './scene';

/**
 * Page → host, for a lesson whose model is `M`: what the kit sends (`ToScene`), and what the
 * runtime's client adds (the size, the forwarded pointer events, the end).
 */
export type ToHost<M = unknown> =
  | ToScene<M>
  | { readonly type: 'resize'; readonly width: number; readonly height: number; readonly pixelRatio: number }
  | { readonly type: 'event'; readonly event: ForwardedEvent }
  /** Put the main camera back at the scene's starting pose (Viewport.resetView). */
  | { readonly type: 'resetView' }
  /** Draw a frame now (on the page's thread: the canvas then prints what the view shows). */
  | { readonly type: 'draw' }
  /** Draw a frame and answer with a still of it (`still`, the same `id`). */
  | { readonly type: 'snapshot'; readonly id: number }
  /** On: after each change of the picture, once no frame has been drawn for `stillDelay` ms, send a still (`still`, id null). */
  | { readonly type: 'stills'; readonly on: boolean }
  /** The view goes away (the page is hidden or unloaded): dispose the scene and the viewport. */
  | { readonly type: 'stop' };

/** Host → page. */
export type FromHost =
  | { readonly type: 'status'; readonly status: SceneStatus }
  | { readonly type: 'setParams'; readonly values: Readonly<Record<string, unknown>> }
  | { readonly type: 'cursor'; readonly value: string }
  | { readonly type: 'caption'; readonly id: string; readonly caption: Caption | null }
  /** A frame showing the update of revision `rev` (or a later one) has been drawn and handed to the page. */
  | { readonly type: 'drawn'; readonly rev: number }
  /** The scene's last mesh update took `ms` milliseconds (SceneContext.reportUpdateTime). */
  | { readonly type: 'updateTime'; readonly ms: number }
  /** A still of the view: the answer to `snapshot` (its id), or one taken once the view settled (id null); null when there is none to give. */
  | { readonly type: 'still'; readonly id: number | null; readonly still: Still | null }
  | { readonly type: 'log'; readonly level: 'error' | 'warn'; readonly text: string };

export interface HostOptions<M> {
  readonly target: ViewportTarget;
  readonly lang: Lang;
  readonly loadScene: () => Promise<SceneModule<M>>;
  readonly send: (message: FromHost) => void;
  /** Makes the viewport (tests give a fake one); default src/three's `createViewport`. */
  readonly createViewport?: typeof createViewport;
  /** How long the view stays still before a still is taken for the page (`stills`), in ms; default STILL_DELAY. */
  readonly stillDelay?: number;
}

/**
 * The pause after the last frame drawn before a still is taken for printing: longer than the gap
 * between two moves of a drag or two frames of an animation, so none is taken while the view moves.
 */
export const STILL_DELAY = 700;

type StillCanvas = HTMLCanvasElement | OffscreenCanvas;

/** The canvas as a PNG, as it is now (an OffscreenCanvas in a worker, a canvas element on the page). */
export function canvasPng(canvas: StillCanvas): Promise<Blob | null> {
  if ('convertToBlob' in canvas) return canvas.convertToBlob({ type: 'image/png' });
  return new Promise((resolve) => canvas.toBlob(resolve, 'image/png'));
}

const nextTask = () => new Promise<void>((resolve) => setTimeout(resolve, 0));

const errorText = (err: unknown) => (err instanceof Error ? `${err.message}\n${err.stack ?? ''}` : String(err));

/**
 * Start the host. Returns the function that takes the page's messages; messages that arrive
 * while the scene is loading are kept (the latest model wins) and applied once it exists.
 */
export function startHost<M>(options: HostOptions<M>): (message: ToHost<M>) => void {
  const { send } = options;
  let lang = options.lang;
  type Update = Extract<ToHost<M>, { type: 'update' }>;
  /** The newest update received, and the one the scene shows (they differ until the next frame). */
  let latest: Update | null = null;
  let applied: Update | null = null;
  let applyPending = false;
  /** The revision shown by the last frame drawn, and the last one reported to the page. */
  let drawnRev = -1;
  let reportedRev = -1;
  let reportPending = false;
  let ready = false;
  let stopped = false;
  let module: SceneModule<M> | null = null;
  let scene: SceneHandle<M> | null = null;
  /** A scene whose update threw is replaced once; a second failure leaves the view failed. */
  let replaced = false;
  let loseContext: WEBGL_lose_context | null = null;
  let contextLost = false;
  const captions = new Map<string, string>();
  /** A target task's target shown (given again to a scene made later), or null. */
  let target: Readonly<Record<string, number>> | null = null;
  // stills: `dirty` once a frame has changed the picture since the last still the page was sent
  let stillsOn = false;
  let dirty = true;
  let snapping = false;
  let stillTimer: ReturnType<typeof setTimeout> | null = null;
  const stillDelay = options.stillDelay ?? STILL_DELAY;

  const report = (): void => {
    if (ready && !stopped && drawnRev > reportedRev) {
      reportedRev = drawnRev;
      send({ type: 'drawn', rev: drawnRev });
    }
  };

  const viewport: Viewport | null = (options.createViewport ?? createViewport)(options.target, {
    onContextLost: () => {
      contextLost = true;
      send({ type: 'status', status: 'contextLost' });
    },
    onContextRestored: () => {
      contextLost = false;
      send({ type: 'status', status: 'contextRestored' });
      if (latest) show(latest, false);
    },
    onRender: () => {
      if (snapping) return; // the frame a still is taken from shows nothing new
      dirty = true;
      armStill();
      if (applied && scene) drawnRev = Math.max(drawnRev, applied.rev); // (a failed scene shows nothing)
      // A frame drawn in an animation frame reaches the screen when that callback returns: say
      // so at the next one.
      if (!ready || drawnRev <= reportedRev || reportPending) return;
      reportPending = true;
      requestAnimationFrame(() => {
        reportPending = false;
        report();
      });
    },
  });

  /**
   * A still of the view as it is: a frame drawn now and read back in the same task (the drawing
   * buffer is not preserved between frames), at the canvas's backing size. Null before the first
   * frame, without a scene, with the context lost, or when the browser cannot encode it.
   */
  async function snap(): Promise<Still | null> {
    if (!viewport || !ready || !scene || stopped || contextLost) return null;
    const canvas = viewport.renderer.domElement as StillCanvas;
    snapping = true;
    try {
      viewport.renderNow();
    } finally {
      snapping = false;
    }
    const { width, height } = canvas;
    try {
      const blob = await canvasPng(canvas);
      return blob && blob.size > 0 && width > 0 && height > 0 ? { blob, width, height, rev: drawnRev } : null;
    } catch (err) {
      send({ type: 'log', level: 'warn', text: `still: ${errorText(err)}` });
      return null;
    }
  }

  /** (Re)start the wait for a still for the page: each frame drawn pushes it back. */
  function armStill(): void {
    if (stillTimer !== null) clearTimeout(stillTimer);
    stillTimer = null;
    if (!stillsOn || !dirty || stopped) return;
    stillTimer = setTimeout(() => {
      stillTimer = null;
      void snap().then((still) => {
        if (!still || !stillsOn || stopped) return;
        dirty = false;
        send({ type: 'still', id: null, still });
      });
    }, stillDelay);
  }

  const context = (vp: Viewport): SceneContext => ({
    viewport: vp,
    lang,
    requestRender: () => vp.requestRender(),
    setParams: (values) => send({ type: 'setParams', values }),
    reportUpdateTime: (ms) => {
      if (Number.isFinite(ms) && ms >= 0) send({ type: 'updateTime', ms });
    },
    caption: (id, given) => {
      // French as printed (U+202F before : ; ! ? and inside « »), as the kit does for labels:
      // a scene writes its captions plainly ('Faux : J n')
      const caption = given && lang === 'fr' ? { ...given, text: frenchTypography(given.text) } : given;
      const key = JSON.stringify(caption);
      if (captions.get(id) === key) return;
      captions.set(id, key);
      send({ type: 'caption', id, caption });
    },
  });

  /** The scene goes away: its own dispose, then the three.js objects it left in the viewport. */
  const disposeScene = (vp: Viewport): void => {
    const gone = scene;
    scene = null;
    try {
      gone?.dispose?.();
    } catch (err) {
      send({ type: 'log', level: 'error', text: errorText(err) });
    }
    for (const id of captions.keys()) send({ type: 'caption', id, caption: null });
    captions.clear();
    const scenes = new Set([vp.scene, ...vp.views.map((v) => v.scene ?? vp.scene)]);
    scenes.forEach((s) => {
      disposeObject(s);
      s.clear();
    });
    vp.setViews([vp.mainView]);
  };

  /** Give the scene `update`; a scene that throws is disposed and replaced (once) by a fresh one. */
  const show = (update: Update, animate: boolean): void => {
    if (!scene || !viewport) return;
    applied = update;
    try {
      scene.update(update.model, update.step, { animate });
      return;
    } catch (err) {
      send({ type: 'log', level: 'error', text: errorText(err) });
    }
    disposeScene(viewport);
    if (replaced || !module) {
      send({ type: 'status', status: 'failed' });
      return;
    }
    replaced = true;
    try {
      scene = module.createScene(context(viewport));
      if (target) scene.target?.(target);
      scene.update(update.model, update.step, { animate: false });
      viewport.requestRender();
    } catch (err) {
      send({ type: 'log', level: 'error', text: errorText(err) });
      disposeScene(viewport);
      send({ type: 'status', status: 'failed' });
    }
  };

  const stop = (vp: Viewport): void => {
    if (stopped) return;
    stopped = true;
    if (stillTimer !== null) clearTimeout(stillTimer);
    disposeScene(vp);
    vp.dispose();
  };

  const apply = (message: ToHost<M>): void => {
    if (!viewport || stopped) {
      if (message.type === 'snapshot') send({ type: 'still', id: message.id, still: null }); // none to give, but an answer
      return;
    }
    switch (message.type) {
      case 'update':
        // Only the newest model reaches the scene, once per frame however many arrive (a drag
        // sends one per pointer move): older ones waiting for that frame are dropped.
        latest = message;
        if (scene && !applyPending) {
          applyPending = true;
          viewport.animate(() => {
            applyPending = false;
            if (latest && latest !== applied) show(latest, latest.animate);
            return false;
          });
        }
        break;
      case 'lang':
        lang = message.lang;
        scene?.setLang?.(lang);
        viewport.requestRender();
        break;
      case 'target':
        target = message.target;
        scene?.target?.(target);
        viewport.requestRender();
        break;
      case 'simulate': {
        loseContext ??= viewport.renderer.getContext().getExtension('WEBGL_lose_context');
        if (message.action === 'lose-context') loseContext?.loseContext();
        else loseContext?.restoreContext();
        break;
      }
      case 'resetView':
        viewport.resetView();
        break;
      case 'draw':
        if (ready && scene && !contextLost) viewport.renderNow();
        break;
      case 'snapshot': {
        const { id } = message;
        void snap().then((still) => send({ type: 'still', id, still }));
        break;
      }
      case 'stills':
        stillsOn = message.on;
        armStill();
        break;
      case 'stop':
        stop(viewport);
        break;
      // 'resize' and 'event' go to the target (worker.ts); nothing else arrives here
      default:
        break;
    }
  };

  if (!viewport) {
    send({ type: 'status', status: 'noWebGL' });
    return apply; // (it answers a snapshot with none, and ignores the rest)
  }

  void (async () => {
    try {
      module = await options.loadScene();
      await nextTask(); // let the thread answer messages between the big pieces of work
      if (stopped) return;
      scene = module.createScene(context(viewport));
      if (target) scene.target?.(target);
      const first = latest as Update | null; // (set by messages while the module loaded)
      if (first) {
        applied = first;
        scene.update(first.model, first.step, { animate: false });
      }
      await nextTask();
      if (stopped) return;
      await viewport.compile(); // shaders compile before the first frame
      if (stopped) return;
      // 'ready' once the first frame is drawn and handed to the page (the next animation frame)
      viewport.renderNow();
      await new Promise((resolve) => requestAnimationFrame(resolve));
      if (stopped) return;
      ready = true;
      send({ type: 'status', status: 'ready' });
      report();
      armStill(); // (the first frame was drawn before `ready`: its still, if the page wants one)
    } catch (err) {
      send({ type: 'log', level: 'error', text: errorText(err) });
      if (!stopped) disposeScene(viewport);
      send({ type: 'status', status: 'failed' });
    }
  })();

  return apply;
}
