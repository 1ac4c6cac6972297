// Same-run comparison of evalMany between built packages (pkg/ directories), e.g. a build of
// main against a build of a branch:
//   node scripts/compare-evalmany.mjs ../main-pkg pkg
// 100 000 parameters per call; the packages alternate in every round (order rotated), 15
// warm-up rounds are dropped, then the fastest of 61 rounds is printed with its ratio to the
// first package (the minimum is robust to the GC and load pauses of a shared machine).
import { pathToFileURL } from 'node:url';
const pkgs = process.argv.slice(2);
const mods = [];
for (const p of pkgs) mods.push(await import(pathToFileURL(`${p}/node.js`).href));
const N = 100000, REPS = 61, WARM = 15;
const ts = new Float64Array(N).map((_, i) => i / (N - 1));
const P2 = new Float64Array([0,0,1,2,2,0,3,2,4,0,5,2,6,0]);
const P3 = new Float64Array(21).map((_, i) => (i * 7) % 5);
const cases = (m) => ({
  'AlphaCurve 2D': new m.AlphaCurve(P2, 0.5),
  'AlphaCurve 3D': new m.AlphaCurve(P3, 0.5),
  'BetaCurve 2D': new m.BetaCurve(P2, 0.5),
  'Curve wang-ball deg 6 2D': new m.Curve('wang-ball', 6, P2),
});
const objs = mods.map(cases);
const names = Object.keys(objs[0]);
const times = objs.map(() => Object.fromEntries(names.map((n) => [n, []])));
for (let r = 0; r < REPS + WARM; r++) {
  for (const n of names) {
    for (let j = 0; j < objs.length; j++) {
      const k = (j + r) % objs.length;
      const c = objs[k][n];
      const t0 = process.hrtime.bigint();
      c.evalMany(ts);
      if (r >= WARM) times[k][n].push(Number(process.hrtime.bigint() - t0) / 1e6);
    }
  }
}
const med = (a) => Math.min(...a);
for (const n of names) {
  const base = med(times[0][n]);
  console.log(n.padEnd(26), pkgs.map((p, k) => `${med(times[k][n]).toFixed(3)} ms (x${(med(times[k][n]) / base).toFixed(3)})`).join('  '));
}
