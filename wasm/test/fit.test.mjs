// Fitting and splines in the built package: minEnergyParameter against the energy computed
// here in JavaScript from the Bernstein Gram formula (on toBezier, tested elsewhere),
// bestParameter recovering a known parameter, fitCurve / fitSpline within tol by distances
// measured here, Spline.interpolate through the data with continuous derivatives, local
// tension, errors, and flat memory.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import init, {
  AlphaCurve, BetaCurve, Curve, Spline, bestParameter, fitCurve, fitSpline, minEnergyParameter,
} from './load-fit.mjs';

const ZIGZAG = [0, 0, 1, 2, 2, 0, 3, 2, 4, 0, 5, 2, 6, 0];
const WAVE = [0, 0, 1, 1.5, 2.5, 1, 3, -1, 4.5, -0.5, 5, 1, 6, 0];

function binom(n, k) {
  let r = 1;
  for (let i = 1; i <= k; i++) r = (r * (n - k + i)) / i;
  return r;
}

/** ∫₀¹ |p″|² of the 2D Bézier polygon `v` (flat): n²(n−1)² Σ Δ²Vᵢ·Δ²Vⱼ Gᵢⱼ, with
 *  Gᵢⱼ = C(m,i) C(m,j) / ((2m+1) C(2m,i+j)), m = n − 2. */
function bendingEnergy(v) {
  const n = v.length / 2 - 1;
  const m = n - 2;
  const d = [];
  for (let i = 0; i <= m; i++) {
    d.push([0, 1].map((k) => v[2 * (i + 2) + k] - 2 * v[2 * (i + 1) + k] + v[2 * i + k]));
  }
  let e = 0;
  for (let i = 0; i <= m; i++) {
    for (let j = 0; j <= m; j++) {
      const g = (binom(m, i) * binom(m, j)) / ((2 * m + 1) * binom(2 * m, i + j));
      e += g * (d[i][0] * d[j][0] + d[i][1] * d[j][1]);
    }
  }
  return (n * (n - 1)) ** 2 * e;
}

const energyAt = (family, n, pts, p) => {
  const c = new Curve(family, n, pts, p);
  const e = bendingEnergy(c.toBezier());
  c.free();
  return e;
};

/** The vertex of the parabola through (a, E(a)), (b, E(b)), (c, E(c)). */
function vertex(f, a, b, c) {
  const [fa, fb, fc] = [f(a), f(b), f(c)];
  const num = (b - a) ** 2 * (fb - fc) - (b - c) ** 2 * (fb - fa);
  const den = (b - a) * (fb - fc) - (b - c) * (fb - fa);
  return b - num / (2 * den);
}

/** Distance from (x, y) to a dense polyline of `pts` (flat): the distance to the curve up to
 *  the chord error of the sampling. */
function distance(pts, x, y) {
  let best = Infinity;
  for (let i = 0; i + 3 < pts.length; i += 2) {
    const [ax, ay, bx, by] = [pts[i], pts[i + 1], pts[i + 2], pts[i + 3]];
    const [dx, dy] = [bx - ax, by - ay];
    const l2 = dx * dx + dy * dy;
    const u = l2 > 0 ? Math.min(1, Math.max(0, ((x - ax) * dx + (y - ay) * dy) / l2)) : 0;
    best = Math.min(best, Math.hypot(ax + u * dx - x, ay + u * dy - y));
  }
  return best;
}

const grid = (k, per) => Float64Array.from({ length: k * per + 1 }, (_, i) => i / per);

