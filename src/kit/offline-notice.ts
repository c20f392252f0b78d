/**
 * The update notice: a new version of the site is installed and waits (offline.ts). A small box in
 * a corner of the page says so in the page's language and offers to reload; nothing reloads until
 * the reader asks. "Reload" tells the waiting worker to take over (the SKIP_WAITING message of
 * workbox's worker) and reloads the page once it has; "Later" closes the box (the next page
 * offers it again). Its words follow the page's language (the `lang` of <html>).
 */
// its stylesheet by address, linked when the notice is shown: imported as CSS, the notice's
// dynamic import would bring Vite's preload helper into offline.ts, which every page loads
import styles from './offline-notice.css?url';
import type { Lang } from './i18n';
import { offlineWords } from './offline-words';

/** The notice's element's class. */
export const NOTICE_CLASS = 'update-notice';
/** The notice of this page, while it is up. */
let current: HTMLElement | null = null;
/** Its stylesheet, linked the first time: settled once loaded (or failed: the box is plain then, but still there). */
let sheet: Promise<void> | null = null;

function linkStyles(): Promise<void> {
  return (sheet ??= new Promise((done) => {
    const link = document.createElement('link');
    link.rel = 'stylesheet';
    link.href = styles;
    link.addEventListener('load', () => done(), { once: true });
    link.addEventListener('error', () => done(), { once: true });
    document.head.append(link);
  }));
}

/**
 * Shows the notice (once: a second call returns the same box).
 * @param registration the site's registration, with its waiting worker
 */
export function showUpdateNotice(registration: ServiceWorkerRegistration): HTMLElement {
  if (current) return current;
  const box = (current = document.createElement('aside'));
  box.className = NOTICE_CLASS;
  const text = document.createElement('p');
  text.setAttribute('role', 'status');
  const reload = document.createElement('button');
  reload.type = 'button';
  reload.className = `${NOTICE_CLASS}__reload`;
  const later = document.createElement('button');
  later.type = 'button';
  later.className = `${NOTICE_CLASS}__later`;
  box.append(text, reload, later);

  const write = () => {
    const words = offlineWords[(document.documentElement.lang === 'en' ? 'en' : 'fr') satisfies Lang];
    box.setAttribute('aria-label', words.updateRegion);
    text.textContent = words.updateReady;
    reload.textContent = words.updateReload;
    later.textContent = words.updateLater;
  };
  write();
  const langs = new MutationObserver(write);
  langs.observe(document.documentElement, { attributes: true, attributeFilter: ['lang'] });

  reload.addEventListener('click', () => {
    reload.disabled = true;
    const waiting = registration.waiting;
    if (!waiting) {
      location.reload(); // another page had it take over already
      return;
    }
    navigator.serviceWorker.addEventListener('controllerchange', () => location.reload(), { once: true });
    waiting.postMessage({ type: 'SKIP_WAITING' });
  });
  later.addEventListener('click', () => {
    langs.disconnect();
    box.remove();
    current = null;
  });
  void linkStyles().then(() => {
    if (current === box) document.body.append(box);
  });
  return box;
}
