// The geometry API of the built package (bbox, extrema, length, lengthRange, tAtLength, area,
// curvature, inflections, project, intersectLine, intersect, selfIntersections, flatten,
// toCubics, toSVGPath) against closed forms derived by hand, never by the code under test:
//
//   parabola  p(t) = (2t − 1, (2t − 1)²)   (Bézier (−1, 1), (0, −1), (1, 1)), x = 2t − 1:
//     box [−1, 1] × [0, 1]; extremum t = ½ (y′ = 0); area ∫(1 − x²) dx = 4/3 (the chord
//     y = 1 runs back right to left: counter-clockwise); curvature 2 / (1 + 4x²)^{3/2};
//     length on [x0, x1] = F(x1) − F(x0), F(x) = x √(1 + 4x²) / 2 + asinh(2x) / 4;
//     y = ¼ crosses at x = ±½ (t = ¼, ¾).
//   S-cubic   Bézier (0, 0), (1, 1), (2, −1), (3, 0): x = 3t, y = 3t(1 − t)(1 − 2t):
//     inflection t = ½ (y″ = 18(2t − 1)); extrema (3 ± √3)/6; area 0 (y(1 − t) = −y(t));
//     the x-axis crosses at t = 0, ½, 1.
//   loop      Bézier (−1, 0), (2, 1), (−2, 1), (1, 0): x(1 − t) = −x(t), y(1 − t) = y(t),
//     x(t) = (2t − 1)(7t² − 7t + 1): self-intersection at t = (7 ∓ √21)/14.
//
// Every tolerance is checked as the guarantee it is documented to be; flatten / toCubics
// deviations are measured on the closed form by dense sampling.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { AlphaCurve, BetaCurve, Curve } from './load.mjs';

const parabola = () => new Curve('bernstein', 2, [-1, 1, 0, -1, 1, 1]);
const sCubic = () => new Curve('bernstein', 3, [0, 0, 1, 1, 2, -1, 3, 0]);
const loop = () => new Curve('bernstein', 3, [-1, 0, 2, 1, -2, 1, 1, 0]);
const P7 = [0, 0, 1, 2, 2, 0, 3, 2, 4, 0, 5, 2, 6, 0];
const P7_3D = [0, 0, 0, 1, 2, 1, 2, 0, 2, 3, 2, 3, 4, 0, 4, 5, 2, 5, 6, 0, 6];
const F = (x) => (x * Math.sqrt(1 + 4 * x * x)) / 2 + Math.asinh(2 * x) / 4;
const parabolaLength = (t0, t1) => F(2 * t1 - 1) - F(2 * t0 - 1);

function near(actual, expected, tol, what = '') {
  assert.ok(Math.abs(actual - expected) <= tol, `${what}: ${actual} vs ${expected} (tol ${tol})`);
}
function nearAll(actual, expected, tol, what = '') {
  assert.equal(actual.length, expected.length, `${what}: ${Array.from(actual)} vs ${expected}`);
  expected.forEach((e, i) => near(actual[i], e, tol, `${what}[${i}]`));
}

test('bbox and extrema: the parabola and the S-cubic (closed forms)', () => {
  const c = parabola();
  const b = c.bbox();
  assert.ok(b.min instanceof Float64Array && b.max instanceof Float64Array);
  nearAll(b.min, [-1, 0], 1e-15, 'min');
  nearAll(b.max, [1, 1], 1e-15, 'max');
  nearAll(c.extrema(), [0.5], 1e-15, 'parabola extrema');
  const s = sCubic();
  nearAll(s.extrema(), [(3 - Math.sqrt(3)) / 6, (3 + Math.sqrt(3)) / 6], 1e-14, 'S extrema');
  // y at the extrema: ±√3/6 · … = ±(√3)/6 exactly: y = 3t(1−t)(1−2t) at t = (3 ∓ √3)/6.
  const t = (3 - Math.sqrt(3)) / 6;
  const ymax = 3 * t * (1 - t) * (1 - 2 * t);
  nearAll(s.bbox().min, [0, -ymax], 1e-14, 'S min');
  nearAll(s.bbox().max, [3, ymax], 1e-14, 'S max');
  // 3D: the sextic's box contains every sample and is touched on each face.
  const c3 = new AlphaCurve(P7_3D, 0.5);
  const { min, max } = c3.bbox();
  assert.equal(min.length, 3);
  const pts = c3.evalMany(Float64Array.from({ length: 2001 }, (_, i) => i / 2000));
  for (let k = 0; k < 3; k++) {
    let lo = Infinity;
    let hi = -Infinity;
    for (let i = k; i < pts.length; i += 3) {
      lo = Math.min(lo, pts[i]);
      hi = Math.max(hi, pts[i]);
    }
    assert.ok(min[k] <= lo + 1e-12 && max[k] >= hi - 1e-12, `axis ${k} contains the samples`);
    assert.ok(lo - min[k] < 1e-5 && max[k] - hi < 1e-5, `axis ${k} is tight`);
  }
  for (const x of [c, s, c3]) x.free();
});