test('minEnergyParameter is the vertex of the exact quadratic E(α), E(β)', () => {
  for (const [family, n, pts] of [['alpha', 6, ZIGZAG], ['beta', 6, ZIGZAG], ['alpha', 6, WAVE],
    ['beta', 6, WAVE], ['alpha', 8, [...WAVE, 7, 2, 8, 0]]]) {
    const e = (p) => energyAt(family, n, pts, p);
    const expected = vertex(e, 0, 0.5, 1);
    const got = minEnergyParameter(family, new Float64Array(pts));
    assert.ok(Math.abs(got - Math.min(expected, 1)) <= 1e-9, `${family} ${n}: ${got} vs ${expected}`);
    assert.ok(e(got) <= e(got + 1e-4) && e(got) <= e(got - 1e-4) || got === 1);
    // jerk differs from bending, and the explicit name gives the same as the default
    assert.equal(minEnergyParameter(family, pts, 'bending'), got);
    const j = call(() => minEnergyParameter(family, pts, 'jerk'));
    assert.ok(j === undefined || Number.isFinite(j));
  }
  // 3D with dim = 3: a planar curve lifted to z = x gives the parameter of the tilted plane
  const lifted = [];
  for (let i = 0; i < 7; i++) lifted.push(ZIGZAG[2 * i], ZIGZAG[2 * i + 1], 0);
  assert.equal(minEnergyParameter('alpha', lifted, undefined, 3), minEnergyParameter('alpha', ZIGZAG));
});

function call(f) {
  try {
    return f();
  } catch (e) {
    assert.ok(e instanceof RangeError, String(e));
    return undefined;
  }
}

test('withMinEnergy on every class equals minEnergyParameter; errors are typed', () => {
  const a = new AlphaCurve(ZIGZAG, 0.5).withMinEnergy();
  assert.ok(a instanceof AlphaCurve);
  assert.equal(a.alpha, minEnergyParameter('alpha', ZIGZAG));
  assert.deepEqual(Array.from(a.points), ZIGZAG);
  const b = new BetaCurve(WAVE, 0).withMinEnergy();
  assert.ok(b instanceof BetaCurve);
  assert.equal(b.beta, minEnergyParameter('beta', WAVE));
  const c = new Curve('beta', 6, WAVE, 0.1).withMinEnergy();
  assert.ok(c instanceof Curve);
  assert.equal(c.parameter, b.beta);
  assert.throws(() => new Curve('bernstein', 6, WAVE).withMinEnergy(), TypeError);
  // α at degree 3: Wang-Ball and Said-Ball coincide, the energy does not depend on α
  assert.throws(() => new Curve('alpha', 3, [0, 0, 1, 1, 2, 1, 3, 0], 0.5).withMinEnergy(),
    /alpha/);
  for (const x of [a, b, c]) x.free();
});

test('minEnergyParameter / bestParameter: errors name the argument', () => {
  assert.throws(() => minEnergyParameter('bernstein', ZIGZAG), TypeError);
  assert.throws(() => minEnergyParameter('nope', ZIGZAG), /family = "nope"/);
  assert.throws(() => minEnergyParameter('alpha', ZIGZAG, 'snap'), /energy = "snap" is not supported; allowed: "bending", "jerk"/);
  assert.throws(() => minEnergyParameter('alpha', ZIGZAG, 3), TypeError);
  assert.throws(() => minEnergyParameter('alpha', ZIGZAG.slice(1)), /points has length 13; expected a multiple of 2/);
  assert.throws(() => minEnergyParameter('alpha', [...ZIGZAG.slice(2), NaN, 0]), /points\[12\]/);
  assert.throws(() => minEnergyParameter('alpha', ZIGZAG, undefined, 4), /dim = 4 is not supported; allowed: 2 or 3/);
  assert.throws(() => minEnergyParameter('alpha', new Float64Array(2 * 26)), RangeError);
  assert.throws(() => bestParameter('beta', ZIGZAG, [0.5, 1]), /samples has length 2; expected a multiple of 3/);
  assert.throws(() => bestParameter('beta', ZIGZAG, []), RangeError);
  assert.throws(() => bestParameter('beta', ZIGZAG, [Infinity, 0, 0]), /samples\[0\]/);
});

test('bestParameter recovers the parameter of sampled curves, 2D and 3D', () => {
  for (const [family, p] of [['alpha', 0.3], ['beta', -0.4], ['alpha', 1]]) {
    const c = new Curve(family, 6, WAVE, p);
    const samples = [];
    for (let j = 0; j <= 10; j++) samples.push(j / 10, ...c.eval(j / 10));
    assert.ok(Math.abs(bestParameter(family, WAVE, samples) - p) <= 1e-12);
    c.free();
  }
  const P3 = [0, 0, 0, 1, 2, 1, 2, 0, 2, 3, 2, 3, 4, 0, 4, 5, 2, 5, 6, 0, 6];
  const c = new Curve('beta', 6, P3, 0.6);
  const samples = [];
  for (let j = 0; j <= 6; j++) samples.push(j / 6, ...c.eval(j / 6));
  assert.ok(Math.abs(bestParameter('beta', P3, samples, 3) - 0.6) <= 1e-12);
  c.free();
});

