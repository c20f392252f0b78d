// The home page's script: the content of both languages is already in the HTML (rendered at
// build time, one language shown by the <head> script); this only switches between them.
import '../styles/base.css';
import './home.css';
import { ui } from '../kit/ui';
import { startLanguageSwitch } from './lang-switch';
import { offlineWhenIdle } from '../kit/offline-later';
import { startHomeProgress } from './progress';

startLanguageSwitch((lang) => ui[lang].siteTitle);
startHomeProgress(); // each lesson's done / total, export, import, forget (./progress.ts)
offlineWhenIdle(); // offline after one visit (src/kit/offline-later.ts)
