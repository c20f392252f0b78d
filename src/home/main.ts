// The home page: the lesson catalogue in the slides' order, in French or English.
import builtLessons from 'virtual:built-lessons';
import '../styles/base.css';
import './home.css';
import { catalogue, type CatalogueEntry } from '../kit/catalogue';
import { chooseLang, ui, type Lang, type UiKey } from '../kit/i18n';
import { thumbnail } from './thumbnails';

const partKey: Record<CatalogueEntry['part'], UiKey> = {
  coordinates: 'partCoordinates',
  matrices: 'partMatrices',
  camera: 'partCamera',
  projection: 'partProjection',
  quaternions: 'partQuaternions',
  deformations: 'partDeformations',
};

function storedLang(): string | null {
  try {
    return localStorage.getItem('lang');
  } catch {
    return null; // storage may be disabled; the URL still carries the choice
  }
}

let lang: Lang = chooseLang(location.search, storedLang(), navigator.languages);

function lessonCard(entry: CatalogueEntry, index: number): HTMLLIElement {
  const li = document.createElement('li');
  li.className = 'lesson-card';
  li.dataset.slug = entry.slug;
  const available = builtLessons.includes(entry.slug);
  const title = `<span class="lesson-card__number">${index + 1}</span> ${entry.title[lang]}`;
  const body =
    `<span class="lesson-card__picture" aria-hidden="true">${thumbnail(entry.slug)}</span>` +
    `<span class="lesson-card__text"><span class="lesson-card__title">${title}</span>` +
    `<span class="lesson-card__summary">${entry.summary[lang]}</span>` +
    `<span class="lesson-card__slides"><span class="visually-hidden">${ui[lang].slidesLabel} : </span>${entry.slides.join(' · ')}</span>` +
    (available ? '' : `<span class="lesson-card__soon">${ui[lang].lessonSoon}</span>`) +
    `</span>`;
  li.innerHTML = available
    ? `<a class="lesson-card__link" href="lessons/${entry.slug}/?lang=${lang}">${body}</a>`
    : `<div class="lesson-card__link lesson-card__link--soon">${body}</div>`;
  return li;
}

function render(): void {
  document.documentElement.lang = lang;
  const strings = ui[lang];
  for (const el of document.querySelectorAll<HTMLElement>('[data-ui]')) {
    el.textContent = strings[el.dataset.ui as UiKey];
  }
  document.title = strings.siteTitle;
  const button = document.getElementById('lang-switch')!;
  button.setAttribute('lang', lang === 'fr' ? 'en' : 'fr');
  const container = document.getElementById('lesson-list')!;
  container.replaceChildren();
  // One section per part of the lecture, each an ordered list continuing the numbering.
  let list: HTMLOListElement | null = null;
  let part: CatalogueEntry['part'] | null = null;
  catalogue.forEach((entry, i) => {
    if (entry.part !== part || list === null) {
      part = entry.part;
      const section = document.createElement('section');
      section.className = 'lesson-part';
      const heading = document.createElement('h3');
      heading.className = 'lesson-part__title';
      heading.textContent = strings[partKey[entry.part]];
      list = document.createElement('ol');
      list.className = 'lesson-list';
      list.start = i + 1;
      section.append(heading, list);
      container.append(section);
    }
    list.append(lessonCard(entry, i));
  });
}

document.getElementById('lang-switch')!.addEventListener('click', () => {
  lang = lang === 'fr' ? 'en' : 'fr';
  const url = new URL(location.href);
  url.searchParams.set('lang', lang);
  history.replaceState(null, '', url);
  try {
    localStorage.setItem('lang', lang);
  } catch {
    /* private mode: the URL keeps the choice */
  }
  render();
});

render();
