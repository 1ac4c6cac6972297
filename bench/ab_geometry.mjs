// A/B timing of the geometry of several wasm packages in one process, interleaved pass by pass:
//   node ab_geometry.mjs REPS DIR_A DIR_B ...   (each DIR a package's cjs/ directory)
// Prints per op and package: median and best pass (ns per call), and the median/best ratio to A.
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';
import { fileURLToPath } from 'node:url';
const require = createRequire(import.meta.url);
const here = path.dirname(fileURLToPath(import.meta.url));
const [repsArg, ...dirs] = process.argv.slice(2);
const reps = Number(repsArg);
const data = JSON.parse(readFileSync(path.join(here, 'data', 'geometry_cubics.json'), 'utf8'));
const TOL = 1e-9;
const libs = dirs.map((d) => require(path.resolve(d, 'ballcurve.js')));
const n = data.cubics.length;
const sets = libs.map((bc) => data.cubics.map((c, i) => {
  const [ax, ay, bx, by] = data.lines[i];
  const len = Math.hypot(bx - ax, by - ay);
  const ux = (5000 * (bx - ax)) / len, uy = (5000 * (by - ay)) / len;
  return { c: new bc.Curve('bernstein', 3, c), q: data.queries[i], a: [ax - ux, ay - uy], b: [ax + ux, ay + uy] };
}));
const sext = libs.map((bc) => data.cubics.slice(0, 200).map((c, i) => {
  const p = [];
  for (let k = 0; k < 7; k++) p.push(c[k % 8] + k, c[(k + 3) % 8] - 2 * k);
  return new bc.AlphaCurve(p, 0.3);
}));
const ops = {
  length: (s) => { for (const x of s) x.c.length(TOL); },
  project: (s) => { for (const x of s) x.c.project(x.q, TOL); },
  bbox: (s) => { for (const x of s) x.c.bbox(); },
  intersectLine: (s) => { for (const x of s) x.c.intersectLine(x.a, x.b); },
  intersect: (s) => { for (let i = 0; i < 100; i++) s[i].c.intersect(s[(i + 1) % n].c, TOL); },
  tAtLength: (s) => { for (const x of s) x.c.tAtLength(10, TOL); },
  flatten: (s) => { for (const x of s) x.c.flatten(1e-3); },
  toCubics: (s) => { for (let i = 0; i < 200; i++) s[i].c.toCubics(1e-6); },
  extrema: (s) => { for (const x of s) x.c.extrema(); },
  curvature: (s) => { for (const x of s) x.c.curvature(0.3); },
  inflections: (s) => { for (const x of s) x.c.inflections(); },
  sexLength: (_, t) => { for (const c of t) c.length(TOL); },
  sexFlatten: (_, t) => { for (const c of t) c.flatten(1e-3); },
  sexProject: (_, t) => { for (const c of t) c.project([20, 30], TOL); },
  sexSelf: (_, t) => { for (const c of t) c.selfIntersections(TOL); },
  evalMany: (_, t) => { const ts = new Float64Array(4096).map((_, i) => i / 4095); for (let k = 0; k < 20; k++) t[k].evalMany(ts); },
};
const per = { intersect: 100, toCubics: 200, sexLength: 200, sexFlatten: 200, sexProject: 200, sexSelf: 200, evalMany: 20 * 4096 };
const only = process.env.OPS ? process.env.OPS.split(",") : null;
for (const [name, f] of Object.entries(ops)) {
  if (only && !only.includes(name)) continue;
  const samples = libs.map(() => []);
  libs.forEach((_, j) => f(sets[j], sext[j]));
  for (let r = 0; r < reps; r++) {
    for (let j = 0; j < libs.length; j++) {
      const t0 = process.hrtime.bigint();
      f(sets[j], sext[j]);
      samples[j].push(Number(process.hrtime.bigint() - t0) / (per[name] ?? n));
    }
  }
  const st = samples.map((v) => { v.sort((a, b) => a - b); return { med: v[v.length >> 1], best: v[0] }; });
  console.log(`AB ${name.padEnd(13)} ` + st.map((s, j) => `${path.basename(path.dirname(path.resolve(dirs[j])))}: ${s.med.toFixed(1)}/${s.best.toFixed(1)} (${(s.med / st[0].med).toFixed(3)}, ${(s.best / st[0].best).toFixed(3)})`).join('  '));
}
