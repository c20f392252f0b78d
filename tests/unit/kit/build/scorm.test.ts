// The SCORM packages' build side (src/kit/build/scorm.ts) on a bundle made here, shaped as Rolldown's
// (two lessons, a scene worker that imports both lessons' scenes, a placeholder name, a stylesheet
// naming fonts, texts named in code): a lesson's files, its page as packaged, and the course's
// manifest read back as XML (its structure, identifiers unique, every file listed in the zip and
// every file of the zip listed, each lesson's launch page). The real build's packages are read the
// same way, with the browser's XML parser, in tests/e2e/scorm.test.ts.
import { describe, expect, it } from 'vitest';
import { strFromU8, unzipSync } from 'fflate';
import { lessonFiles, manifestXml, packageZip, packagedPage, LAUNCH_PARAMETERS, type Bundle, type BundleFile } from '../../../../src/kit/build/scorm';

const page = (slug: string) =>
  `<!doctype html>\n<html lang="fr">\n<head><link rel="icon" href="data:image/svg+xml,x"><link rel="manifest" href="../../manifest.webmanifest"><link rel="stylesheet" crossorigin href="../../assets/main.css"><link rel="modulepreload" crossorigin href="../../assets/shared.js"></head>\n<body><script type="module" crossorigin src="../../assets/${slug}-page.js"></script></body></html>\n`;
const chunk = (fileName: string, moduleIds: string[], imports: string[], dynamicImports: string[], code = ''): BundleFile => ({ type: 'chunk', fileName, moduleIds, imports, dynamicImports, code: code || `import "./x.js";` });
const asset = (fileName: string, source: string): BundleFile => ({ type: 'asset', fileName, source });

const bundle: Bundle = Object.fromEntries(
  [
    asset('lessons/a/index.html', page('a')),
    asset('lessons/b/index.html', page('b')),
    asset('manifest.webmanifest', '{}'),
    // the page names its text and the worker by address; the worker's import comes as a placeholder
    chunk('assets/a-page.js', ['/r/lessons/a/index.html', '/r/lessons/a/main.ts'], ['assets/shared.js', 'assets/scene-worker-!~{00f}~.js'], ['assets/a-scene.js', 'assets/ui-en.js'], 'fetch(new URL("a-text.fr-1.json", import.meta.url)); new URL("scene-worker-W1.js", import.meta.url)'),
    chunk('assets/b-page.js', ['/r/lessons/b/index.html', '/r/lessons/b/main.ts'], ['assets/shared.js'], ['assets/b-scene.js'], 'fetch(new URL("b-text.fr-2.json", import.meta.url))'),
    chunk('assets/scene-worker-W1.js', ['/r/src/runtime/worker.ts'], ['assets/shared.js'], ['assets/a-scene.js', 'assets/b-scene.js'], 'import("./a-scene.js"); import("./b-scene.js")'),
    chunk('assets/a-scene.js', ['/r/lessons/a/scene.ts', '/r/lessons/a/model.ts'], ['assets/shared.js'], []),
    chunk('assets/b-scene.js', ['/r/lessons/b/scene.ts'], ['assets/shared.js'], []),
    chunk('assets/shared.js', ['/r/src/kit/mount.ts'], [], []),
    chunk('assets/ui-en.js', ['/r/src/kit/ui-en.ts'], [], []),
    asset('assets/main.css', '@font-face{src:url(./F-1.woff2) format("woff2"),url("F-1.woff") format("woff")}.x{background:url(data:image/png;base64,AA)}'),
    asset('assets/F-1.woff2', 'w2'),
    asset('assets/F-1.woff', 'w1'),
    asset('assets/a-text.fr-1.json', '{}'),
    asset('assets/b-text.fr-2.json', '{}'),
    asset('assets/unused.png', 'png'),
  ].map((f) => [f.fileName, f]),
);

