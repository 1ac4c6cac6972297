// Builds the npm package `ballcurve` into wasm/pkg/. The package has two modules, each its
// own .wasm: `ballcurve` (the curves, their geometry, batch evaluation) and `ballcurve/fit`
// (the same API plus fitting and splines: the wrapper's feature `fit`), so that a page that
// only draws and measures curves does not download the fitting code. Steps 1–3 run for each:
//
//   1. cargo build -p ballcurve-wasm --target wasm32-unknown-unknown --release [--features fit]
//   2. wasm-bindgen (the pinned CLI 0.2.130) for two targets, --typescript --weak-refs:
//        pkg/web/  --target web     ES module + init; browsers (<script type="module">,
//                                   Vite and other bundlers) and the Node ESM entry
//        pkg/cjs/  --target nodejs  CommonJS, for require('ballcurve')
//      then every object pointer passed to the wasm is checked in JavaScript (guardFreed),
//      and the geometry glue (scripts/glue.js) is appended
//   3. npm binaryen's wasm-opt -O3 on each .wasm (never Debian's binaryen)
//   4. pkg/node.js and pkg/node-fit.js (Node ESM entries: the web builds initialised
//      synchronously from the bytes), pkg/cjs/package.json, pkg/package.json, pkg/README.md
//   5. prints the .wasm sizes, raw and gzipped; fails over each module's ceiling (main: 85 KiB
//      gzipped, 203 KiB raw; fit: 117 KiB gzipped, 280 KiB raw)
//
// Usage: node scripts/build.mjs   (or `npm run build` in wasm/);
//        BALLCURVE_WASM_OPT_LEVEL=s npm run build   for a smaller, slower .wasm;
//        BALLCURVE_WASM_OUT=DIR   builds the package into DIR instead of wasm/pkg (emptied
//        first; `cargo xtask bench-compare` builds its scalar and simd128 packages so)

