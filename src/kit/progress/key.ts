/** The localStorage key of the learner's progress (storage.ts), apart so a lesson page's first script can check it costs nothing. */
export const PROGRESS_KEY = 'transformations:progress';
