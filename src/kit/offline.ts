/**
 * The service worker's registration, the page's side of offline (the worker itself is built by
 * vite-plugin-pwa from build/offline.ts's `precache`: vite.config.ts). Loaded by offline-later.ts
 * once the page is up, and kept small: it uses the browser's API alone, and the update notice's
 * code and words load only when there is an update to offer (offline-notice.ts).
 */

/**
 * The site's root, from the address of one of its chunks: the chunks are in `assets/` (or a
 * folder of it) under the root, wherever the site is served from (`base: './'`), and the service
 * worker and its scope are the root, for every page under it (home, course, lessons).
 * @param moduleUrl a chunk's address (`import.meta.url`)
 * @throws when the address is not in an assets folder
 */
export function siteRoot(moduleUrl: string): string {
  const at = moduleUrl.lastIndexOf('/assets/');
  if (at < 0) throw new Error(`not in the build's assets: ${moduleUrl}`);
  return moduleUrl.slice(0, at + 1);
}

/** What `watchForUpdate` reads of the browser's registration and container (so a test can hand in its own). */
export interface Registration extends EventTarget {
  readonly waiting: object | null;
  readonly installing: (EventTarget & { readonly state: string }) | null;
}

/**
 * Calls `offer` when a new version of the site waits to take over a page that runs an older one:
 * at once when one is waiting already (installed during another visit), else when one finishes
 * installing (one that was installing before this page registered included). The first install
 * (no worker controls the page yet) is no update.
 * @param registration the site's registration
 * @param controlled whether a worker controls the page now (`navigator.serviceWorker.controller`)
 * @param offer shows the notice
 */
export function watchForUpdate(registration: Registration, controlled: () => boolean, offer: () => void): void {
  const follow = (worker: Registration['installing']) =>
    worker?.addEventListener('statechange', () => {
      if (worker.state === 'installed' && controlled()) offer();
    });
  if (registration.waiting && controlled()) offer();
  follow(registration.installing);
  registration.addEventListener('updatefound', () => follow(registration.installing));
}

/** Registers the site's service worker; a new version is offered by the notice, never loaded by itself. */
export async function registerOffline(): Promise<void> {
  const root = siteRoot(import.meta.url);
  try {
    const registration = await navigator.serviceWorker.register(`${root}sw.js`, { scope: root });
    watchForUpdate(registration, () => navigator.serviceWorker.controller !== null, () => {
      void import('./offline-notice').then((m) => m.showUpdateNotice(registration));
    });
  } catch (error) {
    // the page works without: only offline is lost (a host that does not serve sw.js, say)
    console.warn('No offline use: the service worker was not registered.', error);
  }
}