/** Points along a quarter circle of radius 2 and a spiral (flat). */
const ARC = Float64Array.from({ length: 60 }, (_, i) => {
  const a = (Math.PI / 2) * (Math.floor(i / 2) / 29);
  return i % 2 ? 2 * Math.sin(a) : 2 * Math.cos(a);
});
const SPIRAL = Float64Array.from({ length: 402 }, (_, i) => {
  const a = 0.05 * Math.floor(i / 2);
  const r = 1 + 0.1 * a;
  return i % 2 ? r * Math.sin(a) : r * Math.cos(a);
});

test('fitCurve: every data point within maxError ≤ tol, at the parameters ts', () => {
  for (const [family, p] of [['alpha', 0.5], ['beta', 0], ['bernstein', undefined]]) {
    const f = fitCurve(ARC, family, 6, 1e-5, p);
    assert.ok(f.curve instanceof Curve && f.curve.family === family && f.curve.degree === 6);
    assert.ok(f.maxError <= 1e-5, `${family}: ${f.maxError}`);
    assert.equal(f.ts.length, ARC.length / 2);
    const at = f.curve.evalMany(f.ts);
    let worst = 0;
    for (let j = 0; j < ARC.length; j += 2) {
      worst = Math.max(worst, Math.hypot(at[j] - ARC[j], at[j + 1] - ARC[j + 1]));
    }
    assert.ok(worst <= f.maxError * (1 + 1e-9) + 1e-15, `${worst} > ${f.maxError}`);
    const dense = f.curve.evalMany(grid(1, 4000));
    for (let j = 0; j < ARC.length; j += 2) {
      assert.ok(distance(dense, ARC[j], ARC[j + 1]) <= 1e-5 + 1e-7);
    }
    f.curve.free();
  }
});

test('fitSpline: G¹ spline with every data point within tol (distances measured here)', () => {
  for (const [family, p, tol] of [['alpha', 0.5, 1e-3], ['beta', 0.5, 1e-4]]) {
    const { spline, maxError } = fitSpline(SPIRAL, family, 6, tol, p);
    assert.ok(spline instanceof Spline);
    assert.equal(spline.continuity, 'G1');
    assert.ok(spline.segmentCount >= 1 && spline.segmentCount < 60, `${spline.segmentCount} pieces`);
    assert.ok(maxError <= tol, `${maxError} > ${tol}`);
    const dense = spline.evalMany(grid(spline.segmentCount, 20000));
    let worst = 0;
    for (let j = 0; j < SPIRAL.length; j += 2) {
      worst = Math.max(worst, distance(dense, SPIRAL[j], SPIRAL[j + 1]));
    }
    // the polyline's distance differs from the curve's by at most its chord error (~1e-8)
    assert.ok(worst <= tol * 1.001, `${worst} > ${tol}`);
    assert.ok(Math.abs(worst - maxError) <= tol * 2e-3, `${worst} vs ${maxError}`);
    spline.free();
  }
});

test('fitCurve / fitSpline: bad input throws a RangeError naming it', () => {
  assert.throws(() => fitCurve([0, 0], 'alpha', 6, 1e-3, 0.5), /data/);
  assert.throws(() => fitCurve([0, 0, 1, 1, 1, 1, 2, 0], 'alpha', 6, 1e-3, 0.5), /data\[2\]/);
  assert.throws(() => fitCurve([0, 0, 1, NaN], 'alpha', 6, 1e-3, 0.5), /data\[3\]/);
  for (const tol of [0, -1, NaN, Infinity]) {
    assert.throws(() => fitCurve(ARC, 'alpha', 6, tol, 0.5), /tol/);
    assert.throws(() => fitSpline(ARC, 'alpha', 6, tol, 0.5), /tol/);
  }
  assert.throws(() => fitCurve(ARC, 'alpha', 6, 1e-3), TypeError);
  assert.throws(() => fitCurve(ARC, 'alpha', 6, 1e-3, 2), /alpha = 2/);
  assert.throws(() => fitSpline(ARC, 'alpha', 2, 1e-3, 0.5), /degree/);
  assert.throws(() => fitSpline(ARC, 'alpha', 25, 1e-3, 0.5), /degree/);
  assert.throws(() => fitSpline(ARC, 'alpha', 6, 1e-3, 0.5, 5), /dim = 5/);
});

