// The scene host, in Node: without WebGL it says so once and ignores what the page sends; with
// a fake viewport (animation frames run by hand) and a fake scene module it shows only the
// newest model, once per frame, and answers `drawn` once a frame showing it has been handed over.
import { afterEach, beforeEach, describe, expect, it, vi } from 'vitest';
import { startHost, type FromHost, type ToHost } from '../../../src/runtime/host';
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

/** Like src/three's viewport: steps run at a frame, then it draws (on demand, one frame for many requests). */
function fakeViewport() {
  let options: ViewportOptions = {};
  let scheduled = false;
  let steps: ((dt: number) => boolean)[] = [];
  const draws: number[] = [];
  const schedule = () => {
    if (scheduled) return;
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
  const viewport = {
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
    compile: async () => undefined,
    dispose: vi.fn(),
  } as unknown as Viewport;
  const create = (_target: ViewportTarget, o: ViewportOptions = {}) => {
    options = o;
    return viewport;
  };
  return { create, viewport, draws, options: () => options };
}

interface Model {
  readonly n: number;
}

function hostWithScene() {
  const fake = fakeViewport();
  const updates: { model: Model; step: number; animate: boolean }[] = [];
  const dispose = vi.fn();
  const scene = {
    createScene: vi.fn(() => ({
      update: (model: Model, step: number, { animate }: { animate: boolean }) => updates.push({ model, step, animate }),
      dispose,
    })),
  };
  const sent: FromHost[] = [];
  const handle = startHost({
    target: {} as ViewportTarget,
    lang: 'en',
    loadScene: () => Promise.resolve(scene),
    send: (m) => sent.push(m),
    createViewport: fake.create,
  });
  const update = (n: number, animate = true): ToHost => ({ type: 'update', model: { n }, step: 0, animate, rev: n });
  const drawn = () => sent.filter((m) => m.type === 'drawn').map((m) => (m as { rev: number }).rev);
  return { fake, updates, dispose, scene, sent, handle, update, drawn };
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
});
