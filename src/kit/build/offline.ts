/**
 * The site offline and installable, the build's side (the page's is ../offline.ts):
 * - what the service worker precaches (`precache`, handed to vite-plugin-pwa in vite.config.ts):
 *   the whole build, every page, script, stylesheet, lesson text and the KaTeX fonts as WOFF2;
 * - the web manifest (`webManifest`), in French as the site opens, its addresses relative so the
 *   site installs from any sub-folder;
 * - its icons, drawn here from one geometry (`ICON`) as SVG and as PNG (`iconSvg`, `iconPng`): the
 *   PNGs are made at build time, no image file is committed;
 * - the Vite plugin (`webApp`) that emits the manifest and the icons and links the manifest from
 *   every page, with the page's own way up to the site's root.
 * Runs in Node.
 */
import { crc32, deflateSync } from 'node:zlib';
import type { Plugin } from 'vite';
import { ui } from '../ui.ts';

/**
 * What the service worker precaches, as workbox-build's generateSW options (vite-plugin-pwa adds
 * its own: the output folder, `dontCacheBustURLsMatching` for the hashed files of assets/).
 * - `globPatterns`: every page (home, course, each lesson, any other page of the build), the JS
 *   chunks (the scene worker's too), the CSS, the lessons' text (JSON), the manifest and its
 *   icons, and KaTeX's fonts as WOFF2 only. KaTeX's CSS lists each face as WOFF2, then WOFF, then
 *   TTF, and a browser fetches the first format it reads: every browser with service workers reads
 *   WOFF2 (Safari 11.1 on macOS 10.11 is the one exception, no longer updated since 2018), so the
 *   WOFF and TTF files stay in the build for the CSS's fallback online but are not downloaded to
 *   every visitor's cache (they would more than treble the fonts' share of the precache).
 * - `ignoreURLParametersMatching`: a lesson's address carries its state in the query
 *   (`?rho=6&theta=30&lang=en`): every parameter is ignored when matching a request to the
 *   precache, so any state of a lesson opens offline. (The precached files have no query of their own.)
 * - `navigateFallback: null`: the site is many pages, each precached at its own address
 *   (`lessons/camera/` is `lessons/camera/index.html`, workbox's `directoryIndex`); an address
 *   that is no page is not answered with the home page.
 * - `clientsClaim`: the first visit's page is controlled as soon as the precache is complete, so
 *   what it fetches next (the other language's text) is cached already. An update never takes
 *   over by itself (`skipWaiting: false`): the page offers a reload (../offline-notice.ts) and the
 *   new worker waits for it (the SKIP_WAITING message).
 * - `maximumFileSizeToCacheInBytes`: above the largest file (three.js's chunk, ~560 kB), so no
 *   file is left out silently; the precache test (tests/e2e/offline.test.ts) checks the list.
 */
export const precache = {
  globPatterns: ['**/*.{html,js,css,json,woff2,svg,png,webmanifest}'],
  ignoreURLParametersMatching: [/./],
  navigateFallback: null,
  clientsClaim: true,
  skipWaiting: false,
  cleanupOutdatedCaches: true,
  maximumFileSizeToCacheInBytes: 4 * 1024 * 1024,
};

/** The manifest's file name, at the site's root. */
export const MANIFEST_FILE = 'manifest.webmanifest';

/**
 * The icon: the three axes of a frame (x, y receding, z up, as on the slides: z-up) in the axis
 * colours of the pages, lightened for a dark ground that fills the square. Coordinates are
 * fractions of the side; the strokes stay inside the middle circle of radius 0.4 that a "maskable"
 * icon keeps whatever the platform's mask (checked in tests/unit/kit/build/offline.test.ts).
 */
export const ICON = {
  ground: '#14213d',
  width: 0.075,
  /** Drawn in this order, each over the ones before. */
  strokes: [
    { from: [0.33, 0.67], to: [0.62, 0.46], colour: '#7bd389' },
    { from: [0.33, 0.67], to: [0.77, 0.67], colour: '#ef6b73' },
    { from: [0.33, 0.67], to: [0.33, 0.25], colour: '#6ea8ff' },
  ],
} as const;

/** The icons the manifest lists, each a file of the build under icons/. */
export const ICONS = [
  { src: 'icons/icon.svg', sizes: 'any', type: 'image/svg+xml', purpose: 'any' },
  { src: 'icons/icon-192.png', sizes: '192x192', type: 'image/png', purpose: 'any' },
  { src: 'icons/icon-512.png', sizes: '512x512', type: 'image/png', purpose: 'any' },
  { src: 'icons/icon-512.png', sizes: '512x512', type: 'image/png', purpose: 'maskable' },
] as const;

/** The icon as an SVG document, `size` units a side (round caps, as the PNG's strokes). */
export function iconSvg(size = 512): string {
  const u = (v: number) => +(v * size).toFixed(2);
  const paths = ICON.strokes.map(({ from, to, colour }) => `<path d="M${u(from[0])} ${u(from[1])}L${u(to[0])} ${u(to[1])}" stroke="${colour}"/>`).join('');
  return `<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 ${size} ${size}"><rect width="${size}" height="${size}" fill="${ICON.ground}"/><g fill="none" stroke-width="${u(ICON.width)}" stroke-linecap="round">${paths}</g></svg>\n`;
}