test('length, lengthRange, tAtLength: the parabola within the requested tolerance', () => {
  const c = parabola();
  const L = Math.sqrt(5) + Math.asinh(2) / 2;
  near(c.length(), L, 1e-9 + 1e-15, 'length()');
  near(c.length(1e-12), L, 1e-12 + 4e-15, 'length(1e-12)');
  near(c.length(1e-3), L, 1e-3, 'length(1e-3)');
  for (const [t0, t1] of [[0, 1], [0.1, 0.7], [0.5, 0.5], [0.25, 0.9]]) {
    near(c.lengthRange(t0, t1, 1e-11), parabolaLength(t0, t1), 1e-11 + 4e-15, `lengthRange(${t0}, ${t1})`);
  }
  near(c.tAtLength(L / 2, 1e-12), 0.5, 1e-11, 'tAtLength(L/2)');
  for (const s of [0, 0.3, 1.7, L]) {
    const t = c.tAtLength(s, 1e-10);
    assert.ok(t >= 0 && t <= 1, `t = ${t}`);
    near(parabolaLength(0, t), s, 1e-10 + 4e-15, `tAtLength(${s})`);
  }
  // A straight segment, any family representation: length = distance.
  const line = new Curve('said-ball', 4, [0, 0, 0.75, 1, 1.5, 2, 2.25, 3, 3, 4]);
  near(line.length(1e-12), 5, 1e-12, 'straight length');
  line.free();
  c.free();
});

test('area: exact closed forms, sign by orientation, 0 for the antisymmetric S-cubic', () => {
  const c = parabola();
  near(c.area(), 4 / 3, 1e-15, 'parabola area');
  const r = new Curve('bernstein', 2, [1, 1, 0, -1, -1, 1]); // reversed: clockwise
  near(r.area(), -4 / 3, 1e-15, 'reversed area');
  near(sCubic().area(), 0, 1e-15, 'S area');
  for (const x of [c, r]) x.free();
});

test('curvature and inflections: the parabola 2/(1+4x²)^{3/2}, the S-cubic inflects at ½', () => {
  const c = parabola();
  for (const t of [0, 0.2, 0.5, 0.9, 1]) {
    const x = 2 * t - 1;
    near(c.curvature(t), 2 / (1 + 4 * x * x) ** 1.5, 1e-14, `κ(${t})`);
  }
  assert.equal(c.inflections().length, 0);
  const s = sCubic();
  nearAll(s.inflections(), [0.5], 1e-14, 'S inflection');
  // From (0, 0) heading up-right it bends clockwise first (κ < 0: positive is counter-clockwise).
  assert.ok(s.curvature(0.25) < 0 && s.curvature(0.75) > 0, 'S turns right, then left');
  // 3D: unsigned |p′ × p″| / |p′|³; a planar curve in 3D has |κ| of its 2D copy.
  const c3 = new Curve('bernstein', 2, [-1, 1, 0, 0, -1, 0, 1, 1, 0]);
  near(c3.curvature(0.3), c.curvature(0.3), 1e-14, '3D curvature');
  for (const x of [c, s, c3]) x.free();
});

