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
