/**
 * Offline after one visit: the page's entry calls `offlineWhenIdle()` and the service worker is
 * registered (offline.ts, loaded then) once the page has loaded and the browser is idle, so neither
 * its code nor the precache's downloads compete with the page's first paint and its 3D view. Not
 * in dev (the dev server's pages are not the build's), nor where the browser has no service worker,
 * nor in a SCORM package's page (marked `data-package="scorm"`: an LMS serves the package, not the site).
 */
export function offlineWhenIdle(): void {
  if (!import.meta.env.PROD || !('serviceWorker' in navigator)) return;
  // a page of a SCORM package (build/scorm.ts): the site's service worker is not in the package
  if (document.documentElement.dataset.package === 'scorm') return;
  const start = () => void import('./offline').then((m) => m.registerOffline());
  const idle = () => (typeof requestIdleCallback === 'function' ? requestIdleCallback(start, { timeout: 5000 }) : setTimeout(start, 1000));
  if (document.readyState === 'complete') idle();
  else addEventListener('load', idle, { once: true });
}
