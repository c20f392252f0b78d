// The few DOM calls a kind's control makes (dom/html.ts's `h`, the number field and control):
// elements with attributes, children, text, a value and listeners, and a document that makes
// them. Enough to drive a control in Node as a learner would (type, Enter, ↑), nothing more: what
// a browser adds (layout, focus, a range's own clamping) is the e2e tests' business.

export class FakeElement {
  readonly children: (FakeElement | string)[] = [];
  readonly attributes = new Map<string, string>();
  textContent = '';
  value = '';
  private readonly listeners = new Map<string, ((e: object) => void)[]>();

  constructor(readonly tagName: string) {}

  setAttribute(name: string, value: string): void {
    this.attributes.set(name, String(value));
  }

  getAttribute(name: string): string | null {
    return this.attributes.get(name) ?? null;
  }

  removeAttribute(name: string): void {
    this.attributes.delete(name);
  }

  append(...nodes: (FakeElement | string)[]): void {
    this.children.push(...nodes);
  }

  addEventListener(type: string, fn: (e: object) => void): void {
    this.listeners.set(type, [...(this.listeners.get(type) ?? []), fn]);
  }

  /** Run the listeners of `type` with an event holding `init`. */
  fire(type: string, init: object = {}): void {
    for (const fn of this.listeners.get(type) ?? []) fn({ type, preventDefault: () => {}, ...init });
  }

  /** Every element below this one (depth first) that `test` accepts. */
  findAll(test: (el: FakeElement) => boolean): FakeElement[] {
    const found: FakeElement[] = [];
    for (const c of this.children) {
      if (typeof c === 'string') continue;
      if (test(c)) found.push(c);
      found.push(...c.findAll(test));
    }
    return found;
  }

  /** The one element below this one with this class. */
  byClass(name: string): FakeElement {
    const found = this.findAll((el) => (el.getAttribute('class') ?? '').split(' ').includes(name));
    if (found.length !== 1) throw new Error(`${found.length} elements of class ${name}`);
    return found[0]!;
  }
}

/** Install a document making fake elements on globalThis; returns the function that removes it. */
export function installFakeDocument(): () => void {
  const g = globalThis as { document?: unknown };
  const before = g.document;
  g.document = { createElement: (tag: string) => new FakeElement(tag), activeElement: null };
  return () => {
    g.document = before;
  };
}

/** What the learner does in a field: types `text` (one input event), then, if `finish`, presses Enter. */
export function type(input: FakeElement, text: string, finish = true): void {
  input.value = text;
  input.fire('input');
  if (finish) input.fire('keydown', { key: 'Enter' });
}
