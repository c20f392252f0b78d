// The registry (src/kit/params/registry.ts): `checked` registers a kind's module, validates a
// declaration by the kind's own rules and prints its labels through the kind's `labels` hook;
// `kindOf` finds the module again. And the shape of the recipe (src/kit/params/README.md): the
// registry imports no kind, and the facade only re-exports.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import ts from 'typescript';
import { describe, expect, it } from 'vitest';
import { checked, kindOf, RESERVED_NAMES } from '../../../../src/kit/params/registry';
import type { Label, ParamKind, SpecBase } from '../../../../src/kit/params/kind';
import { clampValue, paramOptions, parseParam, serializeParams, type ParamSpec } from '../../../../src/kit/params';

const root = resolve(import.meta.dirname, '../../../..');
const source = (path: string) => ts.createSourceFile(path, readFileSync(resolve(root, path), 'utf8'), ts.ScriptTarget.Latest);
const importsOf = (path: string) =>
  source(path).statements.flatMap((s) =>
    (ts.isImportDeclaration(s) || ts.isExportDeclaration(s)) && s.moduleSpecifier && ts.isStringLiteral(s.moduleSpecifier) ? [s.moduleSpecifier.text] : []);

// A kind of this test's own: a pair of words, `a-b` in the URL, each word's label printed too.
interface PairSpec extends SpecBase<string> {
  readonly kind: 'test-pair';
  readonly words: readonly { readonly value: string; readonly label: Label }[];
  readonly default: readonly [string, string];
}
const words = (spec: PairSpec) => spec.words.map((w) => w.value);
const pairKind: ParamKind<PairSpec> = {
  check: (spec) => (spec.words.length >= 2 ? null : 'a pair needs two words to pick from'),
  read: (_spec, text) => text.split('-'),
  fit: (spec, v) =>
    Array.isArray(v) && v.length === 2 && v.every((w) => words(spec).includes(w as string))
      ? { value: [v[0], v[1]] as [string, string], status: 'ok' }
      : { value: spec.default, status: 'invalid' },
  write: (_spec, v) => v.join('-'),
  same: (a, b) => Array.isArray(a) && Array.isArray(b) && a[0] === b[0] && a[1] === b[1],
  labels: (spec, print) => ({ ...spec, words: spec.words.map((w) => ({ ...w, label: print(w.label) })) }),
  control: () => {
    throw new Error('no control in Node');
  },
};
const pairSpec = (name: string, def: readonly [string, string], n = 2): PairSpec => ({
  kind: 'test-pair', name, label: { fr: 'paire : deux mots', en: 'pair: two words' }, default: def,
  words: ['up', 'down', 'left'].slice(0, n).map((value) => ({ value, label: { fr: `vers l'${value} !`, en: value } })),
});

describe('checked and kindOf', () => {
  it('registers the kind, so every function of the facade asks it', () => {
    const pair = checked(pairKind, pairSpec('pair', ['up', 'down']));
    expect(kindOf(pair)).toBe(pairKind);
    const spec = pair as unknown as ParamSpec;
    expect(parseParam(spec, 'down-up')).toEqual({ value: ['down', 'up'], notice: null });
    expect(parseParam(spec, 'up-sideways').notice).toMatchObject({ kind: 'invalid', used: 'up-down' });
    expect(clampValue(spec, ['x'] as never)).toEqual(['up', 'down']);
    expect(serializeParams([spec], { pair: ['down', 'down'] } as never)).toBe('pair=down-down');
    expect(paramOptions(spec)).toEqual([]); // no `options` hook: nothing to pick steps from
  });

  it('prints the label and, through the kind’s hook, every label it shows; freezes the declaration', () => {
    const pair = checked(pairKind, pairSpec('pair', ['up', 'down']));
    expect(pair.label.fr).toBe('paire\u202f: deux mots');
    expect(pair.words.map((w) => w.label.fr)).toEqual(['vers l’up\u202f!', 'vers l’down\u202f!']);
    expect(pair.words.map((w) => w.label.en)).toEqual(['up', 'down']);
    expect(Object.isFrozen(pair)).toBe(true);
  });

  it('refuses a bad name, a reserved one, what the kind refuses, and a default the kind does not keep', () => {
    expect(() => checked(pairKind, pairSpec('2x', ['up', 'down']))).toThrow("parameter '2x': a name is a letter then letters, digits or _");
    for (const name of RESERVED_NAMES) expect(() => checked(pairKind, pairSpec(name, ['up', 'down']))).toThrow(/reserved by the kit/);
    expect(() => checked(pairKind, pairSpec('p', ['up', 'up'], 1))).toThrow("parameter 'p': a pair needs two words to pick from");
    expect(() => checked(pairKind, pairSpec('p', ['up', 'left']))).toThrow("parameter 'p': default up-left is not a valid value");
  });

  it('names the declaration when its kind was never registered', () => {
    expect(() => kindOf({ kind: 'nowhere', name: 'n', label: { fr: 'n', en: 'n' }, default: 0 })).toThrow("parameter 'n': unknown kind 'nowhere'");
  });
});

describe('the recipe’s shape', () => {
  it('the registry, the kind interface and the numeric helpers import no kind’s module', () => {
    for (const file of ['registry.ts', 'kind.ts', 'numeric.ts', 'values.ts', 'query.ts']) {
      const kinds = importsOf(`src/kit/params/${file}`).filter((m) => !['./kind', './registry', './kinds', './numeric'].includes(m) && m.startsWith('./'));
      expect(kinds, file).toEqual([]);
    }
  });

  it('the facade (src/kit/params.ts) only re-exports', () => {
    const statements = source('src/kit/params.ts').statements;
    expect(statements.length).toBeGreaterThan(5);
    for (const s of statements) expect(ts.isExportDeclaration(s) && s.moduleSpecifier !== undefined, s.getText(source('src/kit/params.ts'))).toBe(true);
  });

  it('every kind of ParamSpec (params/kinds.ts) has its module, whose builder checks its declarations', () => {
    const kinds = importsOf('src/kit/params/kinds.ts').map((m) => m.replace(/^\.\//, '').replace(/-spec$/, ''));
    expect(kinds).toEqual(expect.arrayContaining(['angle', 'length', 'number', 'integer', 'choice', 'vec3', 'quaternion', 'chain', 'lattice']));
    for (const kind of kinds) {
      const text = readFileSync(resolve(root, `src/kit/params/${kind}.ts`), 'utf8');
      expect(text, kind).toMatch(new RegExp(`export function ${kind}<[^]*?return checked\\(${kind}Kind, `));
    }
  });
});