test('project: the global nearest point within tol, point = eval(t)', () => {
  const c = parabola();
  let r = c.project([0, -1]);
  near(r.t, 0.5, 1e-7, 't');
  near(r.distance, 1, 1e-9, 'distance');
  nearAll(r.point, Array.from(c.eval(r.t)), 0, 'point');
  r = c.project(new Float64Array([0.5, 0.25]), 1e-12);
  near(r.t, 0.75, 1e-9, 'on the curve: t');
  near(r.distance, 0, 1e-12, 'on the curve: distance');
  // Against 10⁴ samples of the closed form: never farther than the best sample.
  const q = [0.3, 0.8];
  r = c.project(q, 1e-10);
  let best = Infinity;
  for (let i = 0; i <= 10000; i++) {
    const x = 2 * (i / 10000) - 1;
    best = Math.min(best, Math.hypot(x - q[0], x * x - q[1]));
  }
  assert.ok(r.distance <= best + 1e-10, `${r.distance} vs best sample ${best}`);
  assert.ok(best - r.distance < 1e-6, 'and the samples come close to it');
  // The loop: a query inside the loop whose nearest point is global, not the closest start.
  const l = loop();
  const lq = [0, 0.3];
  const lr = l.project(lq, 1e-10);
  const pts = l.evalMany(Float64Array.from({ length: 10001 }, (_, i) => i / 10000));
  let lb = Infinity;
  for (let i = 0; i < pts.length; i += 2) lb = Math.min(lb, Math.hypot(pts[i] - lq[0], pts[i + 1] - lq[1]));
  assert.ok(lr.distance <= lb + 1e-10, `loop: ${lr.distance} vs ${lb}`);
  // 3D
  const c3 = new BetaCurve(P7_3D, 0.25);
  const p3 = c3.project([3, 1, 3]);
  assert.equal(p3.point.length, 3);
  assert.ok(p3.t >= 0 && p3.t <= 1 && p3.distance >= 0);
  for (const x of [c, l, c3]) x.free();
});

test('intersectLine: exact crossings, ascending, tangential touching once', () => {
  const c = parabola();
  nearAll(c.intersectLine([0, 0.25], [1, 0.25]), [0.25, 0.75], 1e-14, 'y = 1/4');
  nearAll(c.intersectLine([-5, 0], [5, 0]), [0.5], 1e-7, 'tangent y = 0');
  assert.equal(c.intersectLine([0, -1], [1, -1]).length, 0, 'y = −1 misses');
  nearAll(sCubic().intersectLine([0, 0], [1, 0]), [0, 0.5, 1], 1e-14, 'S and the x-axis');
  c.free();
});

test('intersect: parabola against a segment, its mirror image, any families', () => {
  const c = parabola();
  const seg = new Curve('bernstein', 1, [-1, 0.25, 1, 0.25]);
  const tu = c.intersect(seg, 1e-12);
  nearAll(tu, [0.25, 0.25, 0.75, 0.75], 1e-10, 'parabola × segment');
  const down = new Curve('bernstein', 2, [-1, -0.5, 0, 1.5, 1, -0.5]); // y = ½ − x²
  nearAll(c.intersect(down), [0.25, 0.25, 0.75, 0.75], 1e-8, 'parabola × mirror');
  // Sextics of different families: every pair lies on both curves within tol.
  const a = new AlphaCurve(P7, 0.5);
  const b = new BetaCurve(P7.map((v, i) => (i % 2 ? 2 - v : v)), 0.25);
  const ab = a.intersect(b, 1e-10);
  assert.ok(ab.length >= 2 && ab.length % 2 === 0, `${ab.length / 2} points`);
  for (let k = 0; k < ab.length; k += 2) {
    const p = a.eval(ab[k]);
    const q = b.eval(ab[k + 1]);
    assert.ok(Math.hypot(p[0] - q[0], p[1] - q[1]) <= 2e-10, `pair ${k / 2}`);
  }
  for (const x of [c, seg, down, a, b]) x.free();
});

test('selfIntersections: the symmetric loop at t = (7 ∓ √21)/14', () => {
  const l = loop();
  nearAll(l.selfIntersections(1e-12), [(7 - Math.sqrt(21)) / 14, (7 + Math.sqrt(21)) / 14], 1e-9, 'loop');
  assert.equal(parabola().selfIntersections().length, 0);
  l.free();
});

/** Distance from point (x, y) to the segment a–b. */
function segDist(x, y, a, b) {
  const dx = b[0] - a[0];
  const dy = b[1] - a[1];
  const L2 = dx * dx + dy * dy;
  const u = L2 > 0 ? Math.min(1, Math.max(0, ((x - a[0]) * dx + (y - a[1]) * dy) / L2)) : 0;
  return Math.hypot(x - a[0] - u * dx, y - a[1] - u * dy);
}

