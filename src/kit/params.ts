/**
 * Lesson parameters: declared as data, validated, and mapped to and from the URL query. This is
 * the facade lessons and tests import; it only re-exports. Each kind is one module under params/
 * (its declaration, builder, reading, fitting, writing, labels, options and control); the URL
 * rules are params/query.ts, the values' params/values.ts, the registry params/registry.ts.
 * How to add a kind: params/README.md.
 *
 * Units: values are held in INTERFACE units, the numbers the URL and the controls hold —
 * degrees for angles (`?theta=30`). A lesson's compute converts with `radians(deg)`.
 * A bad declaration (default out of range, step ≤ 0, a reserved name) is a programming error and
 * throws when the lesson is loaded.
 *
 * The builders of the kinds only some lessons use, `chain()` and `lattice()`, are not re-exported:
 * a lesson imports them from their module (params/chain.ts, params/lattice.ts), so only its page
 * holds that kind's control.
 */
export type { Label } from './params/kind';
export type { ParamSpec, ParamValue, ParamValues, ValueOf } from './params/kinds';
export { checked, RESERVED_NAMES } from './params/registry';
export { clampValue, defaults, isDefault, paramOptions, paramToString, sameParamValue } from './params/values';
export { parseKitOptions, parseParam, parseParams, serializeParams, type Notice, type ParsedParams } from './params/query';

export { angle, degrees, radians, type AngleSpec } from './params/angle';
export { length, type LengthSpec } from './params/length';
export { number, type NumberSpec } from './params/number';
export { integer, type IntegerSpec } from './params/integer';
export { choice, type ChoiceOption, type ChoiceSpec } from './params/choice';
export { vec3, type Vec3Spec } from './params/vec3';
export { quaternion, type QuaternionSpec } from './params/quaternion';
export { chainOp, type ChainField, type ChainOp, type ChainSpec, type ChainStep } from './params/chain-spec';
export { latticeMoveAt, withLatticeMove, type LatticeMove, type LatticeMoves, type LatticeSpec } from './params/lattice-spec';
