// Start `vite preview` on the built site (dist/) from node_modules/.bin/vite and resolve with its
// address once it prints it; stop() kills it by its PID. Used by the browser tests and the budgets script.
import { spawn } from 'node:child_process';
import { createServer } from 'node:net';
import { existsSync } from 'node:fs';
import { resolve } from 'node:path';
import { stripVTControlCharacters } from 'node:util';

export async function startPreview(root = process.cwd()) {
  // DIST_DIR: serve another build folder (several people testing at once each build their own)
  const outDir = process.env.DIST_DIR ? resolve(process.env.DIST_DIR) : resolve(root, 'dist');
  if (!existsSync(resolve(outDir, 'index.html'))) {
    throw new Error(`${outDir} has no build: run \`npm run build\` first (npm test does).`);
  }
  const vite = resolve(root, 'node_modules/.bin/vite');
  // A free port of our own, held strictly, and no project lock: several people (or test runs)
  // may preview at once, and each must talk to its own server, never to another one's.
  const port = await freePort();
  const child = spawn(vite, ['preview', '--host', '127.0.0.1', '--port', String(port), '--strictPort', '--bypass-lock', '--outDir', outDir], {
    cwd: root,
    stdio: ['ignore', 'pipe', 'pipe'],
    detached: false,
  });
  const url = await new Promise((ok, fail) => {
    let out = '';
    const timer = setTimeout(() => fail(new Error(`vite preview did not start:\n${out}`)), 30_000);
    const onData = (chunk) => {
      out += chunk.toString();
      // strip colour codes, then find the first http address
      const m = stripVTControlCharacters(out).match(new RegExp(`http://127\\.0\\.0\\.1:${port}/`));
      if (m) {
        clearTimeout(timer);
        ok(m[0]);
      }
    };
    child.stdout.on('data', onData);
    child.stderr.on('data', onData);
    child.on('exit', (code) => fail(new Error(`vite preview exited with ${code}:\n${out}`)));
  });
  return {
    url,
    stop: () => {
      if (child.exitCode === null) child.kill('SIGTERM');
    },
  };
}

function freePort() {
  return new Promise((ok, fail) => {
    const probe = createServer();
    probe.on('error', fail);
    probe.listen(0, '127.0.0.1', () => {
      const { port } = probe.address();
      probe.close(() => ok(port));
    });
  });
}
