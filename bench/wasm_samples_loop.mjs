// An isolated loop over one `Samples` (no other method in between, so the buffers stay in
// cache as far as they fit): best ns/point of 40 samples of ~1e6 points each, per N.
//
//   node bench/wasm_samples_loop.mjs [PKG_CJS_DIR=wasm/pkg/cjs] [DEGREE=6]
//
// DEGREE 6: the sextic α-B curve of the bench (α = 1/2); another degree: a Bernstein curve of
// that degree (degree 1: almost no arithmetic, i.e. the memory traffic alone).
import { createRequire } from 'node:module';
import path from 'node:path';

const require = createRequire(import.meta.url);
const [dir = 'wasm/pkg/cjs', degArg = '6'] = process.argv.slice(2);
const m = require(path.resolve(dir, 'ballcurve.js'));
const deg = Number(degArg);
const pts = [0, 0, 1, 3, 2.5, -1, 4, 4, 5.5, -0.5, 7, 2.5, 8, 0];
const curve = deg === 6
  ? new m.AlphaCurve(new Float64Array(pts), 0.5)
  : new m.Curve('bernstein', deg, new Float64Array(2 * (deg + 1)).map((_, i) => pts[i % 14]));
for (const n of [1000, 10000, 100000, 1000000, 3000000]) {
  const s = new m.Samples(n, 2);
  const ts = s.ts;
  for (let i = 0; i < n; i++) ts[i] = i / (n - 1);
  let best = Infinity;
  for (let r = 0; r < 40; r++) {
    const inner = Math.max(1, Math.floor(1e6 / n));
    const t0 = process.hrtime.bigint();
    for (let i = 0; i < inner; i++) curve.evalSamples(s);
    best = Math.min(best, Number(process.hrtime.bigint() - t0) / (inner * n));
  }
  console.log(`N = ${n}: ${best.toFixed(2)} ns/point`);
  s.free();
}
