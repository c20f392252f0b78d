#!/usr/bin/env node
// Budgets of DESIGN.md, measured on the built site (run `npm run build` first):
//  - gzipped JavaScript each page loads (every script response, gzipped here at level 9);
//    the site is served from dist/ with gzip, like any production host;
//  - script time of one parameter change (the kit's `lesson-update` measure: model, panels, scene update);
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

// dist/ served with gzip, as a real host would (vite preview does not compress)
const dist = process.env.DIST_DIR ? resolve(process.env.DIST_DIR) : resolve(root, 'dist');
const preview = await startStaticServer(dist);
const browser = await chromium.launch({ executablePath: chromiumPath, args: chromiumArgs });
const rows = [];
try {
  for (const path of paths) {
    const page = await browser.newPage({ viewport: { width: 1280, height: 800 } });
    const scripts = new Set();
    page.on('response', (r) => {
      if (r.request().resourceType() === 'script') scripts.add(new URL(r.url()).pathname);
    });
    await page.goto(new URL(path.slice(1), preview.url).href, { waitUntil: 'networkidle' });
    let raw = 0;
    let gz = 0;
    for (const s of scripts) {
      const file = readFileSync(resolve(dist, s.slice(1)));
      raw += file.length;
      gz += gzipSync(file, { level: 9 }).length;
    }
    // One parameter change, many times: drive the first range control through its values.
    const update = await page.evaluate(async () => {
      /* global document, Event, requestAnimationFrame -- this callback runs in the page */
      const range = document.querySelector('input[type="range"]');
      if (!range) return null;
      const min = Number(range.min), max = Number(range.max), step = Number(range.step) || 1;
      performance.clearMeasures('lesson-update');
      for (let k = 0; k < 300; k++) {
        range.value = String(min + ((k * step * 7) % (max - min)));
        range.dispatchEvent(new Event('input', { bubbles: true }));
        if (k % 20 === 0) await new Promise((r) => requestAnimationFrame(() => r(null)));
      }
      const d = performance.getEntriesByName('lesson-update').map((e) => e.duration).sort((a, b) => a - b);
      const at = (q) => d[Math.min(d.length - 1, Math.floor(q * d.length))];
      return { n: d.length, median: at(0.5), p95: at(0.95), max: d[d.length - 1] };
    });
    await page.close();
    let lh = { mobile: null, desktop: null };
    if (!skipLighthouse) lh = await runLighthouse(new URL(path.slice(1), preview.url).href);
    rows.push({ path, raw, gz, update, lh });
    console.error(`measured ${path}`);
  }
} finally {
  await browser.close();
  preview.stop();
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
console.log('| page | JS (KB) | JS gzip (KB) | update median / p95 / max (ms) | Lighthouse mobile perf / a11y | desktop perf / a11y |');
console.log('| --- | ---: | ---: | --- | --- | --- |');
for (const r of rows) {
  const u = r.update ? `${ms(r.update.median)} / ${ms(r.update.p95)} / ${ms(r.update.max)} (n=${r.update.n})` : '—';
  const m = r.lh.mobile ? `${r.lh.mobile.performance} / ${r.lh.mobile.accessibility}` : '—';
  const d = r.lh.desktop ? `${r.lh.desktop.performance} / ${r.lh.desktop.accessibility}` : '—';
  console.log(`| \`${r.path}\` | ${kb(r.raw)} | ${kb(r.gz)} | ${u} | ${m} | ${d} |`);
}