const DATA = [0, 0, 1, 1, 2.5, 0.5, 3, -1, 4.5, 0, 5, 1.5];

/** |a − b|∞ relative to max(1, |b|∞). */
const rel = (a, b) => Math.max(...a.map((x, i) => Math.abs(x - b[i]))) / Math.max(1, ...b.map(Math.abs));

function joinsAreContinuous(s, second) {
  const curves = s.toCurves();
  assert.equal(curves.length, s.segmentCount);
  const k = curves.length;
  const joins = s.closed ? k : k - 1;
  for (let i = 0; i < joins; i++) {
    const [a, b] = [curves[i], curves[(i + 1) % k]];
    assert.ok(rel(Array.from(a.eval(1)), Array.from(b.eval(0))) <= 1e-12, `G0 at join ${i}`);
    assert.ok(rel(Array.from(a.deriv(1)), Array.from(b.deriv(0))) <= 1e-12, `C1 at join ${i}`);
    if (second) {
      // p″ by the hodograph's hodograph: differences of deriv of split halves are too coarse,
      // so compare the second differences of the Bézier polygons at the join
      const [va, vb] = [a.toBezier(), b.toBezier()];
      const n = a.degree;
      const end = [0, 1].map((c) => va[2 * n + c] - 2 * va[2 * (n - 1) + c] + va[2 * (n - 2) + c]);
      const start = [0, 1].map((c) => vb[c] - 2 * vb[2 + c] + vb[4 + c]);
      assert.ok(rel(end, start) <= 1e-12, `C2 at join ${i}: ${end} vs ${start}`);
    }
  }
  for (const c of curves) c.free();
}

test('Spline.interpolate: through the data, continuity at every join, every end condition', () => {
  for (const [family, p] of [['alpha', 0.5], ['beta', 0.25], ['bernstein', undefined]]) {
    for (const continuity of ['C1', 'C2', 'G1', 'G2']) {
      for (const ends of ['natural', 'periodic', undefined, [1, 0, 0, -1]]) {
        const s = Spline.interpolate(family, 6, DATA, continuity, ends, p);
        const k = DATA.length / 2 - (ends === 'periodic' ? 0 : 1);
        assert.equal(s.segmentCount, k);
        assert.equal(s.closed, ends === 'periodic');
        assert.equal(s.family, family);
        assert.equal(s.degree, 6);
        assert.equal(s.dim, 2);
        assert.deepEqual(Array.from(s.knots), Array.from({ length: k + 1 }, (_, i) => i));
        for (let j = 0; j < DATA.length / 2; j++) {
          assert.ok(rel(Array.from(s.eval(j)), DATA.slice(2 * j, 2 * j + 2)) <= 1e-12);
        }
        if (Array.isArray(ends)) {
          assert.ok(rel(Array.from(s.deriv(0)), [1, 0]) <= 1e-12);
          assert.ok(rel(Array.from(s.deriv(k)), [0, -1]) <= 1e-12);
        }
        joinsAreContinuous(s, continuity === 'C2' || continuity === 'G2');
        s.free();
      }
    }
  }
  const g0 = Spline.interpolate('alpha', 3, DATA, 'G0', 'natural', 0.5);
  assert.deepEqual(Array.from(g0.eval(0.5)), [0.5, 0.5]);
  g0.free();
  // 3D
  const d3 = [0, 0, 0, 1, 1, 1, 2, 0, 3, 3, 1, 2];
  const s3 = Spline.interpolate('beta', 5, d3, 'C2', 'natural', 0.5, 3);
  assert.equal(s3.dim, 3);
  assert.ok(rel(Array.from(s3.eval(2)), [2, 0, 3]) <= 1e-12);
  s3.free();
});

