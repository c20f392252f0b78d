import { mountLesson } from '../../src/kit/mount';
import { parseParams } from '../../src/kit/params';
import lesson from './lesson';
import { mountEditors } from './editors';
import './coordinates.css';

mountLesson(lesson);

// The spherical and cylindrical editors go right after the kit's controls, now, so nothing
// moves when the 3D scene (which connects them to p) arrives.
const controls = document.querySelector('.lesson__side .controls');
if (controls) {
  const lang = document.documentElement.lang === 'en' ? 'en' : 'fr';
  mountEditors(controls, lesson.compute(parseParams(lesson.params, location.search).values), lang);
}
