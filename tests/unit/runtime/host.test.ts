// The scene host, in Node: without WebGL it says so once and ignores what the page sends; with
// a fake viewport (animation frames run by hand) and a fake scene module it shows only the
// newest model, once per frame, answers `drawn` once a frame showing it has been handed over,
// and disposes the scene whenever it goes away.
import { Mesh, MeshBasicMaterial, Scene, SphereGeometry } from 'three';
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { canvasPng, startHost, type FromHost, type ToHost } from '../../../src/runtime/host';
import type { SceneContext } from '../../../src/runtime/scene';
import type { Viewport, ViewportOptions, ViewportTarget } from '../../../src/three/viewport';

describe('startHost without WebGL', () => {
  it('reports noWebGL when the canvas has no WebGL 2 context, loads no scene and logs nothing', () => {
    const canvas = { getContext: vi.fn(() => null), addEventListener() {}, removeEventListener() {} };
    const target = { canvas, element: canvas, size: () => ({ width: 100, height: 80, pixelRatio: 1 }), onResize: () => () => undefined } as unknown as ViewportTarget;
    const sent: FromHost[] = [];
    const loadScene = vi.fn();
    const error = vi.spyOn(console, 'error');
    const handle = startHost({ target, lang: 'en', loadScene, send: (m) => sent.push(m) });
    handle({ type: 'update', model: { x: 1 }, step: 0, animate: false, rev: 1 });
    handle({ type: 'lang', lang: 'fr' });
    expect(sent).toEqual([{ type: 'status', status: 'noWebGL' }]);
    expect(loadScene).not.toHaveBeenCalled();
    expect(error).not.toHaveBeenCalled();
  });
});

// ---- a viewport without WebGL, whose frames run when the test says -------------------------

let frameQueue: FrameRequestCallback[] = [];
/** Run one animation frame: the callbacks queued before it (later requests wait for the next). */
const tick = (): void => {
  const callbacks = frameQueue;
  frameQueue = [];
  for (const cb of callbacks) cb(performance.now());
};
const settle = async (): Promise<void> => {
  for (let i = 0; i < 6; i++) await new Promise((resolve) => setTimeout(resolve, 0));
};

