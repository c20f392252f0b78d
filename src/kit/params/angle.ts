/**
 * The angle kind: DEGREES in the URL and the controls (`?theta=30`), clamped or wrapped into
 * range. Values are held in these interface units; a lesson's compute converts with
 * `radians(deg)` (src/math works in radians).
 */
import { buildNumberControl } from '../dom/number-control';
import type { Label, ParamKind, SpecBase } from './kind';
import { scalarKind } from './numeric';
import { checked } from './registry';

/** An angle in DEGREES (in the URL and the controls); optionally wrapped instead of clamped. */
export interface AngleSpec<N extends string = string> extends SpecBase<N> {
  readonly kind: 'angle';
  readonly min: number;
  readonly max: number;
  readonly step: number;
  /** Out-of-range values wrap into [min, max] (modulo max − min) instead of being clamped. */
  readonly wrap: boolean;
  readonly default: number;
}

type AngleOptions = { min: number; max: number; step: number; default: number; wrap?: boolean };

/** The declaration as data, not yet checked (`angle()` checks it). */
export function angleSpec<N extends string>(name: N, label: Label, o: AngleOptions): AngleSpec<N> {
  return { kind: 'angle', name, label, min: o.min, max: o.max, step: o.step, wrap: o.wrap ?? false, default: o.default };
}

export const angleKind: ParamKind<AngleSpec> = {
  ...scalarKind<AngleSpec>((s) => ({ min: s.min, max: s.max, step: s.step, wrap: s.wrap })),
  control: (spec, ctx) => buildNumberControl({
    name: spec.name, label: spec.label, components: [null], shown: () => null, unit: '°',
    range: () => ({ min: spec.min, max: spec.max, step: spec.step }), fit: (v) => angleKind.fit(spec, v).value,
  }, ctx),
};

/**
 * An angle in degrees.
 * @example angle('theta', { fr: 'θ (azimut)', en: 'θ (azimuth)' }, { min: -180, max: 180, step: 1, default: 30, wrap: true })
 * @throws RangeError on an invalid declaration
 */
export function angle<N extends string>(name: N, label: Label, o: AngleOptions): AngleSpec<N> {
  return checked(angleKind, angleSpec(name, label, o));
}

/** Degrees to radians: deg / 180 · π (exact for 90, 180, 360…). */
export function radians(deg: number): number {
  return (deg / 180) * Math.PI;
}

/** Radians to degrees: rad / π · 180 (degrees(Math.PI) is exactly 180). */
export function degrees(rad: number): number {
  return (rad / Math.PI) * 180;
}
