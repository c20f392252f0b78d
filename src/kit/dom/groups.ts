/**
 * Groups: the controls, panels, prose sections and exercises shown only for some values of a
 * choice parameter (a lesson's `groups`). The others get `is-other-group` (lesson.css hides it).
 */
import type { LessonGroups } from '../lesson';

const WHERE = [
  ['params', '.controls [data-param]', 'data-param'],
  ['panels', '.panels [data-panel]', 'data-panel'],
  ['prose', '.prose [data-slot]', 'data-slot'],
  ['exercises', '.exercises [data-exercise]', 'data-exercise'],
] as const;

/** Mark what `value` of the groups' parameter does not show, under `root` (the lesson's main). */
export function showGroups(root: Element, groups: LessonGroups, value: string): void {
  for (const [table, selector, attribute] of WHERE) {
    const shownFor = groups[table];
    if (!shownFor) continue;
    for (const el of root.querySelectorAll<HTMLElement>(selector)) {
      const where = shownFor[el.getAttribute(attribute)!];
      el.classList.toggle('is-other-group', where !== undefined && !where.includes(value));
    }
  }
}
