/**
 * In a worker there is no canvas element to listen to: the page forwards its canvas's pointer
 * and wheel events (src/runtime/viewport-client.ts) and this proxy replays them to the listeners that
 * the orbit control (src/three/orbit.ts) and drag.ts registered, with the parts of HTMLElement they read: the size,
 * `getBoundingClientRect`, pointer capture, `style.cursor` and an `ownerDocument` that receives
 * the moves and releases.
 *
 * Coordinates: the page sends clientX/clientY relative to the canvas's top-left corner, so the
 * proxy's rectangle starts at (0, 0) and scrolling the page never needs a message.
 */

/** The fields of a pointer or wheel event the page forwards (plain data, structured-cloneable). */
export interface ForwardedEvent {
  readonly type: string;
  readonly clientX: number;
  readonly clientY: number;
  readonly pointerId?: number;
  readonly pointerType?: string;
  readonly isPrimary?: boolean;
  readonly button: number;
  readonly buttons: number;
  readonly ctrlKey: boolean;
  readonly shiftKey: boolean;
  readonly altKey: boolean;
  readonly metaKey: boolean;
  readonly deltaX?: number;
  readonly deltaY?: number;
  readonly deltaZ?: number;
  readonly deltaMode?: number;
}

/** The event types the page forwards. */
export const FORWARDED_EVENTS = ['pointerdown', 'pointermove', 'pointerup', 'pointercancel', 'pointerleave', 'lostpointercapture', 'wheel', 'contextmenu'] as const;

/** Of these, the ones that also reach the document's listeners (they bubble on a real page). */
const BUBBLES_TO_DOCUMENT = new Set(['pointerdown', 'pointermove', 'pointerup', 'pointercancel', 'wheel', 'contextmenu']);

type Callback = EventListenerOrEventListenerObject;
interface Entry { readonly callback: Callback; readonly capture: boolean; readonly once: boolean }

const captureOf = (options?: boolean | AddEventListenerOptions | EventListenerOptions) => (typeof options === 'boolean' ? options : options?.capture === true);

/** A minimal EventTarget with capture-phase ordering and stopImmediatePropagation. */
export class ListenerList {
  private readonly entries = new Map<string, Entry[]>();

  addEventListener(type: string, callback: Callback | null, options?: boolean | AddEventListenerOptions): void {
    if (!callback) return;
    const list = this.entries.get(type) ?? [];
    const capture = captureOf(options);
    if (list.some((e) => e.callback === callback && e.capture === capture)) return;
    list.push({ callback, capture, once: typeof options === 'object' && options.once === true });
    this.entries.set(type, list);
  }

  removeEventListener(type: string, callback: Callback | null, options?: boolean | EventListenerOptions): void {
    const list = this.entries.get(type);
    if (!list || !callback) return;
    const capture = captureOf(options);
    this.entries.set(type, list.filter((e) => !(e.callback === callback && e.capture === capture)));
  }

  /** Call the listeners of `event.type`, capture ones first; false once one stopped propagation. */
  dispatchEvent(event: Event): boolean {
    const list = this.entries.get(event.type);
    if (!list?.length) return true;
    const ordered = [...list.filter((e) => e.capture), ...list.filter((e) => !e.capture)];
    for (const entry of ordered) {
      if (entry.once) this.removeEventListener(event.type, entry.callback, entry.capture);
      if (typeof entry.callback === 'function') entry.callback.call(this, event);
      else entry.callback.handleEvent(event);
      if ((event as unknown as SyntheticEvent).immediateStopped) return false;
    }
    return !(event as unknown as SyntheticEvent).propagationStopped;
  }
}

interface SyntheticEvent {
  immediateStopped: boolean;
  propagationStopped: boolean;
}

/** A synthetic event object with the forwarded fields and the methods listeners call. */
function syntheticEvent(data: ForwardedEvent, target: object): Event {
  const event = {
    ...data,
    pageX: data.clientX,
    pageY: data.clientY,
    offsetX: data.clientX,
    offsetY: data.clientY,
    target,
    currentTarget: target,
    defaultPrevented: false,
    immediateStopped: false,
    propagationStopped: false,
    preventDefault() {
      event.defaultPrevented = true; // the page already prevents what must be (wheel, contextmenu)
    },
    stopPropagation() {
      event.propagationStopped = true;
    },
    stopImmediatePropagation() {
      event.immediateStopped = true;
      event.propagationStopped = true;
    },
  };
  return event as unknown as Event;
}

/** What the proxy tells the page: the cursor to show over the canvas. */
export type ProxyOutput = { readonly type: 'cursor'; readonly value: string };

/** The stand-in for the canvas element inside a worker. */
export class ElementProxy extends ListenerList {
  clientWidth = 0;
  clientHeight = 0;
  readonly ownerDocument = new ListenerList();
  readonly style: Record<string, string>;
  private readonly captured = new Set<number>();

  constructor(send: (message: ProxyOutput) => void) {
    super();
    const style: Record<string, string> = {};
    // Only the cursor matters to the page (touch-action is set on the real canvas by its CSS).
    this.style = new Proxy(style, {
      set(target, key, value) {
        if (key === 'cursor' && target.cursor !== value) send({ type: 'cursor', value: String(value) });
        target[key as string] = String(value);
        return true;
      },
    });
  }

  setSize(width: number, height: number): void {
    this.clientWidth = width;
    this.clientHeight = height;
  }

  getBoundingClientRect(): DOMRect {
    const w = this.clientWidth, h = this.clientHeight;
    return { x: 0, y: 0, left: 0, top: 0, width: w, height: h, right: w, bottom: h, toJSON: () => ({}) } as DOMRect;
  }

  getRootNode(): ListenerList {
    return this.ownerDocument;
  }

  /** The page captures the pointer on the real canvas at every pointerdown; these only keep count. */
  setPointerCapture(id: number): void {
    this.captured.add(id);
  }

  releasePointerCapture(id: number): void {
    this.captured.delete(id);
  }

  hasPointerCapture(id: number): boolean {
    return this.captured.has(id);
  }

  focus(): void {}

  /** Replay one forwarded event: to the element's listeners, then (as bubbling would) the document's. */
  deliver(data: ForwardedEvent): void {
    if (data.type === 'pointerup' || data.type === 'pointercancel' || data.type === 'lostpointercapture') {
      // released after the listeners ran, as the browser does (they may ask hasPointerCapture)
      queueMicrotask(() => data.pointerId !== undefined && this.captured.delete(data.pointerId));
    }
    const event = syntheticEvent(data, this);
    const goOn = this.dispatchEvent(event);
    if (goOn && BUBBLES_TO_DOCUMENT.has(data.type)) this.ownerDocument.dispatchEvent(event);
  }
}
