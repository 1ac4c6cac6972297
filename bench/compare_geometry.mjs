// The geometry table of `cargo xtask bench-compare`: the same random cubic Béziers through
// bezier-js and through ballcurve's wasm package in one Node process, time per call and
// error against the 40-digit reference of bench/geometry_reference.py
// (bench/data/geometry_cubics.json; computed in mpmath, outside both libraries).
//
//   node bench/compare_geometry.mjs WASM_CJS_DIR [--quick] [--reps R] [--check]
//
// (bezier-js from bench/node_modules: `npm ci` in bench/.) `--check`: exit with status 1 if
// any result of ours misses its tolerance or the reference's number of crossings — the CI
// smoke run (`npm test` in bench/: the quick set against the built wasm/pkg).
//
// Operations (bezier-js name ↔ ours): length() ↔ length(1e-9); project(q) ↔ project(q)
// (tol 1e-9; error: the distance of the returned point from q, minus the true minimum); bbox() ↔ bbox(); intersects(line) ↔ intersectLine(a, b); intersects(curve) ↔
// intersect(other) (tol 1e-9). bezier-js's line is a segment: both get the reference line's
// points moved 10⁴ apart along it, far outside the 100 × 100 box, so the segment is the line
// there. Each operation runs once untimed over all cases, then `reps` timed passes of each
// library, interleaved; the time per call is the median pass / cases. `--quick`: 200 cubics, 20 pairs, 3 reps (CI smoke).
//
// Prints `GEO op lib ns_per_call best_ns max_err median_err violations mismatches cases` lines
// (time per call: median and best pass):
// errors are absolute (length units; parameters t, u for the crossings), `violations` counts
// results of ours outside the requested tolerance (1e-9; for crossings 1e-9 in position,
// |Δt|·|p′|), `mismatches` cases whose number of crossings or intersections differs from the
// reference.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const require = createRequire(import.meta.url);
const here = path.dirname(fileURLToPath(import.meta.url));
const args = process.argv.slice(2);
const wasmDir = args.find((a) => !a.startsWith('--'));
const quick = args.includes('--quick');
const check = args.includes('--check');
const repsAt = args.indexOf('--reps');
const reps = repsAt >= 0 ? Number(args[repsAt + 1]) : quick ? 3 : 7;
if (!wasmDir || !(reps >= 1)) {
  console.error('usage: node compare_geometry.mjs WASM_CJS_DIR [--quick] [--reps R]');
  process.exit(2);
}
const data = JSON.parse(readFileSync(path.join(here, 'data', 'geometry_cubics.json'), 'utf8'));
const { Bezier } = require('bezier-js');
const bc = require(path.resolve(wasmDir, 'ballcurve.js'));
const TOL = 1e-9;

const count = quick ? 200 : data.cubics.length;
const pairs = quick ? 20 : data.pairs;
const num = (x) => Number(x);
const cases = data.cubics.slice(0, count).map((c, i) => {
  const [ax, ay, bx, by] = data.lines[i];
  const dx = bx - ax;
  const dy = by - ay;
  const len = Math.hypot(dx, dy);
  const ux = (5000 * dx) / len;
  const uy = (5000 * dy) / len;
  return {
    pts: c,
    ours: new bc.Curve('bernstein', 3, c),
    theirs: new Bezier(...c),
    q: data.queries[i],
    a: [ax - ux, ay - uy],
    b: [ax + ux, ay + uy],
    ref: {
      length: num(data.reference.length[i]),
      bbox: data.reference.bbox[i].map(num),
      nearest: data.reference.nearest[i].map(num),
      line: data.reference.line[i].map(num),
      intersect: (data.reference.intersect[i] ?? []).map((p) => p.map(num)),
    },
  };
});

/** |p′(t)| of case c (for parameter errors as distances). */
function speed(c, t) {
  const d = c.ours.deriv(t);
  return Math.hypot(d[0], d[1]);
}

/** Largest |x − y| over matched sorted lists, or null if the lengths differ. */
function matchErr(found, want) {
  if (found.length !== want.length) return null;
  let e = 0;
  for (let k = 0; k < want.length; k++) e = Math.max(e, Math.abs(found[k] - want[k]));
  return e;
}

