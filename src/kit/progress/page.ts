/**
 * Progress on a lesson page, loaded by listen.ts: each outcome recorded in storage (storage.ts),
 * the exercises done before marked (a line of text in their box, not a colour alone), and a
 * notice above the exercises, once, when what is kept was set aside or when nothing can be kept.
 */
import './progress.css';
import type { Lang } from '../i18n';
import type { OutcomeDetail } from '../exercises';
import { doneIds, recordOutcome } from './progress';
import { browserStorage, loadProgress, updateProgress, type Loaded } from './storage';
import { pageWords } from './page-words';

let storage: ReturnType<typeof browserStorage> = null;
let host: HTMLElement | null = null;
let lesson = '';
/** The notices shown (each at most once), and the marks, redrawn in the page's language. */
const notices = new Map<'aside' | 'stays' | 'not-kept', HTMLElement>();
const marks: HTMLElement[] = [];
let asideKey = '';

const lang = (): Lang => (document.documentElement.lang === 'en' ? 'en' : 'fr');

function words(): void {
  const w = pageWords[lang()];
  for (const [kind, p] of notices) p.textContent = kind === 'aside' ? w.setAside.replace('{key}', asideKey) : kind === 'stays' ? w.setAsideStays : w.notKept;
  for (const m of marks) m.textContent = w.doneBefore;
}

function notice(kind: 'aside' | 'stays' | 'not-kept'): void {
  if (!host || notices.has(kind)) return;
  const p = document.createElement('p');
  p.className = 'progress-notice';
  p.dataset.progressNotice = kind;
  notices.set(kind, p);
  const heading = host.querySelector('h2');
  if (heading) heading.after(p);
  else host.prepend(p);
  words();
}

function told(r: Loaded & { saved?: boolean }): void {
  if (r.setAside) {
    if (r.setAside.key !== null) asideKey = r.setAside.key;
    notice(r.setAside.key !== null ? 'aside' : 'stays');
  }
  if (!r.keeps || r.saved === false) notice('not-kept');
}

function mark(id: string): void {
  const box = host?.querySelector<HTMLElement>(`[data-exercise="${CSS.escape(id)}"]`);
  if (!box || box.querySelector('[data-done-before]')) return;
  const p = document.createElement('p');
  p.className = 'exercise__kept';
  p.dataset.doneBefore = '';
  box.prepend(p);
  marks.push(p);
}

/** Reads what is kept for the lesson and marks its exercises done before. */
export function startProgress(slug: string, section: HTMLElement): void {
  storage = browserStorage();
  host = section;
  lesson = slug;
  const loaded = loadProgress(storage, Date.now());
  told({ ...loaded, keeps: true }); // storage refused is said at the first outcome, when something is not kept
  for (const id of doneIds(loaded.progress, lesson)) mark(id);
  words();
  new MutationObserver(words).observe(document.documentElement, { attributes: true, attributeFilter: ['lang'] });
}

/** Records one outcome; says once when it could not be kept. */
export function record(detail: OutcomeDetail): void {
  if (detail.lesson !== lesson) return;
  const now = Date.now();
  told(updateProgress(storage, (p) => recordOutcome(p, detail, now), now));
}
