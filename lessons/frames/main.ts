import { mountLesson } from '../../src/kit/mount';
import { startViewportClient } from '../../src/runtime/viewport-client';
import lesson from './lesson';
import './frames.css';

// The preset choice and the vectors keep in step through the lesson's `derive` (lesson.ts).
await mountLesson(lesson, { scene: startViewportClient });
