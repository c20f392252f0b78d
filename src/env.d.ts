/// <reference types="vite/client" />
declare module '*.md' {
  const text: { slots: Record<string, string> };
  export default text;
}
declare module '*?tex' {
  /** The formulas module's data with every formula typeset: `{ html }`, matrices `{ html, rows, cols }`. */
  const formulas: Record<string, { html: string; rows?: number; cols?: number }>;
  export default formulas;
}
declare module 'virtual:scene-worker' {
  /** The address of the 3D view's worker module (src/runtime/worker.ts), built in the site's bundle (vite.config.ts). */
  const url: string;
  export default url;
}
declare module 'virtual:lesson-scenes' {
  /** The built lessons' scene modules by slug, each loaded on demand (src/kit/build/lesson-scenes.ts). */
  const scenes: Readonly<Record<string, () => Promise<unknown>>>;
  export default scenes;
}
interface ImportMeta {
  /**
   * In a module of `lessons/<slug>/`, the folder's name: a lesson is named by its folder, so a copy
   * under a new name is a new lesson (replaced at build and test time by src/kit/build/lesson-slug.ts).
   */
  readonly lessonSlug: string;
}
