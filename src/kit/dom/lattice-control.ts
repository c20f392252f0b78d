/**
 * The lattice control: the moved points as the URL writes them (`i,j,k,dx,dy,dz;…`) in a text
 * field the learner may edit or paste into, how many points are moved, and a button that puts
 * every point back at rest. A text that cannot be read is shown as an error beside the field
 * while the last valid lattice stays in use; a text read with some entries dropped or clamped is
 * used, and the field then shows what was kept. Dragging in the 3D view updates the field.
 */
import type { Lang } from '../i18n';
import { fill } from '../i18n';
import type { LatticeMoves, LatticeSpec } from '../params/lattice-spec';
import type { ControlContext, ParamControl, ParamKind } from '../params/kind';
import { h } from './html';

/** The lattice control's own words (the kit's dictionary, i18n.ts, holds the page's). */
const latticeWords = {
  fr: {
    hint: 'Points déplacés, un par « ; » : i,j,k,dx,dy,dz (déplacement depuis la position de repos).',
    none: 'Aucun point déplacé : la grille est au repos.',
    one: '1 point déplacé.',
    many: '{count} points déplacés.',
    reset: 'Remettre la grille au repos',
    partly: 'Entrées illisibles ou hors de la grille ignorées.',
    invalid: 'Ce texte ne se lit pas comme une liste de points (six nombres par point, point décimal, « ; » entre deux points) : la grille d’avant est gardée.',
  },
  en: {
    hint: 'Moved points, one per “;”: i,j,k,dx,dy,dz (displacement from the rest position).',
    none: 'No point moved: the lattice is at rest.',
    one: '1 point moved.',
    many: '{count} points moved.',
    reset: 'Put the lattice back at rest',
    partly: 'Entries that could not be read or lie outside the lattice were left out.',
    invalid: 'This text does not read as a list of points (six numbers a point, a decimal point, “;” between points): the lattice before it is kept.',
  },
} as const satisfies Record<Lang, Record<string, string>>;

/** Build the control of a lattice parameter; `kind` reads, fits and writes its text. */
export function buildLatticeControl(
  spec: LatticeSpec,
  ctx: ControlContext<LatticeMoves>,
  kind: ParamKind<LatticeSpec>,
): ParamControl<LatticeMoves> {
  const id = `param-${spec.name}`;
  let value = ctx.initial;
  let currentLang = ctx.lang;
  const label = h('label', { class: 'control__label', for: id });
  const hint = h('p', { class: 'control__hint', id: `${id}-hint` });
  // a text area: a lattice of many moved points is a long text, wrapped rather than cut
  const input = h('textarea', {
    rows: 3, id, name: spec.name, class: 'control__text lattice__text', spellcheck: 'false', autocomplete: 'off',
    'aria-describedby': `${id}-hint ${id}-count`,
  });
  const error = h('span', { class: 'control__error', 'aria-live': 'polite' });
  const count = h('p', { class: 'lattice__count', id: `${id}-count`, 'aria-live': 'polite' });
  const reset = h('button', { type: 'button', class: 'button button--quiet lattice__reset', 'data-lattice-action': 'reset' });
  const row = h('div', { class: 'control__inputs' }, input, error);
  const element = h('div', { class: 'control control--lattice', 'data-param': spec.name }, label, hint, row, count, reset);

  const showCount = () => {
    const words = latticeWords[currentLang];
    const said = value.length === 0 ? words.none : value.length === 1 ? words.one : fill(words.many, { count: String(value.length) });
    // a polite live region speaks each write: only a new count is written
    if (count.textContent !== said) count.textContent = said;
    if (reset.disabled !== (value.length === 0)) reset.disabled = value.length === 0;
  };
  const show = () => {
    const text = kind.write(spec, value);
    if (input.value !== text && (document.activeElement !== input || input.getAttribute('aria-invalid') !== 'true')) input.value = text;
    showCount();
  };
  const clearError = () => {
    error.textContent = '';
    input.removeAttribute('aria-invalid');
  };

  const commitText = () => {
    const candidate = kind.read(spec, input.value.trim());
    const fitted = candidate === undefined ? null : kind.fit(spec, candidate);
    // unreadable as a whole: keep the last valid lattice and leave the text for the learner to fix
    if (fitted === null || (fitted.status === 'invalid' && fitted.value === spec.default && input.value.trim() !== '')) {
      error.textContent = latticeWords[currentLang].invalid;
      input.setAttribute('aria-invalid', 'true');
      return;
    }
    clearError();
    if (fitted.status !== 'ok') error.textContent = latticeWords[currentLang].partly;
    value = fitted.value;
    ctx.onChange(value);
    input.value = kind.write(spec, value);
    showCount();
  };
  input.addEventListener('change', commitText);
  // Enter commits, as in a one-line field (the text has no line breaks of its own)
  input.addEventListener('keydown', (e) => {
    if (e.key !== 'Enter') return;
    e.preventDefault();
    commitText();
  });
  input.addEventListener('blur', () => {
    if (input.getAttribute('aria-invalid') !== 'true') show();
  });
  reset.addEventListener('click', () => {
    clearError();
    value = kind.fit(spec, []).value;
    ctx.onChange(value);
    show();
  });

  const control: ParamControl<LatticeMoves> = {
    element,
    set(v) {
      value = v;
      show();
    },
    setLang(l) {
      currentLang = l;
      const words = latticeWords[l];
      label.textContent = spec.label[l];
      hint.textContent = words.hint;
      reset.textContent = words.reset;
      showCount();
    },
  };
  control.setLang(ctx.lang);
  control.set(ctx.initial);
  return control;
}
