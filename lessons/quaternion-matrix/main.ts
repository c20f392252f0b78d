import { mountLesson } from '../../src/kit/mount';
import { startViewportClient } from '../../src/runtime/viewport-client';
import lesson from './lesson';
import { createCard } from './card';
import './quaternion-matrix.css';

// The "case taken" box follows every update through the lesson's `live` (run by the kit after
// the panels are drawn); it goes right after the panels, before the scene arrives.
const card = createCard();
await mountLesson({
  ...lesson,
  live: (model, params, lang) => {
    card.show(model, params, lang);
    return lesson.live!(model, params, lang);
  },
}, { scene: startViewportClient });
document.querySelector('.lesson__side .panels')?.after(card.element);
