import { describe, expect, it } from 'vitest';
import { lessonSlugOf, replaceLessonSlug } from '../../../src/kit/build/lesson-slug';
import camera from '../../../lessons/camera/lesson';

// written in pieces, as a lesson's module would not
const SLUG = ['import', 'meta', 'lessonSlug'].join('.');

describe('a lesson is named by its folder (import.meta.lessonSlug)', () => {
  it('the slug of a module is its lesson folder’s name, with or without a query', () => {
    expect(lessonSlugOf('/repo/lessons/camera/lesson.ts')).toBe('camera');
    expect(lessonSlugOf('/repo/lessons/camera-copy/lesson.ts?v=1')).toBe('camera-copy');
    expect(lessonSlugOf('C:\\repo\\lessons\\look-at\\lesson.ts')).toBe('look-at');
    expect(lessonSlugOf('/repo/src/kit/lesson.ts')).toBeNull();
    expect(lessonSlugOf('/repo/lessons/README.md')).toBeNull();
  });

  it('replaces every use in a lesson’s module, and leaves other modules alone', () => {
    const code = `const a = ${SLUG}; const b = ${SLUG};`;
    expect(replaceLessonSlug(code, '/r/lessons/frames/lesson.ts')).toBe('const a = "frames"; const b = "frames";');
    expect(replaceLessonSlug('const u = import.meta.url;', '/r/lessons/frames/lesson.ts')).toBeNull();
    expect(replaceLessonSlug(code, '/r/src/kit/mount.ts')).toBeNull();
  });

  it('a lesson’s declaration gets its folder’s name', () => {
    expect(camera.slug).toBe('camera');
  });
});
