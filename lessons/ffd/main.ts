import { mountLesson } from '../../src/kit/mount';
import { startViewportClient } from '../../src/runtime/viewport-client';
import './ffd.css';
import lesson from './lesson';
import { bernsteinBars, degreeNote, pointEditor } from './parts';

// The keyboard's editor under the view (the kit's, shared with EFFD), the note on degree changes
// after the controls, the Bernstein bars after the rst panel: page parts, with or without the 3D view.
await mountLesson(lesson, { parts: [pointEditor, degreeNote, bernsteinBars], scene: startViewportClient });
