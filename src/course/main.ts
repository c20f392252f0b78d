// The course page's script: both languages are in the HTML (src/course/render.ts, at build time);
// this only switches between them, as on the home page.
import '../styles/base.css';
import './course.css';
import { startLanguageSwitch } from '../home/lang-switch';
import { courseHeads } from './content';
import { offlineWhenIdle } from '../kit/offline-later';

startLanguageSwitch((lang) => courseHeads[lang].title);
offlineWhenIdle(); // offline after one visit (src/kit/offline-later.ts)
