// Offline after one visit (src/kit/build/offline.ts, src/kit/offline.ts, vite-plugin-pwa):
// - the built service worker's precache lists the whole build: every page, every script (the scene
//   worker and its chunks), the CSS, the lessons' text, the manifest and icons, KaTeX's fonts as
//   WOFF2 (and not their WOFF and TTF: offline.ts says why);
// - served from a sub-folder, a lesson visited once makes the site installable (Chromium's own
//   reading of the manifest) and works with the network gone (its server stopped and the context
//   offline): reloaded, its text, formulas, fonts and 3D view; then the home page and another
//   lesson by following the site's links, the language switched too;
// - the home and course pages register the worker as the lessons do;
// - a new version (the same build with its worker changed, as a deploy changes it) is offered by a
//   quiet notice, in the page's language, that waits for the reader: the page keeps its version
//   until "Reload" is pressed, then shows the new one.
// These tests serve the build from servers of their own (one origin each, so one service worker
// each), since they stop the server or change what it serves; each has a fresh browser context.
import { createServer, type Server } from 'node:http';
import { readdirSync, readFileSync, statSync } from 'node:fs';
import { extname, join, relative, resolve } from 'node:path';
import { gzipSync } from 'node:zlib';
import { afterAll, describe, expect, it } from 'vitest';
import type { BrowserContext, Page } from 'playwright';
import { axeViolations, closeBrowser, getBrowser, screenshot } from './support';
import { drawn, mainCanvas, sceneReady } from './lesson-contract';
import { pixelStats } from './pixels';

afterAll(closeBrowser);

const dist = process.env.DIST_DIR ? resolve(process.env.DIST_DIR) : resolve(import.meta.dirname, '../../dist');
const files = (dir: string): string[] => readdirSync(dir, { withFileTypes: true }).flatMap((d) => (d.isDirectory() ? files(join(dir, d.name)) : [relative(dist, join(dir, d.name)).split('\\').join('/')]));
/** The lessons of the build (LESSONS=… builds only some): camera and effd when built, else the first two. */
const built = readdirSync(resolve(dist, 'lessons')).sort();
const [first, second] = ['camera', 'effd'].every((s) => built.includes(s)) ? ['camera', 'effd'] : built;

