/**
 * The answer key of a seed, for instructors (the guide's "seeds" section): for every lesson the
 * site has, every entry exercise of its entries module (lessons/<slug>/entries.ts, found by the
 * glob: a new one is listed with no edit here), its short name, its givens and its right answer,
 * written as the lesson page writes them (the givens' line of dom/entry-exercise.ts, numbers with
 * a decimal comma in French, a matrix row by row), and a link to the lesson with `?seed=` for the
 * class. The givens are drawn as the page draws them (answers/seed.ts seededGivens, the seed and
 * the exercise's id). Loaded by the guide's script only when the tool is used; the entries modules
 * then, each lazily.
 */
import type { EntryExerciseSpec, LessonEntries } from '../kit/exercises';
import type { Lang } from '../kit/i18n';
import { fill } from '../kit/i18n';
import { seededGivens } from '../kit/answers/seed';
import { isSeed } from '../kit/seed-rule';
import { givensText } from '../kit/answers/givens-text';
import { matrixSide } from '../kit/answers/check';
import { formWords } from '../kit/answers/form-words';
import { formatEntries } from '../kit/format';
import { h } from '../kit/dom/html';

/** What the guide's page gives its tool (render.ts writes it as the form's data-key, JSON). */
export interface KeyData {
  readonly lang: Lang;
  /** The lessons the site has, in the catalogue's order: slug, title, each exercise's short name by id. */
  readonly lessons: readonly { readonly slug: string; readonly title: string; readonly names: Readonly<Record<string, string>> }[];
  readonly words: { readonly invalid: string; readonly loading: string; readonly done: string; readonly answer: string; readonly link: string };
}

/** One exercise of the key. */
export interface KeyExercise {
  readonly id: string;
  readonly name: string;
  readonly quantity: string;
  readonly given: Readonly<Record<string, number>>;
  /** The givens' line, as the page writes it under the question. */
  readonly givens: string;
  /** The right answer's texts, row by row (a matrix: n rows of n; a vector or quaternion: one row; a number: one). */
  readonly rows: readonly (readonly string[])[];
  readonly kind: EntryExerciseSpec['answer']['kind'];
}

export interface KeyLesson {
  readonly slug: string;
  readonly title: string;
  /** The lesson's address from the guide, with the class's seed. */
  readonly href: string;
  readonly exercises: readonly KeyExercise[];
}

/** Every lesson's entries module, loaded only when asked for. */
const entryModules = import.meta.glob<LessonEntries>('../../lessons/*/entries.ts');

/** The slug of a lessons/<slug>/entries.ts path. */
const slugOf = (path: string) => /lessons\/([^/]+)\/entries\.ts$/.exec(path)?.[1] ?? '';

/** A right answer's texts, row by row, in the page's format (one format for the whole value, as the panels do). */
export function answerRows(ex: EntryExerciseSpec, right: readonly number[], lang: Lang): string[][] {
  const texts = formatEntries(right, 4, lang);
  const n = matrixSide(ex.answer);
  // src/math's order is column-major: row r, column c is right[c·n + r]
  if (n) return Array.from({ length: n }, (_, r) => Array.from({ length: n }, (_, c) => texts[c * n + r]!));
  return [texts];
}

/** One exercise's key for a seed. */
export function keyExercise(ex: EntryExerciseSpec, seed: string, lang: Lang, names: Readonly<Record<string, string>>): KeyExercise {
  const given = seededGivens(seed, ex.id, ex.given);
  return {
    id: ex.id, name: names[ex.id] ?? ex.quantity, quantity: ex.quantity, given, kind: ex.answer.kind,
    givens: fill(formWords[lang].given, { givens: givensText(ex, given, lang) }),
    rows: answerRows(ex, ex.right(given), lang),
  };
}

/**
 * The key of a seed: the lessons of `data` that have an entries module, in their order.
 * @param modules the entries modules by path (default: every lessons/*\/entries.ts, lazily)
 */
export async function answerKey(seed: string, data: Pick<KeyData, 'lang' | 'lessons'>, modules: Record<string, () => Promise<LessonEntries>> = entryModules): Promise<KeyLesson[]> {
  if (!isSeed(seed)) throw new Error(`not a seed: "${seed}"`);
  const bySlug = new Map(Object.entries(modules).map(([path, load]) => [slugOf(path), load]));
  const lessons = data.lessons.filter((l) => bySlug.has(l.slug));
  const loaded = await Promise.all(lessons.map((l) => bySlug.get(l.slug)!()));
  return lessons
    .map((l, k) => ({
      slug: l.slug, title: l.title,
      href: `../lessons/${l.slug}/?lang=${data.lang}&seed=${encodeURIComponent(seed)}`,
      exercises: loaded[k]!.entries.map((ex) => keyExercise(ex, seed, data.lang, l.names)),
    }))
    .filter((l) => l.exercises.length);
}

/** The key drawn: a section per lesson (its title, linked with the seed), an item per exercise. */
function drawKey(key: readonly KeyLesson[], data: KeyData): HTMLElement[] {
  return key.map((l) =>
    h('section', { class: 'key-lesson', 'data-key-lesson': l.slug },
      h('h4', { class: 'key-lesson__title' }, h('a', { href: l.href }, l.title)),
      ...l.exercises.map((e) => {
        const answer = e.kind === 'matrix'
          ? h('table', { class: 'key-matrix', 'aria-label': `${data.words.answer} ${e.quantity}` }, h('tbody', {}, ...e.rows.map((row) => h('tr', {}, ...row.map((x) => h('td', {}, x))))))
          : h('p', { class: 'key-value' }, `${data.words.answer} ${e.quantity} = ${e.rows[0]!.length > 1 ? `(${e.rows[0]!.join(data.lang === 'fr' ? '\u202f; ' : ', ')})` : e.rows[0]![0]}`);
        return h('div', { class: 'key-exercise', 'data-key-exercise': e.id, 'data-given': JSON.stringify(e.given) },
          h('p', { class: 'key-exercise__name' }, h('strong', {}, e.name), ` — ${e.quantity}`),
          h('p', { class: 'key-exercise__given' }, e.givens),
          e.kind === 'matrix' ? h('p', { class: 'key-exercise__answer' }, `${data.words.answer} ${e.quantity} =`) : null,
          answer);
      })));
}

/** The tool's submit: check the seed, then write its key (or say what is wrong with it). */
export async function showKey(form: HTMLFormElement): Promise<void> {
  const data = JSON.parse(form.dataset.key!) as KeyData;
  const input = form.querySelector<HTMLInputElement>('input[name="seed"]')!;
  const status = form.querySelector<HTMLElement>('[data-key-status]')!;
  const results = form.querySelector<HTMLElement>('[data-key-results]')!;
  const seed = input.value.trim();
  if (!isSeed(seed)) {
    input.setAttribute('aria-invalid', 'true');
    status.textContent = data.words.invalid;
    results.replaceChildren();
    delete form.dataset.seed;
    return;
  }
  input.removeAttribute('aria-invalid');
  status.textContent = data.words.loading;
  const key = await answerKey(seed, data);
  results.replaceChildren(...drawKey(key, data));
  form.dataset.seed = seed;
  status.textContent = fill(data.words.done, { seed, count: key.reduce((n, l) => n + l.exercises.length, 0) });
}