/** An XML element as read by `parseXml`. */
interface El {
  name: string;
  attrs: Record<string, string>;
  children: El[];
  text: string;
}
/** A strict reader of the XML a manifest is written in (elements, attributes in double quotes, text, the declaration): throws on anything else or on unbalanced tags. */
function parseXml(xml: string): El {
  const body = xml.replace(/^<\?xml version="1\.0" encoding="UTF-8"\?>\n/, '');
  if (body === xml) throw new Error('no XML declaration');
  const doc: El = { name: '#document', attrs: {}, children: [], text: '' };
  const stack = [doc];
  const token = /<(\/?)([A-Za-z_][\w:.-]*)((?:\s+[\w:.-]+="[^"<]*")*)\s*(\/?)>|([^<]+)/y;
  const unescape = (s: string) => {
    if (/&(?!amp;|lt;|gt;|quot;)/.test(s)) throw new Error(`a bare & in ${s}`);
    return s.replace(/&lt;/g, '<').replace(/&gt;/g, '>').replace(/&quot;/g, '"').replace(/&amp;/g, '&');
  };
  while (token.lastIndex < body.length) {
    const at = token.lastIndex;
    const m = token.exec(body);
    if (!m) throw new Error(`not XML at ${at}: ${body.slice(at, at + 40)}`);
    const top = stack[stack.length - 1]!;
    if (m[5] !== undefined) top.text += unescape(m[5]);
    else if (m[1]) {
      if (top.name !== m[2]) throw new Error(`</${m[2]}> closes <${top.name}>`);
      stack.pop();
    } else {
      const attrs: Record<string, string> = {};
      for (const [, k, v] of m[3]!.matchAll(/([\w:.-]+)="([^"]*)"/g)) {
        if (k! in attrs) throw new Error(`attribute ${k} twice`);
        attrs[k!] = unescape(v!);
      }
      const el: El = { name: m[2]!, attrs, children: [], text: '' };
      top.children.push(el);
      if (!m[4]) stack.push(el);
    }
  }
  if (stack.length !== 1 || doc.children.length !== 1) throw new Error('not one root element, or an element left open');
  return doc.children[0]!;
}
const kids = (el: El, name: string) => el.children.filter((c) => c.name === name);
const one = (el: El, name: string) => {
  const found = kids(el, name);
  if (found.length !== 1) throw new Error(`${found.length} <${name}> in <${el.name}>`);
  return found[0]!;
};
const all = (el: El): El[] => [el, ...el.children.flatMap(all)];

describe('a lesson’s files', () => {
  it('are its page, what the page references, the chunks they import and the files their code and CSS name, not another lesson’s', () => {
    expect(lessonFiles(bundle, 'a', '/r/lessons/')).toEqual([
      'lessons/a/index.html',
      'assets/F-1.woff', 'assets/F-1.woff2', 'assets/a-page.js', 'assets/a-scene.js', 'assets/a-text.fr-1.json', 'assets/main.css', 'assets/scene-worker-W1.js', 'assets/shared.js', 'assets/ui-en.js',
    ]);
    const b = lessonFiles(bundle, 'b', '/r/lessons/');
    expect(b).toContain('assets/b-scene.js');
    expect(b.filter((f) => /\/a-|scene-worker|ui-en|unused|manifest/.test(f))).toEqual([]);
  });
  it('a reference to a file the bundle lacks, or a page it lacks, stops the build', () => {
    const broken = { ...bundle, 'assets/shared.js': chunk('assets/shared.js', ['/r/src/kit/mount.ts'], ['assets/gone.js'], []) };
    expect(() => lessonFiles(broken, 'a', '/r/lessons/')).toThrow(/assets\/shared\.js references assets\/gone\.js/);
    expect(() => lessonFiles(bundle, 'c', '/r/lessons/')).toThrow(/no page lessons\/c\/index\.html/);
  });
  it('a packaged page is marked data-package="scorm" and links no web manifest, the rest as it was', () => {
    const p = packagedPage(page('a'));
    expect(p).toMatch(/^<!doctype html>\n<html data-package="scorm" lang="fr">/);
    expect(p).not.toContain('manifest');
    expect(p.replace(' data-package="scorm"', '')).toBe(page('a').replace(/<link rel="manifest"[^>]*>/, ''));
  });
});

