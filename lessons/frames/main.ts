import { mountLesson } from '../../src/kit/mount';
import lesson from './lesson';
import { syncPresets } from './preset-sync';
import './frames.css';

await mountLesson(lesson);
syncPresets();
