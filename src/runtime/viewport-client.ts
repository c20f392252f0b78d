/**
 * The page's side of the 3D view. It makes the canvas (`data-viewport="main"`, role img, the
 * view's label, described by the kit's element that says what it shows) and hands it to the scene host (src/runtime/host.ts):
 * - in a Web Worker, as an OffscreenCanvas, where the browser can: three.js then loads,
 *   compiles its shaders and renders there, and the page's thread stays free for the controls
 *   and the formulas. The page forwards the canvas's pointer and wheel events and its size;
 * - else on this thread (the same host, the page's canvas, no forwarding).
 * Either way the page sends plain messages (model, step, language, a reset of the camera) and
 * receives plain ones (status, parameters set by a drag, the cursor, captions, frames drawn,
 * console lines, stills). Over the view's top-right corner it puts a "recentre" button (`resetView`).
 * A still (`snapshot`, and the recent ones a worker keeps sending for printing, `onStill`) is drawn
 * by the host and comes back as a PNG: the page cannot read a canvas a worker draws on. A view on
 * this thread is printed from a copy of its canvas, drawn at that moment (`printFrame`).
 *
 * When the page is hidden or unloaded (`pagehide`) the scene and its renderer are disposed; a
 * page restored from the back/forward cache (`pageshow`, persisted) starts them again on a
 * fresh canvas, with the last model and language.
 */
import type { Lang } from '../kit/i18n';
import type { SceneClient, SceneClientOptions, SceneStatus, StartSceneClient, Still } from '../kit/scene-port';
import type { FromHost, ToHost } from './host';
import { FORWARDED_EVENTS, type ForwardedEvent } from './event-proxy';
import type { Caption, SceneModule } from './scene';
import type { ToWorker } from './worker';
import sceneWorkerUrl from 'virtual:scene-worker';
import './viewport-client.css';

export type HostStatus = Extract<FromHost, { type: 'status' }>['status'];

export type ViewportClientOptions = SceneClientOptions;
export type ViewportClient<M = unknown> = SceneClient<M>;

const pixelRatio = () => Math.min(globalThis.devicePixelRatio || 1, 2);

/** How long a snapshot may take before the page gives up on it (a busy or lost worker), ms. */
const SNAPSHOT_TIMEOUT = 10_000;

/** Can this browser render WebGL in a worker? (OffscreenCanvas with transferControlToOffscreen, module workers.) */
function workerRendering(canvas: HTMLCanvasElement): boolean {
  return typeof canvas.transferControlToOffscreen === 'function' && typeof Worker === 'function' && typeof OffscreenCanvas === 'function';
}

function makeCanvas(box: HTMLElement, label: string, describedBy: string | undefined): HTMLCanvasElement {
  const canvas = document.createElement('canvas');
  canvas.dataset.viewport = 'main';
  canvas.setAttribute('role', 'img');
  canvas.setAttribute('aria-label', label);
  if (describedBy) canvas.setAttribute('aria-describedby', describedBy); // what it shows now, in words
  canvas.className = 'viewport__canvas';
  box.append(canvas);
  return canvas;
}

/** The name of the view's "recentre" button, in each language (the view's own control: the kit's words do not reach here). */
export const RECENTRE_LABEL: Readonly<Record<Lang, string>> = { fr: 'Recentrer la vue', en: 'Recentre the view' };

// a target: a ring, its centre and four ticks (drawn in the button's text colour)
const RECENTRE_ICON =
  '<svg viewBox="0 0 24 24" width="22" height="22" aria-hidden="true" focusable="false"><circle cx="12" cy="12" r="6.5" fill="none" stroke="currentColor" stroke-width="2"/>' +
  '<circle cx="12" cy="12" r="2.2" fill="currentColor"/><path d="M12 1.5v4M12 18.5v4M1.5 12h4M18.5 12h4" stroke="currentColor" stroke-width="2" stroke-linecap="round"/></svg>';

