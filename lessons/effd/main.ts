import { mountLesson } from '../../src/kit/mount';
import { startViewportClient } from '../../src/runtime/viewport-client';
import type { PagePart } from '../../src/kit/lesson';
import './effd.css';
import lesson, { type EffdModel, type EffdParams } from './lesson';
import { editorPart } from './editor';

await mountLesson(lesson, { parts: [editorPart as PagePart<EffdModel, EffdParams>], scene: startViewportClient });
