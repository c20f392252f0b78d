#!/usr/bin/env node
// Screenshot pages of the built site for a look: node scripts/shoot.mjs <path> [width] [height] [out.png] [full|y]
// (serves dist/ with vite preview; run `npm run build` first).
import { chromium } from 'playwright';
import { chromiumArgs, chromiumPath } from './chromium-path.mjs';
import { startPreview } from './preview-server.mjs';

const [path = '/', width = '1280', height = '800', out = 'test-output/shot.png', full = ''] = process.argv.slice(2);
const preview = await startPreview();
const browser = await chromium.launch({ executablePath: chromiumPath, args: chromiumArgs });
try {
  const page = await browser.newPage({ viewport: { width: Number(width), height: Number(height) } });
  page.on('console', (m) => console.error(`[${m.type()}] ${m.text()}`));
  await page.goto(new URL(path.replace(/^\//, ''), preview.url).href, { waitUntil: 'networkidle' });
  await page.locator('[data-scene="ready"]').waitFor({ timeout: 20_000 }).catch(() => undefined);
  await page.waitForTimeout(800);
  // full: the whole page; a number: a window of the page starting that many pixels down
  const y = Number(full);
  if (full && Number.isFinite(y)) await page.screenshot({ path: out, fullPage: true, clip: { x: 0, y, width: Number(width), height: Number(height) } });
  else await page.screenshot({ path: out, fullPage: full === 'full' });
  console.log(out);
} finally {
  await browser.close();
  preview.stop();
}
