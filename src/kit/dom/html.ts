// Tiny DOM helpers shared by the kit's views.

/** An element with attributes and children; text children are inserted as text, never as HTML. */
export function h<K extends keyof HTMLElementTagNameMap>(
  tag: K,
  attrs: Record<string, string | number | boolean | undefined> = {},
  ...children: (Node | string | null | undefined)[]
): HTMLElementTagNameMap[K] {
  const el = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) {
    if (v === undefined || v === false) continue;
    el.setAttribute(k, v === true ? '' : String(v));
  }
  for (const c of children) if (c != null) el.append(c);
  return el;
}

/** An element whose content is trusted HTML made at build time (typeset lesson text, formulas). */
export function trustedHtml<K extends keyof HTMLElementTagNameMap>(tag: K, attrs: Record<string, string>, html: string) {
  const el = h(tag, attrs);
  el.innerHTML = html;
  return el;
}

// What was last written through setText / setAttr, per element: an update that would write the
// same again reads no DOM and writes nothing (each write invalidates the page's style).
const writtenText = new WeakMap<Node, string>();
const writtenAttrs = new WeakMap<Element, Map<string, string>>();

/** Set an element's text, unless it is what was last set here. For elements whose text only this function writes. */
export function setText(el: Element, text: string): void {
  if (writtenText.get(el) === text) return;
  writtenText.set(el, text);
  el.textContent = text;
}

/** Set an attribute, unless it is what was last set here. For attributes only this function writes. */
export function setAttr(el: Element, name: string, value: string): void {
  let attrs = writtenAttrs.get(el);
  if (!attrs) writtenAttrs.set(el, (attrs = new Map()));
  if (attrs.get(name) === value) return;
  attrs.set(name, value);
  el.setAttribute(name, value);
}
