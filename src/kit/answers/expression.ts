/**
 * What a student types as a number (issue 21, "Answer kinds"): `-0,5` or `-0.5`, `1/2`, `√3/2`
 * or `sqrt(3)/2`, `pi/6` or `π/6`, `2π`, `cos(30°)`, `sin(pi/6)`, `2^-1`, `x²`. Parsed by jsep
 * (a small, well-kept expression parser) and evaluated by a walker that knows only numbers,
 * + − × / ^, √, π, the degree sign and the trigonometric functions: never `eval`, no names of
 * the page, no properties, no calls but the six functions. Pure: no DOM.
 *
 * Before jsep reads it, the text is written the way jsep reads (`rewrite`): a decimal comma
 * between two digits is a point; `√` applies to the number or name right after it (`√3/2` is
 * (√3)/2, as written under a radical); `°` multiplies by π/180, so `cos(30°)` is cos(π/6) and
 * `cos(30)` is the cosine of 30 radians (the 'degrees' mistake, answers/mistakes.ts, names it);
 * a number written against a name, a radical or a parenthesis multiplies it (`2π`, `2√3`); the
 * minus sign U+2212, as the page prints it, is a minus.
 *
 * Trap: jsep binds a prefix minus tighter than any operator, so its tree for `-2^2` is (−2)², not
 * −(2²) as mathematics reads it, and it drops parentheses, so `(-2)^2` gives the same tree. So a
 * parenthesis that groups (not a call's) is written as a call of GROUP, the identity: a power
 * whose base is still a bare prefix minus was then written without parentheses, and is read as
 * −(2²).
 */
import jsep from 'jsep';

// jsep's operators are static: the set of this module, set once at load (no other module uses jsep).
jsep.removeAllBinaryOps();
jsep.removeAllUnaryOps();
jsep.removeAllLiterals();
for (const op of ['+', '-']) jsep.addBinaryOp(op, 9);
for (const op of ['*', '/', '\u00d7', '\u00b7', '\u22c5', '\u00f7', ':']) jsep.addBinaryOp(op, 10);
jsep.addBinaryOp('^', 11, true);
for (const op of ['-', '+']) jsep.addUnaryOp(op);

/** Why a text is not a number. `name` is the unknown name or function, for the message. */
export type ExpressionError =
  | { readonly error: 'empty' }
  | { readonly error: 'syntax' }
  | { readonly error: 'unknown'; readonly name: string }
  | { readonly error: 'arguments'; readonly name: string }
  | { readonly error: 'not-finite' };

export type ExpressionResult = { readonly value: number } | ExpressionError;

const FUNCTIONS: Readonly<Record<string, (x: number) => number>> = {
  sin: Math.sin,
  cos: Math.cos,
  tan: Math.tan,
  tg: Math.tan,
  asin: Math.asin,
  arcsin: Math.asin,
  acos: Math.acos,
  arccos: Math.acos,
  atan: Math.atan,
  arctan: Math.atan,
  sqrt: Math.sqrt,
  racine: Math.sqrt,
};

const CONSTANTS: Readonly<Record<string, number>> = { pi: Math.PI, '\u03c0': Math.PI, '\u00b0': Math.PI / 180 };

const SUPERSCRIPT: Readonly<Record<string, string>> = { '\u00b2': '^2', '\u00b3': '^3' };

/** The identity, as a name: what a grouping parenthesis is written as (see the header's trap). */
const GROUP = '\u2061';

// a number as written: digits with an optional decimal mark (already a point) and exponent
const NUMBER = String.raw`\d+(?:\.\d*)?(?:[eE][+\-]?\d+)?|\.\d+`;

/**
 * The text as jsep reads it (see the header): decimal commas, superscripts, `√`, `°`, the
 * multiplication a number written against a name or a parenthesis means. Exported for its tests.
 */
