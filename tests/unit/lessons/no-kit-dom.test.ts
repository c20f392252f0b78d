// No file under lessons/ dispatches synthetic DOM events or queries the kit's DOM: a lesson
// changes parameters through the store, and a page part gets what it needs from its context.
import { readdirSync, readFileSync } from 'node:fs';
import { relative, resolve } from 'node:path';
import { describe, expect, it } from 'vitest';
import { findKitDomUses, formatKitDomUse } from '../../support/kit-dom';

const root = resolve(import.meta.dirname, '../../..');
const lessonsDir = resolve(root, 'lessons');
const SCRIPT = /\.(ts|tsx|mts|cts|js|mjs|cjs)$/;

/** Every script file under dir, at any depth, as a path from the repository root. */
function scripts(dir: string): string[] {
  return readdirSync(dir, { withFileTypes: true, recursive: true })
    .filter((d) => d.isFile() && SCRIPT.test(d.name))
    .map((d) => relative(root, resolve(d.parentPath, d.name)))
    .sort();
}

const found = (file: string, text: string) => findKitDomUses(file, text).map(formatKitDomUse);

describe('the scan for synthetic events and DOM queries', () => {
  it('finds each pattern, with its file, line and column', () => {
    const text = [
      "const a = document.querySelector('.controls');", // 1
      "for (const b of window.document.querySelectorAll('.panels td')) b.remove();",
      "document.getElementById('x'); document.body.getElementsByClassName('y');",
      "field.dispatchEvent(new Event('change', { bubbles: true }));",
      'dispatchEvent(new CustomEvent("go"));', // 5
      'dot?.click();',
      'new MutationObserver(() => {}).observe(a!, { childList: true });',
      'const q = document.querySelectorAll.bind(document);',
      'el.dispatchEvent(new InputEvent("input")); el.dispatchEvent(new MouseEvent("click"));',
      '(document as Document).getElementsByTagName("a");', // 10
      'export function sync(root: ParentNode = document) {}',
      "const lang = document.documentElement.lang; document.addEventListener('change', f);",
    ].join('\n');
    expect(found('lessons/x/main.ts', text)).toEqual([
      "lessons/x/main.ts:1:11  document.querySelector (queries the page's DOM): document.querySelector('.controls')",
      "lessons/x/main.ts:2:17  document.querySelectorAll (queries the page's DOM): window.document.querySelectorAll('.panels td')",
      "lessons/x/main.ts:3:1  document.getElementById (queries the page's DOM): document.getElementById('x')",
      "lessons/x/main.ts:3:31  document.getElementsByClassName (queries the page's DOM): document.body.getElementsByClassName('y')",
      "lessons/x/main.ts:4:1  dispatchEvent (dispatches a DOM event): field.dispatchEvent(new Event('change', { bubbles: true }))",
      "lessons/x/main.ts:4:21  new Event (makes a synthetic DOM event): new Event('change', { bubbles: true })",
      'lessons/x/main.ts:5:1  dispatchEvent (dispatches a DOM event): dispatchEvent(new CustomEvent("go"))',
      'lessons/x/main.ts:5:15  new CustomEvent (makes a synthetic DOM event): new CustomEvent("go")',
      'lessons/x/main.ts:6:1  .click() (a synthetic click): dot?.click()',
      "lessons/x/main.ts:7:1  new MutationObserver (watches the page's DOM): new MutationObserver(() => {})",
      "lessons/x/main.ts:8:11  document.querySelectorAll (queries the page's DOM): document.querySelectorAll",
      'lessons/x/main.ts:8:42  document (hands the page on, to be queried elsewhere): document.querySelectorAll.bind(document)',
      'lessons/x/main.ts:9:1  dispatchEvent (dispatches a DOM event): el.dispatchEvent(new InputEvent("input"))',
      'lessons/x/main.ts:9:18  new InputEvent (makes a synthetic DOM event): new InputEvent("input")',
      'lessons/x/main.ts:9:44  dispatchEvent (dispatches a DOM event): el.dispatchEvent(new MouseEvent("click"))',
      'lessons/x/main.ts:9:61  new MouseEvent (makes a synthetic DOM event): new MouseEvent("click")',
      "lessons/x/main.ts:10:2  document.getElementsByTagName (queries the page's DOM): (document as Document).getElementsByTagName(\"a\")",
      'lessons/x/main.ts:11:41  document (hands the page on, to be queried elsewhere): root: ParentNode = document',
      "lessons/x/main.ts:12:14  document.documentElement (reaches into the page's DOM): document.documentElement",
      "lessons/x/main.ts:12:45  document.addEventListener (reaches into the page's DOM): document.addEventListener('change', f)",
    ]);
  });

  it("leaves alone a part's own DOM, comments and strings", () => {
    const text = [
      '// document.querySelector(".controls") would reach into the kit; dispatchEvent too',
      "const note = 'call el.click() or new Event(\"x\")';",
      "const card = document.createElement('section');",
      "const svg = document.createElementNS('http://www.w3.org/2000/svg', 'svg');",
      "document.head.append(document.createElement('style'));",
      "if (typeof document === 'undefined') throw new Error('in a worker');",
      'const frame = { document: 1 }; frame.document = 2;',
      "card.querySelector('.scroll')?.classList.add('on');",
      "card.addEventListener('click', () => store.setParams({ step: 1 }));",
      'chart.click(3);',
      'type Handler = (e: MouseEvent) => void;',
    ].join('\n');
    expect(found('lessons/x/part.ts', text)).toEqual([]);
  });
});

describe('no file under lessons/ dispatches synthetic DOM events or queries the kit’s DOM', () => {
  const files = scripts(lessonsDir);
  it('finds the lessons’ scripts', () => {
    expect(files.filter((f) => f.endsWith('/lesson.ts')).length).toBeGreaterThan(0);
  });
  it.each(files)('%s', (file) => {
    expect(found(file, readFileSync(resolve(root, file), 'utf8'))).toEqual([]);
  });
});
