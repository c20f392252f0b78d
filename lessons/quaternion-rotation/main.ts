/**
 * Mounts the quaternion-rotation lesson, with the page glue the kit does not offer (kept here, on
 * the main thread; lesson.ts stays data and pure functions, scene.ts never touches the DOM):
 * 1. Sections. The `section` parameter (a choice, in the URL) and the presentation steps are the
 *    same five parts: choosing a section moves to its step and stepping (← →, the dots) chooses
 *    the section, by operating the kit's own controls. Only the current section's controls,
 *    panels, prose and exercises are shown (SECTION_OF in lesson.ts), so the page is never a wall.
 *    At load an explicit `section=` wins, else an explicit `step=`, else the first section.
 * The scene always gets the latest model (`degenerateScene: 'current'` in lesson.ts): each section
 * of the scene keeps its own last valid picture (scene.ts), so a zero axis in one part never
 * freezes another part.
 */
import { mountLesson } from '../../src/kit/mount';
import { startViewportClient } from '../../src/runtime/viewport-client';
import lesson, { SECTION_OF, SECTIONS, type Section } from './lesson';
import './quaternion-rotation.css';

await mountLesson(lesson, { scene: startViewportClient });

const query = new URLSearchParams(location.search);
const sectionRadio = (s: Section) => document.querySelector<HTMLInputElement>(`input[name="section"][value="${s}"]`);
const currentSection = (): Section => (document.querySelector<HTMLInputElement>('input[name="section"]:checked')?.value as Section | undefined) ?? 'rotate';
const currentStep = (): number => {
  const dots = [...document.querySelectorAll('.steps__dot')];
  return dots.findIndex((d) => d.getAttribute('aria-current') === 'step');
};

/** Show only what belongs to the section shown. */
function showSection(section: Section): void {
  document.querySelector('.lesson')?.setAttribute('data-section', section);
  const mark = (selector: string, table: Readonly<Record<string, readonly Section[]>>, attribute: string) => {
    for (const el of document.querySelectorAll<HTMLElement>(selector)) {
      const key = el.getAttribute(attribute)!;
      const where = table[key];
      el.classList.toggle('is-other-section', where !== undefined && !where.includes(section));
    }
  };
  mark('.controls [data-param]', SECTION_OF.params, 'data-param');
  mark('.panels [data-panel]', SECTION_OF.panels, 'data-panel');
  mark('.prose [data-slot]', SECTION_OF.prose, 'data-slot');
  mark('.exercises [data-exercise]', SECTION_OF.exercises, 'data-exercise');
}

/** Go to a section's step by the kit's own dot buttons (no-op when it is already there). */
function goToStepOf(section: Section): void {
  const k = SECTIONS.indexOf(section);
  if (currentStep() !== k) document.querySelector<HTMLButtonElement>(`.steps__dot[data-step="${k}"]`)?.click();
}

// section chosen → its step
document.addEventListener('change', (e) => {
  const t = e.target as HTMLInputElement;
  if (t.name !== 'section' || !t.checked) return;
  showSection(t.value as Section);
  goToStepOf(t.value as Section);
});

// step moved (arrows, dots, presentation) → its section, through the radio, so the kit updates and the URL follows
const dots = document.querySelector('.steps__dots');
if (dots) {
  new MutationObserver(() => {
    const k = currentStep();
    const s = SECTIONS[k];
    if (s && s !== currentSection()) sectionRadio(s)?.click();
  }).observe(dots, { subtree: true, attributes: true, attributeFilter: ['aria-current'], childList: true });
}

// the prose is rewritten on a language switch: mark its sections again
const prose = document.querySelector('.prose');
if (prose) new MutationObserver(() => showSection(currentSection())).observe(prose, { childList: true });

// at load: an explicit section wins, else an explicit step, else the first section
const stepText = query.get('step');
if (query.has('section') || stepText === null) goToStepOf(currentSection());
else {
  const s = SECTIONS[currentStep()];
  if (s && s !== currentSection()) sectionRadio(s)?.click();
}
showSection(currentSection());
