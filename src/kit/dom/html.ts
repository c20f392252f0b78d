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
