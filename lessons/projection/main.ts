import { mountLesson } from '../../src/kit/mount';
import lesson from './lesson';

mountLesson(lesson);
