// ESLint 9 flat config: the recommended rules of ESLint and typescript-eslint, nothing stricter.
// `npm run lint` runs it with --max-warnings 0, so a warning fails as an error does.
import { defineConfig, globalIgnores } from 'eslint/config';
import js from '@eslint/js';
import tseslint from 'typescript-eslint';

// The Node globals our .mjs scripts use. TypeScript files need no list: typescript-eslint turns
// `no-undef` off for them, since the compiler already knows every global (DOM, worker, Node).
const nodeGlobals = Object.fromEntries(
  [
    'process', 'console', 'Buffer', 'URL', 'URLSearchParams', 'fetch', 'performance',
    'setTimeout', 'clearTimeout', 'setInterval', 'clearInterval', 'setImmediate',
    'structuredClone', 'AbortController', 'TextEncoder', 'TextDecoder',
  ].map((name) => [name, 'readonly']),
);

export default defineConfig(
  globalIgnores(['dist/**', 'test-output/**', 'node_modules/**']),
  js.configs.recommended,
  tseslint.configs.recommended,
  {
    files: ['scripts/**/*.mjs', 'eslint.config.js'],
    languageOptions: { globals: nodeGlobals },
  },
  {
    // dependency-cruiser reads its config with require()
    files: ['**/*.cjs'],
    languageOptions: { sourceType: 'commonjs', globals: { module: 'writable', require: 'readonly' } },
  },
);