test('Spline: segments, evalMany, setParameter keeps the joins, box and nearest', () => {
  const s = Spline.interpolate('alpha', 6, DATA, 'C2', 'natural', 0.5);
  const k = s.segmentCount;
  assert.deepEqual(Array.from(s.parameters), Array(k).fill(0.5));
  const us = grid(k, 7);
  const many = s.evalMany(us);
  for (let i = 0; i < us.length; i++) assert.deepEqual(Array.from(many.slice(2 * i, 2 * i + 2)), Array.from(s.eval(us[i])));
  const seg = s.segment(1);
  assert.ok(seg instanceof Curve && seg.parameter === 0.5);
  assert.deepEqual(Array.from(seg.eval(0.25)), Array.from(s.eval(1.25)));
  seg.free();
  const before = Array.from(s.eval(2.5));
  s.setParameter(2, 0.9);
  assert.equal(s.parameters[2], 0.9);
  assert.notDeepEqual(Array.from(s.eval(2.5)), before, 'the tension changed the segment');
  joinsAreContinuous(s, true);
  for (let j = 0; j < DATA.length / 2; j++) assert.ok(rel(Array.from(s.eval(j)), DATA.slice(2 * j, 2 * j + 2)) <= 1e-12);
  assert.throws(() => s.setParameter(2, 5), /alpha = 5/);
  assert.throws(() => s.setParameter(k, 0.5), /index/);
  assert.throws(() => s.setParameter(0.5, 0.5), /index/);
  assert.throws(() => s.segment(-1), /index/);
  assert.equal(s.parameters[2], 0.9, 'failed calls leave the spline unchanged');
  const box = s.boundingBox();
  const dense = s.evalMany(grid(k, 500));
  for (let i = 0; i < dense.length; i += 2) {
    assert.ok(dense[i] >= box[0] - 1e-12 && dense[i] <= box[2] + 1e-12);
    assert.ok(dense[i + 1] >= box[1] - 1e-12 && dense[i + 1] <= box[3] + 1e-12);
  }
  const q = [2, 3];
  const near = s.nearest(q);
  assert.ok(near.distance <= distance(dense, 2, 3) + 1e-9);
  assert.ok(Math.abs(Math.hypot(near.point[0] - 2, near.point[1] - 3) - near.distance) <= 1e-12);
  assert.deepEqual(Array.from(near.point), Array.from(s.eval(near.u)));
  assert.throws(() => s.nearest([2]), /q/);
  assert.throws(() => s.nearest(q, 0), /tol/);
  s.free();
});

/** The distance from (x, y) to the flat 2D polyline `v`. */
function toPolyline(v, x, y) {
  let best = Infinity;
  for (let i = 0; i + 3 < v.length; i += 2) {
    const [ax, ay, dx, dy] = [v[i], v[i + 1], v[i + 2] - v[i], v[i + 3] - v[i + 1]];
    const l2 = dx * dx + dy * dy;
    const t = l2 > 0 ? Math.min(1, Math.max(0, ((x - ax) * dx + (y - ay) * dy) / l2)) : 0;
    best = Math.min(best, Math.hypot(ax + t * dx - x, ay + t * dy - y));
  }
  return best;
}

