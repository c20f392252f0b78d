import { mountLesson } from '../../src/kit/mount';
import { startViewportClient } from '../../src/runtime/viewport-client';
import lesson from './lesson';
import { syncPresets } from './preset-sync';
import './frames.css';

await mountLesson(lesson, { scene: startViewportClient });
syncPresets();
