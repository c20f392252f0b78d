// The scene host without WebGL: it says so once, in a message the page turns into its notice,
// and ignores what the page sends afterwards.
import { describe, expect, it, vi } from 'vitest';
import { startHost, type FromHost } from '../../../src/runtime/host';
import type { ViewportTarget } from '../../../src/three/viewport';

describe('startHost', () => {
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
