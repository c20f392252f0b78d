#!/usr/bin/env node
// Lighthouse 12 on the built site, as scripts/budgets.mjs runs it (same server, same Chromium, same
// presets), but keeping each report: test-output/lighthouse/<page>-<preset>-<n>.json, and printing
// per run the scores, the load average, the metrics and every audit that lost points, so a page
// under its budget shows why.
// Usage: node scripts/lighthouse-report.mjs [--runs N] [--preset mobile|desktop] path ...
import { mkdirSync, writeFileSync } from 'node:fs';
import { loadavg } from 'node:os';
import { resolve } from 'node:path';
import * as chromeLauncher from 'chrome-launcher';
import lighthouse from 'lighthouse';
import desktopConfig from 'lighthouse/core/config/desktop-config.js';
import { chromiumArgs, chromiumPath } from './chromium-path.mjs';
import { startStaticServer } from './static-server.mjs';

const root = resolve(import.meta.dirname, '..');
const args = process.argv.slice(2);
const option = (name, fallback) => {
  const i = args.indexOf(name);
  if (i < 0) return fallback;
  const [, value] = args.splice(i, 2);
  return value;
};
const runs = Number(option('--runs', '1'));
const presets = option('--preset', 'mobile,desktop').split(',');
const paths = args.length ? args : ['/'];
const outDir = resolve(root, 'test-output', 'lighthouse');
mkdirSync(outDir, { recursive: true });

const dist = process.env.DIST_DIR ? resolve(process.env.DIST_DIR) : resolve(root, 'dist');
const server = await startStaticServer(dist);
const metrics = ['first-contentful-paint', 'largest-contentful-paint', 'total-blocking-time', 'cumulative-layout-shift', 'speed-index'];
try {
  for (const path of paths) {
    for (let n = 1; n <= runs; n++) {
      for (const preset of presets) {
        const load = loadavg()[0].toFixed(2);
        const chrome = await chromeLauncher.launch({ chromePath: chromiumPath, chromeFlags: ['--headless=new', ...chromiumArgs] });
        let lhr;
        try {
          const result = await lighthouse(
            new URL(path.slice(1), server.url).href,
            { port: chrome.port, output: 'json', logLevel: 'error', onlyCategories: ['performance', 'accessibility'] },
            preset === 'desktop' ? desktopConfig : undefined,
          );
          lhr = result.lhr;
        } finally {
          await chrome.kill();
        }
        const name = `${path.replace(/^\/|\/$/g, '').replace(/\//g, '_') || 'home'}-${preset}-${n}`;
        writeFileSync(resolve(outDir, `${name}.json`), JSON.stringify(lhr));
        const c = lhr.categories;
        const score = (k) => Math.round(c[k].score * 100);
        const m = metrics.map((id) => `${id.replace(/-/g, ' ').replace(/\b(\w)\w*/g, '$1').replace(/ /g, '').toUpperCase()} ${lhr.audits[id].displayValue}`).join(', ');
        console.log(`${path} ${preset} #${n}: perf ${score('performance')}, a11y ${score('accessibility')} (load ${load}) | ${m}`);
        // audits that lost points (performance opportunities and diagnostics, failed a11y checks)
        for (const [key, cat] of Object.entries(c)) {
          for (const ref of cat.auditRefs) {
            const a = lhr.audits[ref.id];
            if (a.score === null || a.score >= 0.9 || a.scoreDisplayMode === 'informative' || a.scoreDisplayMode === 'notApplicable') continue;
            if (ref.group === 'metrics') continue;
            const items = (a.details?.items ?? []).slice(0, 4).map((it) => it.url ?? it.node?.selector ?? it.node?.snippet ?? JSON.stringify(it).slice(0, 100));
            console.log(`   ${key} ${ref.id} (${a.score}) ${a.displayValue ?? ''} ${items.join(' | ')}`);
          }
        }
      }
    }
  }
} finally {
  server.stop();
}
