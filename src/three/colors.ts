/** The colours the 3D view shares with the page's CSS and panels: its own module, loaded by every scene. */

/** The site's text colour (`--ink` in src/styles/base.css): labels, points and arrows. */
export const LABEL_INK = '#14213d';

/** Colours of the world axes i, j, k (x, y, z), as in the page's CSS (`--axis-i/j/k`). */
export const AXIS_COLORS: readonly [string, string, string] = Object.freeze(['#c62828', '#2e7d32', '#1565c0'] as const);
/**
 * Colours of a frame gizmo's three vectors (U, V, N by default): other hues than the world
 * axes (orange, teal, purple) so a camera frame is never mistaken for i, j, k.
 */
export const FRAME_COLORS: readonly [string, string, string] = Object.freeze(['#e65100', '#00838f', '#6a1b9a'] as const);
