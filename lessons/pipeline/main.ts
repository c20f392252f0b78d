import { mountLesson } from '../../src/kit/mount';
import { startViewportClient } from '../../src/runtime/viewport-client';
import lesson from './lesson';
import { pipelineCodePart } from './code-part';

await mountLesson(lesson, { parts: [pipelineCodePart], scene: startViewportClient });