const ops = [
  {
    name: 'length',
    n: count,
    ours: (c) => c.ours.length(TOL),
    theirs: (c) => c.theirs.length(),
    err: (c, v) => ({ e: Math.abs(v - c.ref.length) }),
  },
  {
    name: 'project',
    n: count,
    ours: (c) => {
      const r = c.ours.project(c.q, TOL);
      return [r.point[0], r.point[1], r.distance];
    },
    theirs: (c) => {
      const r = c.theirs.project({ x: c.q[0], y: c.q[1] });
      return [r.x, r.y, r.d];
    },
    // The distance of the point returned (bezier-js's own `d` can be far off: up to 2.9
    // length units below the true minimum on this set); ours must also report it within tol.
    err: (c, [x, y, d]) => {
      const e = Math.abs(Math.hypot(x - c.q[0], y - c.q[1]) - c.ref.nearest[1]);
      return { e, pos: Math.max(e, Math.abs(d - c.ref.nearest[1])) };
    },
  },
  {
    name: 'bbox',
    n: count,
    ours: (c) => {
      const { min, max } = c.ours.bbox();
      return [min[0], min[1], max[0], max[1]];
    },
    theirs: (c) => {
      const b = c.theirs.bbox();
      return [b.x.min, b.y.min, b.x.max, b.y.max];
    },
    err: (c, v) => ({ e: Math.max(...v.map((x, k) => Math.abs(x - c.ref.bbox[k]))) }),
  },
  {
    name: 'intersectLine',
    n: count,
    ours: (c) => Array.from(c.ours.intersectLine(c.a, c.b)),
    theirs: (c) => c.theirs.intersects({ p1: { x: c.a[0], y: c.a[1] }, p2: { x: c.b[0], y: c.b[1] } }).map(Number).sort((x, y) => x - y),
    err: (c, v) => {
      const e = matchErr(v, c.ref.line);
      if (e === null) return { mismatch: true };
      const pos = Math.max(0, ...c.ref.line.map((t, k) => Math.abs(v[k] - t) * speed(c, t)));
      return { e, pos };
    },
  },
  {
    name: 'intersect',
    n: pairs,
    ours: (c, i) => {
      const tu = cases[(i + 1) % count].ours;
      const r = c.ours.intersect(tu, TOL);
      const out = [];
      for (let k = 0; k < r.length; k += 2) out.push([r[k], r[k + 1]]);
      return out;
    },
    theirs: (c, i) => c.theirs.intersects(cases[(i + 1) % count].theirs).map((s) => s.split('/').map(Number)),
    err: (c, v, i) => {
      const want = c.ref.intersect;
      if (v.length !== want.length) return { mismatch: true };
      const byT = (a, b) => a[0] - b[0];
      const got = [...v].sort(byT);
      const other = cases[(i + 1) % count];
      let e = 0;
      let pos = 0;
      [...want].sort(byT).forEach(([t, u], k) => {
        const [gt, gu] = got[k];
        e = Math.max(e, Math.abs(gt - t), Math.abs(gu - u));
        pos = Math.max(pos, Math.abs(gt - t) * speed(c, t), Math.abs(gu - u) * speed(other, u));
      });
      return { e, pos };
    },
  },
];

/** Both libraries on `op`, interleaved pass by pass (a shared machine's load hits both). */
function time(op) {
  const libs = ['ours', 'theirs'];
  const out = {};
  for (const which of libs) {
    const results = [];
    for (let i = 0; i < op.n; i++) results.push(op[which](cases[i], i)); // untimed: results, warm-up
    out[which] = { results, samples: [] };
  }
  for (let r = 0; r < reps; r++) {
    for (const which of libs) {
      const f = op[which];
      const t0 = process.hrtime.bigint();
      for (let i = 0; i < op.n; i++) f(cases[i], i);
      out[which].samples.push(Number(process.hrtime.bigint() - t0) / op.n);
    }
  }
  for (const which of libs) {
    const v = out[which].samples.sort((a, b) => a - b);
    out[which].ns = v[v.length >> 1];
    out[which].best = v[0];
  }
  return out;
}

let failed = 0;
for (const op of ops) {
  const timed = time(op);
  for (const which of ['ours', 'theirs']) {
    const { ns, best, results } = timed[which];
    const errs = [];
    let violations = 0;
    let mismatches = 0;
    results.forEach((v, i) => {
      const r = op.err(cases[i], v, i);
      if (r.mismatch) {
        mismatches++;
        if (which === 'ours') violations++;
        return;
      }
      errs.push(r.e);
      const dist = r.pos ?? r.e;
      if (which === 'ours' && !(dist <= TOL * (1 + 1e-6) + 1e-13)) violations++;
    });
    errs.sort((a, b) => a - b);
    const max = errs.length ? errs[errs.length - 1] : NaN;
    const med = errs.length ? errs[errs.length >> 1] : NaN;
    const lib = which === 'ours' ? 'ballcurve' : 'bezier-js';
    if (which === 'ours') failed += violations;
    console.log(`GEO ${op.name} ${lib} ${ns.toFixed(1)} ${best.toFixed(1)} ${max.toExponential(2)} ${med.toExponential(2)} ${violations} ${mismatches} ${op.n}`);
  }
}
for (const c of cases) c.ours.free();
if (check && failed > 0) {
  console.error(`compare_geometry: ${failed} result(s) of ballcurve outside the requested tolerance or with the wrong number of crossings`);
  process.exit(1);
}