export function rewrite(text: string): string {
  let t = text.replace(/[\u00a0\u202f\u2009]/g, ' ').replace(/\u2212/g, '-').trim();
  t = t.replace(/(?<=\d),(?=\d)/g, '.');
  t = t.replace(/[\u00b2\u00b3]/g, (c) => SUPERSCRIPT[c] ?? c);
  t = t.replace(/\s*\u00b0/g, '*\u00b0');
  // √ then a number or a name (not a call: `√(…)` is handled below), as under a radical
  t = t.replace(new RegExp(String.raw`\u221a\s*(${NUMBER}|[A-Za-z\u03c0]+(?![A-Za-z\u03c0(]))`, 'g'), 'sqrt($1)');
  t = t.replace(/\u221a\s*(?=\()/g, 'sqrt');
  // 2π, 2pi, 2sqrt(3), 2(1+x), (1+x)(2), )π: a product written without its sign
  // (the number is never cut short: `1e3` stays one number, not 1 × e3)
  t = t.replace(new RegExp(String.raw`(${NUMBER})(?![\d.]|[eE][+\-]?\d)\s*(?=[A-Za-z\u03c0(])`, 'g'), '$1*');
  t = t.replace(/\)\s*(?=[\dA-Za-z\u03c0(.])/g, ')*');
  // a call's parenthesis follows its name; any other one groups
  t = t.replace(/([A-Za-z]+)\s+\(/g, '$1(');
  t = t.replace(/(?<![A-Za-z0-9_])\(/g, `${GROUP}(`);
  return t;
}

/**
 * The value of what a student typed.
 * @param text the field's text
 * @returns `{ value }`, finite; or why it is not a number (`error`), never a throw
 */
export function evaluateExpression(text: string): ExpressionResult {
  const source = rewrite(text);
  if (source === '') return { error: 'empty' };
  let tree: jsep.Expression;
  try {
    tree = jsep(source);
  } catch {
    return { error: 'syntax' };
  }
  try {
    const value = walk(tree);
    return Number.isFinite(value) ? { value } : { error: 'not-finite' };
  } catch (e) {
    if (e instanceof Refused) return e.reason;
    throw e;
  }
}

class Refused extends Error {
  constructor(readonly reason: ExpressionError) {
    super(reason.error);
  }
}

function walk(node: jsep.Expression): number {
  switch (node.type) {
    case 'Literal': {
      const v = (node as jsep.Literal).value;
      if (typeof v !== 'number') throw new Refused({ error: 'syntax' });
      return v;
    }
    case 'Identifier': {
      const name = (node as jsep.Identifier).name;
      const c = Object.hasOwn(CONSTANTS, name.toLowerCase()) ? CONSTANTS[name.toLowerCase()] : undefined;
      if (c === undefined) throw new Refused({ error: 'unknown', name });
      return c;
    }
    case 'UnaryExpression': {
      const u = node as jsep.UnaryExpression;
      const x = walk(u.argument);
      return u.operator === '+' ? x : -x;
    }
    case 'BinaryExpression': {
      const b = node as jsep.BinaryExpression;
      if (b.operator === '^' && b.left.type === 'UnaryExpression') {
        // −a^b written without parentheses: −(a^b) (the header's trap)
        const u = b.left as jsep.UnaryExpression;
        return walk({ ...u, argument: { ...b, left: u.argument } } as jsep.UnaryExpression);
      }
      const x = walk(b.left);
      const y = walk(b.right);
      switch (b.operator) {
        case '+':
          return x + y;
        case '-':
          return x - y;
        case '^':
          return x ** y;
        case '/':
        case '\u00f7':
        case ':':
          return x / y;
        default:
          return x * y;
      }
    }
    case 'CallExpression': {
      const call = node as jsep.CallExpression;
      if (call.callee.type !== 'Identifier') throw new Refused({ error: 'syntax' });
      const name = (call.callee as jsep.Identifier).name;
      if (name === GROUP) {
        if (call.arguments.length !== 1) throw new Refused({ error: 'syntax' });
        return walk(call.arguments[0]!);
      }
      const f = Object.hasOwn(FUNCTIONS, name.toLowerCase()) ? FUNCTIONS[name.toLowerCase()] : undefined;
      if (f === undefined) throw new Refused({ error: 'unknown', name });
      if (call.arguments.length !== 1) throw new Refused({ error: 'arguments', name });
      return f(walk(call.arguments[0]!));
    }
    default:
      // Compound (`1 000`, `1,2,3`), members, arrays, conditionals: not a number as a student writes it
      throw new Refused({ error: 'syntax' });
  }
}
