/**
 * The libraries a matrix panel's code can be written for, apart from the code that writes it
 * (code-export.ts), which the page loads when a panel's code is first opened.
 */
/** The libraries a matrix can be copied for. */
export type CodeTarget = 'gl-matrix' | 'glsl' | 'three' | 'numpy';

/** The targets in menu order, with their (language-neutral) labels. */
export const CODE_TARGETS: readonly { readonly id: CodeTarget; readonly label: string }[] = [
  { id: 'gl-matrix', label: 'TypeScript (gl-matrix)' },
  { id: 'glsl', label: 'GLSL' },
  { id: 'three', label: 'three.js' },
  { id: 'numpy', label: 'Python (NumPy)' },
];
