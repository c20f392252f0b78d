import { mountLesson } from '../../src/kit/mount';
import { startViewportClient } from '../../src/runtime/viewport-client';
import './homogeneous.css';
import lesson from './lesson';

// (Display formulas of the prose wider than the column scroll, and are focusable while they do: the kit.)
await mountLesson(lesson, { scene: startViewportClient });