import { execFileSync } from 'node:child_process';
import { copyFileSync, mkdirSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { dirname, join, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';

const WASM_BINDGEN_VERSION = '0.2.130';
const here = dirname(fileURLToPath(import.meta.url));
const crateDir = join(here, '..');
const pkgDir = process.env.BALLCURVE_WASM_OUT ? resolve(process.env.BALLCURVE_WASM_OUT) : join(crateDir, 'pkg');
// The two modules: output name and the wrapper's cargo features.
const modules = [
  { outName: 'ballcurve', features: [] },
  { outName: 'ballcurve_fit', features: ['fit'] },
];

function run(cmd, args, opts = {}) {
  console.error(`$ ${cmd} ${args.join(' ')}`);
  return execFileSync(cmd, args, { cwd: crateDir, stdio: ['ignore', 'pipe', 'inherit'], ...opts });
}

// wasm-bindgen refuses Wasm built against another version; fail early with a clear message.
const bindgenVersion = run('wasm-bindgen', ['--version']).toString().trim();
if (!bindgenVersion.endsWith(` ${WASM_BINDGEN_VERSION}`)) {
  throw new Error(`need wasm-bindgen ${WASM_BINDGEN_VERSION} on PATH, found "${bindgenVersion}"`);
}

const meta = JSON.parse(
  run('cargo', ['metadata', '--format-version', '1', '--no-deps']).toString(),
);
const crate = meta.packages.find((p) => p.name === 'ballcurve-wasm');
const core = meta.packages.find((p) => p.name === 'ballcurve');
if (!crate || !core) throw new Error('cargo metadata lists no ballcurve-wasm / ballcurve package');

// Optional size-for-speed trade: BALLCURVE_WASM_OPT_LEVEL=s (or z) builds the wasm with that
// opt-level (smaller, but evalMany is markedly slower); default: the release profile (3).
// panic = "abort": the wrapper never panics on any input (every export returns Result), so
// the unwinding and panic-message machinery is dead weight in the .wasm.
// -inline-threshold=25 (LLVM's default at opt-level 3: 250) keeps opt-level 3 but stops LLVM
// from inlining every cold core function (constructors, conversions, splitting) into each
// export: 17 KiB smaller. -unroll-runtime=false: no partial unrolling of loops with a run-time
// trip count (the batch kernel's degree loops): 5 KiB smaller, evalMany as fast. The hot loops are #[inline(always)]/small and still inlined;
// evalMany is as fast as with the default threshold (same-run comparison, branch wasmsize).
const cargoEnv = {
  ...process.env,
  CARGO_PROFILE_RELEASE_PANIC: 'abort',
  RUSTFLAGS: [process.env.RUSTFLAGS, '-C llvm-args=-inline-threshold=25', '-C llvm-args=-unroll-runtime=false'].filter(Boolean).join(' '),
};
const optLevel = process.env.BALLCURVE_WASM_OPT_LEVEL;
if (optLevel) {
  if (!['0', '1', '2', '3', 's', 'z'].includes(optLevel)) {
    throw new Error(`BALLCURVE_WASM_OPT_LEVEL must be one of 0 1 2 3 s z, got "${optLevel}"`);
  }
  cargoEnv.CARGO_PROFILE_RELEASE_OPT_LEVEL = optLevel;
}
// wasm SIMD (simd128; Node >= 16.4 and every current browser): the batch kernel of evalMany
// runs on f64x2 lanes. On by default (faster: wasm/README.md, "Performance");
// BALLCURVE_WASM_SIMD=0 builds the scalar .wasm for engines without SIMD.
const simd = process.env.BALLCURVE_WASM_SIMD !== '0';
if (simd) {
  cargoEnv.RUSTFLAGS = `${cargoEnv.RUSTFLAGS} -C target-feature=+simd128`;
}
// The core crate at the release profile's opt-level 3 like the wrapper. (Built at "z" it was
// 3.6 KiB smaller before the geometry; with the geometry, whose root finder, nearest-point and
// intersection searches are the core's own code, "z" is 4.2 KB raw but only 0.15 KB gzipped
// smaller, and project, intersectLine, intersect, inflections and the sextic's
// selfIntersections took 1.1–1.7× their time at opt-level 3: wasm/README.md, "Size".)
function cargoBuild(features) {
  run('cargo', [
    'build',
    '-p', 'ballcurve-wasm', '--target', 'wasm32-unknown-unknown', '--release',
    ...(features.length > 0 ? ['--features', features.join(',')] : []),
  ], {
    stdio: ['ignore', 'inherit', 'inherit'],
    env: cargoEnv,
  });
  return join(meta.target_directory, 'wasm32-unknown-unknown', 'release', 'ballcurve_wasm.wasm');
}

rmSync(pkgDir, { recursive: true, force: true });
mkdirSync(pkgDir, { recursive: true });

const wasmOpt = join(crateDir, 'node_modules', '.bin', 'wasm-opt');
// The features rustc enables by default for wasm32-unknown-unknown; wasm-opt must accept them.
const features = [
  '--enable-bulk-memory',
  '--enable-mutable-globals',
  '--enable-nontrapping-float-to-int',
  '--enable-sign-ext',
  '--enable-reference-types',
  '--enable-multivalue',
  ...(simd ? ['--enable-simd'] : []),
];

// A freed object (or a foreign `this`) must throw in JavaScript, before the call enters the
// wasm: wasm-bindgen passes its pointer 0 to the export, whose shim throws from inside the
// wasm ("null pointer passed to rust") without restoring the wasm stack pointer, and after
// some ten thousand such calls the module traps. So every object pointer passed to an export
// (`wasm.f(this.__wbg_ptr, …)`, `samples.__wbg_ptr`) goes through `__wbg_live`, which throws
// a TypeError naming it for 0 or a non-number.
const LIVE = `
function __wbg_live(obj, name) {
    const ptr = obj.__wbg_ptr;
    if (typeof ptr !== 'number' || ptr === 0) {
        const what = name === 'this' ? \`this \${typeof obj?.constructor?.name === 'string' ? obj.constructor.name : 'object'}\` : name;
        throw new TypeError(\`\${what} has been freed (free() was called) or is not an object of this package\`);
    }
    return ptr;
}
`;
// The geometry glue (scripts/glue.js): bbox, project and intersectLine read their results
// from the wasm's scratch buffer. Appended to each generated module.
const GLUE = readFileSync(join(here, 'glue.js'), 'utf8');

function guardFreed(file) {
  let count = 0;
  const text = readFileSync(file, 'utf8').replace(/\bwasm\.(\w+)\(([^()]*)\)/g, (call, name, args) => {
    const guarded = args.replace(/\b(\w+)\.__wbg_ptr\b/g, (_, who) => {
      count++;
      return `__wbg_live(${who}, '${who}')`;
    });
    return `wasm.${name}(${guarded})`;
  });
  if (count === 0) throw new Error(`${file}: no object pointers found to guard (wasm-bindgen output changed?)`);
  writeFileSync(file, `${text}${LIVE}\n${GLUE}`);
}

const sizes = [];
for (const { outName, features: cargoFeatures } of modules) {
  // Each module's wasm-bindgen runs right after its cargo build (both builds write the same file).
  const input = cargoBuild(cargoFeatures);
  for (const [dir, target] of [['web', 'web'], ['cjs', 'nodejs']]) {
    const outDir = join(pkgDir, dir);
    run('wasm-bindgen', [
      '--target', target, '--out-dir', outDir, '--out-name', outName,
      '--typescript', '--weak-refs', input,
    ]);
    guardFreed(join(outDir, `${outName}.js`));
    const wasm = join(outDir, `${outName}_bg.wasm`);
    // --merge-similar-functions: one body for functions differing only in constants (the
    // 2D/3D and alpha/beta copies of cold code); --converge: repeat until no further gain.
    run(wasmOpt, [
      '-O3', '--merge-similar-functions', '--converge', '--strip-producers', '--strip-target-features',
      ...features, wasm, '-o', wasm,
    ]);
    const bytes = readFileSync(wasm);
    sizes.push({ module: outName, file: `pkg/${dir}/${outName}_bg.wasm`, raw: bytes.length, gzip: gzipSync(bytes, { level: 9 }).length });
  }
}

// The nodejs target is CommonJS; the package is "type": "module".
writeFileSync(join(pkgDir, 'cjs', 'package.json'), `${JSON.stringify({ type: 'commonjs' }, null, 2)}\n`);

function nodeEntry(file, outName, what) {
  writeFileSync(
    join(pkgDir, file),
    `// Node entry of \`${what}\` (ES module): the web build, initialised synchronously from the
// .wasm file next to it, so \`import { AlphaCurve } from '${what}'\` needs no init call.
// \`init()\` and \`initSync()\` are re-exported and return at once (already initialised).
import { readFileSync } from 'node:fs';
import { initSync } from './web/${outName}.js';

initSync({ module: readFileSync(new URL('./web/${outName}_bg.wasm', import.meta.url)) });

export * from './web/${outName}.js';
export { default } from './web/${outName}.js';
`,
  );
}
nodeEntry('node.js', 'ballcurve', 'ballcurve');
nodeEntry('node-fit.js', 'ballcurve_fit', 'ballcurve/fit');

const webTypes = './web/ballcurve.d.ts';
const fitTypes = './web/ballcurve_fit.d.ts';
const pkgJson = {
  name: 'ballcurve',
  version: crate.version,
  description:
    'Generalized Ball curves with shape parameters (Tu & Yan 2022) in WebAssembly: alpha-B and beta-B sextic curves, Bezier, Said-Ball and Wang-Ball curves of any degree up to 24, exact conversion to Bezier form.',
  license: crate.license,
  repository: core.repository ?? undefined,
  keywords: ['ball-curve', 'bezier', 'cad', 'geometry', 'wasm', 'webassembly'],
  type: 'module',
  // No module of the package runs for its effects alone: node.js initialises the wasm for its
  // own exports, so a bundler that keeps any of them keeps it. Bundlers may drop the rest.
  sideEffects: false,
  main: './cjs/ballcurve.js',
  module: './web/ballcurve.js',
  types: webTypes,
  exports: {
    '.': {
      node: {
        import: { types: webTypes, default: './node.js' },
        require: { types: './cjs/ballcurve.d.ts', default: './cjs/ballcurve.js' },
      },
      types: webTypes,
      browser: './web/ballcurve.js',
      default: './web/ballcurve.js',
    },
    './fit': {
      node: {
        import: { types: fitTypes, default: './node-fit.js' },
        require: { types: './cjs/ballcurve_fit.d.ts', default: './cjs/ballcurve_fit.js' },
      },
      types: fitTypes,
      browser: './web/ballcurve_fit.js',
      default: './web/ballcurve_fit.js',
    },
    './web': { types: webTypes, default: './web/ballcurve.js' },
    './web/fit': { types: fitTypes, default: './web/ballcurve_fit.js' },
    './ballcurve_bg.wasm': './web/ballcurve_bg.wasm',
    './ballcurve_fit_bg.wasm': './web/ballcurve_fit_bg.wasm',
    './package.json': './package.json',
  },
  files: ['node.js', 'node-fit.js', 'web/', 'cjs/', 'README.md'],
  engines: { node: '>=18' },
};
writeFileSync(join(pkgDir, 'package.json'), `${JSON.stringify(pkgJson, null, 2)}\n`);
copyFileSync(join(crateDir, 'README.md'), join(pkgDir, 'README.md'));

for (const s of sizes) {
  console.log(`${s.file}: ${s.raw} bytes raw (${(s.raw / 1024).toFixed(1)} KiB), ${s.gzip} bytes gzipped (${(s.gzip / 1024).toFixed(1)} KiB)`);
}
// The size ceilings, enforced for the default (simd128, opt-level 3) build: a build over either
// number fails. BALLCURVE_WASM_SIMD=0 and BALLCURVE_WASM_OPT_LEVEL builds (benchmark variants)
// only report their size. Issue 13's target for the main module with the geometry toolkit is
// 48 KiB gzipped and 128 KiB raw; it is not met (wasm/README.md, "Size": what the bytes are
// and what was cut). Each ceiling is today's size plus a small margin, so that any growth is
// a decision, not an accident: the last raises (main from 180 / 78 KiB to 204 / 86 KiB, fit
// from 254 / 109 KiB to 286 / 118 KiB) paid for the 2D arc length and nearest point on the
// planar curve (15 KB raw, 4.5–4.8 KB gzipped; 1.5–1.7× and 1.2–1.3× faster) and for the
// faster flattening (8.7 KB raw, 2.6 KB gzipped in the main module; wasm/README.md, "Size");
// the raise to 207 / 88 KiB (fit 289 / 120 KiB) paid for the faster arc length (the 40-,
// 48- and 64-point rules, the simultaneous Aberth sweeps, the rule's power ladder: 3.5 KB
// raw, 2.3 KB gzipped after 2.4 KB won back elsewhere in arclen.rs; `length` 1.3–1.6× faster
// in Node) and the flattening plan's refinement at tight turns. Lowered to 198 / 85 KiB
// (fit 272 / 116 KiB) when `compact` builds dropped the flattening's degree-24 unrolled
// loops and inlined copies of cold helpers (200 725 / 85 992 B, fit 276 934 / 117 934 B;
// with faster line crossings and flattening, 200 564 / 85 744 B, fit 278 154 / 118 123 B).
// Raised to 202 / 85 KiB (fit 280 / 117 KiB) for the core at opt-level 3 (4.2 KB raw, 0.15 KB
// gzipped; 6–7 KB raw in the fit module; see cargoBuild) and the arc length's contexts
// without the clearing of a 25 × 25 matrix per call (1.3 KB raw, 0.5 KB gzipped; `length`
// 0.90–1.00 of the time), then 205 946 / 86 215 B, fit 285 565 / 118 725 B. Raised to 203 KiB raw
// for the cubic's box copy in compact builds (0.7 KB raw; bbox() 0.71–0.80 of the time) and a
// cubic's Taylor form in closed form (0.6 KB raw; length() best passes 0.80–0.96), today
// 207 322 / 86 893 B, fit 286 101 / 119 345 B (wasm/README.md,
// "Size"). The fit module is a
// superset of the main one (the curves and their geometry as well as fitting and splines),
// loaded only by pages that fit.
const target = { raw: 128 * 1024, gzip: 48 * 1024 };
const budgets = {
  ballcurve: { raw: 203 * 1024, gzip: 85 * 1024 },
  ballcurve_fit: { raw: 280 * 1024, gzip: 117 * 1024 },
};
for (const s of sizes) {
  if (s.module === 'ballcurve' && (s.raw > target.raw || s.gzip > target.gzip)) {
    const budget = budgets[s.module];
    console.log(`${s.file}: over issue 13's target of ${target.raw} raw, ${target.gzip} gzipped (ceiling ${budget.raw} raw, ${budget.gzip} gzipped)`);
  }
}
const over = sizes.filter((s) => s.raw > budgets[s.module].raw || s.gzip > budgets[s.module].gzip);
for (const s of over) {
  const budget = budgets[s.module];
  console.error(`${s.file} is ${s.raw} bytes raw, ${s.gzip} gzipped: over the budget of ${budget.raw} raw, ${budget.gzip} gzipped`);
}
if (over.length > 0 && simd && !optLevel) {
  throw new Error(`${over.map((s) => s.file).join(', ')}: over the size ceiling (wasm/scripts/build.mjs)`);
}
console.log(`built ${pkgDir} (ballcurve ${crate.version})`);
