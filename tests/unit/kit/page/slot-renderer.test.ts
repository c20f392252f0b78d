// The slot renderer (src/kit/page/slot-renderer.ts) in Node: a fake page whose regions hold live
// spans and links, rewritten (new nodes) whenever a region gets other HTML. The renderer looks for
// spans and links again only after a region was written with a new key, computes the live values
// again only for a new model, parameters or language, and leaves every span and link right.
import fc from 'fast-check';
import { describe, expect, it } from 'vitest';
import { createSlotRenderer, type LiveSpan, type TextLink } from '../../../../src/kit/page/slot-renderer';
import type { Lang } from '../../../../src/kit/i18n';

type Model = { readonly x: number };
type Params = { readonly p: number };

/** A span that counts the writes of its text. */
function span(name: string): LiveSpan & { writes: number } {
  let text: string | null = null;
  return {
    dataset: { live: name },
    writes: 0,
    get textContent() {
      return text;
    },
    set textContent(v) {
      this.writes++;
      text = v;
    },
  };
}
function link(href: string): TextLink & { href: string } {
  return { href, getAttribute: function () { return this.href; }, setAttribute: function (_n, v) { this.href = v; } };
}
const liveOf = (m: Model, p: Params, lang: Lang) => ({ a: `${lang}:${m.x}`, b: `${p.p}` });

/** A page of regions; writing a region with HTML `html` gives it new spans (one per `{{name}}`) and a link. */
function fakePage() {
  const regions = new Map<string, { spans: ReturnType<typeof span>[]; links: ReturnType<typeof link>[] }>();
  const counts = { findLive: 0, findLinks: 0, live: 0 };
  const page = {
    counts,
    regions,
    write(region: string, html: string) {
      const names = [...html.matchAll(/\{\{(\w+)\}\}/g)].map((m) => m[1]!);
      regions.set(region, { spans: names.map(span), links: [link('#old')] });
    },
    spans: () => [...regions.values()].flatMap((r) => r.spans),
    links: () => [...regions.values()].flatMap((r) => r.links),
  };
  const renderer = createSlotRenderer<Model, Params>({
    findLive: () => (counts.findLive++, page.spans()),
    findLinks: (prefix) => (counts.findLinks++, page.links().filter((l) => l.href.startsWith(prefix) || l.href === '#old')),
    live: (m, p, lang) => (counts.live++, liveOf(m, p, lang)),
  });
  return { page, renderer };
}

describe('slot renderer', () => {
  it('looks for the spans again only after a region got other HTML', () => {
    const { page, renderer } = fakePage();
    const m = { x: 1 }, p = { p: 2 };
    page.write('step', '{{a}}');
    renderer.wrote('step', ['fr', 0]);
    renderer.render(m, p, 'fr');
    expect(page.counts.findLive).toBe(1);
    expect(page.spans()[0]!.textContent).toBe('fr:1');
    // the same region written with the same key: nothing to look for; the same state: nothing computed
    renderer.wrote('step', ['fr', 0]);
    renderer.render(m, p, 'fr');
    expect(page.counts).toMatchObject({ findLive: 1, live: 1 });
    // a new step's text: looked for again
    page.write('step', '{{a}} {{b}}');
    renderer.wrote('step', ['fr', 1]);
    renderer.render(m, p, 'fr');
    expect(page.counts.findLive).toBe(2);
    expect(page.spans().map((s) => s.textContent)).toEqual(['fr:1', '2']);
  });

  it('computes the values again for a new model or language, and writes only the spans that change', () => {
    const { page, renderer } = fakePage();
    const p = { p: 2 };
    page.write('prose', '{{a}} {{b}}');
    renderer.wrote('prose', ['text-fr']);
    renderer.render({ x: 1 }, p, 'fr');
    const [a, b] = page.spans();
    renderer.render({ x: 3 }, p, 'fr');
    expect(page.counts).toMatchObject({ findLive: 1, live: 2 });
    expect([a!.textContent, a!.writes, b!.textContent, b!.writes]).toEqual(['fr:3', 2, '2', 1]);
    renderer.render({ x: 3 }, p, 'en');
    expect(page.counts.live).toBe(3);
    expect(a!.textContent).toBe('en:3');
  });

  it('keeps the links pointed, and looks for them again after a rewrite only', () => {
    const { page, renderer } = fakePage();
    page.write('prose', '');
    renderer.wrote('prose', ['text-fr']);
    renderer.setLink('#old', '#new');
    expect(page.links()[0]!.href).toBe('#new');
    renderer.render({ x: 0 }, { p: 0 }, 'fr');
    expect(page.counts.findLinks).toBe(1);
    page.write('prose', '');
    renderer.wrote('prose', ['text-en']);
    renderer.render({ x: 0 }, { p: 0 }, 'en');
    expect(page.counts.findLinks).toBe(2);
    expect(page.links()[0]!.href).toBe('#new');
  });

  it('after any sequence of writes and updates, every span shows its value and the spans were looked for no more often than regions changed', () => {
    const region = fc.constantFrom('status', 'step', 'prose');
    const op = fc.oneof(
      fc.record({ kind: fc.constant('write' as const), region, key: fc.integer({ min: 0, max: 2 }), html: fc.constantFrom('', '{{a}}', '{{b}} {{a}}') }),
      fc.record({ kind: fc.constant('render' as const), x: fc.integer({ min: 0, max: 2 }), lang: fc.constantFrom<Lang>('fr', 'en') }),
    );
    const models = [{ x: 0 }, { x: 1 }, { x: 2 }];
    const params = { p: 7 };
    fc.assert(
      fc.property(fc.array(op, { maxLength: 30 }), (ops) => {
        const { page, renderer } = fakePage();
        const keys = new Map<string, number>();
        let changes = 0;
        for (const o of ops) {
          if (o.kind === 'write') {
            // a writer rewrites its region exactly when its key changes (as the kit's writers do)
            if (keys.get(o.region) === o.key) continue;
            keys.set(o.region, o.key);
            changes++;
            page.write(o.region, `${o.html}`);
            renderer.wrote(o.region, [o.key]);
          } else {
            renderer.render(models[o.x]!, params, o.lang);
            const want = liveOf(models[o.x]!, params, o.lang);
            for (const s of page.spans()) expect(s.textContent).toBe(want[s.dataset.live as 'a' | 'b']);
          }
        }
        expect(page.counts.findLive).toBeLessThanOrEqual(changes + 1); // and once at the first update
      }),
    );
  });
});
