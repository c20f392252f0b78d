/**
 * The lesson page's skeleton: header (home link, title, presentation, copy link, language, help), the stage
 * (3D view and the step bar), the side column (status, controls, panels) and the prose column
 * (prose, exercises), the presenting drawer and blank screen, and the shortcuts dialog. Only elements: the wiring is in mount.ts and src/kit/page/.
 */
import type { MatrixView } from './panels';
import { h, trustedHtml } from './html';

// a download: an arrow into a tray (drawn in the button's text colour)
const IMAGE_ICON =
  '<svg viewBox="0 0 24 24" width="22" height="22" aria-hidden="true" focusable="false"><path d="M12 3.5v10.5M7.5 10l4.5 4.5 4.5-4.5M4.5 15.5v4h15v-4" fill="none" stroke="currentColor" stroke-width="2" stroke-linecap="round" stroke-linejoin="round"/></svg>';

export const VIEWS = ['written', 'transposed', 'memory'] as const satisfies readonly MatrixView[];

/** Build the page's regions under `root` (replacing what it held); `views` are the matrix readings offered (none: no switch). */
export function buildLayout(root: HTMLElement, decimals: number, view: MatrixView, views: readonly MatrixView[] = VIEWS) {
  const homeLink = h('a', { class: 'lesson-header__home', href: '../../' });
  const title = h('h1', { class: 'lesson-header__title' });
  const langButton = h('button', { type: 'button', class: 'button', id: 'lang-switch' });
  const presentButton = h('button', { type: 'button', class: 'button', id: 'present-toggle', 'aria-pressed': 'false' });
  const helpButton = h('button', { type: 'button', class: 'button button--icon', id: 'help-toggle', 'aria-haspopup': 'dialog' }, '?');
  // presenting: the controls and editors wait in a drawer the presenter opens (dom/present.ts)
  const drawerButton = h('button', { type: 'button', class: 'button', id: 'drawer-toggle', 'aria-expanded': 'false', 'aria-controls': 'lesson-drawer', hidden: true });
  // the state's address to the clipboard (dom/copy-link.ts, loaded at the first press); its status, and
  // the field to copy by hand where the clipboard is refused, in a box under the header
  const copyLinkButton = h('button', { type: 'button', class: 'button', id: 'copy-link' });
  const copyLinkBox = h('div', { class: 'copy-link' }, h('p', { class: 'copy-link__status', 'aria-live': 'polite' }));
  const header = h(
    'header',
    { class: 'site-header lesson-header' },
    h('div', { class: 'site-header__inner' }, h('div', {}, homeLink, title), h('div', { class: 'lesson-header__tools' }, drawerButton, presentButton, copyLinkButton, langButton, helpButton)),
    copyLinkBox,
  );

  const status = h('div', { class: 'status', role: 'status', 'aria-live': 'polite' });
  const viewportBox = h('div', { class: 'viewport', id: 'viewport' });
  const viewportMessage = h('p', { class: 'viewport__message', id: 'viewport-message', hidden: true });
  // on a touch screen a swipe on the view turns it; pressed, a swipe scrolls the page instead
  const scrollToggle = h('button', { type: 'button', class: 'viewport__scroll-toggle', 'aria-pressed': 'false' });
  // the view in words (src/kit/view-words.ts): the canvas's description, and a polite live region
  // that says it again after the parameters move
  const viewDescription = h('p', { class: 'visually-hidden', id: 'view-description' });
  const viewAnnouncer = h('p', { class: 'visually-hidden', id: 'view-announcer', 'aria-live': 'polite' });
  
  // saves the view as a PNG (page/view-image.ts), under the view's own "recentre" button
  const imageButton = trustedHtml('button', { type: 'button', class: 'viewport__image', 'data-viewport-action': 'image' }, IMAGE_ICON);
  viewportBox.append(viewportMessage, scrollToggle, imageButton, viewDescription, viewAnnouncer);
  const steps = h('section', { class: 'steps', 'aria-labelledby': 'steps-heading' });

  const controlsHeading = h('h2', { class: 'section-title', id: 'controls-heading' });
  const resetButton = h('button', { type: 'button', class: 'button button--quiet', id: 'reset' });
  const precisionLabel = h('label', { for: 'precision' });
  const precision = h('select', { id: 'precision', name: 'precision' }, ...[2, 4, 6].map((d) => h('option', { value: d, selected: d === decimals }, String(d))));
  const viewLegend = h('legend');
  const viewHelp = h('p', { class: 'view-help' });
  const viewRadios = views.map((v) => {
    const input = h('input', { type: 'radio', name: 'matrix-view', value: v, id: `view-${v}`, checked: v === view });
    const label = h('label', { for: input.id, class: 'chip chip--radio' }, input, h('span'));
    return { v, input, label };
  });
  const controlsTools = h('div', { class: 'controls__tools' }, resetButton, h('span', { class: 'precision' }, precisionLabel, precision));
  const viewField = h('fieldset', { class: 'view-switch', hidden: views.length < 2 }, viewLegend, ...viewRadios.map((r) => r.label), viewHelp);

  const formulasHeading = h('h2', { class: 'section-title', id: 'formulas-heading' });
  const panelsSection = h('section', { class: 'panels', 'aria-labelledby': 'formulas-heading' }, formulasHeading);
  const controlsSection = h('section', { class: 'controls', 'aria-labelledby': 'controls-heading' }, controlsHeading);
  const prose = h('article', { class: 'prose' });
  const exercisesSection = h('section', { class: 'exercises prose', 'aria-labelledby': 'exercises-heading' });

  const dialogTitle = h('h2', { id: 'help-title' });
  const dialogList = h('ul');
  const dialogNote = h('p', { class: 'help__note' });
  const dialogLessonTitle = h('h3', { class: 'help__lesson-title' });
  const dialogLesson = h('ul');
  const dialogClose = h('button', { type: 'button', class: 'button' });
  const dialog = h('dialog', { class: 'help', 'aria-labelledby': 'help-title' }, dialogTitle, dialogList, dialogNote, dialogLessonTitle, dialogLesson, dialogClose);

  const drawerTitle = h('h2', { class: 'drawer__title', id: 'drawer-title', tabindex: '-1' });
  const drawerClose = h('button', { type: 'button', class: 'button button--quiet drawer__close', id: 'drawer-close' });
  const drawerBody = h('div', { class: 'drawer__body' });
  const drawer = h('aside', { class: 'drawer', id: 'lesson-drawer', 'aria-labelledby': 'drawer-title', hidden: true }, h('div', { class: 'drawer__head' }, drawerTitle, drawerClose), drawerBody);
  // B blanks the screen while presenting (a click or B again brings the lesson back)
  const blank = h('div', { class: 'blank-screen', id: 'blank-screen', hidden: true });

  const proseColumn = h('div', { class: 'lesson__prose' }, prose, exercisesSection);
  const side = h('div', { class: 'lesson__side' }, status, controlsSection, panelsSection);
  const stageSticky = h('div', { class: 'lesson__stage-sticky' }, viewportBox, steps);
  const main = h(
    'main',
    { class: 'lesson', id: 'main' },
    // the stage sticks while the side column scrolls, and only then: its wrapper spans the first row;
    // on a phone the view alone sticks while the steps, controls and panels under it scroll (the
    // work wrapper is its containing block: the view leaves when the prose comes)
    h('div', { class: 'lesson__work' }, h('div', { class: 'lesson__stage' }, stageSticky), side),
    proseColumn,
  );
  root.replaceChildren(header, main, drawer, blank, dialog);
  return {
    header, copyLinkButton, copyLinkBox, main, side, stageSticky, homeLink, title, langButton, presentButton, helpButton, status, viewportBox, viewportMessage, scrollToggle, imageButton, viewDescription, viewAnnouncer, steps,
    drawer, drawerButton, drawerTitle, drawerClose, drawerBody, blank,
    controlsHeading, controlsSection, controlsTools, resetButton, precisionLabel, precision, viewLegend, viewHelp, viewRadios, viewField,
    formulasHeading, panelsSection, prose, proseColumn, exercisesSection, dialog, dialogTitle, dialogList, dialogNote, dialogLessonTitle, dialogLesson, dialogClose,
  };
}

export type Layout = ReturnType<typeof buildLayout>;

/**
 * `embed=1`: the lesson alone, for an iframe in a course's page (an LMS). The site's header goes
 * (its home link would leave the course's page; its buttons have their keys: P, ?, F), the
 * lesson's title stays as the page's heading for screen readers, at the top of the main region.
 */
export function embedLayout(L: Layout): void {
  document.body.classList.add('embed');
  L.header.hidden = true;
  L.title.classList.add('visually-hidden');
  L.main.prepend(L.title);
  // a link of the text (another lesson) opens in a tab of its own and leaves the course's page as it is
  L.main.addEventListener('click', (e) => {
    const a = (e.target as Element | null)?.closest?.('a[href]');
    if (a instanceof HTMLAnchorElement && !a.getAttribute('href')!.startsWith('#')) {
      a.target = '_blank';
      a.rel = 'noopener';
    }
  });
}
