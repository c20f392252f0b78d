#!/usr/bin/env node
// Where a page load's main-thread time goes, roughly as Lighthouse's mobile preset sees it: the
// page on a phone's viewport at 4× CPU slowdown (RATE=…), and its long animation frames (Chromium's
// long-animation-frame entries) over WAIT ms: each frame's duration, blocking time and style and
// layout time, and the scripts in it over 5 ms with their forced style and layout (a
// ResizeObserver callback, a font event, an idle callback…). Run `npm run build` first.
// Usage: node scripts/long-frames.mjs path ...   (DIST=… for another build)
import { resolve } from 'node:path';
import { chromium } from 'playwright';
import { chromiumArgs, chromiumPath } from './chromium-path.mjs';
import { startStaticServer } from './static-server.mjs';

const server = await startStaticServer(resolve(process.env.DIST ?? resolve(import.meta.dirname, '..', 'dist')));
const browser = await chromium.launch({ executablePath: chromiumPath, args: chromiumArgs });
try {
  for (const path of process.argv.slice(2)) {
    const context = await browser.newContext({ viewport: { width: 412, height: 823 }, deviceScaleFactor: 1.75, isMobile: true, hasTouch: true });
    await context.addInitScript(() => {
      /* global window, PerformanceObserver -- this callback runs in the page */
      window.longFrames = [];
      new PerformanceObserver((list) => {
        for (const e of list.getEntries()) {
          window.longFrames.push({
            start: e.startTime,
            duration: e.duration,
            blocking: e.blockingDuration,
            styleAndLayout: e.startTime + e.duration - e.styleAndLayoutStart,
            scripts: e.scripts.map((s) => ({
              invoker: `${s.invokerType} ${s.invoker}`,
              source: `${s.sourceFunctionName} ${(s.sourceURL || '').split('/').pop()}`,
              duration: s.duration,
              forced: s.forcedStyleAndLayoutDuration,
            })),
          });
        }
      }).observe({ type: 'long-animation-frame', buffered: true });
    });
    const page = await context.newPage();
    const cdp = await context.newCDPSession(page);
    await cdp.send('Emulation.setCPUThrottlingRate', { rate: Number(process.env.RATE ?? 4) });
    await page.goto(new URL(path.slice(1), server.url).href);
    await page.waitForTimeout(Number(process.env.WAIT ?? 10000));
    const frames = await page.evaluate(() => window.longFrames);
    console.log(path);
    for (const f of frames) {
      console.log(`  frame @${Math.round(f.start)} ms: ${Math.round(f.duration)} ms, blocking ${Math.round(f.blocking)}, style and layout ${Math.round(f.styleAndLayout)}`);
      for (const s of f.scripts) if (s.duration > 5) console.log(`      ${s.invoker} (${s.source}) ${Math.round(s.duration)} ms, forced style and layout ${Math.round(s.forced)}`);
    }
    console.log(`  blocking in all: ${Math.round(frames.reduce((sum, f) => sum + Math.max(0, f.blocking), 0))} ms`);
    await context.close();
  }
} finally {
  await browser.close();
  server.stop();
}
