import { mountLesson } from '../../src/kit/mount';
import { startViewportClient } from '../../src/runtime/viewport-client';
import type { PagePart } from '../../src/kit/lesson';
import './effd.css';
import lesson, { type EffdModel, type EffdParams } from './lesson';
import { pointEditor, twinsPart } from './editor';

// The keyboard's editor under the view (the kit's, shared with FFD) and the twins panel after
// the ΔP panel: page parts, with or without the 3D view.
await mountLesson(lesson, { parts: [pointEditor, twinsPart as PagePart<EffdModel, EffdParams>], scene: startViewportClient });
