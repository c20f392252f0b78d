// SCORM 2004 (src/kit/scorm-find.ts, scorm.ts; the packages: src/kit/build/scorm.ts). The camera
// lesson's package (dist/scorm/camera.zip), unzipped and served alone by a static server of its
// own, is framed by an LMS page at that server's origin (answered by Playwright's page.route), whose
// runtime is scorm-again 3.4.3's Scorm2004API as window.API_1484_11. A wrong and a right option of
// a choice exercise and a right typed C: the runtime records three interactions in their types'
// formats, the score, the completion and the success, a Commit after each; leaving the lesson (the
// frame navigated away: pagehide) terminates the session. No request of the package fails and
// nothing is logged. The same lesson opened outside an LMS loads no SCORM code and logs nothing.
import { mkdirSync, mkdtempSync, readFileSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import { dirname, join, resolve } from 'node:path';
import { strFromU8, unzipSync } from 'fflate';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import type { Page } from 'playwright';
import { startStaticServer } from '../../scripts/static-server.mjs';
import { cameraMatrix } from '../../src/math/camera';
import { closeBrowser, getBrowser } from './support';

const require = createRequire(import.meta.url);
// scorm-again's browser build (dist/scorm2004.js: a script that sets window.Scorm2004API)
const runtimeScript = readFileSync(require.resolve('scorm-again/scorm2004'), 'utf8');
const dist = resolve(process.env.DIST_DIR ?? 'dist');

let server: { url: string; stop: () => void } | null = null;
let dir = '';

beforeAll(async () => {
  dir = mkdtempSync(join(tmpdir(), 'scorm-camera-'));
  for (const [name, data] of Object.entries(unzipSync(readFileSync(join(dist, 'scorm/camera.zip'))))) {
    mkdirSync(dirname(join(dir, name)), { recursive: true });
    writeFileSync(join(dir, name), data);
  }
  server = await startStaticServer(dir);
});

afterAll(async () => {
  server?.stop();
  rmSync(dir, { recursive: true, force: true });
  await closeBrowser();
});

/** A page of a new context that records problems (console errors and warnings, page errors, CSP refusals) and failed requests. */
async function watchedPage(): Promise<{ page: Page; problems: string[]; failed: string[]; scripts: string[]; close: () => Promise<void> }> {
  const context = await (await getBrowser()).newContext({ viewport: { width: 1280, height: 900 }, locale: 'en-US' });
  await context.addInitScript(() => {
    document.addEventListener('securitypolicyviolation', (e) => console.error(`securitypolicyviolation: ${e.violatedDirective} refused ${e.blockedURI || 'inline'}`));
  });
  const page = await context.newPage();
  const problems: string[] = [], failed: string[] = [], scripts: string[] = [];
  page.on('console', (m) => {
    if (m.type() === 'error' || m.type() === 'warning') problems.push(`${m.type()}: ${m.text()}`);
  });
  page.on('pageerror', (e) => problems.push(`pageerror: ${e.message}`));
  page.on('requestfailed', (r) => failed.push(`${r.url()}: ${r.failure()?.errorText}`));
  page.on('response', (r) => {
    if (r.status() >= 400) failed.push(`${r.url()}: HTTP ${r.status()}`);
    if (r.request().resourceType() === 'script') scripts.push(new URL(r.url()).pathname);
  });
  return { page, problems, failed, scripts, close: () => context.close() };
}

type Recorded = { calls: [string, string?, string?][]; cmi: { interactions: Record<string, { id: string; type: string; learner_response: string; result: string; timestamp: string }>; score: Record<string, string>; completion_status: string; success_status: string; exit: string; session_time: string; suspend_data: string } };

describe('SCORM 2004', () => {
  it('in an LMS (scorm-again as the runtime): the unzipped package loads alone, reports a wrong and a right choice and a typed C, commits after each, terminates on pagehide', async () => {
    const { page, problems, failed, close } = await watchedPage();
    const lms = new URL('__lms/index.html', server!.url).href;
    await page.route(lms, (route) =>
      route.fulfill({
        contentType: 'text/html; charset=utf-8',
        body: `<!doctype html><html lang="en"><head><meta charset="utf-8"><link rel="icon" href="data:,"><title>An LMS</title>
<script src="runtime.js"></script>
<script>
  window.recorded = [];
  const api = new Scorm2004API({ autocommit: false, lmsCommitUrl: false });
  for (const name of ['Initialize', 'Commit', 'Terminate']) api.on(name, () => recorded.push([name]));
  api.on('SetValue.cmi.*', (element, value) => recorded.push(['SetValue', element, value]));
  window.API_1484_11 = api;
</script></head>
<body><iframe title="The lesson" src="../lessons/camera/index.html?embed=1&amp;lang=en" width="1200" height="850"></iframe></body></html>`,
      }),
    );
    await page.route(new URL('__lms/runtime.js', server!.url).href, (route) => route.fulfill({ contentType: 'text/javascript', body: runtimeScript }));
    await page.goto(lms);
    const frame = page.frameLocator('iframe');
    await frame.locator('[data-scene="ready"]').waitFor({ timeout: 60_000 });
    await page.waitForFunction(() => (window as unknown as { recorded: string[][] }).recorded.some((c) => c[0] === 'Initialize'));

    // a choice: a wrong option, then the right one
    await frame.locator('label[for="exercise-flip-T"]').click();
    await frame.locator('label[for="exercise-flip-Mu"]').click();
    // an entry: C for its givens, typed right
    const form = frame.locator('form[data-exercise="camera-by-hand"]');
    await form.scrollIntoViewIfNeeded();
    // built once it comes near the screen (src/kit/dom/exercises.ts)
    await frame.locator('form[data-exercise="camera-by-hand"][data-given]').waitFor({ state: 'attached' });
    const g = JSON.parse((await form.getAttribute('data-given'))!) as { rho: number; theta: number; phi: number };
    const C = cameraMatrix(g.rho, (g.theta * Math.PI) / 180, (g.phi * Math.PI) / 180);
    for (let r = 0; r < 4; r++) for (let c = 0; c < 4; c++) await form.locator(`input[name="e${r + 1}${c + 1}"]`).fill(C[c * 4 + r]!.toFixed(4));
    await form.locator('button[type="submit"]').click();
    await expect.poll(() => form.getAttribute('data-verdict')).toBe('right');
    await page.waitForFunction(() => (window as unknown as { API_1484_11: { cmi: { interactions: { childArray: unknown[] } } } }).API_1484_11.cmi.interactions.childArray.length === 3);
    // leaving the lesson: pagehide
    await page.evaluate(() => (document.querySelector('iframe')!.src = 'about:blank'));
    await page.waitForFunction(() => (window as unknown as { recorded: string[][] }).recorded.some((c) => c[0] === 'Terminate'));

    const got = await page.evaluate(() => {
      const w = window as unknown as { recorded: string[][]; API_1484_11: { cmi: { toJSON(): unknown } } };
      return { calls: w.recorded, cmi: JSON.parse(JSON.stringify(w.API_1484_11.cmi)) } as unknown;
    }) as Recorded;
    const { score } = got.cmi;
    const interactions = Object.values(got.cmi.interactions); // (scorm-again writes the list as an object keyed by index)
    expect(interactions.map((i) => [i.id, i.type, i.result])).toEqual([
      ['urn:transformations:camera:flip', 'choice', 'incorrect'],
      ['urn:transformations:camera:flip', 'choice', 'correct'],
      ['urn:transformations:camera:camera-by-hand', 'other', 'correct'],
    ]);
    expect(interactions.map((i) => i.learner_response).slice(0, 2)).toEqual(['T', 'Mu']);
    expect(interactions[2]!.learner_response.split(';')).toHaveLength(16);
    for (const i of interactions) expect(i.timestamp).toMatch(/^\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\.\d\dZ$/);
    // 2 done of the lesson's exercises (its declaration's list, whatever it holds)
    const total = (await import('../../lessons/camera/lesson')).default.exercises.length;
    expect(total).toBeGreaterThan(2);
    expect([score.raw, score.min, score.max].map(Number)).toEqual([2, 0, total]);
    expect(Math.abs(Number(score.scaled) - 2 / total), 'scaled, to SCORM’s 7 decimals').toBeLessThanOrEqual(5e-8);
    expect(got.cmi.completion_status).toBe('incomplete');
    expect(got.cmi.success_status).toBe('unknown'); // the two state exercises not tried yet
    expect(got.cmi.exit).toBe('suspend');
    expect(got.cmi.session_time).toMatch(/^PT\d+H\d+M\d+\.\d\dS$/);
    expect(JSON.parse(got.cmi.suspend_data)).toEqual({ v: 1, done: ['flip', 'camera-by-hand'], tried: ['flip', 'camera-by-hand'] });
    // the order of calls: Initialize, a Commit after each answer, Terminate last
    const names = got.calls.map((c) => c[0]).filter((n) => n !== 'SetValue');
    expect(names).toEqual(['Initialize', 'Commit', 'Commit', 'Commit', 'Commit', 'Terminate']);
    const commits = got.calls.flatMap((c, k) => (c[0] === 'Commit' ? [k] : []));
    const answered = got.calls.flatMap((c, k) => (c[0] === 'SetValue' && /^cmi\.interactions\.\d+\.result$/.test(c[1]!) ? [k] : []));
    answered.forEach((k, n) => expect(commits[n + 1]).toBeGreaterThan(k));
    expect(failed).toEqual([]);
    expect(problems).toEqual([]);
    await close();
  });

  it('outside an LMS the packaged lesson loads no SCORM code, requests nothing that fails and logs nothing', async () => {
    const { page, problems, failed, scripts, close } = await watchedPage();
    await page.goto(new URL('lessons/camera/index.html?lang=en', server!.url).href);
    await page.locator('[data-scene="ready"]').waitFor({ timeout: 60_000 });
    // an outcome told (the finder looked at mount, before the page's first await: had it found an API, its code would be loaded by now)
    await page.locator('label[for="exercise-flip-Mu"]').click();
    await expect.poll(() => page.locator('#exercise-flip-Mu').isChecked()).toBe(true);
    expect(scripts.length).toBeGreaterThan(3);
    expect(scripts.filter((s) => /\/scorm-[\w-]+\.js$/.test(s))).toEqual([]);
    expect(failed).toEqual([]);
    expect(problems).toEqual([]);
    await close();
  });

  it('every package of the build: its manifest read by the browser’s XML parser lists exactly the files of its zip, one SCO a lesson launched from its page; the course holds every lesson', async () => {
    const { page, close } = await watchedPage();
    const zips = readdirSync(join(dist, 'scorm')).filter((f) => f.endsWith('.zip')).sort();
    const lessons = readdirSync(join(dist, 'lessons')).filter((f) => !f.includes('.')).sort();
    expect(zips).toEqual([...lessons, 'course'].map((s) => `${s}.zip`).sort());
    for (const name of zips) {
      const zip = unzipSync(readFileSync(join(dist, 'scorm', name)));
      const read = await page.evaluate((xml) => {
        const doc = new DOMParser().parseFromString(xml, 'application/xml');
        if (doc.querySelector('parsererror')) return null;
        const CP = 'http://www.imsglobal.org/xsd/imscp_v1p1', ADLCP = 'http://www.adlnet.org/xsd/adlcp_v1p3';
        const els = (n: string, root: Element | Document = doc) => [...root.getElementsByTagNameNS(CP, n)];
        return {
          root: [doc.documentElement.namespaceURI, doc.documentElement.localName],
          schema: els('schema').map((e) => e.textContent), version: els('schemaversion').map((e) => e.textContent),
          organizations: els('organization').length,
          ids: [...doc.querySelectorAll('[identifier]')].map((e) => e.getAttribute('identifier')),
          items: els('item').map((i) => ({ ref: i.getAttribute('identifierref'), parameters: i.getAttribute('parameters') })),
          resources: els('resource').map((r) => ({ id: r.getAttribute('identifier'), href: r.getAttribute('href'), scormType: r.getAttributeNS(ADLCP, 'scormType'), files: els('file', r).map((f) => f.getAttribute('href')!) })),
        };
      }, strFromU8(zip['imsmanifest.xml']!));
      expect(read, name).not.toBeNull();
      const m = read!;
      expect(m.root).toEqual(['http://www.imsglobal.org/xsd/imscp_v1p1', 'manifest']);
      expect([m.schema, m.version, m.organizations]).toEqual([['ADL SCORM'], ['2004 4th Edition'], 1]);
      expect(new Set(m.ids).size, `${name}: identifiers unique`).toBe(m.ids.length);
      const slugs = name === 'course.zip' ? lessons : [name.replace(/\.zip$/, '')];
      expect(m.resources.map((r) => r.href).sort()).toEqual(slugs.map((s) => `lessons/${s}/index.html`).sort());
      expect(m.items.map((i) => i.ref).sort()).toEqual(m.resources.map((r) => r.id).sort());
      for (const r of m.resources) {
        expect(r.scormType).toBe('sco');
        expect(r.files[0]).toBe(r.href);
        // a lesson's page is the only page of its files
        expect(r.files.filter((f) => f.endsWith('.html'))).toEqual([r.href]);
      }
      expect([...new Set(m.resources.flatMap((r) => r.files))].sort(), name).toEqual(Object.keys(zip).filter((f) => f !== 'imsmanifest.xml').sort());
      expect(m.items.every((i) => i.parameters === '?embed=1')).toBe(true);
    }
    await close();
  });
});
