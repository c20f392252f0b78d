import { mountLesson } from '../../src/kit/mount';
import lesson from './lesson';
import { projectionFigure } from './page';

await mountLesson(lesson, { parts: [projectionFigure] });