/**
 * The button over the view's top-right corner that puts the camera back where the scene placed
 * it (`resetView`): hidden until the view has drawn, and while it cannot draw (no WebGL, a failed
 * scene, a lost context).
 */
function makeRecentre(box: HTMLElement, lang: Lang, onClick: () => void) {
  const button = document.createElement('button');
  button.type = 'button';
  button.className = 'viewport__recentre';
  button.dataset.viewportAction = 'recentre';
  button.hidden = true;
  button.innerHTML = RECENTRE_ICON;
  button.addEventListener('click', onClick);
  box.append(button);
  const setLang = (l: Lang) => {
    button.setAttribute('aria-label', RECENTRE_LABEL[l]);
    button.title = RECENTRE_LABEL[l];
  };
  setLang(lang);
  return {
    setLang,
    status(status: SceneStatus) {
      button.hidden = !(status === 'ready' || status === 'contextRestored');
    },
  };
}

/** One run of the host: on a canvas of its own, in a worker or on this thread, until `stop`. */
interface Session<M> {
  readonly mode: () => 'worker' | 'page';
  readonly send: (message: ToHost<M>) => void;
  readonly canvas: () => HTMLCanvasElement;
  /** Dispose the scene and the renderer, and remove the canvas. */
  readonly stop: () => void;
}

