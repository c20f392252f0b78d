/**
 * Keeps the "Start from" choice and the four vector controls in step, in the page:
 * - picking a preset writes its U, V, N and origin into the vector fields;
 * - editing a vector selects the preset it now equals, or "your own";
 * - a URL naming a preset but no vectors (`?preset=skewed`) opens on that preset.
 * It drives the kit's own form controls (a `change` event on each number field, the way a
 * learner types a value), so the values go through the kit's validation, the URL and the model
 * exactly like any input. The kit has no hook for "one parameter sets others"; see the report.
 */
import type { Vec3 } from '../../src/math/types';
import { matchingPreset, PRESETS, type FrameValues, type PresetName } from './presets';

const VECTORS = ['U', 'V', 'N', 'origin'] as const;

export function syncPresets(root: ParentNode = document, query = location.search): void {
  const radios = [...root.querySelectorAll<HTMLInputElement>('input[type="radio"][name="preset"]')];
  const fields = (name: string) => [...root.querySelectorAll<HTMLInputElement>(`[data-param="${name}"] input[type="number"]`)];
  if (radios.length === 0 || VECTORS.some((v) => fields(v).length !== 3)) return;
  let applying = false;

  const current = (): FrameValues =>
    Object.fromEntries(VECTORS.map((v) => [v, fields(v).map((f) => Number(f.value)) as unknown as Vec3])) as unknown as FrameValues;
  const selected = () => radios.find((r) => r.checked)?.value ?? 'custom';

  const select = (value: string) => {
    const radio = radios.find((r) => r.value === value);
    if (!radio || radio.checked) return;
    applying = true;
    radio.checked = true;
    radio.dispatchEvent(new Event('change', { bubbles: true }));
    applying = false;
  };

  const apply = (name: PresetName) => {
    const preset = PRESETS[name];
    applying = true;
    for (const v of VECTORS) {
      fields(v).forEach((field, k) => {
        const x = String(preset[v][k]);
        if (field.value === x) return;
        field.value = x;
        field.dispatchEvent(new Event('change', { bubbles: true }));
      });
    }
    applying = false;
  };

  for (const radio of radios) {
    radio.addEventListener('change', () => {
      if (applying || !radio.checked || radio.value === 'custom') return;
      apply(radio.value as PresetName);
    });
  }
  for (const v of VECTORS) {
    const box = root.querySelector(`[data-param="${v}"]`)!;
    // bubbling: the kit's own listener on the field has already taken the new value
    const follow = () => {
      if (!applying) select(matchingPreset(current()) ?? 'custom');
    };
    box.addEventListener('input', follow);
    box.addEventListener('change', follow);
  }

  // The state the page opened with.
  const chosen = selected();
  if (chosen === 'custom' || matchingPreset(current()) === chosen) return;
  const q = new URLSearchParams(query);
  if (VECTORS.every((v) => !q.has(v))) apply(chosen as PresetName);
  else select(matchingPreset(current()) ?? 'custom');
}