describe('a package’s manifest (SCORM 2004 4th edition)', () => {
  const lessons = ['a', 'b'].map((slug) => ({ slug, title: `Leçon ${slug} & co`, files: lessonFiles(bundle, slug, '/r/lessons/') }));
  const zip = unzipSync(packageZip(manifestXml('course-id', 'Le cours', lessons), lessons, (f) => {
    const file = bundle[f]!;
    return new TextEncoder().encode(file.type === 'asset' ? String(file.source) : file.code);
  }));
  const manifest = parseXml(strFromU8(zip['imsmanifest.xml']!));

  it('has the namespaces and schema locations of SCORM 2004 4th edition and its metadata', () => {
    expect(manifest.name).toBe('manifest');
    expect(manifest.attrs).toMatchObject({
      identifier: 'course-id',
      xmlns: 'http://www.imsglobal.org/xsd/imscp_v1p1',
      'xmlns:adlcp': 'http://www.adlnet.org/xsd/adlcp_v1p3',
      'xmlns:adlseq': 'http://www.adlnet.org/xsd/adlseq_v1p3',
      'xmlns:adlnav': 'http://www.adlnet.org/xsd/adlnav_v1p3',
      'xmlns:imsss': 'http://www.imsglobal.org/xsd/imsss',
    });
    const locations = manifest.attrs['xsi:schemaLocation']!.split(/\s+/);
    expect(Object.fromEntries(Array.from({ length: locations.length / 2 }, (_, k) => [locations[2 * k], locations[2 * k + 1]]))).toEqual({
      'http://www.imsglobal.org/xsd/imscp_v1p1': 'imscp_v1p1.xsd',
      'http://www.adlnet.org/xsd/adlcp_v1p3': 'adlcp_v1p3.xsd',
      'http://www.adlnet.org/xsd/adlseq_v1p3': 'adlseq_v1p3.xsd',
      'http://www.adlnet.org/xsd/adlnav_v1p3': 'adlnav_v1p3.xsd',
      'http://www.imsglobal.org/xsd/imsss': 'imsss_v1p0.xsd',
    });
    const metadata = one(manifest, 'metadata');
    expect([one(metadata, 'schema').text, one(metadata, 'schemaversion').text]).toEqual(['ADL SCORM', '2004 4th Edition']);
  });

  it('has one organization, the default, an item a lesson pointing at its SCO, launched alone (embed=1), identifiers unique', () => {
    const organizations = one(manifest, 'organizations');
    const organization = one(organizations, 'organization');
    expect(organizations.attrs.default).toBe(organization.attrs.identifier);
    expect(one(organization, 'title').text).toBe('Le cours');
    const items = kids(organization, 'item');
    expect(items.map((i) => one(i, 'title').text)).toEqual(['Leçon a & co', 'Leçon b & co']);
    const resources = kids(one(manifest, 'resources'), 'resource');
    const byId = new Map(resources.map((r) => [r.attrs.identifier, r]));
    for (const [k, item] of items.entries()) {
      expect(item.attrs.parameters).toBe(LAUNCH_PARAMETERS);
      const r = byId.get(item.attrs.identifierref)!;
      expect(r.attrs).toMatchObject({ type: 'webcontent', 'adlcp:scormType': 'sco', href: `lessons/${lessons[k]!.slug}/index.html` });
      expect(kids(r, 'file')[0]!.attrs.href).toBe(r.attrs.href);
    }
    const ids = all(manifest).flatMap((e) => (e.attrs.identifier ? [e.attrs.identifier] : []));
    expect(ids).toHaveLength(1 + 1 + 2 + 2);
    expect(new Set(ids).size).toBe(ids.length);
  });

  it('lists every file of the zip and only those; each lesson its own', () => {
    const resources = kids(one(manifest, 'resources'), 'resource');
    const listed = new Set(resources.flatMap((r) => kids(r, 'file').map((f) => f.attrs.href!)));
    expect([...listed].sort()).toEqual(Object.keys(zip).filter((f) => f !== 'imsmanifest.xml').sort());
    expect(kids(resources[0]!, 'file').map((f) => f.attrs.href)).toEqual(lessons[0]!.files);
    expect(strFromU8(zip['lessons/a/index.html']!)).toContain('<html data-package="scorm"');
    expect(strFromU8(zip['assets/main.css']!)).toBe(String((bundle['assets/main.css'] as { source: string }).source));
  });
});
