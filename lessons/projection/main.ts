import { mountLesson } from '../../src/kit/mount';
import { startViewportClient } from '../../src/runtime/viewport-client';
import lesson from './lesson';
import { projectionFigure } from './page';
import './projection.css';

await mountLesson(lesson, { parts: [projectionFigure], scene: startViewportClient });