test('Spline: length, flatten, toCubics and toSVGPath, measured here', () => {
  const s = Spline.interpolate('beta', 6, DATA, 'C2', 'natural', 0.5);
  const k = s.segmentCount;
  // Length: composite Simpson on |s′| from deriv (an independent quadrature; 4000 intervals
  // per segment of these smooth sextics: error far below 1e-9).
  let ref = 0;
  const m = 4000;
  for (let i = 0; i < k * m; i++) {
    const [u0, u1] = [i / m, (i + 1) / m];
    const f = (u) => Math.hypot(...s.deriv(u));
    ref += ((u1 - u0) / 6) * (f(u0) + 4 * f((u0 + u1) / 2) + f(u1));
  }
  assert.ok(Math.abs(s.length(1e-10) - ref) <= 1e-9, `${s.length(1e-10)} vs ${ref}`);
  assert.equal(s.length(), s.length(1e-9));
  const dense = s.evalMany(grid(k, 400));
  const tol = 1e-3;
  const line = s.flatten(tol);
  assert.deepEqual(Array.from(line.slice(0, 2)), Array.from(s.eval(0)));
  assert.deepEqual(Array.from(line.slice(-2)), Array.from(s.eval(k)));
  for (let i = 0; i < dense.length; i += 2) {
    assert.ok(toPolyline(line, dense[i], dense[i + 1]) <= tol, `sample ${i / 2} off the polyline`);
  }
  const c = s.toCubics(tol);
  assert.equal(c.length % 8, 0);
  for (let i = 8; i < c.length; i += 8) assert.deepEqual([c[i], c[i + 1]], [c[i - 2], c[i - 1]], 'pieces chain');
  // Every sampled cubic point within tol of the spline (nearest), and the SVG path is exactly
  // these numbers.
  for (let i = 0; i < c.length; i += 8) {
    for (const t of [0.25, 0.5, 0.75]) {
      const b = [0, 1].map((d) => (1 - t) ** 3 * c[i + d] + 3 * (1 - t) ** 2 * t * c[i + 2 + d]
        + 3 * (1 - t) * t * t * c[i + 4 + d] + t ** 3 * c[i + 6 + d]);
      assert.ok(s.nearest(b, 1e-12).distance <= tol);
    }
  }
  const d = s.toSVGPath(tol);
  const nums = d.split(/[ MC]+/).filter(Boolean).map(Number);
  const want = [c[0], c[1]];
  for (let i = 0; i < c.length; i += 8) want.push(...c.slice(i + 2, i + 8));
  assert.deepEqual(nums, want);
  assert.match(d, /^M -?[\d.e-]+ -?[\d.e-]+ C /);
  assert.match(s.toSVGPath(tol, 2), /^M 0 0 C /);
  for (const bad of [0, -1, NaN, Infinity]) {
    assert.throws(() => s.length(bad), (e) => e instanceof RangeError && /tol/.test(e.message));
    assert.throws(() => s.flatten(bad), (e) => e instanceof RangeError && /tol/.test(e.message));
    assert.throws(() => s.toCubics(bad), (e) => e instanceof RangeError && /tol/.test(e.message));
    assert.throws(() => s.toSVGPath(bad), (e) => e instanceof RangeError && /tol/.test(e.message));
  }
  assert.throws(() => s.length('1'), TypeError);
  assert.throws(() => s.toSVGPath(tol, 1.5), /digits/);
  const s3 = Spline.interpolate('alpha', 6, [0, 0, 0, 1, 1, 1, 2, 0, 2], 'C2', 'natural', 0.5, 3);
  assert.equal(s3.flatten(tol).length % 3, 0);
  assert.equal(s3.toCubics(tol).length % 12, 0);
  assert.throws(() => s3.toSVGPath(tol), TypeError);
  s3.free();
  s.free();
});

test('Spline.interpolate: errors name the argument', () => {
  assert.throws(() => Spline.interpolate('alpha', 6, DATA, 'C3', 'natural', 0.5),
    /continuity = "C3" is not supported; allowed: "G0", "G1", "C1", "G2", "C2"/);
  assert.throws(() => Spline.interpolate('alpha', 6, DATA, 2, 'natural', 0.5), TypeError);
  assert.throws(() => Spline.interpolate('alpha', 6, DATA, undefined, 'natural', 0.5), TypeError);
  assert.throws(() => Spline.interpolate('alpha', 6, DATA, 'C2', 'open', 0.5), /ends = "open"/);
  assert.throws(() => Spline.interpolate('alpha', 6, DATA, 'C2', [1, 0, 0], 0.5), /ends/);
  assert.throws(() => Spline.interpolate('alpha', 6, DATA, 'C2', {}, 0.5), TypeError);
  assert.throws(() => Spline.interpolate('alpha', 6, [0, 0], 'C2', 'natural', 0.5), /data/);
  assert.throws(() => Spline.interpolate('alpha', 6, [0, 0, 0, 0, 1, 1], 'C2', 'natural', 0.5), /data\[1\]/);
  assert.throws(() => Spline.interpolate('alpha', 2, DATA, 'C2', 'natural', 0.5), /degree/);
  assert.throws(() => Spline.interpolate('alpha', 6, DATA, 'C2', 'natural'), TypeError);
  assert.throws(() => Spline.interpolate('alpha', 6, DATA.slice(2), 'C2', 'natural', 0.5, 3), /data has length 10; expected a multiple of 3/);
  const s = Spline.interpolate('alpha', 6, DATA, 'C2', 'natural', 0.5);
  assert.throws(() => s.eval(NaN), RangeError);
  assert.throws(() => s.evalMany([0, Infinity]), /us\[1\]/);
  s.free();
});