test('flatten: vertices on the parabola, every arc within tol of its chord', () => {
  const c = parabola();
  for (const tol of [0.25, 1e-2, 1e-4]) {
    const f = c.flatten(tol);
    assert.ok(f instanceof Float64Array && f.length % 2 === 0 && f.length >= 4);
    const v = [];
    for (let i = 0; i < f.length; i += 2) v.push([f[i], f[i + 1]]);
    nearAll(v[0], [-1, 1], 0, 'starts at p(0)');
    nearAll(v.at(-1), [1, 1], 0, 'ends at p(1)');
    let worst = 0;
    for (let k = 0; k + 1 < v.length; k++) {
      const [x0] = v[k];
      const [x1] = v[k + 1];
      assert.ok(x1 > x0, 'monotone in x');
      near(v[k][1], x0 * x0, 1e-12, 'vertex on the curve');
      for (let j = 0; j <= 64; j++) {
        const x = x0 + ((x1 - x0) * j) / 64;
        worst = Math.max(worst, segDist(x, x * x, v[k], v[k + 1]));
      }
    }
    assert.ok(worst <= tol, `tol ${tol}: deviation ${worst}`);
    // Few segments: the optimum is ∫ √(κ/(8 tol)) ds; allow 1.2× + 2 (SPEC §9).
    const opt = integrate((t) => Math.sqrt(c.curvature(t) / (8 * tol)) * Math.hypot(...c.deriv(t)));
    assert.ok(v.length - 1 <= 1.2 * opt + 2 + 1, `${v.length - 1} segments, optimum ${opt.toFixed(1)}`);
  }
  c.free();
});

/** ∫₀¹ f by the composite Simpson rule on 2000 panels. */
function integrate(f) {
  const n = 2000;
  let s = f(0) + f(1);
  for (let i = 1; i < n; i++) s += (i % 2 ? 4 : 2) * f(i / n);
  return s / (3 * n);
}

/** The points of flat cubic pieces, sampled (cubic Bernstein form) at `m + 1` parameters each. */
function sampleCubics(c, dim, m) {
  const out = [];
  for (let k = 0; k < c.length; k += 4 * dim) {
    for (let j = 0; j <= m; j++) {
      const u = j / m;
      const s = 1 - u;
      const w = [s * s * s, 3 * s * s * u, 3 * s * u * u, u * u * u];
      const p = [];
      for (let d = 0; d < dim; d++) p.push(w.reduce((acc, wi, i) => acc + wi * c[k + i * dim + d], 0));
      out.push(p);
    }
  }
  return out;
}

/** Distance from (x, y) to the parabola y = x² (|x| ≤ 1) by dense sampling + refinement. */
function parabolaDist(x, y) {
  let best = Infinity;
  let bx = 0;
  for (let i = 0; i <= 400; i++) {
    const u = -1 + i / 200;
    const d = Math.hypot(u - x, u * u - y);
    if (d < best) [best, bx] = [d, u];
  }
  let h = 1 / 200;
  for (let it = 0; it < 60; it++, h /= 2) {
    for (const u of [bx - h, bx + h]) {
      const v = Math.min(1, Math.max(-1, u));
      const d = Math.hypot(v - x, v * v - y);
      if (d < best) [best, bx] = [d, v];
    }
  }
  return best;
}

test('toCubics: pieces chain from p(0) to p(1) within tol of the parabola', () => {
  const c = parabola();
  for (const tol of [1e-2, 1e-4, 1e-6]) {
    const k = c.toCubics(tol);
    assert.ok(k.length > 0 && k.length % 8 === 0, `length ${k.length}`);
    nearAll(k.subarray(0, 2), [-1, 1], 0, 'start');
    nearAll(k.subarray(k.length - 2), [1, 1], 0, 'end');
    for (let i = 8; i < k.length; i += 8) {
      nearAll(k.subarray(i, i + 2), Array.from(k.subarray(i - 2, i)), 0, `piece ${i / 8} starts at the previous end`);
    }
    let worst = 0;
    for (const [x, y] of sampleCubics(k, 2, 64)) worst = Math.max(worst, parabolaDist(x, y));
    assert.ok(worst <= tol * (1 + 1e-6), `tol ${tol}: cubics → curve ${worst}`);
  }
  // The S-cubic (x = 3t): the vertical distance |y − y(x/3)| bounds the distance to it.
  const s = sCubic();
  for (const tol of [1e-3, 1e-9]) {
    let worst = 0;
    for (const [x, y] of sampleCubics(s.toCubics(tol), 2, 64)) {
      const t = x / 3;
      assert.ok(t >= -tol && t <= 1 + tol, `x = ${x} beyond the curve`);
      const u = Math.min(1, Math.max(0, t));
      worst = Math.max(worst, Math.hypot(x - 3 * u, y - 3 * u * (1 - u) * (1 - 2 * u)));
    }
    assert.ok(worst <= tol * (1 + 1e-6), `S tol ${tol}: ${worst}`);
  }
  const c3 = new AlphaCurve(P7_3D, 0.5).toCubics(1e-3);
  assert.equal(c3.length % 12, 0, '3D: 12 numbers a piece');
  c.free();
  s.free();
});

