import { mountLesson } from '../../src/kit/mount';
import lesson from './lesson';
import { projectionFigure } from './page';

mountLesson(lesson, { parts: [projectionFigure] });