test('20 000 interpolate/fit/free cycles keep the wasm memory flat', async () => {
  const wasm = await init();
  const bytes = () => wasm.memory.buffer.byteLength;
  let sink = 0;
  const cycle = (i) => {
    const s = Spline.interpolate('alpha', 6, DATA, i % 2 ? 'C2' : 'C1', 'natural', 0.5);
    s.setParameter(i % 5, 0.25);
    sink += s.eval(1.5)[0] + s.parameters[0];
    const c = s.segment(i % 5);
    sink += c.eval(0.5)[1];
    c.free();
    for (const x of s.toCurves()) x.free();
    s.free();
    if (i % 20 === 0) {
      const f = fitCurve(ARC, 'beta', 6, 1e-3, 0.5);
      sink += f.maxError;
      f.curve.free();
      const g = fitSpline(ARC, 'alpha', 6, 1e-2, 0.5);
      sink += g.maxError;
      g.spline.free();
    }
    sink += minEnergyParameter('alpha', ZIGZAG);
    assert.throws(() => Spline.interpolate('alpha', 6, DATA, 'C3', 'natural', 0.5), RangeError);
    assert.throws(() => fitCurve([0, 0], 'alpha', 6, 1e-3, 0.5), RangeError);
  };
  for (let i = 0; i < 1000; i++) cycle(i);
  const before = bytes();
  for (let i = 0; i < 20000; i++) cycle(i);
  assert.ok(Number.isFinite(sink));
  assert.equal(bytes(), before, `wasm memory grew from ${before} to ${bytes()} bytes`);
});

test('two modules: ballcurve/fit is a superset of ballcurve, which carries no fitting', async () => {
  const main = await import('./load.mjs');
  const fit = await import('./load-fit.mjs');
  const mainKeys = Object.keys(main).sort();
  const missing = mainKeys.filter((k) => !(k in fit));
  assert.deepEqual(missing, [], 'exports of ballcurve missing from ballcurve/fit');
  for (const k of ['Spline', 'fitCurve', 'fitSpline', 'minEnergyParameter', 'bestParameter']) {
    assert.ok(k in fit, `ballcurve/fit exports ${k}`);
    assert.ok(!(k in main), `ballcurve does not export ${k}`);
  }
  const P = new Float64Array(ZIGZAG);
  const a = new main.AlphaCurve(P, 0.5);
  const f = new fit.AlphaCurve(P, 0.5);
  assert.equal(typeof a.withMinEnergy, 'undefined');
  assert.equal(typeof a.energy, 'undefined');
  // Same core, same numbers.
  for (const t of [0, 0.125, 0.5, 0.9]) assert.deepEqual(Array.from(f.eval(t)), Array.from(a.eval(t)));
  assert.deepEqual(Array.from(f.bbox()), Array.from(a.bbox()));
  // Curves are read by value across modules (toBezier), so geometry between them works...
  const other = new main.Curve('bernstein', 1, new Float64Array([0, 2, 6, -1]));
  assert.deepEqual(Array.from(f.intersect(other)), Array.from(a.intersect(other)));
  // ...while a class argument of the other module is refused in JavaScript, not trapped.
  const s = new main.Samples(4);
  assert.throws(() => f.evalSamples(s), (e) => e instanceof Error && !(e instanceof WebAssembly.RuntimeError));
  assert.deepEqual(Array.from(f.eval(0.5)), [3, 0.9375], 'fit module still usable');
  for (const o of [a, f, other, s]) o.free();
});
