#!/usr/bin/env node
// Budgets of DESIGN.md, measured on the built site (run `npm run build` first):
//  - gzipped JavaScript each page loads (every script response, gzipped here at level 9);
//    the site is served from dist/ with gzip, like any production host;
//  - time of one parameter change (the kit's `lesson-update` measure: model, panels, scene update), as
//    script time (the main thread's CPU time, from a trace; the budget's measure) and as wall time;
//  - Lighthouse 12 scores, mobile and desktop presets, in headless Chromium.
// Usage: node scripts/budgets.mjs [path ...]   (default: /, /course/ and every lesson). Prints a Markdown table.
import { readFileSync, readdirSync, existsSync } from 'node:fs';
import { gzipSync } from 'node:zlib';
import { resolve } from 'node:path';
import { chromium } from 'playwright';
import * as chromeLauncher from 'chrome-launcher';
import lighthouse from 'lighthouse';
import desktopConfig from 'lighthouse/core/config/desktop-config.js';
import { chromiumArgs, chromiumPath } from './chromium-path.mjs';
import { startStaticServer } from './static-server.mjs';

const root = resolve(import.meta.dirname, '..');
const lessonDir = (d) => resolve(process.env.DIST_DIR ? resolve(process.env.DIST_DIR) : resolve(root, 'dist'), 'lessons', d);
const lessons = existsSync(lessonDir('')) ? readdirSync(lessonDir('')).filter((d) => existsSync(resolve(lessonDir(d), 'index.html'))) : [];
const paths = process.argv.slice(2).length ? process.argv.slice(2) : ['/', '/course/', ...lessons.map((s) => `/lessons/${s}/`)];
const skipLighthouse = process.env.SKIP_LIGHTHOUSE === '1';
/** How many of the first changes are shown apart (before V8 has optimized the update's code). */
const FIRST = 20;

// dist/ served with gzip, as a real host would (vite preview does not compress)
const dist = process.env.DIST_DIR ? resolve(process.env.DIST_DIR) : resolve(root, 'dist');
const preview = await startStaticServer(dist);
const browser = await chromium.launch({ executablePath: chromiumPath, args: chromiumArgs });
const rows = [];
try {
  for (const path of paths) {
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    const scripts = new Set();
    // the lesson's text, a JSON file fetched by a two-line module (src/kit/build/vite-plugin.ts): shown apart
    const texts = new Set();
    page.on('response', (r) => {
      if (r.request().resourceType() === 'script') scripts.add(new URL(r.url()).pathname);
      else if (new URL(r.url()).pathname.endsWith('.json')) texts.add(new URL(r.url()).pathname);
    });
    await page.goto(new URL(path.slice(1), preview.url).href, { waitUntil: 'networkidle' });
    // a lesson's 3D view starts after its first update: count its scripts once it has drawn
    const viewport = await page.$('#viewport');
    if (viewport) {
      await page.waitForSelector('#viewport[data-scene="ready"]', { timeout: 60_000 }).catch(() => console.error(`${path}: the 3D view did not start`));
      await page.waitForLoadState('networkidle');
    }
    let raw = 0;
    let gz = 0;
    for (const s of scripts) {
      const file = readFileSync(resolve(dist, s.slice(1)));
      raw += file.length;
      gz += gzipSync(file, { level: 9 }).length;
    }
    let textGz = 0;
    for (const t of texts) textGz += gzipSync(readFileSync(resolve(dist, t.slice(1))), { level: 9 }).length;
    // One parameter change per frame, 200 times: the first range control driven through its values.
    // Wall time (the `lesson-update` measure) counts whatever else the 2 shared cores run meanwhile
    // (SwiftShader's raster threads, other processes); script time is the main thread's CPU time
    // over the same update, read from a trace (the innermost traced task around each measure).
    const hasRange = await page.evaluate(() => document.querySelector('input[type="range"]') !== null);
    let update = null;
    if (hasRange) {
      await browser.startTracing(page, { categories: ['devtools.timeline', 'blink.user_timing'] });
      const wall = await page.evaluate(async () => {
        /* global document, Event, requestAnimationFrame -- this callback runs in the page */
        const range = document.querySelector('input[type="range"]');
        const min = Number(range.min), max = Number(range.max), step = Number(range.step) || 1;
        performance.clearMeasures('lesson-update');
        for (let k = 0; k < 200; k++) {
          range.value = String(min + ((k * step * 7) % (max - min)));
          range.dispatchEvent(new Event('input', { bubbles: true }));
          await new Promise((r) => requestAnimationFrame(() => r(null)));
        }
        return performance.getEntriesByName('lesson-update').map((e) => e.duration);
      });
      const trace = JSON.parse((await browser.stopTracing()).toString('utf8'));
      const cpu = updateThreadTimes(trace.traceEvents ?? trace);
      // The first changes run before V8 has optimized the update's code (2× slower or so): they
      // are in the p95 (a learner's first drag is one), and also shown apart with the p95 after them.
      update = { wall: quantiles(wall), cpu: quantiles(cpu), first: quantiles(cpu.slice(0, FIRST)), after: quantiles(cpu.slice(FIRST)) };
    }
    await page.close();
    let lh = { mobile: null, desktop: null };
    if (!skipLighthouse) lh = await runLighthouse(new URL(path.slice(1), preview.url).href);
    rows.push({ path, raw, gz, textGz, update, lh });
    console.error(`measured ${path}`);
  }
} finally {
  await browser.close();
  preview.stop();
}

