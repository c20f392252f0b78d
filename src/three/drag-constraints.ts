/**
 * How a dragged point may move, as in three.js's TransformControls or Blender: along one world
 * axis (`x`, `y`, `z`), in one world plane (`xy`, `yz`, `zx`), or in the plane facing the camera
 * (`view`, free in the picture). Its own module: a lesson's page offers these as a choice without
 * loading geometry.ts (the drag's maths, used by the scene).
 */
export type DragConstraint = 'x' | 'y' | 'z' | 'xy' | 'yz' | 'zx' | 'view';
export const DRAG_CONSTRAINTS: readonly DragConstraint[] = ['x', 'y', 'z', 'xy', 'yz', 'zx', 'view'];
