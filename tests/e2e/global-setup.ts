// Once for the whole e2e project: one `vite preview` of the built site and one headless Chromium
// (a browser server that every test file connects to), both stopped at the end.
import type { TestProject } from 'vitest/node';
import { chromium } from 'playwright';
import { chromiumArgs, chromiumPath } from '../../scripts/chromium-path.mjs';
import { startPreview } from '../../scripts/preview-server.mjs';

declare module 'vitest' {
  export interface ProvidedContext {
    baseURL: string;
    wsEndpoint: string;
  }
}

export default async function setup(project: TestProject) {
  const preview = await startPreview();
  const browser = await chromium.launchServer({ executablePath: chromiumPath, args: chromiumArgs, headless: true });
  project.provide('baseURL', preview.url);
  project.provide('wsEndpoint', browser.wsEndpoint());
  return async () => {
    await browser.close();
    preview.stop();
  };
}