/** The precache the built worker holds: each entry's address, relative to the site's root. */
function precached(): string[] {
  const sw = readFileSync(resolve(dist, 'sw.js'), 'utf8');
  const list = /precacheAndRoute\(\[(.*?)\]/s.exec(sw)?.[1];
  if (!list) throw new Error('sw.js has no precacheAndRoute([...]) list');
  return [...list.matchAll(/url:"([^"]+)"/g)].map((m) => m[1]!);
}

const types: Record<string, string> = {
  '.html': 'text/html; charset=utf-8', '.js': 'text/javascript', '.css': 'text/css', '.json': 'application/json', '.webmanifest': 'application/manifest+json',
  '.svg': 'image/svg+xml', '.png': 'image/png', '.woff2': 'font/woff2', '.woff': 'font/woff', '.ttf': 'font/ttf',
};

/**
 * A server of the build that a test can stop or have serve a changed file; `version` 2 serves
 * `changes`. With `folder`, the site is served from that sub-folder (`cours/3d/`) and nothing else is.
 */
async function serve(changes: Record<string, (body: string) => string> = {}, folder = ''): Promise<{ url: string; version: number; stop: () => Promise<void> }> {
  const state = { version: 1 };
  const server: Server = createServer((req, res) => {
    const pathname = decodeURIComponent(new URL(req.url ?? '/', 'http://x').pathname);
    if (!pathname.startsWith(`/${folder}`)) {
      res.writeHead(404).end();
      return;
    }
    let path = pathname.slice(folder.length + 1);
    if (path === '' || path.endsWith('/')) path += 'index.html';
    const file = resolve(dist, path);
    if (!file.startsWith(dist) || !statSync(file, { throwIfNoEntry: false })?.isFile()) {
      res.writeHead(404).end();
      return;
    }
    const change = state.version === 2 ? changes[path] : undefined;
    res.writeHead(200, { 'content-type': types[extname(file)] ?? 'application/octet-stream', 'cache-control': 'no-cache' });
    res.end(change ? change(readFileSync(file, 'utf8')) : readFileSync(file));
  });
  await new Promise<void>((ok) => server.listen(0, '127.0.0.1', ok));
  const { port } = server.address() as { port: number };
  return Object.assign(state, {
    url: `http://127.0.0.1:${port}/${folder}`,
    stop: () => new Promise<void>((ok) => {
      server.closeAllConnections();
      server.close(() => ok());
    }),
  });
}

/** A fresh context and page that record console errors and warnings, page errors and failed requests. */
async function fresh(options: { width?: number; height?: number } = {}): Promise<{ context: BrowserContext; page: Page; problems: string[] }> {
  const context = await (await getBrowser()).newContext({ viewport: { width: options.width ?? 1280, height: options.height ?? 800 }, locale: 'fr-FR' });
  await context.addInitScript(() => {
    document.addEventListener('securitypolicyviolation', (e) => console.error(`securitypolicyviolation: ${e.violatedDirective} refused ${e.blockedURI || 'inline'}`));
  });
  const page = await context.newPage();
  const problems: string[] = [];
  page.on('console', (m) => {
    if (/GL Driver Message .*ReadPixels/.test(m.text())) return;
    if (m.type() === 'error' || m.type() === 'warning') problems.push(`${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('requestfailed', (r) => problems.push(`requestfailed: ${r.url()} ${r.failure()?.errorText ?? ''}`));
  page.on('response', (r) => {
    if (r.status() >= 400) problems.push(`http ${r.status()}: ${r.url()}`);
  });
  return { context, page, problems };
}

/** Wait until the site's service worker controls the page: installed, its precache complete, active. */
async function controlled(page: Page): Promise<void> {
  await page.waitForFunction(() => navigator.serviceWorker.controller?.state === 'activated', undefined, { timeout: 90_000, polling: 250 });
}

/** A lesson page as a reader sees it: laid out, its text and formulas, the maths fonts loaded, the 3D view drawn. */
async function lessonWorks(page: Page, slug: string): Promise<void> {
  await page.locator('body[data-laid-out="true"]').waitFor({ state: 'attached', timeout: 30_000 });
  expect(new URL(page.url()).pathname).toMatch(new RegExp(`/lessons/${slug}/$`));
  expect((await page.locator('[data-step-text]').textContent())?.trim().length, `${slug}: the step's text`).toBeGreaterThan(20);
  expect(await page.locator('.katex').count(), `${slug}: formulas`).toBeGreaterThan(0);
  const faces = await page.evaluate(async () => {
    await document.fonts.ready;
    return [...document.fonts].filter((f) => f.family.includes('KaTeX')).map((f) => `${f.family.replace(/"/g, '')} ${f.style} ${f.status}`);
  });
  expect(faces, `${slug}: KaTeX's main and math faces`).toEqual(expect.arrayContaining(['KaTeX_Main normal loaded', 'KaTeX_Math italic loaded']));
  expect(faces.filter((f) => f.endsWith(' error')), `${slug}: no face failed`).toEqual([]);
  await sceneReady(page);
  await page.keyboard.press('End');
  await drawn(page);
  const stats = await pixelStats(page, await mainCanvas(page).screenshot());
  expect(stats.colours, `${slug}: distinct colours in the canvas`).toBeGreaterThan(20);
  expect(stats.nonBackground, `${slug}: share of the canvas that is not background`).toBeGreaterThan(0.05);
}

describe('offline', () => {
  it('the service worker precaches every page, script (the scene worker’s too), stylesheet, lesson text, the manifest and icons, and KaTeX’s WOFF2 fonts, not their WOFF or TTF', () => {
    const listed = precached();
    expect(new Set(listed).size, 'each file once').toBe(listed.length);
    const all = files(dist);
    const expected = all.filter((f) => /\.(html|js|css|json|woff2|svg|png|webmanifest)$/.test(f) && f !== 'sw.js' && !/^workbox-[\w-]+\.js$/.test(f));
    expect([...listed].sort()).toEqual(expected.sort());
    for (const page of ['index.html', 'course/index.html', ...built.map((s) => `lessons/${s}/index.html`)]) expect(listed, page).toContain(page);
    expect(listed.filter((f) => /^assets\/scene-worker-[\w-]+\.js$/.test(f)), 'the scene worker').toHaveLength(1);
    for (const s of built) for (const lang of ['fr', 'en']) expect(listed.some((f) => new RegExp(`^assets/${s}-text\\.${lang}-[\\w-]+\\.json$`).test(f)), `${s}'s ${lang} text`).toBe(true);
    const fonts = listed.filter((f) => /KaTeX_.*\.woff2$/.test(f));
    expect(fonts.length, 'KaTeX’s faces as WOFF2').toBe(all.filter((f) => /KaTeX_.*\.woff2$/.test(f)).length);
    expect(fonts.length).toBeGreaterThanOrEqual(20);
    expect(listed.filter((f) => /\.(woff|ttf)$/.test(f)), 'no WOFF or TTF').toEqual([]);
    for (const f of ['manifest.webmanifest', 'icons/icon.svg', 'icons/icon-192.png', 'icons/icon-512.png']) expect(listed).toContain(f);
    // the figures for docs/budgets.md
    const bytes = listed.map((f) => readFileSync(resolve(dist, f)));
    const kb = (n: number) => (n / 1024).toFixed(1);
    console.info(`precache: ${listed.length} files, ${kb(bytes.reduce((s, b) => s + b.length, 0))} KB (${kb(bytes.reduce((s, b) => s + gzipSync(b, { level: 9 }).length, 0))} KB gzipped)`);
  });

  it(`served from a sub-folder, ${first} visited once makes the site installable and it works with the network gone: reloaded, then the home page and ${second} by their links, text, formulas, fonts and 3D view, in both languages`, async () => {
    const server = await serve({}, 'cours/3d/');
    const { context, page, problems } = await fresh();
    await page.goto(`${server.url}lessons/${first}/?lang=fr`);
    await lessonWorks(page, first);
    await controlled(page);
    expect(await page.evaluate(async () => (await navigator.serviceWorker.getRegistration())?.scope), 'the scope: the site’s folder').toBe(server.url);
    // the manifest as Chromium reads it, and what it lacks to be installed: nothing but a profile
    // that is not incognito (every Playwright context is one)
    const cdp = await context.newCDPSession(page);
    const manifest = (await cdp.send('Page.getAppManifest')) as { url: string; errors: { message: string }[]; data?: string };
    expect(manifest.url).toBe(`${server.url}manifest.webmanifest`);
    expect(manifest.errors).toEqual([]);
    expect(JSON.parse(manifest.data ?? '{}')).toMatchObject({ lang: 'fr', start_url: './', scope: './' });
    const { installabilityErrors } = (await cdp.send('Page.getInstallabilityErrors')) as { installabilityErrors: { errorId: string }[] };
    expect(installabilityErrors.map((e) => e.errorId), 'installable').toEqual(['in-incognito']);
    await cdp.detach();
    // the network gone: the server stopped, the context offline
    await server.stop();
    await context.setOffline(true);

    const reloaded = await page.reload();
    expect(reloaded?.fromServiceWorker(), 'the page from the service worker').toBe(true);
    await lessonWorks(page, first);
    // the other language's text, never fetched by this page yet
    await page.locator('#lang-switch').click();
    await page.waitForFunction(() => document.documentElement.lang === 'en');
    await drawn(page);

    await page.locator('a.lesson-header__home').click();
    await page.waitForURL((u) => u.pathname === new URL(server.url).pathname);
    expect(await page.locator(`a.lesson-card__link[href^="lessons/${second}/"]`).count(), `the home page lists ${second}`).toBeGreaterThan(0);
    await page.locator(`a.lesson-card__link[href^="lessons/${second}/"]:visible`).click();
    await lessonWorks(page, second);
    expect(await page.evaluate(() => document.documentElement.lang), 'the language chosen offline').toBe('en');
    expect(problems).toEqual([]);
    await context.close();
  });

  it('the home and course pages register the service worker too, its scope the site’s root', async () => {
    const server = await serve();
    for (const path of ['', 'course/']) {
      const { context, page, problems } = await fresh();
      await page.goto(`${server.url}${path}?lang=fr`);
      await controlled(page);
      expect(await page.evaluate(async () => (await navigator.serviceWorker.getRegistration())?.scope), path || 'home').toBe(server.url);
      expect(problems).toEqual([]);
      await context.close();
    }
    await server.stop();
  });

  it('a new version waiting is offered by a quiet notice in the page’s language, and only "Reload" loads it', async () => {
    // version 2: the worker changes (a new revision of the lesson's page in its precache) and so
    // does the page; the browser finds the new worker as it would after a deploy
    const page2 = `lessons/${first}/index.html`;
    const server = await serve({
      'sw.js': (sw) => {
        const changed = sw.replace(new RegExp(`(url:"${page2}",revision:")([0-9a-f]+)"`), '$1$2-2"');
        if (changed === sw) throw new Error(`sw.js: no revision for ${page2}`);
        return changed;
      },
      [page2]: (html) => html.replace('</head>', '<meta name="build" content="2"></head>'),
    });
    const { context, page, problems } = await fresh({ width: 390, height: 844 });
    const isBuild2 = () => page.locator('meta[name="build"]').count().then((n) => n === 1);
    const notice = page.locator('aside.update-notice');
    await page.goto(`${server.url}lessons/${first}/?lang=fr`);
    await page.locator('body[data-laid-out="true"]').waitFor({ state: 'attached', timeout: 30_000 });
    await controlled(page);
    expect(await notice.count(), 'no notice on the first visit').toBe(0);
    // Each reload waits for the 3D view to be up. On a loaded machine, a reload while the view's
    // worker was starting once left the old service worker with a client of no address (seen in
    // chrome://serviceworker-internals) and the new worker did not take over within a minute of
    // "Reload", though skipWaiting() had resolved; a reader reloads a page that has settled.
    await sceneReady(page);

    server.version = 2;
    // the reader comes back: the browser checks the worker at the navigation, finds it changed and installs it
    await page.reload();
    await page.locator('body[data-laid-out="true"]').waitFor({ state: 'attached', timeout: 30_000 });
    await page.evaluate(() => ((window as unknown as { sameDocument: boolean }).sameDocument = true));
    await notice.waitFor({ timeout: 90_000 });
    expect(await notice.textContent()).toMatch(/^Une nouvelle version du site est prête\u202F: rechargez la page pour l’utiliser\.RechargerPlus tard$/);
    expect(await notice.getAttribute('aria-label')).toBe('Mise à jour du site');
    expect(await isBuild2(), 'the page is still the first version').toBe(false);
    expect(await page.evaluate(async () => Boolean((await navigator.serviceWorker.getRegistration())?.waiting)), 'the new worker waits').toBe(true);
    await sceneReady(page);
    await screenshot(page, 'offline-update-notice-fr-phone');

    // the page's language switched: the notice's words follow; axe finds nothing
    await page.locator('#lang-switch').evaluate((b: HTMLElement) => b.click());
    await expect.poll(() => notice.textContent()).toMatch(/^A new version of the site is ready: reload the page to use it\.ReloadLater$/);
    expect(await axeViolations(page)).toEqual([]);
    await screenshot(page, 'offline-update-notice-en-phone');
    await page.setViewportSize({ width: 1920, height: 1080 });
    await page.evaluate(() => document.getElementById('present-toggle')!.click());
    await page.waitForFunction(() => document.body.classList.contains('present') && !document.querySelector('main[data-present-fitting]'));
    await drawn(page);
    await screenshot(page, 'offline-update-notice-en-projector-present');
    // it has not reloaded by itself
    expect(await page.evaluate(() => (window as unknown as { sameDocument?: boolean }).sameDocument)).toBe(true);

    // "Later" closes it; the next page offers it again, still the first version
    await notice.locator('button.update-notice__later').click();
    expect(await notice.count()).toBe(0);
    await page.reload();
    await page.locator('body[data-laid-out="true"]').waitFor({ state: 'attached', timeout: 30_000 });
    await notice.waitFor({ timeout: 30_000 });
    expect(await isBuild2(), 'the page is still the first version').toBe(false);

    // "Reload": the new worker takes over, the page reloads as the new version
    await sceneReady(page);
    await Promise.all([page.waitForEvent('load', { timeout: 60_000 }), notice.locator('button.update-notice__reload').click()]);
    await page.locator('body[data-laid-out="true"]').waitFor({ state: 'attached', timeout: 30_000 });
    expect(await isBuild2(), 'the page is the new version').toBe(true);
    expect(await page.evaluate(async () => Boolean((await navigator.serviceWorker.getRegistration())?.waiting)), 'nothing waits').toBe(false);
    expect(problems).toEqual([]);
    await context.close();
    await server.stop();
  });
});
