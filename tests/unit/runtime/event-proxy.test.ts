// The worker's stand-in for the canvas: listeners see forwarded events as they would on a page
// (capture listeners first, stopImmediatePropagation honoured, moves reaching the document),
// and a change of cursor is sent back to the page.
import { describe, expect, it, vi } from 'vitest';
import { ElementProxy, ListenerList, type ForwardedEvent } from '../../../src/runtime/event-proxy';

const pointer = (type: string, extra: Partial<ForwardedEvent> = {}): ForwardedEvent => ({
  type, clientX: 10, clientY: 20, pointerId: 1, pointerType: 'mouse', button: 0, buttons: 1,
  ctrlKey: false, shiftKey: false, altKey: false, metaKey: false, ...extra,
});

describe('ListenerList', () => {
  it('calls capture listeners before the others, each once, in the order they were added', () => {
    const list = new ListenerList();
    const calls: string[] = [];
    list.addEventListener('pointerdown', () => calls.push('bubble 1'));
    list.addEventListener('pointerdown', () => calls.push('capture'), { capture: true });
    const twice = () => calls.push('bubble 2');
    list.addEventListener('pointerdown', twice);
    list.addEventListener('pointerdown', twice); // a duplicate is ignored, as by EventTarget
    list.dispatchEvent({ type: 'pointerdown' } as Event);
    expect(calls).toEqual(['capture', 'bubble 1', 'bubble 2']);
  });

  it('removes a listener only with the same capture flag; once listeners run once', () => {
    const list = new ListenerList();
    const f = vi.fn();
    const g = vi.fn();
    list.addEventListener('wheel', f, true);
    list.removeEventListener('wheel', f); // not the capture one
    list.addEventListener('wheel', g, { once: true });
    list.dispatchEvent({ type: 'wheel' } as Event);
    list.dispatchEvent({ type: 'wheel' } as Event);
    expect(f).toHaveBeenCalledTimes(2);
    expect(g).toHaveBeenCalledTimes(1);
    list.removeEventListener('wheel', f, { capture: true });
    list.dispatchEvent({ type: 'wheel' } as Event);
    expect(f).toHaveBeenCalledTimes(2);
  });

  it('accepts listener objects', () => {
    const list = new ListenerList();
    const handleEvent = vi.fn();
    list.addEventListener('pointerup', { handleEvent });
    list.dispatchEvent({ type: 'pointerup' } as Event);
    expect(handleEvent).toHaveBeenCalledOnce();
  });
});

describe('ElementProxy', () => {
  it('replays a forwarded event with its fields, pageX/Y and the methods listeners call', () => {
    const proxy = new ElementProxy(() => undefined);
    let seen: PointerEvent | null = null;
    proxy.addEventListener('pointerdown', (e) => {
      seen = e as PointerEvent;
      e.preventDefault();
    });
    proxy.deliver(pointer('pointerdown', { clientX: 33, clientY: 44 }));
    expect(seen).not.toBeNull();
    const e = seen as unknown as PointerEvent;
    expect([e.clientX, e.clientY, e.pageX, e.pageY, e.pointerId, e.pointerType, e.button]).toEqual([33, 44, 33, 44, 1, 'mouse', 0]);
    expect(e.defaultPrevented).toBe(true);
    expect(e.target).toBe(proxy);
  });

  it('stopImmediatePropagation in a capture listener keeps the others (OrbitControls) and the document from the event', () => {
    const proxy = new ElementProxy(() => undefined);
    const orbit = vi.fn();
    const doc = vi.fn();
    proxy.addEventListener('pointerdown', orbit);
    proxy.addEventListener('pointerdown', (e) => e.stopImmediatePropagation(), { capture: true });
    proxy.ownerDocument.addEventListener('pointerdown', doc);
    proxy.deliver(pointer('pointerdown'));
    expect(orbit).not.toHaveBeenCalled();
    expect(doc).not.toHaveBeenCalled();
  });

  it('moves and releases reach the document (OrbitControls listens there), leave events do not', () => {
    const proxy = new ElementProxy(() => undefined);
    const types: string[] = [];
    for (const t of ['pointermove', 'pointerup', 'pointerleave']) proxy.ownerDocument.addEventListener(t, (e) => types.push(e.type));
    proxy.deliver(pointer('pointermove'));
    proxy.deliver(pointer('pointerup'));
    proxy.deliver(pointer('pointerleave'));
    expect(types).toEqual(['pointermove', 'pointerup']);
    expect(proxy.getRootNode()).toBe(proxy.ownerDocument);
  });

  it('has the size it is given, a rectangle at (0, 0), and keeps pointer capture until the release has been handled', async () => {
    const proxy = new ElementProxy(() => undefined);
    proxy.setSize(640, 480);
    expect([proxy.clientWidth, proxy.clientHeight]).toEqual([640, 480]);
    const r = proxy.getBoundingClientRect();
    expect([r.left, r.top, r.width, r.height, r.right, r.bottom]).toEqual([0, 0, 640, 480, 640, 480]);
    proxy.setPointerCapture(7);
    let during = false;
    proxy.addEventListener('pointerup', () => (during = proxy.hasPointerCapture(7)));
    proxy.deliver(pointer('pointerup', { pointerId: 7 }));
    expect(during).toBe(true);
    await Promise.resolve();
    expect(proxy.hasPointerCapture(7)).toBe(false);
  });

  it('sends the page a new cursor, once per change', () => {
    const send = vi.fn();
    const proxy = new ElementProxy(send);
    proxy.style.cursor = 'grab';
    proxy.style.cursor = 'grab';
    proxy.style.touchAction = 'none';
    proxy.style.cursor = '';
    expect(send.mock.calls).toEqual([[{ type: 'cursor', value: 'grab' }], [{ type: 'cursor', value: '' }]]);
  });
});
