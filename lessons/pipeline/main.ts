import { mountLesson } from '../../src/kit/mount';
import { startViewportClient } from '../../src/runtime/viewport-client';
import lesson from './lesson';

await mountLesson(lesson, { scene: startViewportClient });
