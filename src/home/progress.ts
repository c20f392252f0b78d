/**
 * Progress on the home page: each lesson card's "done / total" from what this browser keeps
 * (src/kit/progress/), and the tools rendered with the page (render.ts): export as a JSON file,
 * import one (read and checked first: a bad file gives a message and changes nothing; a good one
 * is merged into what is kept, see mergeProgress), forget (after a confirmation). A kept text
 * that cannot be read is set aside by loadProgress and said here; storage refused is said too.
 */
import { isLang, type Lang } from '../kit/i18n';
import { serialiseProgress, type Progress } from '../kit/progress/progress';
import { lessonCount, mergeProgress, progressSize, readImport } from '../kit/progress/merge';
import { browserStorage, forgetProgress, loadProgress, updateProgress, type Loaded } from '../kit/progress/storage';
import { countWords, fillWords, progressWords, setAsideNotice } from '../kit/progress/words';

const blockLang = (el: Element): Lang => {
  const lang = el.closest<HTMLElement>('[data-lang-block]')?.dataset.langBlock;
  return isLang(lang) ? lang : 'fr';
};

/** Wires the progress of the home page (both language blocks). */
export function startHomeProgress(): void {
  const storage = browserStorage();

  const showCounts = (p: Progress) => {
    for (const el of document.querySelectorAll<HTMLElement>('[data-progress-count]')) {
      const slug = el.closest<HTMLElement>('[data-slug]')?.dataset.slug ?? '';
      const ids = (el.dataset.exercises ?? '').split(' ').filter(Boolean);
      const { done, total } = lessonCount(p, slug, ids);
      el.textContent = countWords(blockLang(el), done, total);
      el.dataset.done = String(done);
      el.classList.toggle('is-all', done === total && total > 0);
    }
  };
  const notice = (loaded: Loaded) => {
    for (const el of document.querySelectorAll<HTMLElement>('[data-progress-notice]')) {
      const lang = blockLang(el);
      const lines: string[] = [];
      if (loaded.setAside) lines.push(setAsideNotice(lang, loaded.setAside.why, loaded.setAside.key));
      if (!loaded.keeps && !loaded.setAside) lines.push(progressWords[lang].notKept);
      if (!lines.length) continue;
      el.textContent = lines.join(' ');
      el.hidden = false;
    }
  };
  const say = (section: Element, text: string, refused = false) => {
    const el = section.querySelector<HTMLElement>('[data-progress-message]')!;
    el.textContent = text;
    el.classList.toggle('is-refused', refused);
  };

  const loaded = loadProgress(storage, Date.now());
  showCounts(loaded.progress);
  notice(loaded);

  for (const section of document.querySelectorAll<HTMLElement>('[data-progress-tools]')) {
    const lang = blockLang(section);
    const w = progressWords[lang];
    section.hidden = false;

    section.querySelector('[data-progress-export]')!.addEventListener('click', () => {
      const text = serialiseProgress(loadProgress(storage, Date.now()).progress);
      const url = URL.createObjectURL(new Blob([text], { type: 'application/json' }));
      const a = document.createElement('a');
      a.href = url;
      a.download = `transformations-progress-${new Date().toISOString().slice(0, 10)}.json`;
      a.hidden = true;
      document.body.append(a);
      a.click();
      a.remove();
      setTimeout(() => URL.revokeObjectURL(url), 10_000);
    });

    const input = section.querySelector<HTMLInputElement>('[data-progress-import]')!;
    input.addEventListener('change', () => {
      const file = input.files?.[0];
      input.value = ''; // the same file can be chosen again
      if (!file) return;
      file.text().then(
        (text) => {
          const read = readImport(text, file.size);
          if (!read.ok) return say(section, w.importRefused[read.why], true);
          const now = Date.now();
          const r = updateProgress(storage, (p) => mergeProgress(p, read.progress), now);
          showCounts(r.progress);
          notice(r);
          if (!r.saved) return say(section, w.notKept, true);
          const size = progressSize(read.progress);
          say(section, fillWords(w.imported, { done: size.done, lessons: size.lessons }));
        },
        () => say(section, w.importRefused.read, true),
      );
    });

    const forget = section.querySelector<HTMLButtonElement>('[data-progress-forget]')!;
    const confirm = section.querySelector<HTMLElement>('[data-progress-confirm]')!;
    const ask = (open: boolean) => {
      confirm.hidden = !open;
      forget.setAttribute('aria-expanded', String(open));
    };
    forget.addEventListener('click', () => {
      ask(confirm.hidden);
      if (!confirm.hidden) confirm.querySelector<HTMLButtonElement>('[data-progress-forget-no]')!.focus();
    });
    confirm.querySelector('[data-progress-forget-no]')!.addEventListener('click', () => {
      ask(false);
      forget.focus();
    });
    confirm.querySelector('[data-progress-forget-yes]')!.addEventListener('click', () => {
      const gone = forgetProgress(storage);
      ask(false);
      forget.focus();
      if (!gone) return say(section, w.notKept, true);
      showCounts(loadProgress(storage, Date.now()).progress);
      for (const el of document.querySelectorAll<HTMLElement>('[data-progress-notice]')) el.hidden = true;
      say(section, w.forgotten);
    });
  }
}
