// Finds, in a lesson's source, the ways a lesson could work around the kit instead of through its
// store: dispatching synthetic DOM events (`dispatchEvent`, `new Event(…)`, `.click()`), and
// querying, watching or reaching into the page's DOM, which is the kit's (`document.querySelector…`,
// `getElement…`, `MutationObserver`, any `document.x` but making elements). A page part gets
// what it needs from its context, and holds the elements it built itself.
// Read from the TypeScript syntax tree, so comments and strings never count and a split line does.
import ts from 'typescript';

/** One place a lesson reaches the kit's DOM: where, what was found, and the code itself. */
export interface KitDomUse {
  readonly file: string;
  /** 1-based, as editors show them. */
  readonly line: number;
  readonly column: number;
  /** What was found, e.g. `document.querySelector` or `new Event`. */
  readonly found: string;
  /** Why it is not allowed, in a few words. */
  readonly why: string;
  /** The expression as written (first line, shortened). */
  readonly code: string;
}

// DOM event constructors: `new X(...)` makes a synthetic event whatever is done with it next
const EVENT_CONSTRUCTORS = new Set([
  'Event', 'CustomEvent', 'UIEvent', 'InputEvent', 'MouseEvent', 'PointerEvent', 'KeyboardEvent',
  'FocusEvent', 'WheelEvent', 'TouchEvent', 'DragEvent', 'CompositionEvent', 'ClipboardEvent',
]);
const QUERY_METHODS = new Set(['querySelector', 'querySelectorAll', 'getElementById']);
const isQueryMethod = (name: string) => QUERY_METHODS.has(name) || name.startsWith('getElementsBy');
// What a page part may do with the page's document: make its own elements (and add a <style>
// to the head). Any other member reaches into the page, which is the kit's.
const OWN_DOM = new Set([
  'createElement', 'createElementNS', 'createTextNode', 'createDocumentFragment', 'createComment', 'head',
]);
// the objects `document` hangs off: `window.document` is `document`
const GLOBAL_OBJECTS = new Set(['window', 'globalThis', 'self']);

/** The name a callee ends with: `Event` for `new Event()`, `click` for `a.b?.click()`. */
function calleeName(e: ts.Expression): string | null {
  if (ts.isIdentifier(e)) return e.text;
  if (ts.isPropertyAccessExpression(e)) return e.name.text;
  return null;
}

/** The outermost node that is still the same object as `e`: through `(e)`, `e!`, `e as T`. */
function outermost(e: ts.Node): ts.Node {
  const p = e.parent;
  const same =
    ts.isParenthesizedExpression(p) || ts.isNonNullExpression(p) || ts.isAsExpression(p) || ts.isSatisfiesExpression(p);
  return same ? outermost(p) : e;
}

/** True where this node is the page's document as a value: `document`, `window.document`. */
function isDocument(node: ts.Node): boolean {
  if (ts.isIdentifier(node)) {
    if (node.text !== 'document') return false;
    const p = node.parent;
    // not a member name (`a.document`, `{ document: 1 }`), a declaration, or a type
    if (ts.isPropertyAccessExpression(p) && p.name === node) return false;
    if ((ts.isPropertyAssignment(p) || ts.isVariableDeclaration(p) || ts.isParameter(p)) && p.name === node) return false;
    return !ts.isTypeQueryNode(p) && !ts.isQualifiedName(p);
  }
  return (
    ts.isPropertyAccessExpression(node) &&
    node.name.text === 'document' &&
    ts.isIdentifier(node.expression) &&
    GLOBAL_OBJECTS.has(node.expression.text)
  );
}

/** Every synthetic DOM event and every use of the page's DOM in one source file, in source order. */
export function findKitDomUses(file: string, text: string): KitDomUse[] {
  const kind = /\.[cm]?js$/.test(file) ? ts.ScriptKind.JS : file.endsWith('x') ? ts.ScriptKind.TSX : ts.ScriptKind.TS;
  const source = ts.createSourceFile(file, text, ts.ScriptTarget.Latest, true, kind);
  const uses: KitDomUse[] = [];
  // `shown` is the code quoted in the message: the whole call where the node is its callee
  const report = (node: ts.Node, found: string, why: string, shown: ts.Node = node) => {
    const { line, character } = source.getLineAndCharacterOfPosition(node.getStart(source));
    const first = shown.getText(source).split('\n')[0]!;
    uses.push({ file, line: line + 1, column: character + 1, found, why, code: first.length > 100 ? first.slice(0, 99) + '…' : first });
  };

  // `document.querySelector(…)` is reported at `document`, quoting the whole call
  const visitDocument = (node: ts.Node) => {
    const outer = outermost(node);
    const member = ts.isPropertyAccessExpression(outer.parent) && outer.parent.expression === outer ? outer.parent : null;
    if (member === null) {
      if (!ts.isTypeOfExpression(outer.parent)) report(node, 'document', "hands the page on, to be queried elsewhere", outer.parent);
      return;
    }
    const name = member.name.text;
    if (OWN_DOM.has(name)) return;
    // `document.body.querySelector(…)` is a query of the page, like `document.querySelector(…)`
    const next = ts.isPropertyAccessExpression(member.parent) && member.parent.expression === member ? member.parent : null;
    const query = isQueryMethod(name) ? member : next !== null && isQueryMethod(next.name.text) ? next : null;
    const end = query ?? member;
    const call = ts.isCallExpression(end.parent) && end.parent.expression === end ? end.parent : end;
    if (query !== null) report(node, `document.${query.name.text}`, "queries the page's DOM", call);
    else report(node, `document.${name}`, "reaches into the page's DOM", call);
  };

  const visit = (node: ts.Node): void => {
    if (ts.isCallExpression(node)) {
      const name = calleeName(node.expression);
      if (name === 'dispatchEvent') report(node, 'dispatchEvent', 'dispatches a DOM event');
      else if (name === 'click' && ts.isPropertyAccessExpression(node.expression) && node.arguments.length === 0)
        report(node, '.click()', 'a synthetic click');
    } else if (ts.isNewExpression(node)) {
      const name = calleeName(node.expression);
      if (name !== null && EVENT_CONSTRUCTORS.has(name)) report(node, `new ${name}`, 'makes a synthetic DOM event');
      else if (name === 'MutationObserver') report(node, 'new MutationObserver', "watches the page's DOM");
    } else if (isDocument(node)) {
      visitDocument(node);
      return; // `window.document` is reported once, not again for its `document`
    }
    ts.forEachChild(node, visit);
  };
  visit(source);
  return uses;
}

/** `lessons/x/main.ts:12:3  document.querySelector (queries the page's DOM): document.querySelector('.a')` */
export function formatKitDomUse(u: KitDomUse): string {
  return `${u.file}:${u.line}:${u.column}  ${u.found} (${u.why}): ${u.code}`;
}
