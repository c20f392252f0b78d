/**
 * Mounts the quaternion-rotation lesson. The `section` parameter and the presentation steps are
 * the same five parts (`stepsFollow` in lesson.ts), and only the current section's controls,
 * panels, prose and exercises are shown (`groups`, SECTION_OF). At load an explicit `section=`
 * wins, else an explicit `step=`, else the first section.
 * The scene always gets the latest model (`degenerateScene: 'current'` in lesson.ts): each section
 * of the scene keeps its own last valid picture (scene.ts), so a zero axis in one part never
 * freezes another part.
 */
import { mountLesson } from '../../src/kit/mount';
import { startViewportClient } from '../../src/runtime/viewport-client';
import lesson from './lesson';
import './quaternion-rotation.css';

await mountLesson(lesson, { scene: startViewportClient });
