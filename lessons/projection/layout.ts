/** The two parts of the projection lesson's canvas (scene.ts), shared with the page's CSS (page.ts). */

/** Below this canvas width the two parts are stacked (space on top), as on a phone. */
export const STACK_BELOW = 560;
/** Share of the canvas given to the space view. */
export const SPACE_SHARE = 0.58;
