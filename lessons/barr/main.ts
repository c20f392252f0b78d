import { mountLesson } from '../../src/kit/mount';
import { startViewportClient } from '../../src/runtime/viewport-client';
import './barr.css';
import lesson from './lesson';

await mountLesson(lesson, { scene: startViewportClient });
