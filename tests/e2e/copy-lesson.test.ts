// A lesson is one folder (lessons/README.md): copying a lesson's folder under a new name gives a
// new lesson, with no edit anywhere else. In a copy of the project (node_modules linked), the
// folder lessons/camera is copied to lessons/camera-copy; then the copy
// - type-checks (the whole project, as `npm run typecheck`) and lints (eslint on the new folder,
//   dependency-cruiser's layering on src and lessons),
// - builds alone (`LESSONS=camera-copy`), with one scene chunk, its own page and its text,
// - is listed on the built home and course pages,
// - and passes the shared browser contract (tests/e2e/lessons-contract.test.ts), run in that copy.
import { spawnSync, type SpawnSyncReturns } from 'node:child_process';
import { cpSync, existsSync, mkdtempSync, readdirSync, readFileSync, rmSync, symlinkSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join, relative, resolve } from 'node:path';
import { stripVTControlCharacters } from 'node:util';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';

const root = resolve(import.meta.dirname, '../..');
const COPY = 'camera-copy';
/** Each step runs a whole tool (the type checker, a build, a browser run) on a 2-core machine. */
const SLOW = 600_000;
/** What a copy of the project leaves out: installed, built or written by tests. */
const SKIP = new Set(['node_modules', 'dist', 'test-output', '.git', 'coverage']);

let dir = '';

/** Run a command of the project in the copy; its output is the failure's message. */
function run(command: string, args: readonly string[], env: Record<string, string | undefined> = {}): SpawnSyncReturns<string> {
  // nothing of this test run's own settings: no other build folder, no lesson filter, no vitest state
  const childEnv: NodeJS.ProcessEnv = {};
  for (const [k, v] of Object.entries(process.env)) if (!/^(VITEST|DIST_DIR$|LESSONS$|NODE_ENV$|TEST$)/.test(k)) childEnv[k] = v;
  for (const [k, v] of Object.entries(env)) childEnv[k] = v;
  return spawnSync(command, args, { cwd: dir, env: childEnv, encoding: 'utf8', maxBuffer: 64 * 1024 * 1024 });
}
const bin = (name: string) => join(dir, 'node_modules/.bin', name);
const output = (r: SpawnSyncReturns<string>) => `${r.stdout}\n${r.stderr}`.slice(-6000);

beforeAll(() => {
  dir = mkdtempSync(join(tmpdir(), 'copy-lesson-'));
  cpSync(root, dir, { recursive: true, filter: (src) => !SKIP.has(relative(root, src).split(/[\\/]/)[0] ?? '') });
  symlinkSync(join(root, 'node_modules'), join(dir, 'node_modules'), 'dir');
  cpSync(join(dir, 'lessons/camera'), join(dir, 'lessons', COPY), { recursive: true });
});

afterAll(() => {
  if (dir) rmSync(dir, { recursive: true, force: true });
});

describe('copying a lesson’s folder under a new name gives a new lesson, with no edit anywhere else', () => {
  it('the copy type-checks and lints', () => {
    const tsc = run(bin('tsc'), ['-p', 'tsconfig.json', '--noEmit']);
    expect(tsc.status, output(tsc)).toBe(0);
    const eslint = run(bin('eslint'), ['--max-warnings', '0', `lessons/${COPY}`]);
    expect(eslint.status, output(eslint)).toBe(0);
    const depcruise = run(bin('depcruise'), ['src', 'lessons', '--config', '.dependency-cruiser.cjs', '--output-type', 'err']);
    expect(depcruise.status, output(depcruise)).toBe(0);
  }, SLOW);

  it('builds alone, and is listed on the home and course pages', () => {
    const build = run(bin('vite'), ['build', '--logLevel', 'warn'], { LESSONS: COPY });
    expect(build.status, output(build)).toBe(0);
    const dist = join(dir, 'dist');
    expect(existsSync(join(dist, 'lessons', COPY, 'index.html'))).toBe(true);
    // only the copy's scene: the worker's list follows LESSONS
    expect(readdirSync(join(dist, 'assets')).filter((f) => /^scene-(?!worker)/.test(f))).toHaveLength(1);
    expect(readdirSync(join(dist, 'assets')).filter((f) => f.startsWith(`${COPY}-text.`))).toHaveLength(2);
    for (const page of ['index.html', 'course/index.html']) {
      expect(readFileSync(join(dist, page), 'utf8'), page).toMatch(new RegExp(`href="[./]*lessons/${COPY}/`));
    }
  }, SLOW);

  it('passes the shared browser contract', () => {
    const e2e = run(bin('vitest'), ['run', '--project', 'e2e', '--reporter=verbose', 'tests/e2e/lessons-contract.test.ts'], { LESSONS: COPY });
    expect(e2e.status, output(e2e)).toBe(0);
    // the contract ran on the copy (every one of its tests passed), and on it alone
    const printed = stripVTControlCharacters(e2e.stdout);
    expect(printed).toContain(`${COPY}: the page contract`);
    expect(printed).not.toMatch(/\bcamera: the page contract/);
    expect(printed).toMatch(/Tests\s+(\d+) passed \(\1\)/);
  }, SLOW);
});
