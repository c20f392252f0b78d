/**
 * The words of the update notice (offline-notice.ts), in both languages with the same keys (the
 * English typed against the French). French as printed: the narrow no-break space (U+202F) before
 * the colon is written here, since these strings reach the page as they are.
 */
import type { Lang } from './i18n';

const fr = {
  updateRegion: 'Mise à jour du site',
  updateReady: 'Une nouvelle version du site est prête\u202F: rechargez la page pour l’utiliser.',
  updateReload: 'Recharger',
  updateLater: 'Plus tard',
};

const en: typeof fr = {
  updateRegion: 'Site update',
  updateReady: 'A new version of the site is ready: reload the page to use it.',
  updateReload: 'Reload',
  updateLater: 'Later',
};

export type OfflineWords = typeof fr;
export const offlineWords: Readonly<Record<Lang, OfflineWords>> = { fr, en };
