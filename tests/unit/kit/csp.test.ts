// The pages' Content-Security-Policy (src/kit/build/csp.ts): the browser test checks that no page
// trips it; here, that the policy is the one written down and the inline script's hash is exact.
import { createHash } from 'node:crypto';
import { describe, expect, it } from 'vitest';
import { inlineScripts, pagePolicy, scriptHash, withPolicy } from '../../../src/kit/build/csp';
import { langBootScript } from '../../../src/kit/i18n';

const page = (boot: string) => `<!doctype html><html><head><meta charset="utf-8"><script>${boot}</script><script type="module" crossorigin src="./a.js"></script></head><body></body></html>`;

describe('every page carries a Content-Security-Policy', () => {
  it('allows the inline script by the SHA-256 of its exact text, and no other inline script', () => {
    const boot = langBootScript();
    expect(inlineScripts(page(boot))).toEqual([boot]);
    const expected = `'sha256-${createHash('sha256').update(boot).digest('base64')}'`;
    expect(scriptHash(boot)).toBe(expected);
    expect(pagePolicy(page(boot))).toContain(`script-src 'self' ${expected};`);
    expect(pagePolicy(page(`${boot} `))).not.toContain(expected);
    expect(pagePolicy('<head></head>')).toContain("script-src 'self';");
  });

  it('names the sources the issue asks for and nothing loose', () => {
    const policy = pagePolicy(page(langBootScript()));
    for (const d of ["default-src 'self'", "worker-src 'self'", "object-src 'none'", "base-uri 'none'", "style-src 'self'", "font-src 'self'", "connect-src 'self'", "manifest-src 'self'"]) expect(policy).toContain(d);
    expect(policy).not.toMatch(/unsafe-eval|script-src[^;]*unsafe-inline|\*/);
    // a <meta> cannot carry frame-ancestors (the browser would warn)
    expect(policy).not.toContain('frame-ancestors');
  });

  it('lets images, and only images, come from blob: addresses (the printed still of the 3D view)', () => {
    const policy = pagePolicy(page(langBootScript()));
    const directives = new Map(policy.split('; ').map((d) => [d.split(' ')[0], d.split(' ').slice(1)] as const));
    expect(directives.get('img-src')).toEqual(["'self'", 'data:', 'blob:']);
    for (const [name, sources] of directives) if (name !== 'img-src') expect(sources, name).not.toContain('blob:');
  });

  it('puts the policy first in the head, once', () => {
    const html = withPolicy(page('x()'), 'p.html');
    expect(html).toMatch(/^<!doctype html><html><head><meta http-equiv="Content-Security-Policy" content="default-src 'self'; script-src 'self' 'sha256-[^']+'; /);
    expect(() => withPolicy(html, 'p.html')).toThrow(/p\.html: it has a Content-Security-Policy already/);
    expect(() => withPolicy('<html></html>', 'q.html')).toThrow(/q\.html: no <head>/);
  });
});