/** A canvas that encodes itself as a PNG (an OffscreenCanvas's convertToBlob), `fail`: it cannot. */
function fakeCanvas(width = 200, height = 100) {
  const png = new Uint8Array([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  const canvas = { width, height, fail: false, convertToBlob: vi.fn(async () => {
    if (canvas.fail) throw new Error('no encoder');
    return new Blob([png], { type: 'image/png' });
  }) };
  return canvas;
}

/** Like src/three's viewport: steps run at a frame, then it draws (on demand, one frame for many requests). */
function fakeViewport() {
  let options: ViewportOptions = {};
  let scheduled = false;
  let steps: ((dt: number) => boolean)[] = [];
  const draws: number[] = [];
  const mainView = { camera: null, rect: () => ({ x: 0, y: 0, w: 1, h: 1 }) };
  let views: readonly unknown[] = [mainView];
  let disposed = false;
  const schedule = () => {
    if (scheduled || disposed) return;
    scheduled = true;
    requestAnimationFrame(() => {
      scheduled = false;
      const running = steps;
      steps = [];
      for (const s of running) if (s(0.016)) steps.push(s);
      viewport.renderNow();
      if (steps.length) schedule();
    });
  };
  const canvas = fakeCanvas();
  const viewport = {
    renderer: { domElement: canvas },
    requestRender: schedule,
    renderNow: () => {
      draws.push(draws.length);
      options.onRender?.();
    },
    animate(step: (dt: number) => boolean) {
      steps.push(step);
      schedule();
      return () => void (steps = steps.filter((s) => s !== step));
    },
    compile: vi.fn(async () => undefined),
    resetView: vi.fn(),
    dispose: vi.fn(() => void (disposed = true)),
    scene: new Scene(),
    mainView,
    get views() {
      return views;
    },
    setViews: (next: readonly unknown[]) => void (views = next),
  } as unknown as Viewport;
  const create = (_target: ViewportTarget, o: ViewportOptions = {}) => {
    options = o;
    return viewport;
  };
  return { create, viewport, draws, canvas, options: () => options };
}

interface Model {
  readonly n: number;
}

/** A host on the fake viewport with a fake scene module; the first `failures` updates to the model n = 2 throw. */
function hostWithScene(failures = 0, stillDelay?: number) {
  const fake = fakeViewport();
  const updates: { model: Model; step: number; animate: boolean }[] = [];
  const dispose = vi.fn();
  /** Each target the scenes were given, with the number of the scene (1 for the first made). */
  const targets: { scene: number; target: unknown }[] = [];
  let made = 0;
  const scene = {
    createScene: vi.fn(({ viewport }: SceneContext) => {
      const number = ++made;
      // the scene's own objects, which the host frees when the scene goes away
      viewport.scene.add(new Mesh(new SphereGeometry(1), new MeshBasicMaterial()));
      return {
        update: (model: Model, step: number, { animate }: { animate: boolean }) => {
          if (model.n === 2 && failures-- > 0) throw new Error(`cannot show ${model.n}`);
          updates.push({ model, step, animate });
        },
        target: (target: unknown) => targets.push({ scene: number, target }),
        dispose,
      };
    }),
  };
  const sent: FromHost[] = [];
  const handle = startHost({
    target: {} as ViewportTarget,
    lang: 'en',
    loadScene: () => Promise.resolve(scene),
    send: (m) => sent.push(m),
    createViewport: fake.create,
    stillDelay,
  });
  const update = (n: number, animate = true): ToHost<Model> => ({ type: 'update', model: { n }, step: 0, animate, rev: n });
  const drawn = () => sent.filter((m) => m.type === 'drawn').map((m) => (m as { rev: number }).rev);
  return { fake, updates, dispose, scene, sent, handle, update, drawn, targets };
}

describe('startHost with a scene', () => {
  beforeEach(() => {
    frameQueue = [];
    vi.stubGlobal('requestAnimationFrame', (cb: FrameRequestCallback) => frameQueue.push(cb));
  });
  afterEach(() => vi.unstubAllGlobals());

  it('says drawn(rev) once the first frame showing the model has been handed over, after ready', async () => {
    const h = hostWithScene();
    h.handle(h.update(1));
    await settle();
    expect(h.updates).toEqual([{ model: { n: 1 }, step: 0, animate: false }]); // the first picture never animates
    expect(h.fake.draws.length).toBe(1);
    expect(h.drawn()).toEqual([]); // drawn, not yet on screen
    tick();
    await settle();
    const statuses = h.sent.filter((m) => m.type === 'status' || m.type === 'drawn');
    expect(statuses).toEqual([{ type: 'status', status: 'ready' }, { type: 'drawn', rev: 1 }]);
  });

  it('draws a later update at the next frame and says drawn at the one after', async () => {
    const h = hostWithScene();
    h.handle(h.update(1));
    await settle();
    tick();
    await settle();
    h.handle(h.update(2));
    expect(h.updates.length).toBe(1); // nothing before the frame
    tick();
    expect(h.updates.at(-1)).toEqual({ model: { n: 2 }, step: 0, animate: true });
    expect(h.drawn()).toEqual([1]);
    tick();
    expect(h.drawn()).toEqual([1, 2]);
    tick(); // an orbit or a resize redraws the same model: no new answer
    h.fake.viewport.requestRender();
    tick();
    tick();
    expect(h.drawn()).toEqual([1, 2]);
  });

  it('applies only the newest of a flood of updates, at most once per frame', async () => {
    const h = hostWithScene();
    h.handle(h.update(1));
    await settle();
    tick();
    await settle();
    const before = h.updates.length;
    for (let n = 2; n <= 51; n++) h.handle(h.update(n)); // fifty pointer moves in one task
    tick();
    expect(h.updates.slice(before)).toEqual([{ model: { n: 51 }, step: 0, animate: true }]);
    for (let n = 52; n <= 60; n++) {
      h.handle(h.update(n));
      h.handle(h.update(n + 100));
      tick();
    }
    const later = h.updates.slice(before + 1).map((u) => u.model.n);
    expect(later).toEqual([152, 153, 154, 155, 156, 157, 158, 159, 160]); // one per frame, the newest
    tick();
    expect(h.drawn().at(-1)).toBe(160);
    expect(h.drawn()).not.toContain(52); // dropped models are never drawn
  });

  it('keeps only the newest model that arrived while the scene module loaded', async () => {
    const h = hostWithScene();
    for (let n = 1; n <= 5; n++) h.handle(h.update(n));
    await settle();
    tick();
    await settle();
    expect(h.updates).toEqual([{ model: { n: 5 }, step: 0, animate: false }]);
    expect(h.drawn()).toEqual([5]);
  });

  /** Start a host and let it show model 1 (ready, drawn). */
  const started = async (failures = 0) => {
    const h = hostWithScene(failures);
    h.handle(h.update(1));
    await settle();
    tick();
    await settle();
    expect(h.drawn()).toEqual([1]);
    return h;
  };

  it('disposes the scene, its objects and the viewport when stopped, and ignores what comes after', async () => {
    const h = await started();
    const mesh = h.fake.viewport.scene.children[0] as Mesh;
    const freed = vi.fn();
    mesh.geometry.addEventListener('dispose', freed);
    h.handle({ type: 'stop' });
    expect(h.dispose).toHaveBeenCalledTimes(1);
    expect(freed).toHaveBeenCalledTimes(1);
    expect(h.fake.viewport.scene.children).toEqual([]);
    expect(h.fake.viewport.dispose).toHaveBeenCalledTimes(1);
    const count = h.sent.length;
    h.handle(h.update(2));
    h.handle({ type: 'stop' });
    tick();
    tick();
    expect(h.updates.map((u) => u.model.n)).toEqual([1]);
    expect(h.sent.length).toBe(count);
    expect(h.dispose).toHaveBeenCalledTimes(1);
  });

  it('stopped while the scene module loads: no scene is built, the viewport is disposed, nothing is reported', async () => {
    const h = hostWithScene();
    h.handle(h.update(1));
    h.handle({ type: 'stop' });
    await settle();
    tick();
    await settle();
    expect(h.scene.createScene).not.toHaveBeenCalled();
    expect(h.fake.viewport.dispose).toHaveBeenCalledTimes(1);
    expect(h.sent).toEqual([]);
  });

  it('replaces a scene whose update throws by a fresh one showing the newest model, after disposing it', async () => {
    const error = vi.spyOn(console, 'error');
    const h = await started(1);
    h.handle(h.update(2));
    tick();
    expect(h.dispose).toHaveBeenCalledTimes(1);
    expect(h.scene.createScene).toHaveBeenCalledTimes(2);
    expect(h.fake.viewport.scene.children.length).toBe(1); // the old scene's objects are gone, the new one's are there
    expect(h.sent).toContainEqual(expect.objectContaining({ type: 'log', level: 'error', text: expect.stringMatching(/cannot show 2/) }));
    expect(h.sent).not.toContainEqual({ type: 'status', status: 'failed' });
    expect(h.updates.at(-1)).toEqual({ model: { n: 2 }, step: 0, animate: false }); // the fresh scene's first picture
    h.handle(h.update(3));
    tick();
    tick();
    expect(h.updates.at(-1)).toEqual({ model: { n: 3 }, step: 0, animate: true });
    expect(h.drawn().at(-1)).toBe(3);
    expect(error).not.toHaveBeenCalled(); // said to the page, which logs it
    error.mockRestore();
  });

  it('gives a target task\'s target to the scene (one sent while it loads once it is made, and again to a scene that replaces it), and its hiding', async () => {
    const h = hostWithScene(1);
    h.handle({ type: 'target', target: { rho: 5 } });
    h.handle(h.update(1));
    await settle();
    tick();
    await settle();
    expect(h.targets).toEqual([{ scene: 1, target: { rho: 5 } }]);
    h.handle({ type: 'target', target: null });
    h.handle({ type: 'target', target: { rho: 6 } });
    const draws = h.fake.draws.length;
    tick();
    expect(h.fake.draws.length).toBe(draws + 1); // one frame shows it
    h.handle(h.update(2)); // the scene throws: a fresh one is made, with the target shown
    tick();
    expect(h.targets).toEqual([{ scene: 1, target: { rho: 5 } }, { scene: 1, target: null }, { scene: 1, target: { rho: 6 } }, { scene: 2, target: { rho: 6 } }]);
  });

  it('a scene that fails again is disposed and the view reports failed', async () => {
    const h = await started(2);
    h.handle(h.update(2));
    tick();
    tick();
    expect(h.scene.createScene).toHaveBeenCalledTimes(2);
    expect(h.dispose).toHaveBeenCalledTimes(2);
    expect(h.fake.viewport.scene.children).toEqual([]);
    expect(h.sent.at(-1)).toEqual({ type: 'status', status: 'failed' });
    expect(h.drawn()).toEqual([1]); // the model it could not show is never said to be drawn
    h.handle(h.update(4));
    tick();
    tick();
    expect(h.updates.map((u) => u.model.n)).toEqual([1]);
  });

  it('a start that fails after the scene is built disposes it and reports failed', async () => {
    const h = hostWithScene();
    vi.mocked(h.fake.viewport.compile).mockRejectedValueOnce(new Error('no shaders'));
    h.handle(h.update(1));
    await settle();
    expect(h.dispose).toHaveBeenCalledTimes(1);
    expect(h.fake.viewport.scene.children).toEqual([]);
    expect(h.sent.at(-1)).toEqual({ type: 'status', status: 'failed' });
    expect(h.sent.some((m) => m.type === 'status' && m.status === 'ready')).toBe(false);
  });

  it('passes a scene\'s reported mesh update time to the page, and drops one that is not a time', async () => {
    const h = hostWithScene();
    h.handle(h.update(1));
    await settle();
    const ctx = h.scene.createScene.mock.calls[0]![0];
    ctx.reportUpdateTime(3.25);
    ctx.reportUpdateTime(Number.NaN);
    ctx.reportUpdateTime(-1);
    expect(h.sent.filter((m) => m.type === 'updateTime')).toEqual([{ type: 'updateTime', ms: 3.25 }]);
  });
});

describe('captions over the view', () => {
  beforeEach(() => {
    frameQueue = [];
    vi.stubGlobal('requestAnimationFrame', (cb: FrameRequestCallback) => frameQueue.push(cb));
  });
  afterEach(() => vi.unstubAllGlobals());

  it('a French caption gets French typography, an English one is sent as written, each once', async () => {
    const h = hostWithScene();
    h.handle({ type: 'lang', lang: 'fr' });
    h.handle(h.update(1));
    await settle();
    const ctx = h.scene.createScene.mock.calls[0]![0];
    const captions = () => h.sent.filter((m) => m.type === 'caption');
    ctx.caption('naive', { text: 'Faux : J n', className: 'x' });
    ctx.caption('naive', { text: 'Faux : J n', className: 'x' });
    expect(captions()).toEqual([{ type: 'caption', id: 'naive', caption: { text: 'Faux\u202f: J n', className: 'x' } }]);
    h.handle({ type: 'lang', lang: 'en' });
    ctx.caption('naive', { text: 'Wrong: J n', className: 'x' });
    ctx.caption('other', null);
    expect(captions().slice(1)).toEqual([
      { type: 'caption', id: 'naive', caption: { text: 'Wrong: J n', className: 'x' } },
      { type: 'caption', id: 'other', caption: null },
    ]);
  });
});

describe('the view’s reset', () => {
  beforeEach(() => {
    frameQueue = [];
    vi.stubGlobal('requestAnimationFrame', (cb: FrameRequestCallback) => frameQueue.push(cb));
  });
  afterEach(() => vi.unstubAllGlobals());

  it('puts the camera back at its home (Viewport.resetView), leaves the scene’s model alone, and does nothing once stopped', async () => {
    const h = hostWithScene();
    h.handle(h.update(1));
    await settle();
    tick();
    const updates = h.updates.length;
    h.handle({ type: 'resetView' });
    expect(h.fake.viewport.resetView).toHaveBeenCalledTimes(1);
    tick();
    expect(h.updates.length).toBe(updates);
    h.handle({ type: 'stop' });
    h.handle({ type: 'resetView' });
    expect(h.fake.viewport.resetView).toHaveBeenCalledTimes(1);
  });
});

describe('stills of the view', () => {
  beforeEach(() => {
    frameQueue = [];
    vi.stubGlobal('requestAnimationFrame', (cb: FrameRequestCallback) => frameQueue.push(cb));
  });
  afterEach(() => {
    vi.useRealTimers();
    vi.unstubAllGlobals();
  });
  /** Under fake timers: run the host's start-up (its tasks and its first frame) until it is ready. */
  const start = async (h: ReturnType<typeof hostWithScene>) => {
    const ready = () => h.sent.some((m) => m.type === 'status' && m.status === 'ready');
    for (let i = 0; i < 10 && !ready(); i++) {
      await vi.advanceTimersByTimeAsync(1);
      tick();
    }
    expect(h.sent, JSON.stringify(h.sent)).toContainEqual({ type: 'status', status: 'ready' });
  };
  const stills = (sent: FromHost[]) => sent.filter((m): m is Extract<FromHost, { type: 'still' }> => m.type === 'still');

  it('answers a snapshot with a PNG of a frame drawn for it, at the canvas’s size and the revision shown, under the same id', async () => {
    const h = hostWithScene();
    h.handle(h.update(1));
    await settle();
    tick();
    await settle();
    const draws = h.fake.draws.length;
    h.handle({ type: 'snapshot', id: 7 });
    expect(h.fake.draws.length).toBe(draws + 1); // drawn at once: the drawing buffer is read in the same task
    await settle();
    const [answer] = stills(h.sent);
    expect(answer).toMatchObject({ id: 7, still: { width: 200, height: 100, rev: 1 } });
    expect(answer?.still?.blob.type).toBe('image/png');
    expect(answer?.still?.blob.size).toBeGreaterThan(0);
    // that frame shows nothing new: no second `drawn`
    tick();
    await settle();
    expect(h.drawn()).toEqual([1]);
  });

  it('answers null before the first frame, once stopped, without WebGL, and when the canvas cannot be encoded (with a warning)', async () => {
    const h = hostWithScene();
    h.handle({ type: 'snapshot', id: 1 }); // loading
    h.handle(h.update(1));
    await settle();
    tick();
    await settle();
    h.fake.canvas.fail = true;
    h.handle({ type: 'snapshot', id: 2 });
    await settle();
    h.handle({ type: 'stop' });
    h.handle({ type: 'snapshot', id: 3 });
    await settle();
    expect(stills(h.sent)).toEqual([1, 2, 3].map((id) => ({ type: 'still', id, still: null })));
    expect(h.sent.filter((m) => m.type === 'log').map((m) => (m as { text: string }).text)).toEqual([expect.stringMatching(/^still: no encoder/)]);

    const canvas = { getContext: () => null, addEventListener() {}, removeEventListener() {} };
    const target = { canvas, element: canvas, size: () => ({ width: 100, height: 80, pixelRatio: 1 }), onResize: () => () => undefined } as unknown as ViewportTarget;
    const sent: FromHost[] = [];
    startHost({ target, lang: 'en', loadScene: vi.fn(), send: (m) => sent.push(m) })({ type: 'snapshot', id: 4 });
    expect(sent).toEqual([{ type: 'status', status: 'noWebGL' }, { type: 'still', id: 4, still: null }]);
  });

  it('with stills on, sends one once no frame has been drawn for the delay, never while frames keep coming, and none again until the picture changes', async () => {
    vi.useFakeTimers({ toFake: ['setTimeout', 'clearTimeout'] });
    const h = hostWithScene(0, 500);
    const wait = async (ms: number) => {
      await vi.advanceTimersByTimeAsync(ms);
    };
    h.handle({ type: 'stills', on: true });
    h.handle(h.update(1));
    await start(h);
    // a drag: a new model every 100 ms, each drawn at the next frame
    for (let n = 2; n < 12; n++) {
      h.handle(h.update(n));
      tick();
      await wait(100);
    }
    expect(stills(h.sent)).toEqual([]);
    await wait(400);
    expect(stills(h.sent)).toHaveLength(1);
    expect(stills(h.sent)[0]).toMatchObject({ id: null, still: { width: 200, height: 100, rev: 11 } });
    // nothing drawn since: the page has that picture already, even if stills are asked for again
    h.handle({ type: 'stills', on: false });
    h.handle({ type: 'stills', on: true });
    await wait(2000);
    expect(stills(h.sent)).toHaveLength(1);
    // a frame (an orbit, a resize) changes the picture: another still, after the delay
    h.fake.viewport.requestRender();
    tick();
    await wait(499);
    expect(stills(h.sent)).toHaveLength(1);
    await wait(1);
    expect(stills(h.sent)).toHaveLength(2);
  });

  it('sends none while stills are off, nor once turned off before the delay ends, nor after a stop', async () => {
    vi.useFakeTimers({ toFake: ['setTimeout', 'clearTimeout'] });
    const h = hostWithScene(0, 500);
    h.handle(h.update(1));
    await start(h);
    await vi.advanceTimersByTimeAsync(2000);
    expect(stills(h.sent)).toEqual([]);
    h.handle({ type: 'stills', on: true }); // (the first picture was never sent: one comes)
    await vi.advanceTimersByTimeAsync(200);
    h.handle({ type: 'stills', on: false });
    await vi.advanceTimersByTimeAsync(2000);
    expect(stills(h.sent)).toEqual([]);
    h.handle({ type: 'stills', on: true });
    h.handle({ type: 'stop' });
    await vi.advanceTimersByTimeAsync(2000);
    expect(stills(h.sent)).toEqual([]);
  });

  it('draws a frame at once on `draw` (what a print takes from a canvas on the page), only once the view is ready', async () => {
    const h = hostWithScene();
    h.handle({ type: 'draw' });
    expect(h.fake.draws.length).toBe(0);
    h.handle(h.update(1));
    await settle();
    tick();
    await settle();
    const draws = h.fake.draws.length;
    h.handle({ type: 'draw' });
    expect(h.fake.draws.length).toBe(draws + 1);
  });
});

describe('canvasPng', () => {
  it('encodes an OffscreenCanvas with convertToBlob and a canvas element with toBlob, as PNG', async () => {
    const blob = new Blob(['x'], { type: 'image/png' });
    const offscreen = { convertToBlob: vi.fn(async () => blob) };
    expect(await canvasPng(offscreen as unknown as OffscreenCanvas)).toBe(blob);
    expect(offscreen.convertToBlob).toHaveBeenCalledWith({ type: 'image/png' });
    const types: unknown[] = [];
    const element = { toBlob: (done: (b: Blob | null) => void, type?: string) => (types.push(type), done(blob)) };
    expect(await canvasPng(element as unknown as HTMLCanvasElement)).toBe(blob);
    expect(types).toEqual(['image/png']);
  });
});
