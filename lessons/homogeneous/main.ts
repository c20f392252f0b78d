import { mountLesson } from '../../src/kit/mount';
import './homogeneous.css';
import lesson from './lesson';

// (Display formulas of the prose wider than the column scroll, and are focusable while they do: the kit.)
await mountLesson(lesson);