/** The numbers of an `M x y C x y …` path; throws on anything else. */
function parsePath(d) {
  const m = /^M (\S+) (\S+)(?: C ((?:\S+ ?)+))?$/.exec(d);
  assert.ok(m, `path syntax: ${d.slice(0, 80)}`);
  const nums = [m[1], m[2], ...(m[3] ? m[3].trim().split(' ') : [])].map(Number);
  assert.ok(nums.every(Number.isFinite), 'numbers');
  assert.equal((nums.length - 2) % 6, 0, 'six numbers per cubic');
  return nums;
}

test('toSVGPath: the toCubics pieces as M … C …, exact or rounded to digits', () => {
  const c = new AlphaCurve(P7, 0.5);
  const k = c.toCubics(1e-3);
  const d = c.toSVGPath(1e-3);
  assert.equal(typeof d, 'string');
  const nums = parsePath(d);
  // The start, then the last three points of every piece, bit for bit (shortest round trip).
  const want = [k[0], k[1]];
  for (let i = 0; i < k.length; i += 8) want.push(...k.subarray(i + 2, i + 8));
  assert.deepEqual(nums, want);
  const d2 = c.toSVGPath(1e-3, 2);
  const n2 = parsePath(d2);
  assert.equal(n2.length, want.length);
  n2.forEach((x, i) => {
    near(x, want[i], 0.005 + 1e-12, `rounded [${i}]`);
    assert.ok(Math.abs(x * 100 - Math.round(x * 100)) < 1e-6, `${x} has at most 2 decimals`);
  });
  assert.ok(!/-0(?![.\d])/.test(d2), 'no −0');
  assert.match(c.toSVGPath(1e-3, 0), /^M 0 0 C /);
  c.free();
});

test('bad input throws RangeError/TypeError naming the argument; the module stays usable', () => {
  const c = parabola();
  const c3 = new AlphaCurve(P7_3D, 0.5);
  const range = (f, name) => assert.throws(f, (e) => e instanceof RangeError && e.message.includes(name), name);
  const type = (f, name) => assert.throws(f, (e) => e instanceof TypeError && e.message.includes(name), name);
  for (const tol of [0, -1, NaN, Infinity, -Infinity]) {
    range(() => c.length(tol), 'tol');
    range(() => c.lengthRange(0, 1, tol), 'tol');
    range(() => c.tAtLength(0.5, tol), 'tol');
    range(() => c.project([0, 0], tol), 'tol');
    range(() => c.intersect(c, tol), 'tol');
    range(() => c.selfIntersections(tol), 'tol');
    range(() => c.flatten(tol), 'tol');
    range(() => c.toCubics(tol), 'tol');
    range(() => c.toSVGPath(tol), 'tol');
  }
  range(() => c.project([0, 0, 0]), 'q');
  range(() => c.project([0]), 'q');
  range(() => c.project([0, NaN]), 'q');
  type(() => c.project('ab'), 'q');
  range(() => c3.project([0, 0]), 'q');
  range(() => c.intersectLine([0, 0], [NaN, 1]), 'b');
  range(() => c.intersectLine([0], [1, 1]), 'a');
  range(() => c.curvature(NaN), 't');
  range(() => c.toSVGPath(1e-3, 2.5), 'digits');
  range(() => c.toSVGPath(1e-3, -1), 'digits');
  range(() => c.toSVGPath(1e-3, 16), 'digits');
  range(() => c.flatten(1e-300), 'tol');
  for (const f of [() => c3.area(), () => c3.inflections(), () => c3.intersectLine([0, 0], [1, 1]),
    () => c3.selfIntersections(), () => c3.intersect(c), () => c3.toSVGPath(1e-3)]) type(f, 'this');
  type(() => c.intersect(c3), 'other');
  for (const junk of [null, undefined, 3, 'curve', {}, [1, 2], { toBezier: () => new Float64Array(6), dim: 2 }]) {
    type(() => c.intersect(junk), 'other');
  }
  const gone = parabola();
  gone.free();
  type(() => c.intersect(gone), 'other');
  assert.throws(() => gone.length(), Error);
  assert.throws(() => gone.project([0, 0]), Error);
  // still usable, same answers
  near(c.area(), 4 / 3, 1e-15, 'area after errors');
  c.free();
  c3.free();
});
