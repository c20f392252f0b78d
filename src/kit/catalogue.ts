/**
 * The lessons in the order of the slides (DESIGN.md, "Lessons"), made of the lesson folders
 * found: each `lessons/<slug>/entry.ts` writes its lesson's part, order, title, summary and
 * slides (its slug is the folder's name), and the parts of the lecture, in their order, are
 * written once, here. The home and course pages list the catalogue, each lesson's page (its
 * generated HTML head, its heading) reads its own entry by slug. Read at build time and by the
 * tests, in Node (build/lesson-entries.ts); the pages' scripts never load it.
 */
import type { Lang } from './i18n';
import { frenchTypography } from './typography.ts';
import { readLessonEntries, type FoundEntry } from './build/lesson-entries.ts';

/** The lecture's parts, in the slides' order, with the heading the home page shows above their lessons. */
export const parts = [
  { id: 'coordinates', heading: { fr: 'Systèmes de coordonnées', en: 'Coordinate systems' } },
  { id: 'matrices', heading: { fr: 'Matrices homogènes et repères', en: 'Homogeneous matrices and frames' } },
  { id: 'camera', heading: { fr: 'Repères de caméra', en: 'Camera frames' } },
  { id: 'projection', heading: { fr: 'Projections', en: 'Projections' } },
  { id: 'quaternions', heading: { fr: 'Quaternions', en: 'Quaternions' } },
  { id: 'deformations', heading: { fr: 'Déformations', en: 'Deformations' } },
  { id: 'synthesis', heading: { fr: 'Synthèse', en: 'Synthesis' } },
] as const satisfies readonly { id: string; heading: Record<Lang, string> }[];

export type Part = (typeof parts)[number]['id'];

/** What a lesson's `entry.ts` exports by default (`export default { … } satisfies LessonEntry`). */
export interface LessonEntry {
  /** The lecture's part: the lesson is listed under its heading. */
  part: Part;
  /** Where the lesson comes among its part's lessons, smaller first (any number: 2.5 goes between 2 and 3; a tie goes by slug). */
  order: number;
  /** The lesson's heading, and its page's <title> before the site's name. French typography is added by the build. */
  title: Record<Lang, string>;
  /** One sentence: the home page's card and the page's <meta name="description">. May hold <sub>. */
  summary: Record<Lang, string>;
  /** The slide titles the lesson covers, as the lecture writes them (in French). */
  slides: readonly string[];
}

export interface CatalogueEntry {
  /** The lesson's folder under lessons/. */
  slug: string;
  /** The slide titles the lesson covers, as the lecture writes them (in French). */
  slides: readonly string[];
  /** The lesson's heading, and its page's <title> before the site's name. */
  title: Record<Lang, string>;
  /** One sentence: the home page's card and the page's <meta name="description">. */
  summary: Record<Lang, string>;
  /** The lecture's part: shown as a small heading above its lessons on the home page. */
  part: Part;
}

const isText = (v: unknown): v is Record<Lang, string> =>
  typeof v === 'object' && v !== null && typeof (v as Record<string, unknown>).fr === 'string' && typeof (v as Record<string, unknown>).en === 'string';

/**
 * An entry.ts's export checked field by field (the type checker checks it too, with
 * `satisfies LessonEntry`; this is for the build's message).
 * @throws Error naming the file and every field that is wrong
 */
export function checkEntry(found: FoundEntry): LessonEntry {
  const e = (typeof found.data === 'object' && found.data !== null ? found.data : {}) as Record<string, unknown>;
  const wrong: string[] = [];
  if (!parts.some((p) => p.id === e.part)) wrong.push(`part must be one of ${parts.map((p) => `'${p.id}'`).join(', ')}`);
  if (typeof e.order !== 'number' || !Number.isFinite(e.order)) wrong.push('order must be a number');
  if (!isText(e.title) || !e.title.fr.trim() || !e.title.en.trim()) wrong.push('title needs fr and en');
  if (!isText(e.summary) || !e.summary.fr.trim() || !e.summary.en.trim()) wrong.push('summary needs fr and en');
  if (!Array.isArray(e.slides) || e.slides.length === 0 || !e.slides.every((s) => typeof s === 'string' && s.trim())) wrong.push('slides must list the slide titles it covers');
  if (wrong.length) throw new Error(`${found.file}: ${wrong.join('; ')}`);
  return e as unknown as LessonEntry;
}

/** A French string as printed (typography.ts); the <sub> marks of summaries hold none of ; : ! ? ' « ». */
const printed = (fr: string) => frenchTypography(fr);

/**
 * The catalogue of these entries: checked, sorted by part (in the order of `parts`), then by
 * order, then by slug, and their French printed.
 * @param found the entries found in the lesson folders
 */
export function catalogueOf(found: readonly FoundEntry[]): CatalogueEntry[] {
  const partIndex = (p: Part) => parts.findIndex((q) => q.id === p);
  return found
    .map((f) => ({ slug: f.slug, entry: checkEntry(f) }))
    .sort((a, b) => partIndex(a.entry.part) - partIndex(b.entry.part) || a.entry.order - b.entry.order || (a.slug < b.slug ? -1 : a.slug > b.slug ? 1 : 0))
    .map(({ slug, entry: e }) => ({
      slug,
      part: e.part,
      slides: e.slides.map(printed),
      title: { ...e.title, fr: printed(e.title.fr) },
      summary: { ...e.summary, fr: printed(e.summary.fr) },
    }));
}

/** The lessons found in lessons/, as pages print them, in the slides' order. */
export const catalogue: readonly CatalogueEntry[] = catalogueOf(readLessonEntries());

/** A part's heading as printed. */
export function partHeading(part: Part, lang: Lang): string {
  const heading = parts.find((p) => p.id === part)!.heading[lang];
  return lang === 'fr' ? printed(heading) : heading;
}

/**
 * The catalogue's entry of a lesson.
 * @param slug the lesson's folder name under lessons/
 * @returns its entry
 * @throws Error when the lesson's folder has no entry.ts
 */
export function catalogueEntry(slug: string): CatalogueEntry {
  const entry = catalogue.find((e) => e.slug === slug);
  if (!entry) throw new Error(`lessons/${slug}/entry.ts: missing. A lesson's folder holds its catalogue entry (export default { part, order, title, summary, slides } satisfies LessonEntry; lessons/README.md)`);
  return entry;
}
