// Typed numbers as a student writes them: read by value, never eval'd, and never a throw.
import { describe, expect, it } from 'vitest';
import fc from 'fast-check';
import { evaluateExpression } from '../../../../src/kit/answers/expression';

const value = (text: string) => {
  const r = evaluateExpression(text);
  return 'value' in r ? r.value : r.error;
};

describe('evaluateExpression', () => {
  it('reads what the issue lists, either decimal mark, and the usual ways of writing', () => {
    const cases: [string, number][] = [
      ['-0,5', -0.5], ['-0.5', -0.5], ['−0,5', -0.5], ['1/2', 0.5], ['√3/2', Math.sqrt(3) / 2], ['sqrt(3)/2', Math.sqrt(3) / 2],
      ['√(3)/2', Math.sqrt(3) / 2], ['-√3/2', -Math.sqrt(3) / 2], ['pi/6', Math.PI / 6], ['π/6', Math.PI / 6], ['PI/6', Math.PI / 6],
      ['cos(30°)', Math.cos(Math.PI / 6)], ['cos(30 °)', Math.cos(Math.PI / 6)], ['sin(pi/6)', Math.sin(Math.PI / 6)], ['sin (pi/2)', 1],
      ['2π', 2 * Math.PI], ['2 pi', 2 * Math.PI], ['2√3', 2 * Math.sqrt(3)], ['2(3+1)', 8], ['(1+2)(3)', 9], ['2×3', 6], ['2·3', 6], ['6÷4', 1.5], ['6:4', 1.5],
      ['2^-1', 0.5], ['2^3^2', 512], ['3²', 9], ['√2²', 2], ['1e3', 1000], ['2,5e-1', 0.25], ['1e−2', 0.01], ['0,5e2', 50], ['.5', 0.5],
      ['tan(45°)', Math.tan(Math.PI / 4)], ['acos(0)', Math.PI / 2], ['arctan(1)', Math.PI / 4], ['\u202f0,5\u00a0', 0.5], ['(1,5)', 1.5], ['((2))', 2],
      ['cos(30)', Math.cos(30)], ['cos(1,2)', Math.cos(1.2)], ['cos(1)(2)', 2 * Math.cos(1)],
    ];
    for (const [text, x] of cases) expect(value(text), text).toBeCloseTo(x, 12);
  });

  it('reads a minus before a power as mathematics does: −2² is −4, (−2)² is 4', () => {
    expect(value('-2^2')).toBe(-4);
    expect(value('−2²')).toBe(-4);
    expect(value('(-2)^2')).toBe(4);
    expect(value('--2^2')).toBe(4);
    expect(value('-(2)^2')).toBe(-4);
    expect(value('2*-3^2')).toBe(-18);
    expect(value('-cos(0)^2')).toBe(-1);
    expect(value('2^-3^2')).toBe(2 ** -9);
  });

  it('refuses, with a reason, what is no number: nothing, a list, thousands, names, code', () => {
    const refused: [string, string][] = [
      ['', 'empty'], ['  ', 'empty'], ['1,2,3', 'syntax'], ['1 000', 'syntax'], ['1.2.3', 'syntax'], ['()', 'syntax'], ['a.b', 'syntax'], ['[1]', 'syntax'],
      ['1?2:3', 'syntax'], ['"1"', 'syntax'], ['true', 'unknown'], ['x', 'unknown'], ['alert(1)', 'unknown'], ['constructor', 'unknown'], ['toString', 'unknown'],
      ['__proto__', 'unknown'], ['e', 'unknown'], ['cos(1, 2)', 'arguments'], ['cos()', 'arguments'], ['1/0', 'not-finite'], ['2^2000', 'not-finite'],
      ['sqrt(-1)', 'not-finite'], ['this', 'syntax'],
    ];
    for (const [text, error] of refused) expect(value(text), JSON.stringify(text)).toBe(error);
  });

  it('never throws and gives a finite number or a reason, whatever is typed', () => {
    const pieces = fc.constantFrom('1', '0,5', '.', ',', '-', '−', '+', '*', '/', '^', '(', ')', '√', '°', 'π', 'pi', 'cos', 'sin', 'e', ' ', '²', 'x', '[', '"', '`', '${', '\\', '__proto__');
    fc.assert(
      fc.property(fc.oneof(fc.string({ maxLength: 40 }), fc.array(pieces, { maxLength: 16 }).map((a) => a.join(''))), (text) => {
        const r = evaluateExpression(text);
        if ('value' in r) expect(Number.isFinite(r.value)).toBe(true);
        else expect(['empty', 'syntax', 'unknown', 'arguments', 'not-finite']).toContain(r.error);
      }),
      { numRuns: 3000 },
    );
  });

  // an independent reference: random expression trees, evaluated directly, printed as a student may write them
  type Tree = { n: number } | { op: '+' | '-' | '*' | '/'; a: Tree; b: Tree } | { neg: Tree } | { f: 'sin' | 'cos'; deg: boolean; a: Tree } | { sqrt: number };
  const tree: fc.Arbitrary<Tree> = fc.letrec<{ t: Tree }>((tie) => ({
    t: fc.oneof(
      { depthSize: 'small', withCrossShrink: true },
      fc.integer({ min: 0, max: 999 }).map((k) => ({ n: k / 100 })),
      fc.integer({ min: 0, max: 50 }).map((k) => ({ sqrt: k })),
      fc.record({ op: fc.constantFrom('+' as const, '-' as const, '*' as const, '/' as const), a: tie('t'), b: tie('t') }),
      fc.record({ neg: tie('t') }),
      fc.record({ f: fc.constantFrom('sin' as const, 'cos' as const), deg: fc.boolean(), a: tie('t') }),
    ),
  })).t;
  const evalTree = (t: Tree): number =>
    'n' in t ? t.n : 'sqrt' in t ? Math.sqrt(t.sqrt) : 'neg' in t ? -evalTree(t.neg) : 'f' in t ? Math[t.f](t.deg ? (evalTree(t.a) * Math.PI) / 180 : evalTree(t.a))
      : t.op === '+' ? evalTree(t.a) + evalTree(t.b) : t.op === '-' ? evalTree(t.a) - evalTree(t.b) : t.op === '*' ? evalTree(t.a) * evalTree(t.b) : evalTree(t.a) / evalTree(t.b);
  const print = (t: Tree, comma: boolean, times: string): string =>
    'n' in t ? (comma ? String(t.n).replace('.', ',') : String(t.n))
      : 'sqrt' in t ? `√${t.sqrt}`
        : 'neg' in t ? `(−${print(t.neg, comma, times)})`
          : 'f' in t ? (t.deg ? `${t.f}((${print(t.a, comma, times)})°)` : `${t.f}(${print(t.a, comma, times)})`)
            : `(${print(t.a, comma, times)} ${t.op === '*' ? times : t.op} ${print(t.b, comma, times)})`;

  it('gives the value of a random expression written with commas or points, × or *, degrees or radians', () => {
    fc.assert(
      fc.property(tree, fc.boolean(), fc.constantFrom('*', '×', '·'), (t, comma, times) => {
        const expected = evalTree(t);
        const r = evaluateExpression(print(t, comma, times));
        if (!Number.isFinite(expected)) expect('error' in r).toBe(true);
        else {
          expect('value' in r, print(t, comma, times)).toBe(true);
          if ('value' in r) expect(Math.abs(r.value - expected)).toBeLessThanOrEqual(1e-9 * Math.max(1, Math.abs(expected)));
        }
      }),
      { numRuns: 1000 },
    );
  });
});
