import { defineConfig } from 'vitest/config';
import { lessonText } from './src/kit/build/vite-plugin.ts';
import { lessonSlug } from './src/kit/build/lesson-slug.ts';

// Two projects: `unit` runs in Node (src/math, lesson compute, the kit's pure parts, benchmarks);
// `e2e` drives the built site in one headless Chromium against one `vite preview` server,
// both started once by tests/e2e/global-setup.ts.
export default defineConfig({
  // a lesson's slug is its folder's name; lesson text (.md) and formulas (?tex) are typeset at
  // import time, in Node as in the build
  plugins: [lessonSlug(), lessonText()],
  test: {
    projects: [
      {
        extends: true,
        test: {
          name: 'unit',
          environment: 'node',
          include: ['tests/unit/**/*.test.ts'],
          setupFiles: ['tests/support/setup.ts'],
          // a unit test asserts, it is not timed (speed lives in bench/): the timeout only catches a
          // hang, so a property test on a loaded 2-core machine does not fail for being slow
          testTimeout: 60_000,
          benchmark: { include: ['bench/**/*.bench.ts'] },
        },
      },
      {
        // the shared contract reads each lesson's declaration (its slug is its folder's name)
        plugins: [lessonSlug()],
        test: {
          name: 'e2e',
          environment: 'node',
          include: ['tests/e2e/**/*.test.ts'],
          setupFiles: ['tests/support/matchers.ts'],
          globalSetup: ['tests/e2e/global-setup.ts'],
          fileParallelism: false,
          testTimeout: 120_000,
          hookTimeout: 120_000,
        },
      },
    ],
  },
});
