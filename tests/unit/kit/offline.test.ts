// Offline after one visit, its parts that run without a browser: the manifest and its icons
// (src/kit/build/offline.ts), the page's registration (src/kit/offline.ts: the site's root, when an
// update is offered), the notice's words, and that dev never registers (src/kit/offline-later.ts).
// The built service worker, offline and the update notice in a browser: tests/e2e/offline.test.ts.
import { inflateSync, crc32 } from 'node:zlib';
import { afterEach, describe, expect, it, vi } from 'vitest';
import type { Plugin } from 'vite';
import { ICON, ICONS, MANIFEST_FILE, iconPng, iconSvg, upToRoot, webApp, webManifest } from '../../../src/kit/build/offline';
import { siteRoot, watchForUpdate, type Registration } from '../../../src/kit/offline';
import { offlineWords } from '../../../src/kit/offline-words';
import { frenchTypographyFaults } from '../../../src/kit/typography';

/** A PNG file read back: its chunks (each CRC checked) and its RGB pixels. */
function readPng(file: Buffer): { width: number; height: number; colourType: number; pixel: (x: number, y: number) => number[] } {
  expect([...file.subarray(0, 8)]).toEqual([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  const chunks: { type: string; data: Buffer }[] = [];
  for (let at = 8; at < file.length; ) {
    const length = file.readUInt32BE(at), type = file.toString('ascii', at + 4, at + 8), data = file.subarray(at + 8, at + 8 + length);
    expect(file.readUInt32BE(at + 8 + length), `${type}'s CRC`).toBe(crc32(file.subarray(at + 4, at + 8 + length)) >>> 0);
    chunks.push({ type, data });
    at += 12 + length;
  }
  expect(chunks.map((c) => c.type)).toEqual(['IHDR', 'IDAT', 'IEND']);
  const ihdr = chunks[0]!.data;
  const width = ihdr.readUInt32BE(0), height = ihdr.readUInt32BE(4);
  const raw = inflateSync(chunks[1]!.data);
  expect(raw.length).toBe(height * (width * 3 + 1));
  return {
    width, height, colourType: ihdr[9]!,
    pixel: (x, y) => {
      const row = y * (width * 3 + 1);
      expect(raw[row], 'row filter').toBe(0);
      return [...raw.subarray(row + 1 + x * 3, row + 4 + x * 3)];
    },
  };
}
const rgb = (hex: string) => [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16));

describe('the icons', () => {
  it('are PNGs of 192 and 512 pixels a side: the ground in the corners, each axis in its colour along its stroke', () => {
    for (const size of [192, 512]) {
      const png = readPng(iconPng(size));
      expect([png.width, png.height, png.colourType]).toEqual([size, size, 2]);
      for (const [x, y] of [[0, 0], [size - 1, 0], [0, size - 1], [size - 1, size - 1], [size / 2, 8]]) expect(png.pixel(x!, y!), `(${x}, ${y})`).toEqual(rgb(ICON.ground));
      for (const { from, to, colour } of ICON.strokes) {
        // two thirds of the way along: away from the origin, where the strokes overlap
        const x = Math.floor((from[0] + (2 / 3) * (to[0] - from[0])) * size), y = Math.floor((from[1] + (2 / 3) * (to[1] - from[1])) * size);
        expect(png.pixel(x, y), `${colour} at (${x}, ${y})`).toEqual(rgb(colour));
      }
    }
  });

  it('keep every stroke inside the circle of radius 0.4 a maskable icon keeps whatever the mask', () => {
    for (const { from, to } of ICON.strokes) for (const [x, y] of [from, to]) expect(Math.hypot(x - 0.5, y - 0.5) + ICON.width / 2).toBeLessThanOrEqual(0.4);
  });

  it('the SVG draws the strokes the PNGs are made of, on the same ground', () => {
    const svg = iconSvg(512);
    expect(svg).toContain(`fill="${ICON.ground}"`);
    const paths = [...svg.matchAll(/<path d="M([\d.]+) ([\d.]+)L([\d.]+) ([\d.]+)" stroke="(#[0-9a-f]{6})"\/>/g)].map((m) => [m.slice(1, 5).map(Number), m[5]]);
    expect(paths).toEqual(ICON.strokes.map(({ from, to, colour }) => [[...from, ...to].map((v) => +(v * 512).toFixed(2)), colour]));
    expect(svg).toContain(`stroke-width="${+(ICON.width * 512).toFixed(2)}" stroke-linecap="round"`);
  });
});

describe('the web manifest', () => {
  it('is in French, with a short name that fits under an icon, and every address relative (the site installs from any sub-folder)', () => {
    const m = webManifest();
    expect(m.lang).toBe('fr');
    for (const text of [m.name, m.short_name, m.description]) expect(frenchTypographyFaults(text), text).toEqual([]);
    expect(m.name).toMatch(/^Transformations 3D/);
    expect(m.short_name.length).toBeLessThanOrEqual(12);
    expect([m.start_url, m.scope]).toEqual(['./', './']);
    const at = 'https://cours.example/univers/3d/';
    const manifestUrl = new URL(MANIFEST_FILE, at);
    expect(new URL(m.start_url, manifestUrl).href).toBe(at);
    for (const icon of m.icons) expect(new URL(icon.src, manifestUrl).href.startsWith(at), icon.src).toBe(true);
    expect(m.icons.map((i) => `${i.type} ${i.sizes} ${i.purpose}`)).toEqual(expect.arrayContaining(['image/svg+xml any any', 'image/png 192x192 any', 'image/png 512x512 any', 'image/png 512x512 maskable']));
    expect(m.theme_color).toMatch(/^#[0-9a-f]{6}$/);
  });

  it('the plugin emits the manifest and every icon it lists, and links it from each page with the page’s way up to the root', () => {
    const plugin = webApp() as Plugin & { generateBundle: (this: unknown) => void; transformIndexHtml: { handler: (html: string, ctx: { path: string }) => { attrs: { href: string } }[] } };
    const emitted = new Map<string, unknown>();
    plugin.generateBundle.call({ emitFile: (f: { fileName: string; source: unknown }) => emitted.set(f.fileName, f.source) });
    expect(JSON.parse(emitted.get(MANIFEST_FILE) as string)).toEqual(webManifest());
    for (const icon of ICONS) expect(emitted.has(icon.src), icon.src).toBe(true);
    for (const [path, page] of [['/index.html', 'https://h/sub/'], ['/course/index.html', 'https://h/sub/course/'], ['/lessons/camera/index.html', 'https://h/sub/lessons/camera/?rho=6']]) {
      const [link] = plugin.transformIndexHtml.handler('<html></html>', { path: path! });
      expect(new URL(link!.attrs.href, page).href, path).toBe(`https://h/sub/${MANIFEST_FILE}`);
    }
    expect(upToRoot('/lessons/camera/index.html')).toBe('../../');
  });
});

describe('the page’s registration', () => {
  it('finds the site’s root from a chunk’s address, wherever the site is served', () => {
    expect(siteRoot('https://h/assets/offline-x1.js')).toBe('https://h/');
    expect(siteRoot('https://h/cours/3d/assets/offline-x1.js')).toBe('https://h/cours/3d/');
    expect(siteRoot('https://h/assets/cours/assets/lessons/camera-x.js')).toBe('https://h/assets/cours/');
    expect(() => siteRoot('https://h/src/kit/offline.ts')).toThrow(/not in the build's assets/);
  });

  /** A registration as the browser's, with a worker that can be made to install. */
  function fakeRegistration(start: { waiting?: boolean; installing?: boolean } = {}) {
    const worker = () => Object.assign(new EventTarget(), { state: 'installing' });
    const r = Object.assign(new EventTarget(), { waiting: start.waiting ? {} : null, installing: start.installing ? worker() : null }) as Registration & { waiting: object | null; installing: ReturnType<typeof worker> | null };
    return {
      registration: r as Registration,
      /** A new worker is found, then installed (it waits, or activates when it is the first). */
      install(w = worker()) {
        r.installing = w;
        r.dispatchEvent(new Event('updatefound'));
        this.installed(w);
      },
      installed(w = r.installing!) {
        w.state = 'installed';
        r.installing = null;
        r.waiting = w;
        w.dispatchEvent(new Event('statechange'));
      },
    };
  }

  it('offers an update that was waiting already, or that installs later, or was installing when the page registered', () => {
    const offers: string[] = [];
    const waiting = fakeRegistration({ waiting: true });
    watchForUpdate(waiting.registration, () => true, () => offers.push('waiting'));
    expect(offers).toEqual(['waiting']);
    const later = fakeRegistration();
    watchForUpdate(later.registration, () => true, () => offers.push('later'));
    expect(offers).toEqual(['waiting']);
    later.install();
    expect(offers).toEqual(['waiting', 'later']);
    const installing = fakeRegistration({ installing: true });
    watchForUpdate(installing.registration, () => true, () => offers.push('installing'));
    installing.installed();
    expect(offers).toEqual(['waiting', 'later', 'installing']);
  });

  it('offers nothing on the first install, when no worker controls the page', () => {
    const offers: string[] = [];
    const first = fakeRegistration({ waiting: true });
    watchForUpdate(first.registration, () => false, () => offers.push('first'));
    first.install();
    expect(offers).toEqual([]);
  });
});

describe('the update notice’s words', () => {
  it('are the same keys in both languages, none empty, the French as printed', () => {
    expect(Object.keys(offlineWords.en).sort()).toEqual(Object.keys(offlineWords.fr).sort());
    for (const lang of ['fr', 'en'] as const) for (const [k, v] of Object.entries(offlineWords[lang])) expect(v.trim(), `${lang}.${k}`).not.toBe('');
    for (const v of Object.values(offlineWords.fr)) expect(frenchTypographyFaults(v), v).toEqual([]);
    expect(offlineWords.fr.updateReady).toContain('\u202F:');
  });
});

describe('registering the service worker', () => {
  afterEach(() => {
    vi.unstubAllEnvs();
    vi.unstubAllGlobals();
  });

  async function scheduled(prod: boolean, packaged = false): Promise<number> {
    vi.resetModules();
    vi.stubEnv('PROD', prod);
    const idle = vi.fn();
    vi.stubGlobal('navigator', { serviceWorker: {} });
    vi.stubGlobal('document', { readyState: 'complete', documentElement: { dataset: packaged ? { package: 'scorm' } : {} } });
    vi.stubGlobal('requestIdleCallback', idle);
    const { offlineWhenIdle } = await import('../../../src/kit/offline-later');
    offlineWhenIdle();
    return idle.mock.calls.length;
  }

  it('is scheduled for when the page is idle in a build, never in dev', async () => {
    expect(await scheduled(false)).toBe(0);
    expect(await scheduled(true)).toBe(1);
  });

  it('is not, in a page of a SCORM package (data-package="scorm": the site’s service worker is not in the package)', async () => {
    expect(await scheduled(true, true)).toBe(0);
  });
});