/** Median, p95 and max of some durations (ms). */
function quantiles(d) {
  const v = [...d].sort((a, b) => a - b);
  const at = (q) => v[Math.min(v.length - 1, Math.floor(q * v.length))];
  return { n: v.length, median: at(0.5), p95: at(0.95), max: v[v.length - 1] };
}

/**
 * The main thread's CPU time (ms) of each `lesson-update` in a Chromium trace: the thread time
 * (tdur) of the script call that ran it, the innermost `FunctionCall` around the measure's
 * midpoint (the animation-frame callback; at worst a little more than the update itself). The
 * midpoint, not the whole span: performance.now() is coarsened with jitter, so a span's end may
 * fall just after its call's end, and the next enclosing event (the frame's task, with its
 * style, layout and paint) is not script time.
 */
function updateThreadTimes(events) {
  const spans = [];
  const open = new Map();
  for (const e of events) {
    if (e.name !== 'lesson-update' || (e.ph !== 'b' && e.ph !== 'e')) continue;
    const id = e.id ?? e.id2?.local;
    if (e.ph === 'b') open.set(id, e.ts);
    else if (open.has(id)) spans.push((open.get(id) + e.ts) / 2);
  }
  const calls = events.filter((e) => e.ph === 'X' && e.name === 'FunctionCall' && e.tdur !== undefined && e.dur !== undefined);
  const out = [];
  for (const mid of spans) {
    let best = null;
    for (const t of calls) if (t.ts <= mid && t.ts + t.dur >= mid && (!best || t.dur < best.dur)) best = t;
    if (best) out.push(best.tdur / 1000);
  }
  return out;
}

async function runLighthouse(url) {
  const out = {};
  for (const preset of ['mobile', 'desktop']) {
    const chrome = await chromeLauncher.launch({
      chromePath: chromiumPath,
      chromeFlags: ['--headless=new', ...chromiumArgs],
    });
    try {
      const result = await lighthouse(
        url,
        { port: chrome.port, output: 'json', logLevel: 'error', onlyCategories: ['performance', 'accessibility'] },
        preset === 'desktop' ? desktopConfig : undefined,
      );
      const c = result.lhr.categories;
      out[preset] = { performance: Math.round(c.performance.score * 100), accessibility: Math.round(c.accessibility.score * 100) };
    } finally {
      await chrome.kill();
    }
  }
  return out;
}

const kb = (b) => (b / 1024).toFixed(1);
const ms = (x) => (x == null ? '—' : x.toFixed(3));
console.log(`Measured ${new Date().toISOString().slice(0, 10)} on ${process.platform} ${process.arch}, Node ${process.version}, Chromium (SwiftShader, no GPU)\n`);
console.log(`| page | JS (KB) | JS gzip (KB) | text JSON gzip (KB) | update script time median / p95 / max (ms) | script time, first ${FIRST} changes median / max; p95 of the rest (ms) | update wall time median / p95 / max (ms) | Lighthouse mobile perf / a11y | desktop perf / a11y |`);
console.log('| --- | ---: | ---: | ---: | --- | --- | --- | --- | --- |');
for (const r of rows) {
  const q = (x) => (x && x.n ? `${ms(x.median)} / ${ms(x.p95)} / ${ms(x.max)} (n=${x.n})` : '—');
  const m = r.lh.mobile ? `${r.lh.mobile.performance} / ${r.lh.mobile.accessibility}` : '—';
  const d = r.lh.desktop ? `${r.lh.desktop.performance} / ${r.lh.desktop.accessibility}` : '—';
  const split = r.update?.first?.n ? `${ms(r.update.first.median)} / ${ms(r.update.first.max)}; ${ms(r.update.after.p95)}` : '—';
  console.log(`| \`${r.path}\` | ${kb(r.raw)} | ${kb(r.gz)} | ${kb(r.textGz)} | ${q(r.update?.cpu)} | ${split} | ${q(r.update?.wall)} | ${m} | ${d} |`);
}
