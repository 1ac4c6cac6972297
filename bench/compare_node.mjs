// Node peers for `cargo xtask bench-compare`.
//
//   node compare_node.mjs time N REPS BEZIER_CSV POINTS_CSV ALPHA [WASM_DIR=label ...]
//   node compare_node.mjs dump N OUT_PREFIX BEZIER_CSV POINTS_CSV ALPHA [WASM_DIR=label ...]
//
// BEZIER_CSV: the Bézier polygon x0,y0,x1,y1,… of the comparison curve; POINTS_CSV and
// ALPHA: its α-B control points and α (for ballcurve's wasm `AlphaCurve`). Methods:
// `bezier_js` (bezier-js `compute` per point), `js_horner` (a hand-written Volk–Schumaker
// Horner loop on Float64Array), and `wasm_<label>` (ballcurve wasm `evalMany`) for each
// wasm-bindgen `--target nodejs` package directory given: `evalManyInto(ts, out)` into a
// reused array when the package has it (then also `wasm_<label>_new_array`: `evalMany`), and
// `wasm_<label>_samples`: `evalSamples` on a `Samples` (zero-copy).
// Parameters t_i = i/(N−1).
// `time` prints `RESULT method N median min max` (ns/point); `dump` writes OUT_PREFIX.method.bin
// (f64 little-endian x,y pairs).
import { createRequire } from 'node:module';
import { writeFileSync } from 'node:fs';
import path from 'node:path';

const require = createRequire(import.meta.url);
const [mode, nArg, third, bezCsv, ptsCsv, alphaArg, ...wasmArgs] = process.argv.slice(2);
const n = Number(nArg);
const bez = Float64Array.from(bezCsv.split(',').map(Number));
const pts = Float64Array.from(ptsCsv.split(',').map(Number));
const alpha = Number(alphaArg);
const deg = bez.length / 2 - 1;

const ts = new Float64Array(n);
for (let i = 0; i < n; i++) ts[i] = i / (Math.max(n, 2) - 1);

// bezier-js, resolved from the harness's node_modules (NODE_PATH).
const { Bezier } = require('bezier-js');
const bj = new Bezier(Array.from({ length: deg + 1 }, (_, i) => ({ x: bez[2 * i], y: bez[2 * i + 1] })));
function bezierJs(ts, out) {
  for (let i = 0; i < ts.length; i++) {
    const p = bj.compute(ts[i]);
    out[2 * i] = p.x;
    out[2 * i + 1] = p.y;
  }
  return out;
}

// Hand-written Horner (Volk–Schumaker: s^n Σ C(n,i) V_i (t/s)^i for t ≤ 1/2, mirrored above).
const cx = new Float64Array(deg + 1);
const cy = new Float64Array(deg + 1);
{
  let c = 1;
  for (let i = 0; i <= deg; i++) {
    cx[i] = c * bez[2 * i];
    cy[i] = c * bez[2 * i + 1];
    c = (c * (deg - i)) / (i + 1);
  }
}
function jsHorner(ts, out) {
  for (let j = 0; j < ts.length; j++) {
    const t = ts[j];
    const s = 1 - t;
    let x, y, p = 1;
    if (t <= 0.5) {
      const u = t / s;
      x = cx[deg];
      y = cy[deg];
      for (let i = deg - 1; i >= 0; i--) {
        x = x * u + cx[i];
        y = y * u + cy[i];
        p *= s;
      }
    } else {
      const v = s / t;
      x = cx[0];
      y = cy[0];
      for (let i = 1; i <= deg; i++) {
        x = x * v + cx[i];
        y = y * v + cy[i];
        p *= t;
      }
    }
    out[2 * j] = x * p;
    out[2 * j + 1] = y * p;
  }
  return out;
}

// bezier-js costs ~1 µs/point: the harness caps the N it is timed at (BENCH_BEZIER_JS_MAX_N).
const bezierJsMaxN = Number(process.env.BENCH_BEZIER_JS_MAX_N || Infinity);
// BENCH_JS_LABEL=L: the JS loop only, reported as `js_horner_L` (the baseline of a run that
// times another wasm build), no bezier-js.
const jsLabel = process.env.BENCH_JS_LABEL;
const methods = [[jsLabel ? `js_horner_${jsLabel}` : 'js_horner', (ts, out) => jsHorner(ts, out)]];
if (!jsLabel && (mode === 'dump' || n <= bezierJsMaxN)) methods.unshift(['bezier_js', (ts, out) => bezierJs(ts, out)]);
// In `time` mode every method reads the same parameters and writes the same output buffer,
// as the native harness's methods do: views of a `Samples` of the (first) wasm module (the JS
// loops and evalManyInto run on them as on any Float64Array; evalSamples on the `Samples`
// itself, with no copy). Views are taken afresh before each timed call (a growing wasm
// memory detaches old ones); the first package given hosts them. `dump` mode: plain arrays.
let host = null;
for (const arg of wasmArgs) {
  const [dir, label] = arg.split('=');
  const wasm = require(path.resolve(dir, 'ballcurve.js'));
  const curve = new wasm.AlphaCurve(pts, alpha);
  if (typeof wasm.Samples === 'function') {
    // Zero-copy: the parameters in the module's memory (a caller fills `samples.ts` instead
    // of an array of its own), the points read from `samples.points`.
    const samples = new wasm.Samples(n, 2);
    samples.ts.set(ts);
    if (mode === 'time' && !host) host = samples;
    methods.push([`wasm_${label}_samples`, () => (curve.evalSamples(samples), samples.points)]);
  }
  if (typeof curve.evalManyInto === 'function') {
    // The caller's arrays (copied in and out in chunks); evalMany (a new array per call) too.
    methods.push([`wasm_${label}`, (ts, out) => (curve.evalManyInto(ts, out), out)]);
    methods.push([`wasm_${label}_new_array`, (ts) => curve.evalMany(ts)]);
  } else {
    methods.push([`wasm_${label}`, (ts) => curve.evalMany(ts)]);
  }
}

if (mode === 'dump') {
  for (const [name, f] of methods) {
    const out = f(ts, new Float64Array(2 * n));
    writeFileSync(`${third}.${name}.bin`, Buffer.from(out.buffer, out.byteOffset, out.byteLength));
  }
} else {
  const reps = Number(third);
  const own = new Float64Array(2 * n);
  const buffers = () => (host ? [host.ts, host.points] : [ts, own]);
  const samples = methods.map(() => []);
  for (const [, f] of methods) for (let w = 0; w < 3; w++) f(...buffers()); // warm-up / JIT
  for (let r = 0; r < reps; r++) {
    methods.forEach(([name, f], k) => {
      // ~1 ms samples (bezier-js is ~100× slower: fewer calls).
      const budget = name === 'bezier_js' ? 1_000 : 50_000;
      const inner = Math.max(1, Math.floor(budget / n));
      const [tv, ov] = buffers();
      // One untimed call first: each method is timed in its own steady state (its buffers
      // and code as a caller evaluating repeatedly has them), as the native harness does.
      f(tv, ov);
      const t0 = process.hrtime.bigint();
      for (let i = 0; i < inner; i++) f(tv, ov);
      const dt = Number(process.hrtime.bigint() - t0);
      samples[k].push(dt / (inner * n));
    });
  }
  methods.forEach(([name], k) => {
    const v = samples[k].sort((a, b) => a - b);
    const med = v[v.length >> 1];
    console.log(`RESULT ${name} ${n} ${med.toFixed(4)} ${v[0].toFixed(4)} ${v[v.length - 1].toFixed(4)}`);
  });
}
