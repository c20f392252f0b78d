// Shared by the browser tests: one connection to the browser server started by global-setup,
// pages that record every console error and warning, axe-core, screenshots for review.
import { readFileSync, mkdirSync } from 'node:fs';
import { createRequire } from 'node:module';
import { resolve } from 'node:path';
import { inject } from 'vitest';
import { chromium, type Browser, type BrowserContext, type Locator, type Page } from 'playwright';

const require = createRequire(import.meta.url);
const axeSource = readFileSync(require.resolve('axe-core/axe.min.js'), 'utf8');
export const screenshotDir = resolve(process.cwd(), 'test-output/screenshots');

let browser: Browser | null = null;

export async function getBrowser(): Promise<Browser> {
  browser ??= await chromium.connect(inject('wsEndpoint'));
  return browser;
}

export async function closeBrowser(): Promise<void> {
  await browser?.close();
  browser = null;
}

export function url(path: string): string {
  return new URL(path.replace(/^\//, ''), inject('baseURL')).href;
}

export interface OpenOptions {
  width?: number;
  height?: number;
  /** Make every WebGL context request fail, as on a machine without WebGL. */
  noWebGL?: boolean;
  /** Render the 3D view on the page's thread, as a browser without OffscreenCanvas does. */
  pageThread?: boolean;
  /** Device pixels per CSS pixel (1 unless told). */
  deviceScaleFactor?: number;
  reducedMotion?: boolean;
  /**
   * Record in `window.htmlWithMarker` every string containing this text that the page gives to
   * innerHTML, outerHTML, insertAdjacentHTML, document.write, DOMParser or a Range's fragment.
   */
  watchHtml?: string;
}

export interface OpenedPage {
  page: Page;
  context: BrowserContext;
  /** Console errors and warnings, and uncaught page errors, in order. */
  problems: string[];
  /** The path of every script the page (and its workers) loaded, each once, from the first request on. */
  scripts: Set<string>;
  close: () => Promise<void>;
}

export async function open(path: string, options: OpenOptions = {}): Promise<OpenedPage> {
  const b = await getBrowser();
  const context = await b.newContext({
    viewport: { width: options.width ?? 1280, height: options.height ?? 800 },
    reducedMotion: options.reducedMotion ? 'reduce' : 'no-preference',
    locale: 'en-US',
    deviceScaleFactor: options.deviceScaleFactor ?? 1,
  });
  if (options.pageThread && !options.noWebGL) {
    await context.addInitScript(() => {
      delete (HTMLCanvasElement.prototype as Partial<HTMLCanvasElement>).transferControlToOffscreen;
    });
  }
  if (options.noWebGL) {
    await context.addInitScript(() => {
      // A worker's canvas is out of reach of this script: without OffscreenCanvas the kit renders
      // on the page, where getContext is the one below.
      delete (HTMLCanvasElement.prototype as Partial<HTMLCanvasElement>).transferControlToOffscreen;
      const original = HTMLCanvasElement.prototype.getContext;
      HTMLCanvasElement.prototype.getContext = function (this: HTMLCanvasElement, type: string, ...rest: unknown[]) {
        if (/webgl/i.test(type)) return null;
        return (original as (...a: unknown[]) => unknown).call(this, type, ...rest);
      } as typeof original;
    });
  }
  // Every page carries a Content-Security-Policy (src/kit/build/csp.ts): whatever it refuses is a problem of the page
  await context.addInitScript(() => {
    document.addEventListener('securitypolicyviolation', (e) => console.error(`securitypolicyviolation: ${e.violatedDirective} refused ${e.blockedURI || 'inline'} (${e.sourceFile}:${e.lineNumber})`));
  });
  if (options.watchHtml) {
    await context.addInitScript((marker: string) => {
      const seen: string[] = [];
      (window as unknown as { htmlWithMarker: string[] }).htmlWithMarker = seen;
      const note = (where: string, html: unknown) => {
        if (String(html).includes(marker)) seen.push(`${where}: ${String(html).slice(0, 200)}`);
      };
      for (const [proto, prop] of [[Element.prototype, 'innerHTML'], [Element.prototype, 'outerHTML'], [ShadowRoot.prototype, 'innerHTML']] as const) {
        const d = Object.getOwnPropertyDescriptor(proto, prop)!;
        Object.defineProperty(proto, prop, { ...d, set(this: Element, v: string) { note(prop, v); d.set!.call(this, v); } });
      }
      const adjacent = Element.prototype.insertAdjacentHTML;
      Element.prototype.insertAdjacentHTML = function (this: Element, at: InsertPosition, html: string) { note('insertAdjacentHTML', html); adjacent.call(this, at, html); };
      const write = Document.prototype.write;
      Document.prototype.write = function (this: Document, ...html: string[]) { note('document.write', html.join('')); write.apply(this, html); };
      const parse = DOMParser.prototype.parseFromString;
      DOMParser.prototype.parseFromString = function (this: DOMParser, html: string, type: DOMParserSupportedType) { note('DOMParser', html); return parse.call(this, html, type); };
      const fragment = Range.prototype.createContextualFragment;
      Range.prototype.createContextualFragment = function (this: Range, html: string) { note('createContextualFragment', html); return fragment.call(this, html); };
    }, options.watchHtml);
  }
  const page = await context.newPage();
  const problems: string[] = [];
  page.on('console', (m) => {
    // SwiftShader reports a "GPU stall due to ReadPixels" whenever the test takes a screenshot of
    // the WebGL canvas: that message is caused by the test harness, not by the page.
    if (/GL Driver Message .*ReadPixels/.test(m.text())) return;
    if (m.type() === 'error' || m.type() === 'warning') problems.push(`${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('requestfailed', (r) => problems.push(`requestfailed: ${r.url()} ${r.failure()?.errorText ?? ''}`));
  const scripts = new Set<string>();
  page.on('response', (r) => {
    if (r.status() >= 400) problems.push(`http ${r.status()}: ${r.url()}`);
    else if (r.request().resourceType() === 'script') scripts.add(new URL(r.url()).pathname);
  });
  await page.goto(url(path), { waitUntil: 'load' });
  // A lesson page builds itself once its language's text has loaded, then lays out its panels
  // and prose one per frame (src/kit/page/staged-reveal.ts): tests start from the page a reader sees settled.
  if (path.includes('/lessons/')) await page.locator('body[data-laid-out="true"]').waitFor({ state: 'attached', timeout: 30_000 });
  return { page, context, problems, scripts, close: () => context.close() };
}

/**
 * The problems of a page a test leaves on purpose (a reload, a goto): a request cut short by the
 * leaving (a lazy chunk, the idle-time offline module, a scene) is not one of them.
 */
export const problemsBesidesLeaving = (problems: readonly string[]): string[] =>
  problems.filter((p) => !/^requestfailed: \S+ net::ERR_ABORTED$/.test(p));

/**
 * Add CSS to the page for a test (e.g. hide captions before comparing pixels): a constructed
 * style sheet, since the page's Content-Security-Policy refuses an inline <style> (addStyleTag).
 */
export async function addTestStyle(page: Page, css: string): Promise<void> {
  await page.evaluate((text) => {
    const sheet = new CSSStyleSheet();
    sheet.replaceSync(text);
    document.adoptedStyleSheets = [...document.adoptedStyleSheets, sheet];
  }, css);
}

/** axe-core's violations on the page as "rule: selector" lines (empty when clean). */
export async function axeViolations(page: Page): Promise<string[]> {
  // evaluated through the DevTools protocol, not as an inline script: the page's Content-Security-Policy refuses those
  await page.evaluate(axeSource);
  const violations = await page.evaluate(async () => {
    // @ts-expect-error axe is the global the script tag just defined
    const result = await window.axe.run(document, { resultTypes: ['violations'] });
    return (result.violations as { id: string; nodes: { target: string[] }[] }[]).map(
      (v) => `${v.id}: ${v.nodes.map((n) => n.target.join(' ')).join(', ')}`,
    );
  });
  return violations;
}

export async function screenshot(page: Page, name: string): Promise<string> {
  mkdirSync(screenshotDir, { recursive: true });
  const file = resolve(screenshotDir, `${name}.png`);
  await page.screenshot({ path: file, fullPage: false });
  return file;
}

/** The review sizes: a phone and a projector. */
export const reviewSizes = [
  { name: 'phone', width: 390, height: 844 },
  { name: 'projector', width: 1920, height: 1080 },
] as const;

/**
 * An entry exercise's form once it is built: its code and the lesson's entries load when an
 * entry exercise comes near the screen (src/kit/dom/exercises.ts), so the page is scrolled to it
 * first, as a learner does, and the form waited for (it has its givens then).
 */
export async function entryForm(page: Page, id: string): Promise<Locator> {
  const selector = `form[data-exercise="${id}"]`;
  // scrolled to again at each poll: the page may still be laying out what comes above it
  await page.waitForFunction((s) => {
    const form = document.querySelector(s);
    if (form?.hasAttribute('data-given')) return true;
    form?.scrollIntoView({ block: 'center' });
    return false;
  }, selector, { polling: 250 });
  return page.locator(selector);
}
