// The layering of DESIGN.md ("One direction of dependency") as rules, checked by `npm run lint`:
//   src/math    -> nothing outside src/math
//   src/three   -> src/math, three
//   src/kit     -> src/math (plus its own styles; src/kit/build may use katex, markdown-it, typescript, vite, Node)
//   src/runtime -> src/kit, src/three, src/math, three, the lessons' scene modules
//   lessons/<a> -> src/kit, src/three, src/runtime, src/math, three, and never lessons/<b>
//   lessons/<a>/scene.ts -> never lessons/<a>/lesson.ts (both import lessons/<a>/model.ts)
// and no cycles. Type-only imports count (tsPreCompilationDeps): a type is a dependency too.
// Each rule lists what a layer MAY import, so a new kind of import has to be allowed on purpose.

/** A resolved path inside node_modules of one of these packages (its code or its @types). */
const pkg = (...names) => `^node_modules/(@types/)?(${names.join('|')})/`;

/** @type {import('dependency-cruiser').IConfiguration} */
module.exports = {
  forbidden: [
    {
      name: 'no-circular',
      severity: 'error',
      comment:
        'A cycle means two modules are one module in two files: cut it where the arrow points up the layers. No exception, ' +
        'not even through a type: what a lesson\'s page and worker share is in its model.ts, which imports neither.',
      from: { path: '^(src|lessons)/' },
      to: { circular: true },
    },
    {
      name: 'not-to-unresolvable',
      severity: 'error',
      comment:
        'An import the checker cannot resolve escapes every other rule. (virtual:scene-worker is the worker\'s address, made by vite.config.ts; ' +
        'virtual:lesson-scenes the worker\'s list of the built lessons\' scene modules, made by src/kit/build/lesson-scenes.ts.)',
      from: {},
      to: { couldNotResolve: true, pathNot: '^virtual:(scene-worker|lesson-scenes)$' },
    },
    {
      name: 'math-imports-nothing',
      severity: 'error',
      comment: 'src/math is pure: it runs in Node and in the worker, and imports nothing outside src/math.',
      from: { path: '^src/math/' },
      to: { pathNot: '^src/math/' },
    },
    {
      name: 'three-imports-math-and-three',
      severity: 'error',
      comment: 'src/three knows three.js and src/math, nothing of the kit, the runtime or the lessons.',
      from: { path: '^src/three/' },
      to: { pathNot: ['^src/(three|math)/', pkg('three')] },
    },
    {
      name: 'kit-imports-math',
      severity: 'error',
      comment:
        'The kit imports neither three.js, src/three nor src/runtime: the page entry hands it the viewport client. ' +
        'It may load its own styles and KaTeX\'s stylesheet; its typed answers (src/kit/answers) read expressions ' +
        'with jsep and draw seeded givens with pure-rand.',
      from: { path: '^src/kit/', pathNot: '^src/kit/build/' },
      to: { pathNot: ['^src/(kit|math)/', '^src/styles/[^/]+\\.css$', '^node_modules/katex/dist/[^/]+\\.css$', pkg('jsep', 'pure-rand')] },
    },
    {
      name: 'kit-build-imports-math-and-build-tools',
      severity: 'error',
      comment: 'src/kit/build runs at build time in Node: it may use katex, markdown-it, typescript, vite, fflate (the SCORM packages) and Node, never three or the runtime.',
      from: { path: '^src/kit/build/' },
      to: {
        pathNot: ['^src/(kit|math)/', pkg('katex', 'markdown-it[^/]*', 'typescript', 'vite', 'fflate')],
        dependencyTypesNot: ['core'],
      },
    },
    {
      name: 'runtime-imports-kit-three-math-scenes',
      severity: 'error',
      comment: 'src/runtime is the one place that knows the lessons\' scene modules; nothing else of a lesson.',
      from: { path: '^src/runtime/' },
      to: { pathNot: ['^src/(runtime|kit|three|math)/', '^lessons/[^/]+/scene\\.ts$', pkg('three'), '^virtual:(scene-worker|lesson-scenes)$'] },
    },
    {
      name: 'lesson-imports-kit-three-runtime-math',
      severity: 'error',
      comment: 'A lesson is built on src/kit, src/three, src/runtime, src/math and three.js; anything two lessons need goes there.',
      // imports between lessons are the next rule's business
      from: { path: '^lessons/' },
      to: { pathNot: ['^lessons/', '^src/(kit|three|runtime|math)/', pkg('three')] },
    },
    {
      name: 'lesson-never-imports-another-lesson',
      severity: 'error',
      comment: 'A lesson never imports another lesson: what two lessons share belongs in the kit or src/three.',
      from: { path: '^lessons/([^/]+)/' },
      to: { path: '^lessons/', pathNot: '^lessons/$1/' },
    },
    {
      name: 'scene-never-imports-lesson',
      severity: 'error',
      comment:
        'A scene (the worker\'s side) never imports its lesson.ts (the page\'s declaration: panels, ?tex formulas, exercises), ' +
        'not even a type: the model\'s types and compute are in the lesson\'s model.ts.',
      from: { path: '^lessons/[^/]+/scene\\.ts$' },
      // directly or through another file of the lesson
      to: { path: '^lessons/[^/]+/lesson\\.ts$', reachable: true },
    },
  ],
  options: {
    doNotFollow: { path: 'node_modules' },
    exclude: { path: '^(dist|test-output)/' },
    tsPreCompilationDeps: true,
    tsConfig: { fileName: 'tsconfig.json' },
    // node_modules is a symlink in some checkouts: name packages by where they are imported from
    preserveSymlinks: true,
    enhancedResolveOptions: {
      // resolve as Vite does, through package.json "exports" (three/addons/..., vite's types)
      exportsFields: ['exports'],
      conditionNames: ['import', 'types', 'browser', 'default'],
      mainFields: ['module', 'main', 'types', 'typings'],
      extensions: ['.ts', '.d.ts', '.js', '.mjs', '.cjs', '.json'],
    },
  },
};
