/**
 * The scene host: the half of a lesson page that owns three.js. It makes the viewport, loads
 * the lesson's scene module, builds the scene and keeps it up to date from the messages the page
 * sends (the model, the step, the language, the size, the forwarded pointer events).
 *
 * It runs in a Web Worker on an OffscreenCanvas (worker.ts), so three.js's start-up, shader
 * compilation and software-rendered frames never block the page; or, where a browser cannot
 * do that, on the main thread with the page's own canvas (src/runtime/viewport-client.ts). The
 * messages are the same either way and are plain data.
 */
import type { Lang } from '../kit/i18n';
import type { Caption, SceneHandle, SceneModule } from '../kit/lesson';
import { createViewport, type Viewport, type ViewportTarget } from '../three/viewport';
import type { ForwardedEvent } from './event-proxy';

/** Page → host. */
export type ToHost =
  | { readonly type: 'update'; readonly model: unknown; readonly step: number; readonly animate: boolean; readonly rev: number }
  | { readonly type: 'lang'; readonly lang: Lang }
  | { readonly type: 'resize'; readonly width: number; readonly height: number; readonly pixelRatio: number }
  | { readonly type: 'event'; readonly event: ForwardedEvent }
  /** What a lost GPU does, on demand (WEBGL_lose_context): lets a test check the page's recovery. */
  | { readonly type: 'simulate'; readonly action: 'lose-context' | 'restore-context' };

/** Host → page. */
export type FromHost =
  | { readonly type: 'status'; readonly status: 'noWebGL' | 'ready' | 'failed' | 'contextLost' | 'contextRestored' }
  | { readonly type: 'setParams'; readonly values: Readonly<Record<string, unknown>> }
  | { readonly type: 'cursor'; readonly value: string }
  | { readonly type: 'caption'; readonly id: string; readonly caption: Caption | null }
  /** A frame showing the update of revision `rev` (or a later one) has been drawn and handed to the page. */
  | { readonly type: 'drawn'; readonly rev: number }
  | { readonly type: 'log'; readonly level: 'error' | 'warn'; readonly text: string };

export interface HostOptions {
  readonly target: ViewportTarget;
  readonly lang: Lang;
  readonly loadScene: () => Promise<SceneModule<unknown>>;
  readonly send: (message: FromHost) => void;
  /** Makes the viewport (tests give a fake one); default src/three's `createViewport`. */
  readonly createViewport?: typeof createViewport;
}

const nextTask = () => new Promise<void>((resolve) => setTimeout(resolve, 0));

/**
 * Start the host. Returns the function that takes the page's messages; messages that arrive
 * while the scene is loading are kept (the latest model wins) and applied once it exists.
 */
export function startHost(options: HostOptions): (message: ToHost) => void {
  const { send } = options;
  let lang = options.lang;
  type Update = Extract<ToHost, { type: 'update' }>;
  /** The newest update received, and the one the scene shows (they differ until the next frame). */
  let latest: Update | null = null;
  let applied: Update | null = null;
  let applyPending = false;
  /** The revision shown by the last frame drawn, and the last one reported to the page. */
  let drawnRev = -1;
  let reportedRev = -1;
  let reportPending = false;
  let ready = false;
  let scene: SceneHandle<unknown> | null = null;
  let loseContext: WEBGL_lose_context | null = null;
  const captions = new Map<string, string>();

  const report = (): void => {
    if (ready && drawnRev > reportedRev) {
      reportedRev = drawnRev;
      send({ type: 'drawn', rev: drawnRev });
    }
  };

  const viewport: Viewport | null = (options.createViewport ?? createViewport)(options.target, {
    onContextLost: () => send({ type: 'status', status: 'contextLost' }),
    onContextRestored: () => {
      send({ type: 'status', status: 'contextRestored' });
      if (scene && latest) {
        scene.update(latest.model, latest.step, { animate: false });
        applied = latest;
      }
    },
    onRender: () => {
      if (applied) drawnRev = Math.max(drawnRev, applied.rev);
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

  /** Show the newest model: called in an animation frame, right before it is drawn. */
  const applyLatest = (): void => {
    if (!scene || !latest || latest === applied) return;
    const next = latest;
    applied = next;
    scene.update(next.model, next.step, { animate: next.animate });
  };

  const apply = (message: ToHost): void => {
    if (!viewport) return;
    switch (message.type) {
      case 'update':
        // Only the newest model reaches the scene, once per frame however many arrive (a drag
        // sends one per pointer move): older ones waiting for that frame are dropped.
        latest = message;
        if (scene && !applyPending) {
          applyPending = true;
          viewport.animate(() => {
            applyPending = false;
            applyLatest();
            return false;
          });
        }
        break;
      case 'lang':
        lang = message.lang;
        scene?.setLang?.(lang);
        viewport.requestRender();
        break;
      case 'simulate': {
        loseContext ??= viewport.renderer.getContext().getExtension('WEBGL_lose_context');
        if (message.action === 'lose-context') loseContext?.loseContext();
        else loseContext?.restoreContext();
        break;
      }
      // 'resize' and 'event' go to the target (worker.ts); nothing else arrives here
      default:
        break;
    }
  };

  if (!viewport) {
    send({ type: 'status', status: 'noWebGL' });
    return () => undefined;
  }

  void (async () => {
    try {
      const module = await options.loadScene();
      await nextTask(); // let the thread answer messages between the big pieces of work
      scene = module.createScene({
        viewport,
        lang,
        requestRender: () => viewport.requestRender(),
        setParams: (values) => send({ type: 'setParams', values }),
        caption: (id, caption) => {
          const key = JSON.stringify(caption);
          if (captions.get(id) === key) return;
          captions.set(id, key);
          send({ type: 'caption', id, caption });
        },
      });
      const first = latest as Update | null; // (set by messages while the module loaded)
      if (first) {
        scene.update(first.model, first.step, { animate: false });
        applied = first;
      }
      await nextTask();
      await viewport.compile(); // shaders compile before the first frame
      // 'ready' once the first frame is drawn and handed to the page (the next animation frame)
      viewport.renderNow();
      await new Promise((resolve) => requestAnimationFrame(resolve));
      ready = true;
      send({ type: 'status', status: 'ready' });
      report();
    } catch (err) {
      send({ type: 'log', level: 'error', text: err instanceof Error ? `${err.message}\n${err.stack ?? ''}` : String(err) });
      send({ type: 'status', status: 'failed' });
    }
  })();

  return apply;
}