const rgb = (hex: string): [number, number, number] => [1, 3, 5].map((i) => parseInt(hex.slice(i, i + 2), 16)) as [number, number, number];

/** Distance from (px, py) to the segment a–b. */
function toSegment(px: number, py: number, a: readonly number[], b: readonly number[]): number {
  const [ax, ay] = a as [number, number], [bx, by] = b as [number, number];
  const dx = bx - ax, dy = by - ay;
  const t = Math.max(0, Math.min(1, ((px - ax) * dx + (py - ay) * dy) / (dx * dx + dy * dy)));
  return Math.hypot(px - (ax + t * dx), py - (ay + t * dy));
}

/**
 * The icon's pixels, `size` a side, RGB rows top first: each pixel the mean of 4×4 samples, a
 * sample the colour of the last stroke it lies in (within half the width of its segment: a round
 * cap), else the ground.
 */
export function iconPixels(size: number): Uint8Array {
  const N = 4;
  const out = new Uint8Array(size * size * 3);
  const ground = rgb(ICON.ground);
  const strokes = ICON.strokes.map((s) => ({ ...s, rgb: rgb(s.colour) }));
  for (let y = 0; y < size; y++)
    for (let x = 0; x < size; x++) {
      const sum = [0, 0, 0];
      for (let sy = 0; sy < N; sy++)
        for (let sx = 0; sx < N; sx++) {
          const px = (x + (sx + 0.5) / N) / size, py = (y + (sy + 0.5) / N) / size;
          let c = ground;
          for (const s of strokes) if (toSegment(px, py, s.from, s.to) <= ICON.width / 2) c = s.rgb;
          for (let k = 0; k < 3; k++) sum[k]! += c[k]!;
        }
      for (let k = 0; k < 3; k++) out[(y * size + x) * 3 + k] = Math.round(sum[k]! / (N * N));
    }
  return out;
}

/** One PNG chunk: length, type, data, CRC of type and data. */
function chunk(type: string, data: Uint8Array): Buffer {
  const head = Buffer.alloc(8);
  head.writeUInt32BE(data.length, 0);
  head.write(type, 4, 'ascii');
  const crc = Buffer.alloc(4);
  crc.writeUInt32BE(crc32(Buffer.concat([head.subarray(4), data])) >>> 0, 0);
  return Buffer.concat([head, data, crc]);
}

/**
 * An RGB image as a PNG file (8 bits a channel, no filter, deflated).
 * @param pixels RGB rows, top first
 * @param size the side, in pixels
 */
export function encodePng(pixels: Uint8Array, size: number): Buffer {
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(size, 0);
  ihdr.writeUInt32BE(size, 4);
  ihdr.set([8, 2, 0, 0, 0], 8); // bit depth 8, colour type 2 (RGB), deflate, no filter method, no interlace
  const raw = Buffer.alloc(size * (size * 3 + 1));
  for (let y = 0; y < size; y++) raw.set(pixels.subarray(y * size * 3, (y + 1) * size * 3), y * (size * 3 + 1) + 1); // each row: filter 0, then its bytes
  const signature = Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]);
  return Buffer.concat([signature, chunk('IHDR', ihdr), chunk('IDAT', deflateSync(raw, { level: 9 })), chunk('IEND', new Uint8Array(0))]);
}

/** The icon as a PNG file, `size` pixels a side. */
export function iconPng(size: number): Buffer {
  return encodePng(iconPixels(size), size);
}

/**
 * The web manifest: in French, the language the site opens in; `start_url` and `scope` relative
 * to the manifest (at the site's root), so an install from `https://host/cours/3d/` opens there
 * and keeps its pages in that folder; the icons' addresses relative likewise.
 */
export function webManifest() {
  return {
    name: `${ui.fr.siteTitle} — un cours interactif`,
    short_name: 'Transfos 3D',
    description: ui.fr.siteSubtitle,
    lang: 'fr',
    dir: 'ltr',
    start_url: './',
    scope: './',
    display: 'standalone',
    background_color: '#fbfaf7',
    theme_color: ICON.ground,
    categories: ['education'],
    icons: ICONS.map((i) => ({ ...i })),
  };
}

/**
 * The way up from a page to the site's root: `''` for `/index.html`, `../../` for
 * `/lessons/camera/index.html`.
 * @param path the page's path in the build, from its root (`/course/index.html`)
 */
export function upToRoot(path: string): string {
  return '../'.repeat(Math.max(0, path.split('/').length - 2));
}

/**
 * Vite plugin (build only): emits the manifest and its icons, and links the manifest from every
 * page (`<link rel="manifest">`, relative to the page: the site has no absolute address).
 */
export function webApp(): Plugin {
  return {
    name: 'web-app',
    apply: 'build',
    generateBundle() {
      this.emitFile({ type: 'asset', fileName: MANIFEST_FILE, source: `${JSON.stringify(webManifest(), null, 2)}\n` });
      this.emitFile({ type: 'asset', fileName: 'icons/icon.svg', source: iconSvg() });
      for (const size of [192, 512]) this.emitFile({ type: 'asset', fileName: `icons/icon-${size}.png`, source: iconPng(size) });
    },
    transformIndexHtml: {
      order: 'post',
      handler: (_html, ctx) => [{ tag: 'link', attrs: { rel: 'manifest', href: `${upToRoot(ctx.path) || './'}${MANIFEST_FILE}` }, injectTo: 'head' as const }],
    },
  };
}
