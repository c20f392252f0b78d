// Tests of the parts of src/three/viewport.ts that need no WebGL: the view-rectangle layouts,
// the z-up camera, and the null returned (with nothing logged, no canvas added) when the
// browser has no WebGL 2. The rendering itself is checked in a real Chromium by tests/e2e.
import { OrthographicCamera } from 'three';
import { afterEach, describe, expect, it, vi } from 'vitest';
import { createCamera, createViewport, fullRect, insetRect, splitRect, type ViewportTarget } from '../../../src/three/viewport';

describe('view rectangles (CSS px from the bottom-left)', () => {
  it('fullRect is the canvas', () => {
    expect(fullRect(800, 600)).toEqual({ x: 0, y: 0, w: 800, h: 600 });
  });

  it('insetRect sits in its corner with the canvas aspect, larger on a phone', () => {
    expect(insetRect(0.25, 'bottom-right', 10)(800, 600)).toEqual({ x: 590, y: 10, w: 200, h: 150 });
    expect(insetRect(0.25, 'top-left', 10)(800, 600)).toEqual({ x: 10, y: 440, w: 200, h: 150 });
    expect(insetRect(0.25)(400, 600).w).toBe(180);
    expect(insetRect(0.3, 'bottom-right', 10, 4 / 3)(1000, 600)).toEqual({ x: 750, y: 10, w: 240, h: 180 });
    expect(insetRect(0.5, 'bottom-left', 0, 4)(1000, 600)).toEqual({ x: 0, y: 0, w: 600, h: 150 }); // at most 60% wide
  });

  it('splitRect goes side by side on a wide canvas and stacks (part 0 on top) on a tall one', () => {
    expect(splitRect(0, 0.5, 2)(800, 400)).toEqual({ x: 0, y: 0, w: 399, h: 400 });
    expect(splitRect(1, 0.5, 2)(800, 400)).toEqual({ x: 401, y: 0, w: 399, h: 400 });
    expect(splitRect(0, 0.5, 2)(400, 800)).toEqual({ x: 0, y: 401, w: 400, h: 399 });
    expect(splitRect(1, 0.5, 2)(400, 800)).toEqual({ x: 0, y: 0, w: 400, h: 399 });
  });
});

describe('createCamera', () => {
  it('is z-up and looks at its target', () => {
    const c = createCamera({ position: [5, 0, 0], target: [0, 0, 0] });
    expect(c.up.toArray()).toEqual([0, 0, 1]);
    const forward = c.getWorldDirection(c.position.clone()).toArray();
    expect(forward).toBeCloseToArray([-1, 0, 0], 1e-12);
    expect(new OrthographicCamera().up.toArray()).toEqual([0, 1, 0]); // the global default is left alone
  });
});

describe('createViewport without WebGL', () => {
  afterEach(() => vi.restoreAllMocks());

  const targetOf = (canvas: object) => ({ canvas, element: canvas, size: () => ({ width: 10, height: 10, pixelRatio: 1 }), onResize: vi.fn(() => () => undefined) }) as unknown as ViewportTarget;

  it('returns null, listens to nothing and logs nothing', () => {
    const listeners = new Map<string, unknown>();
    const canvas = {
      getContext: vi.fn(() => null),
      addEventListener: (t: string, f: unknown) => listeners.set(t, f),
      removeEventListener: (t: string) => listeners.delete(t),
    };
    const error = vi.spyOn(console, 'error');
    const warn = vi.spyOn(console, 'warn');
    const target = targetOf(canvas);
    expect(createViewport(target)).toBeNull();
    expect(canvas.getContext).toHaveBeenCalledWith('webgl2', expect.objectContaining({ alpha: false, antialias: true }));
    expect(target.onResize).not.toHaveBeenCalled();
    expect(listeners.size).toBe(0);
    expect(error).not.toHaveBeenCalled();
    expect(warn).not.toHaveBeenCalled();
  });

  it('returns null when getContext throws', () => {
    const canvas = { getContext: () => { throw new Error('blocked'); }, addEventListener() {}, removeEventListener() {} };
    expect(createViewport(targetOf(canvas))).toBeNull();
  });
});
