/**
 * The Web Worker that renders a lesson's 3D view on an OffscreenCanvas (see host.ts). The page
 * (src/runtime/viewport-client.ts) sends `init` with the transferred canvas, then the host's
 * messages; pointer and wheel events are replayed on an ElementProxy that stands in for the
 * canvas element.
 */
import type { Lang } from '../kit/i18n';
import type { ViewportTarget } from '../three/viewport';
import { ElementProxy } from './event-proxy';
import { startHost, type FromHost, type ToHost } from './host';
import type { SceneModule } from './scene';
import scenes from 'virtual:lesson-scenes';

/** The first message: the canvas (transferred), the lesson and the size. */
export interface WorkerInit {
  readonly type: 'init';
  readonly slug: string;
  readonly lang: Lang;
  readonly canvas: OffscreenCanvas;
  readonly width: number;
  readonly height: number;
  readonly pixelRatio: number;
}

/**
 * Everything the page posts to the worker: `init`, then the host's messages. The worker serves
 * any lesson, so the model is `unknown` here; the page's side is typed by the lesson's model.
 */
export type ToWorker<M = unknown> = WorkerInit | ToHost<M>;

// (typed by hand: the DOM library types `self` as a Window, whose postMessage takes an origin)
const scope = self as unknown as { postMessage(message: unknown): void };
const post = (message: FromHost) => scope.postMessage(message);

// The page's console is where people (and the browser tests) look: warnings and errors raised
// here (three.js's included) are repeated there.
for (const level of ['warn', 'error'] as const) {
  const original = console[level].bind(console);
  console[level] = (...args: unknown[]) => {
    original(...args);
    post({ type: 'log', level, text: args.map((a) => (a instanceof Error ? a.message : String(a))).join(' ') });
  };
}
self.addEventListener('error', (e) => post({ type: 'log', level: 'error', text: `worker: ${e.message}` }));
self.addEventListener('unhandledrejection', (e) => post({ type: 'log', level: 'error', text: `worker: ${String(e.reason)}` }));

let handle: ((message: ToHost<unknown>) => void) | null = null;
let proxy: ElementProxy | null = null;
const resizeListeners = new Set<() => void>();
let size = { width: 0, height: 0, pixelRatio: 1 };

self.onmessage = (e: MessageEvent<ToWorker>) => {
  const message = e.data;
  if (message.type === 'init') {
    const element = new ElementProxy(post);
    proxy = element;
    size = { width: message.width, height: message.height, pixelRatio: message.pixelRatio };
    element.setSize(size.width, size.height);
    const target: ViewportTarget = {
      canvas: message.canvas,
      element: element as unknown as HTMLElement,
      size: () => size,
      onResize(listener) {
        resizeListeners.add(listener);
        return () => resizeListeners.delete(listener);
      },
    };
    // the built lessons' scene modules (src/kit/build/lesson-scenes.ts), each its own chunk
    const load = Object.hasOwn(scenes, message.slug) ? (scenes[message.slug] as () => Promise<SceneModule<unknown>>) : undefined;
    handle = startHost({
      target,
      lang: message.lang,
      loadScene: load ?? (() => Promise.reject(new Error(`no scene module for lesson "${message.slug}"`))),
      send: post,
    });
    return;
  }
  if (message.type === 'resize') {
    size = { width: message.width, height: message.height, pixelRatio: message.pixelRatio };
    proxy?.setSize(size.width, size.height);
    resizeListeners.forEach((l) => l());
  } else if (message.type === 'event') {
    proxy?.deliver(message.event);
  } else if (message.type === 'stop') {
    // the page is hidden or unloaded: the host disposes the scene and the renderer, and the worker ends
    handle?.(message);
    handle = null;
    resizeListeners.clear();
    self.close();
  } else {
    handle?.(message);
  }
};
