/**
 * Vite plugin: every built page carries a Content-Security-Policy `<meta>`, first in its head.
 * The policy allows what the site needs and nothing else; each source, with its reason:
 * - `default-src 'self'`: whatever is not named below comes from the site itself;
 * - `script-src 'self'` plus the hash of the page's one inline script (the language boot,
 *   `langBootScript` in ../i18n.ts, which must run before the first paint): no other inline
 *   script, no eval, no script from elsewhere;
 * - `worker-src 'self'`: the 3D view's module worker (src/runtime/worker.ts) and the service worker
 *   that keeps the site offline (`sw.js`, registered by src/kit/offline.ts) are files of the site;
 * - `manifest-src 'self'`: the web manifest that makes the site installable (`manifest.webmanifest`,
 *   src/kit/build/offline.ts) is a file of the site (written out, though `default-src` gives the same);
 * - `style-src 'self'` and `style-src-attr 'unsafe-inline'`: stylesheets are the site's files, but
 *   KaTeX's typeset formulas position their parts with `style="…"` attributes (inline `<style>`
 *   elements stay refused);
 * - `font-src 'self'`: KaTeX's fonts are files of the build; `connect-src 'self'`: the lesson's
 *   text is a JSON file fetched from the site;
 * - `img-src 'self' data: blob:`: the pages' icon is a small SVG written in the page as a `data:`
 *   address (src/kit/build/lesson-pages.ts), which costs no request; a printed lesson shows a still
 *   of its 3D view, a PNG the page holds as a `blob:` address (src/kit/page/view-image.ts: the
 *   canvas prints blank, and a worker's canvas cannot be read by the page);
 * - `object-src 'none'`, `base-uri 'none'`, `form-action 'none'`: no plugin, no `<base>` that
 *   would redirect the relative addresses, no form sending anything anywhere.
 * (`frame-ancestors` cannot be given in a `<meta>`: a host that must forbid framing sets it as a
 * header.) The dev server's pages get none: Vite's client injects its own inline code there.
 */
import { createHash } from 'node:crypto';
import { readFileSync, writeFileSync } from 'node:fs';
import { resolve } from 'node:path';
import type { Plugin } from 'vite';

/** The inline scripts of a page (a `<script>` with no `src`), as the browser hashes them. */
export function inlineScripts(html: string): string[] {
  return [...html.matchAll(/<script(?![^>]*\bsrc=)[^>]*>([\s\S]*?)<\/script>/gi)].map((m) => m[1] ?? '');
}

/** A CSP source for one inline script: `'sha256-…'` of its exact text. */
export function scriptHash(code: string): string {
  return `'sha256-${createHash('sha256').update(code, 'utf8').digest('base64')}'`;
}

/**
 * The page's policy.
 * @param html the page
 * @returns the policy's text, its inline scripts allowed by hash
 */
export function pagePolicy(html: string): string {
  const hashes = inlineScripts(html).map(scriptHash);
  return [
    "default-src 'self'",
    `script-src 'self'${hashes.map((h) => ` ${h}`).join('')}`,
    "worker-src 'self'",
    "manifest-src 'self'",
    "style-src 'self'",
    "style-src-attr 'unsafe-inline'",
    "font-src 'self'",
    "img-src 'self' data: blob:",
    "connect-src 'self'",
    "object-src 'none'",
    "base-uri 'none'",
    "form-action 'none'",
  ].join('; ');
}

/**
 * The page with its policy's `<meta>` first in its head (a policy applies to what follows it).
 * @throws when the page has no `<head>` or has a policy already
 */
export function withPolicy(html: string, page = 'page'): string {
  if (/http-equiv=["']?Content-Security-Policy/i.test(html)) throw new Error(`${page}: it has a Content-Security-Policy already`);
  const head = /<head[^>]*>/i.exec(html);
  if (!head) throw new Error(`${page}: no <head> to put the Content-Security-Policy in`);
  const meta = `<meta http-equiv="Content-Security-Policy" content="${pagePolicy(html)}">`;
  const at = head.index + head[0].length;
  return html.slice(0, at) + meta + html.slice(at);
}

/** The plugin: once the pages are written, each gets its policy. */
export function contentSecurityPolicy(): Plugin {
  return {
    name: 'content-security-policy',
    apply: 'build',
    enforce: 'post',
    writeBundle(options, bundle) {
      for (const name of Object.keys(bundle).filter((f) => f.endsWith('.html'))) {
        const file = resolve(options.dir ?? 'dist', name);
        writeFileSync(file, withPolicy(readFileSync(file, 'utf8'), name));
      }
    },
  };
}