/** Start the 3D view in `box`. */
export const startViewportClient: StartSceneClient = <M>(o: ViewportClientOptions): ViewportClient<M> => {
  const { box } = o;
  let label = o.label;
  let lang = o.lang;
  const captions = new Map<string, HTMLElement>();

  const showCaption = (id: string, caption: Caption | null) => {
    let p = captions.get(id);
    if (!caption) {
      p?.remove();
      captions.delete(id);
      return;
    }
    if (!p) {
      p = document.createElement('p');
      p.setAttribute('aria-hidden', 'true'); // the canvas's label says what the view shows
      p.dataset.caption = id;
      box.append(p);
      captions.set(id, p);
    }
    p.className = `viewport__caption${caption.className ? ` ${caption.className}` : ''}`;
    if (p.textContent !== caption.text) p.textContent = caption.text;
    const r = caption.rect;
    if (r) {
      // on the rectangle's top edge (rectangles are measured from the canvas's bottom-left)
      Object.assign(p.style, { left: `${r.x - 2}px`, right: 'auto', bottom: `${r.y + r.h + 2}px`, maxWidth: `${r.w + 4}px` });
      p.dataset.rect = `${r.x},${r.y},${r.w},${r.h}`; // the view's rectangle, for tests
    } else {
      p.removeAttribute('style');
      delete p.dataset.rect;
    }
  };

  const recentre = makeRecentre(box, lang, () => resetView());

  // whether the view has a picture (it can be printed, or saved)
  let drawable = false;
  const receive = (m: FromHost) => {
    switch (m.type) {
      case 'status':
        drawable = m.status === 'ready' || m.status === 'contextRestored';
        recentre.status(m.status);
        o.onStatus(m.status);
        break;
      case 'setParams':
        o.onSetParams(m.values);
        break;
      case 'cursor':
        if (session) session.canvas().style.cursor = m.value;
        break;
      case 'caption':
        showCaption(m.id, m.caption);
        break;
      case 'drawn':
        o.onDrawn?.(m.rev);
        break;
      case 'updateTime':
        o.onUpdateTime?.(m.ms);
        break;
      case 'log':
        console[m.level](m.text);
        break;
      case 'still':
        if (m.id === null) {
          if (m.still) o.onStill?.(m.still);
        } else answer(m.id, m.still);
        break;
    }
  };

  // snapshots asked for and not answered yet
  const waiting = new Map<number, (still: Still | null) => void>();
  let nextId = 1;
  function answer(id: number, still: Still | null): void {
    waiting.get(id)?.(still);
    waiting.delete(id);
  }
  const snapshot = (): Promise<Still | null> => {
    if (!session) return Promise.resolve(null);
    const id = nextId++;
    const answered = new Promise<Still | null>((resolve) => waiting.set(id, resolve));
    setTimeout(() => answer(id, null), SNAPSHOT_TIMEOUT);
    session.send({ type: 'snapshot', id });
    return answered;
  };
  // A recent still for printing, from a worker (its canvas cannot be read here), while the page is
  // visible (a hidden page draws nothing new). On this thread, reading the canvas back would hold
  // the page: `printFrame` draws the frame the print takes instead.
  const stillsWanted = () => o.onStill !== undefined && document.visibilityState === 'visible';
  if (o.onStill) {
    document.addEventListener('visibilitychange', () => {
      if (session?.mode() === 'worker') session.send({ type: 'stills', on: stillsWanted() });
    });
  }

  // The newest model: a restarted session starts from it (and from the current language).
  let lastUpdate: Extract<ToHost<M>, { type: 'update' }> | null = null;

  const start = (): Session<M> => {
    let canvas = makeCanvas(box, label, o.describedBy);
    let stopped = false;
    const size = () => ({ width: box.clientWidth, height: box.clientHeight, pixelRatio: pixelRatio() });
    // Messages from a stopped session's host (a worker finishing its work) are not the page's concern.
    const receiveLive = (m: FromHost) => {
      if (!stopped) receive(m);
    };

    // ---- on this thread -------------------------------------------------------------------
    let pageHost: ((m: ToHost<M>) => void) | null = null;
    const queued: ToHost<M>[] = [];
    const startOnPage = async () => {
      const [{ startHost }, { canvasTarget }] = await Promise.all([import('./host'), import('../three/viewport')]);
      if (stopped) return;
      pageHost = startHost<M>({ target: canvasTarget(canvas, box), lang, loadScene: o.loadScene as () => Promise<SceneModule<M>>, send: receiveLive });
      for (const m of queued.splice(0)) pageHost(m);
    };

    if (!workerRendering(canvas)) {
      void startOnPage();
      return {
        mode: () => 'page',
        send: (m) => (pageHost ? pageHost(m) : queued.push(m)),
        canvas: () => canvas,
        stop() {
          stopped = true;
          pageHost?.({ type: 'stop' });
          canvas.remove();
        },
      };
    }

    // ---- in a worker ----------------------------------------------------------------------
    let worker: Worker | null = new Worker(sceneWorkerUrl, { type: 'module', name: `scene-${o.slug}` });
    const post = (w: Worker, message: ToWorker<M>, transfer: Transferable[] = []) => w.postMessage(message, transfer);
    let answered = false;
    const offscreen = canvas.transferControlToOffscreen();
    const s = size();
    post(worker, { type: 'init', slug: o.slug, lang, canvas: offscreen, ...s }, [offscreen]);
    const sent: ToHost<M>[] = []; // replayed if the worker cannot start and the page takes over
    worker.onmessage = (e: MessageEvent<FromHost>) => {
      answered = true;
      receiveLive(e.data);
    };
    worker.onerror = (e) => {
      if (answered || !worker || stopped) return;
      // The worker did not even start (no module workers here): the page renders instead, on a
      // fresh canvas (the first one belongs to the OffscreenCanvas now).
      e.preventDefault();
      worker.terminate();
      worker = null;
      stopForwarding();
      const fresh = makeCanvas(box, canvas.getAttribute('aria-label') ?? label, o.describedBy);
      canvas.replaceWith(fresh);
      canvas = fresh;
      queued.push(...sent.filter((m) => m.type !== 'event' && m.type !== 'resize'));
      void startOnPage();
    };

    const send = (m: ToHost<M>) => {
      if (worker) {
        post(worker, m);
        if (m.type === 'update' || m.type === 'lang') sent.splice(0, sent.length, ...sent.filter((x) => x.type !== m.type), m);
      } else if (pageHost) pageHost(m);
      else queued.push(m);
    };

    // The canvas's events, replayed in the worker on its proxy element (coordinates from the canvas's top-left).
    const forward = (e: Event) => {
      const p = e as PointerEvent & WheelEvent;
      if (e.type === 'wheel' || e.type === 'contextmenu') e.preventDefault(); // zoom the view, not the page
      if (e.type === 'pointerdown') {
        try {
          canvas.setPointerCapture(p.pointerId); // moves and the release keep coming while the pointer is down
        } catch {
          /* the pointer is already gone */
        }
      }
      const r = canvas.getBoundingClientRect();
      const event: ForwardedEvent = {
        type: e.type,
        clientX: p.clientX - r.left,
        clientY: p.clientY - r.top,
        button: p.button,
        buttons: p.buttons,
        ctrlKey: p.ctrlKey,
        shiftKey: p.shiftKey,
        altKey: p.altKey,
        metaKey: p.metaKey,
        ...('pointerId' in p ? { pointerId: p.pointerId, pointerType: p.pointerType, isPrimary: p.isPrimary } : {}),
        ...(e.type === 'wheel' ? { deltaX: p.deltaX, deltaY: p.deltaY, deltaZ: p.deltaZ, deltaMode: p.deltaMode } : {}),
      };
      send({ type: 'event', event });
    };
    for (const type of FORWARDED_EVENTS) canvas.addEventListener(type, forward, { passive: type !== 'wheel' && type !== 'contextmenu' });
    let last = s;
    const onResize = () => {
      const now = size();
      if (now.width === last.width && now.height === last.height && now.pixelRatio === last.pixelRatio) return;
      last = now;
      send({ type: 'resize', ...now });
    };
    const observer = new ResizeObserver(onResize);
    observer.observe(box);
    window.addEventListener('resize', onResize);
    function stopForwarding(): void {
      for (const type of FORWARDED_EVENTS) canvas.removeEventListener(type, forward);
      observer.disconnect();
      window.removeEventListener('resize', onResize);
    }

    if (o.onStill) send({ type: 'stills', on: stillsWanted() });
    return {
      mode: () => (worker ? 'worker' : 'page'),
      send,
      canvas: () => canvas,
      stop() {
        if (worker) {
          stopForwarding();
          // The worker disposes the scene and the renderer, then closes itself (terminating it
          // now would skip that).
          post(worker, { type: 'stop' });
        } else pageHost?.({ type: 'stop' });
        stopped = true;
        canvas.remove();
      },
    };
  };

  let session: Session<M> | null = start();

  const send = (m: ToHost<M>) => {
    if (m.type === 'update') lastUpdate = m;
    else if (m.type === 'lang') {
      lang = m.lang;
      recentre.setLang(lang);
    }
    session?.send(m);
  };
  function resetView(): void {
    session?.send({ type: 'resetView' });
  }

  // The view goes away with the page; a page restored from the back/forward cache gets it back.
  addEventListener('pagehide', () => {
    session?.stop();
    session = null;
    drawable = false;
    for (const id of [...waiting.keys()]) answer(id, null);
    for (const id of [...captions.keys()]) showCaption(id, null);
  });
  addEventListener('pageshow', (e) => {
    if (!e.persisted || session) return;
    session = start();
    if (lastUpdate) session.send({ ...lastUpdate, animate: false });
  });

  return {
    get mode() {
      return session?.mode() ?? 'page';
    },
    send,
    setLabel: (next) => {
      label = next;
      session?.canvas().setAttribute('aria-label', next);
    },
    resetView,
    snapshot,
    printFrame() {
      if (!session || session.mode() !== 'page' || !drawable) return null;
      session.send({ type: 'draw' }); // (the host is on this thread: drawn before this returns)
      const view = session.canvas();
      const copy = document.createElement('canvas');
      copy.width = view.width;
      copy.height = view.height;
      copy.getContext('2d')?.drawImage(view, 0, 0);
      return copy;
    },
  };
};
