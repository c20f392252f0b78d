import { mountLesson } from '../../src/kit/mount';
import lesson from './lesson';

await mountLesson(lesson);
