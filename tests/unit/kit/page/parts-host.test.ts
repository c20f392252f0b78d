// The parts host (src/kit/page/parts-host.ts) in Node: parts built in order with their context,
// placed after the kit's anchors (each after the last one placed at its spot), told of updates
// and languages, and disposed of once when the page is torn down, never updated after.
import { describe, expect, it } from 'vitest';
import { hostParts, type PartAnchor, type PartsHostInputs } from '../../../../src/kit/page/parts-host';
import type { PagePart } from '../../../../src/kit/lesson';
import type { LessonStore } from '../../../../src/kit/store';

type M = { readonly n: number };
type P = { readonly k: number };

/** A stand-in element: what is placed after it is recorded. */
function element(name: string): HTMLElement & { name: string; next: string[] } {
  const el = { name, next: [] as string[], after(e: { name: string }) { el.next.push(e.name); } };
  return el as unknown as HTMLElement & { name: string; next: string[] };
}

function inputs(log: string[]) {
  const controls = element('controls');
  const i: PartsHostInputs<M, P> = {
    store: {} as LessonStore<P, M>,
    model: { n: 0 },
    lang: 'fr',
    text: (slot) => `<b>${slot}</b>`,
    words: (slot) => slot,
    anchor: (where): PartAnchor | null => (where === 'after-controls' ? controls : null),
    append: (e) => log.push(`append ${(e as unknown as { name: string }).name}`),
    presenting: {
      addTool: (e) => log.push(`tool ${(e as unknown as { name: string }).name}`),
      addFigure: (e, steps) => log.push(`figure ${(e as unknown as { name: string }).name} ${steps.join(',')}`),
      addPanelPart: (e, panel) => log.push(`panel part ${(e as unknown as { name: string }).name} ${panel}`),
    },
    placed: (key) => log.push(`placed ${key}`),
    markEntries: () => undefined,
    setLinks: () => undefined,
  };
  return { i, controls };
}

/** A part that logs what it is told and places its element where asked. */
const part = (name: string, log: string[], place: (ctx: Parameters<PagePart<M, P>>[0], el: HTMLElement) => void, dispose = true): PagePart<M, P> => (ctx) => {
  log.push(`build ${name} ${ctx.model.n} ${ctx.lang} ${ctx.words('w')}`);
  place(ctx, element(name));
  return {
    update: (m, _p, step) => log.push(`update ${name} ${m.n} ${step}`),
    setLang: (lang) => log.push(`lang ${name} ${lang}`),
    ...(dispose ? { dispose: () => log.push(`dispose ${name}`) } : {}),
  };
};

describe('parts host', () => {
  it('builds and places the parts in order, each after the last one placed at its spot', () => {
    const log: string[] = [];
    const { i, controls } = inputs(log);
    hostParts([
      part('a', log, (ctx, el) => ctx.place(el, 'after-controls')),
      part('b', log, (ctx, el) => ctx.place(el, 'after-controls')),
      part('c', log, (ctx, el) => ctx.place(el, { afterPanel: 'M' })),
      part('d', log, (ctx, el) => ctx.place(el, 'after-panels', { steps: [1, 2] })),
    ], i);
    expect(controls.next).toEqual(['a']);
    expect(log).toEqual([
      'build a 0 fr w', 'placed after-controls', 'tool a',
      'build b 0 fr w', 'placed after-controls', 'tool b',
      'build c 0 fr w', 'placed panel:M', 'append c', 'panel part c M',
      'build d 0 fr w', 'placed after-panels', 'append d', 'figure d 1,2',
    ]);
  });

  it('tells every part of updates and languages, disposes of each once, and updates none after', () => {
    const log: string[] = [];
    const host = hostParts([part('a', log, () => undefined), part('b', log, () => undefined, false), part('c', log, () => undefined)], inputs(log).i);
    log.length = 0;
    host.update({ n: 3 }, { k: 1 }, 2);
    host.setLang('en');
    host.dispose();
    host.dispose();
    host.update({ n: 4 }, { k: 1 }, 0);
    host.setLang('fr');
    expect(log).toEqual(['update a 3 2', 'update b 3 2', 'update c 3 2', 'lang a en', 'lang b en', 'lang c en', 'dispose a', 'dispose c']);
  });
});
