// The instructors' guide's script: both languages are in the HTML (src/guide/render.ts, at build
// time); this switches between them, as on the home page, and runs the embedding tool: the code
// of an iframe of the chosen lesson, with this site's real address, and its copy button.
import '../styles/base.css';
import './guide.css';
import { startLanguageSwitch } from '../home/lang-switch';
import { isLang } from '../kit/i18n';
import { guideHeads } from './content';
import { embedPath, embedSnippet } from './snippet';
import { offlineWhenIdle } from '../kit/offline-later';

startLanguageSwitch((lang) => guideHeads[lang].title);
offlineWhenIdle(); // offline after one visit (src/kit/offline-later.ts)

for (const tool of document.querySelectorAll<HTMLElement>('[data-embed-tool]')) {
  const lesson = tool.querySelector<HTMLSelectElement>('[data-embed-lesson]')!;
  const lang = tool.querySelector<HTMLSelectElement>('[data-embed-lang]')!;
  const code = tool.querySelector<HTMLTextAreaElement>('[data-embed-code]')!;
  const open = tool.querySelector<HTMLAnchorElement>('[data-embed-open]')!;
  const status = tool.querySelector<HTMLElement>('[data-embed-status]')!;
  const write = () => {
    const l = isLang(lang.value) ? lang.value : 'fr';
    const path = embedPath(lesson.value, l);
    const title = lesson.selectedOptions[0]?.getAttribute(`data-title-${l}`) ?? '';
    code.value = embedSnippet(new URL(path, location.href).href, title);
    open.href = path;
    status.textContent = '';
  };
  lesson.addEventListener('change', write);
  lang.addEventListener('change', write);
  tool.querySelector('[data-embed-copy]')!.addEventListener('click', async () => {
    try {
      await navigator.clipboard.writeText(code.value);
      status.textContent = tool.dataset.copied ?? '';
    } catch {
      // refused (or no clipboard off HTTPS): the code, selected, to copy by hand
      code.focus();
      code.select();
      status.textContent = tool.dataset.copyFailed ?? '';
    }
  });
  write();
}

// the answer key of a seed: its code and the lessons' entries modules are loaded at the first use
for (const form of document.querySelectorAll<HTMLFormElement>('[data-key-tool]')) {
  form.addEventListener('submit', (e) => {
    e.preventDefault();
    void import('./answer-key').then((m) => m.showKey(form));
  });
}
