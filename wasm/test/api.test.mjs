// The JS API of the built package against exact references derived by hand from SPEC §2–3
// (and BigInt binomials), every error path, and evalMany ≡ eval (up to rounding) ≡ evalManyInto.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import {
  AlphaCurve, BetaCurve, Curve, alphaBasis, betaBasis, alphaMatrix, betaMatrix, basis,
  basisDeriv, basisMatrix, admissibleInterval, alphaGeometry, betaGeometry, Samples,
} from './load.mjs';

const ZIGZAG = [0, 0, 1, 2, 2, 0, 3, 2, 4, 0, 5, 2, 6, 0];
const P = () => new Float64Array(ZIGZAG);
const P3 = () => new Float64Array([0, 0, 0, 1, 2, 1, 2, 0, 2, 3, 2, 3, 4, 0, 4, 5, 2, 5, 6, 0, 6]);

/** |a − b| ≤ tol·max(1, |b|) for every entry. */
function close(actual, expected, tol = 4e-16) {
  assert.equal(actual.length, expected.length, 'length');
  for (let i = 0; i < expected.length; i++) {
    const err = Math.abs(actual[i] - expected[i]);
    assert.ok(err <= tol * Math.max(1, Math.abs(expected[i])), `[${i}]: ${actual[i]} vs ${expected[i]}`);
  }
}

function binom(n, k) {
  let r = 1n;
  for (let i = 1n; i <= BigInt(k); i++) r = (r * (BigInt(n) - BigInt(k) + i)) / i;
  return r;
}

test('alphaBasis at t = 1/2 is exact (SPEC §2 Definition 1)', () => {
  for (const a of [0, 0.25, 0.5, 1, -0.5]) {
    // b0 = (1 − 2αt + αt²) s², b1 = (2 + 2α − 4αt) t s³, b2 = (4 + 6α) t² s⁴, b3 = (8 + 12α) t³ s³
    const b0 = (1 - a + a / 4) / 4, b1 = 2 / 16, b2 = (4 + 6 * a) / 64, b3 = (8 + 12 * a) / 64;
    assert.deepEqual(Array.from(alphaBasis(a, 0.5)), [b0, b1, b2, b3, b2, b1, b0]);
  }
});

test('betaBasis at t = 1/2 is exact (SPEC §3 Definition 3)', () => {
  for (const b of [0, 0.5, 1, -1.5]) {
    const c0 = (1 - b + b / 4) / 16, c1 = (4 + 2 * b - 3 * b) / 32, c2 = (10 + 5 * b) / 64, c3 = 20 / 64;
    assert.deepEqual(Array.from(betaBasis(b, 0.5)), [c0, c1, c2, c3, c2, c1, c0]);
  }
});

test('classic bases at t = 1/2, degree 6 and Bernstein of every degree', () => {
  // Said-Ball: s⁴, 4ts⁴, 10t²s⁴, 20t³s³ …; Wang-Ball: s², 2ts³, 4t²s⁴, 8t³s³ …
  assert.deepEqual(Array.from(basis('said-ball', 6, 0.5)), [4, 8, 10, 20, 10, 8, 4].map((x) => x / 64));
  assert.deepEqual(Array.from(basis('wang-ball', 6, 0.5)), [16, 8, 4, 8, 4, 8, 16].map((x) => x / 64));
  for (let n = 1; n <= 24; n++) {
    const want = Array.from({ length: n + 1 }, (_, i) => Number(binom(n, i)) / 2 ** n);
    assert.deepEqual(Array.from(basis('bernstein', n, 0.5)), want, `n = ${n}`);
  }
  // the families at degree 6 are the sextic bases
  assert.deepEqual(basis('alpha', 6, 0.3, 0.25), alphaBasis(0.25, 0.3));
  assert.deepEqual(basis('beta', 6, 0.7, 0.5), betaBasis(0.5, 0.7));
  // b0'(0) = −(2α + 2), c0'(0) = −(2β + 4), c1'(0) = 2β + 4 (SPEC §2, §3)
  assert.equal(basisDeriv('alpha', 6, 0, 0.5)[0], -3);
  const d = basisDeriv('beta', 6, 0, 0.5);
  assert.equal(d[0], -5);
  assert.equal(d[1], 5);
  // Bernstein derivative of degree 2 at 1/2: B0' = −2s = −1, B1' = 2 − 4t = 0, B2' = 2t = 1
  assert.deepEqual(Array.from(basisDeriv('bernstein', 2, 0.5)), [-1, 0, 1]);
});

/** Row i of M(α) (SPEC §2), rows 4..6 by the mirror rule row_{6−i}[6−j] = row_i[j]. */
function specM(a) {
  const top = [
    [1, (4 - 2 * a) / 6, (6 - 5 * a) / 15, (4 - 4 * a) / 20, (1 - a) / 15, 0, 0],
    [0, (2 + 2 * a) / 6, 4 / 15, (2 - 2 * a) / 20, 0, 0, 0],
    [0, 0, (4 + 6 * a) / 15, 0, 0, 0, 0],
    [0, 0, 0, (8 + 12 * a) / 20, 0, 0, 0],
  ];
  return mirror(top);
}
function specN(b) {
  const top = [
    [1, (2 - 2 * b) / 6, (1 - b) / 15, 0, 0, 0, 0],
    [0, (4 + 2 * b) / 6, (4 - 4 * b) / 15, 0, 0, 0, 0],
    [0, 0, (10 + 5 * b) / 15, 0, 0, 0, 0],
    [0, 0, 0, 1, 0, 0, 0],
  ];
  return mirror(top);
}
function mirror(top) {
  const m = new Array(49).fill(0);
  for (let i = 0; i < 7; i++) {
    for (let j = 0; j < 7; j++) m[7 * i + j] = i <= 3 ? top[i][j] : top[6 - i][6 - j];
  }
  // row 3 is its own mirror image: its entries beyond the middle are the mirror of its first half
  return m;
}

test('alphaMatrix and betaMatrix equal M(α), N(β) of SPEC §2–3, row-major', () => {
  for (const a of [0, 0.25, 0.5, 1, -0.6]) close(alphaMatrix(a), specM(a), 1e-15);
  for (const b of [0, 1 / 3, 1, -1.9]) close(betaMatrix(b), specN(b), 1e-15);
  // α = 0, 1 and β = 1 are single classic bases: entries are correctly rounded quotients
  assert.deepEqual(Array.from(alphaMatrix(1)), specM(1));
  assert.deepEqual(Array.from(betaMatrix(1)), specN(1));
  assert.deepEqual(basisMatrix('alpha', 6, 0.25), alphaMatrix(0.25));
  assert.deepEqual(Array.from(basisMatrix('bernstein', 3)), [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1]);
});

test('AlphaCurve: values, ends, Bézier polygon (SPEC §4), getters and setter', () => {
  const c = new AlphaCurve(P(), 0.5);
  assert.equal(c.dim, 2);
  assert.equal(c.degree, 6);
  assert.equal(c.alpha, 0.5);
  assert.deepEqual(Array.from(c.points), ZIGZAG);
  assert.deepEqual(Array.from(c.eval(0)), [0, 0]);
  assert.deepEqual(Array.from(c.eval(1)), [6, 0]);
  // p(1/2) = Σ Pᵢ bᵢ(1/2) with b = [5, 4, 3.5, 7, 3.5, 4, 5]/32: x = 96/32, y = 30/32
  close(c.eval(0.5), [3, 30 / 32], 1e-15);
  // p'(0) = (2α + 2)(P1 − P0), p'(1) = (2α + 2)(P6 − P5)
  close(c.deriv(0), [3, 6], 1e-14);
  close(c.deriv(1), [3, -6], 1e-14);
  // V1 = ((4 − 2α)P0 + (2 + 2α)P1)/6, V3 = ((4 − 4α)(P0 + P6) + (2 − 2α)(P1 + P5) + (8 + 12α)P3)/20
  const v = c.toBezier();
  assert.equal(v.length, 14);
  close(v.subarray(2, 4), [0.5, 1], 1e-15);
  close(v.subarray(6, 8), [(2 * 6 + 1 * 6 + 14 * 3) / 20, (1 * 4 + 14 * 2) / 20], 1e-15);
  c.alpha = 0;
  assert.equal(c.alpha, 0);
  // α = 0 is Wang-Ball: p(1/2) = Σ Pᵢ Wᵢ(1/2), W = [16, 8, 4, 8, 4, 8, 16]/64
  close(c.eval(0.5), [(8 + 8 + 24 + 16 + 40 + 96) / 64, (16 + 16 + 16) / 64], 1e-15);
  c.free();
});

test('BetaCurve in 3D: ends, derivative, β = 1 is Bézier', () => {
  const q = new BetaCurve(P3(), 0.5);
  assert.equal(q.dim, 3);
  assert.equal(q.beta, 0.5);
  const Q = P3();
  assert.deepEqual(Array.from(q.eval(0)), Array.from(Q.subarray(0, 3)));
  assert.deepEqual(Array.from(q.eval(1)), Array.from(Q.subarray(18, 21)));
  // q'(0) = (2β + 4)(Q1 − Q0) = 5·(1, 2, 1)
  close(q.deriv(0), [5, 10, 5], 1e-14);
  q.beta = 1;
  assert.deepEqual(Array.from(q.toBezier()), Array.from(Q));
  // Bézier at 1/2: Σ C(6,i)/64 Qᵢ
  const w = [1, 6, 15, 20, 15, 6, 1];
  const want = [0, 1, 2].map((k) => w.reduce((acc, wi, i) => acc + (wi * Q[3 * i + k]) / 64, 0));
  close(q.eval(0.5), want, 1e-15);
});

test('construction: 28 points, level 0 = toBezier, levels by lerp, last = eval', () => {
  const c = new AlphaCurve(P(), 1);
  const t = 0.5;
  const tri = c.construction(t);
  assert.equal(tri.length, 28 * 2);
  assert.deepEqual(Array.from(tri.subarray(0, 14)), Array.from(c.toBezier()));
  // level 1, point 0 = (V0 + V1)/2 exactly at t = 1/2
  const v = c.toBezier();
  assert.deepEqual(Array.from(tri.subarray(14, 16)), [(v[0] + v[2]) / 2, (v[1] + v[3]) / 2]);
  close(tri.subarray(54, 56), c.eval(t), 1e-15);
  const g = new Curve('wang-ball', 3, new Float64Array([0, 0, 1, 1, 2, 1, 3, 0]));
  assert.equal(g.construction(0.25).length, 10 * 2);
});

test('split: same class and parameter, halves meet at p(t) and trace the curve', () => {
  for (const c of [new AlphaCurve(P(), 0.25), new BetaCurve(P3(), -1), new Curve('said-ball', 5, new Float64Array(12).map((_, i) => i % 5))]) {
    const [l, r] = c.split(0.3);
    assert.equal(l.constructor, c.constructor);
    assert.equal(l.degree, c.degree);
    close(l.eval(1), c.eval(0.3), 1e-12);
    close(r.eval(0), c.eval(0.3), 1e-12);
    close(l.eval(0.5), c.eval(0.15), 1e-12);
    close(r.eval(0.5), c.eval(0.65), 1e-12);
  }
  const [l] = new AlphaCurve(P(), 0.25).split(0.5);
  assert.equal(l.alpha, 0.25);
});

test('Curve: families, parameter getter/setter, equals the sextic classes', () => {
  const b = new Curve('bernstein', 2, new Float64Array([0, 0, 1, 2, 2, 0]));
  assert.equal(b.family, 'bernstein');
  assert.equal(b.parameter, undefined);
  assert.deepEqual(Array.from(b.eval(0.5)), [1, 1]);
  const a = new Curve('alpha', 6, P(), 0.5);
  assert.equal(a.family, 'alpha');
  assert.equal(a.parameter, 0.5);
  assert.deepEqual(a.eval(0.3), new AlphaCurve(P(), 0.5).eval(0.3));
  a.parameter = 1;
  assert.deepEqual(a.eval(0.3), new AlphaCurve(P(), 1).eval(0.3));
  const q = new Curve('beta', 6, P3(), 0);
  assert.deepEqual(q.evalMany([0.1, 0.9]), new BetaCurve(P3(), 0).evalMany([0.1, 0.9]));
  const hi = new Curve('bernstein', 24, new Float64Array(75).fill(1));
  close(hi.eval(0.37), [1, 1, 1], 1e-14);
});

test('evalAccurate / evalWithErrorBound / derivAccurate: exact near a multiple root, certified', () => {
  // Said-Ball cubic with P = (−1, 2, −2, 1) is (2t − 1)³ (S = s², 2ts², 2t²s, t²); at
  // t = 1/2 + 2⁻¹⁰ the exact value 2⁻²⁷ is a double, so a faithful result is exact.
  const t = 0.5 + 2 ** -10;
  const c = new Curve('said-ball', 3, [0, -1, 1, 2, 2, -2, 3, 1]);
  const p = c.evalAccurate(t);
  assert.ok(p instanceof Float64Array && p.length === 2);
  assert.equal(p[1], 2 ** -27);
  const [q, bound, faithful] = c.evalWithErrorBound(t);
  assert.deepEqual(Array.from(q), Array.from(p));
  assert.ok(bound instanceof Float64Array && bound.length === 2);
  assert.ok(bound[1] >= 0 && bound[1] < 2 ** -27 * 2 ** -53, `bound ${bound[1]}`);
  assert.equal(faithful, true);
  // c'(t) = 6 (2t − 1)² = 6 · 2⁻¹⁸
  assert.equal(c.derivAccurate(t)[1], 6 * 2 ** -18);
  // β = 1 is Bézier: Q_j = (−1)^(6−j) gives (2t − 1)⁶, = 2⁻⁴² at t = 1/2 + 2⁻⁸ (3D, z = y)
  const Q = [];
  for (let j = 0; j <= 6; j++) Q.push(j, (-1) ** (6 - j), (-1) ** (6 - j));
  const b = new BetaCurve(new Float64Array(Q), 1);
  const r = b.evalAccurate(0.5 + 2 ** -8);
  assert.equal(r.length, 3);
  assert.equal(r[1], 2 ** -42);
  assert.equal(r[2], 2 ** -42);
  assert.equal(b.evalWithErrorBound(0.5 + 2 ** -8)[2], true);
  // AlphaCurve: the same point as eval up to rounding, with a bound, certified
  const a = new AlphaCurve(P(), 0.5);
  close(a.evalAccurate(0.3), a.eval(0.3), 1e-15);
  close(a.derivAccurate(0.3), a.deriv(0.3), 1e-14);
  const [ap, ab, af] = a.evalWithErrorBound(0.3);
  assert.deepEqual(Array.from(ap), Array.from(a.evalAccurate(0.3)));
  assert.ok(ab.every((x) => x >= 0 && x <= 1e-15) && af === true);
  for (const cur of [a, b, c]) {
    for (const f of [(x) => cur.evalAccurate(x), (x) => cur.evalWithErrorBound(x), (x) => cur.derivAccurate(x)]) {
      assert.throws(() => f(NaN), (e) => e instanceof RangeError && /t = NaN/.test(e.message));
      assert.throws(() => f(Infinity), RangeError);
    }
  }
  for (const cur of [a, b, c]) cur.free();
});

test('admissibleInterval: exact ends per family and degree', () => {
  assert.deepEqual(admissibleInterval('alpha', 6), { lo: -2 / 3, hi: 1, loClosed: false, hiClosed: true, text: '(-2/3, 1]' });
  assert.deepEqual(admissibleInterval('beta', 6), { lo: -2, hi: 1, loClosed: false, hiClosed: true, text: '(-2, 1]' });
  assert.equal(admissibleInterval('alpha', 8).text, '(-8/27, 1]');
  assert.equal(admissibleInterval('beta', 7).text, '(-10/11, 1]');
  assert.equal(admissibleInterval('beta', 24).text, '(-663/4144, 1]');
  const all = admissibleInterval('alpha', 3);
  assert.equal(all.lo, -Infinity);
  assert.equal(all.hi, Infinity);
  assert.equal(all.text, '(-Infinity, Infinity)');
});

test('alphaGeometry and betaGeometry (paper §2.3, §3.3)', () => {
  const g = alphaGeometry(P(), 0.5);
  // v1 = P0 + (1 + α)/3 (P1 − P0), q1 = (P0 + P6)/2, q2 = (P1 + P5)/2, v1 = V1 of toBezier
  close(g.v1, [0.5, 1], 1e-15);
  assert.deepEqual(Array.from(g.q1), [3, 0]);
  assert.deepEqual(Array.from(g.q2), [3, 2]);
  const v = new AlphaCurve(P(), 0.5).toBezier();
  close(g.v3, v.subarray(6, 8), 1e-15);
  close(g.v5, v.subarray(10, 12), 1e-15);
  assert.deepEqual(Array.from(g.ratio), [1.5, 1.5]);
  const h = betaGeometry(P3(), 0.5);
  const w = new BetaCurve(P3(), 0.5).toBezier();
  for (const [k, i] of [['v1', 1], ['v2', 2], ['v4', 4], ['v5', 5]]) close(h[k], w.subarray(3 * i, 3 * i + 3), 1e-14);
});

test('evalMany / derivMany equal repeated eval / deriv, for every class and dimension', () => {
  let seed = 12345;
  const rnd = () => ((seed = (seed * 1103515245 + 12345) % 2 ** 31) / 2 ** 31);
  const ts = new Float64Array(257).map(() => rnd() * 1.4 - 0.2);
  const curves = [
    new AlphaCurve(P(), 0.3), new AlphaCurve(P3(), -0.5), new BetaCurve(P(), 0.7), new BetaCurve(P3(), -1.5),
    new Curve('wang-ball', 9, new Float64Array(20).map(() => rnd())),
    new Curve('beta', 11, new Float64Array(36).map(() => rnd()), 0.2),
  ];
  for (const c of curves) {
    const many = c.evalMany(ts);
    const dmany = c.derivMany(ts);
    assert.equal(many.length, ts.length * c.dim);
    // evalMany runs the core's vectorised batch kernel (centred power form / Volk–Schumaker
    // on lanes), eval the scalar Horner scheme: equal up to rounding, which scales with the
    // Bézier polygon's size D (and n·D for the derivative); measured ≤ 2e-15·D here.
    const D = Math.max(...c.toBezier().map(Math.abs));
    for (let k = 0; k < ts.length; k++) {
      const p = c.eval(ts[k]);
      const d = c.deriv(ts[k]);
      for (let i = 0; i < c.dim; i++) {
        assert.ok(Math.abs(many[k * c.dim + i] - p[i]) <= 1e-14 * D, `evalMany[${k}] vs eval`);
        assert.ok(Math.abs(dmany[k * c.dim + i] - d[i]) <= 1e-14 * c.degree * D, `derivMany[${k}] vs deriv`);
      }
    }
    // A parameter's result does not depend on its position in ts (nor on the array kind).
    assert.deepEqual(c.evalMany(Array.from(ts.subarray(0, 3))), many.subarray(0, 3 * c.dim));
    assert.deepEqual(c.evalMany(ts.subarray(100, 101)), many.subarray(100 * c.dim, 101 * c.dim));
    assert.equal(c.evalMany(new Float64Array(0)).length, 0);
    // evalManyInto / derivManyInto write exactly what evalMany / derivMany return.
    const out = new Float64Array(ts.length * c.dim).fill(7);
    assert.equal(c.evalManyInto(ts, out), undefined);
    assert.deepEqual(out, many);
    c.derivManyInto(Array.from(ts), out);
    assert.deepEqual(out, dmany);
    c.evalManyInto(new Float64Array(0), new Float64Array(0));
  }
});

test('evalManyInto / derivManyInto: bad out or ts throw RangeError, out unchanged, module usable', () => {
  const c = new AlphaCurve(P(), 0.5);
  const ts = new Float64Array([0, 0.25, 0.5, 1]);
  for (const [name, f] of [['evalManyInto', (t, o) => c.evalManyInto(t, o)], ['derivManyInto', (t, o) => c.derivManyInto(t, o)]]) {
    for (const len of [0, 7, 9, 16]) {
      const out = new Float64Array(len).fill(3);
      assert.throws(() => f(ts, out), (e) => e instanceof RangeError && /out has length \d+; expected 8/.test(e.message), `${name} out.length ${len}`);
      assert.ok(out.every((v) => v === 3), `${name}: out unchanged`);
    }
    const out = new Float64Array(8).fill(3);
    assert.throws(() => f(new Float64Array([0, NaN, 1, 0.5]), out), (e) => e instanceof RangeError && /ts\[1\] is not finite/.test(e.message));
    assert.throws(() => f([0, 0.5, 1, -Infinity], out), (e) => e instanceof RangeError && /ts\[3\] is not finite/.test(e.message));
    assert.ok(out.every((v) => v === 3), `${name}: out unchanged after a non-finite t`);
    assert.throws(() => f('0.5', out), TypeError);
    assert.throws(() => f(ts, [0, 0, 0, 0, 0, 0, 0, 0]), TypeError);
  }
  // Still usable: the same results as before the refused calls.
  const out = new Float64Array(8);
  c.evalManyInto(ts, out);
  assert.deepEqual(out, c.evalMany(ts));
  close(out.subarray(0, 2), [0, 0], 1e-15); // p(0) = P₀
  close(out.subarray(6, 8), [6, 0], 1e-15); // p(1) = P₆
});

test('evalMany / evalManyInto: long inputs in chunks, views with byte offsets, hostile arrays', () => {
  const c = new AlphaCurve(P(), 0.3);
  const N = 10000; // more than two of the wrapper's chunks of 4096 parameters
  const ts = new Float64Array(N).map((_, i) => ((i * 7919) % N) / N);
  const many = c.evalMany(ts);
  assert.ok(many instanceof Float64Array && many.length === 2 * N);
  // Chunking changes nothing: around every chunk boundary, equal to the one-parameter call.
  for (const k of [0, 1, 4095, 4096, 4097, 8191, 8192, 8193, N - 1]) {
    assert.deepEqual(many.subarray(2 * k, 2 * k + 2), c.evalMany(ts.subarray(k, k + 1)), `t[${k}]`);
  }
  assert.deepEqual(c.derivMany(ts).subarray(2 * 4096, 2 * 4097), c.derivMany([ts[4096]]));
  // Views into larger buffers, in and out: only the viewed numbers are read and written.
  const big = new Float64Array(N + 5).fill(NaN);
  big.set(ts, 3);
  assert.deepEqual(c.evalMany(big.subarray(3, 3 + N)), many);
  const obig = new Float64Array(2 * N + 4).fill(9);
  c.evalManyInto(big.subarray(3, 3 + N), obig.subarray(2, 2 + 2 * N));
  assert.deepEqual(obig.subarray(2, 2 + 2 * N), many);
  assert.deepEqual([obig[0], obig[1], obig[2 * N + 2], obig[2 * N + 3]], [9, 9, 9, 9]);
  // A non-finite t in a later chunk: the error names its index, and out is unchanged.
  const bad = ts.slice();
  bad[9000] = NaN;
  const out = new Float64Array(2 * N).fill(3);
  for (const f of [(t, o) => c.evalManyInto(t, o), (t, o) => c.derivManyInto(t, o)]) {
    assert.throws(() => f(bad, out), (e) => e instanceof RangeError && /ts\[9000\] is not finite/.test(e.message));
    assert.ok(out.every((v) => v === 3), 'out unchanged');
  }
  assert.throws(() => c.evalMany(bad), (e) => e instanceof RangeError && /ts\[9000\] is not finite/.test(e.message));
  // Hostile arrays: lying or throwing getters, proxies, detached buffers are refused with a
  // TypeError (never a trap), many times over, and the module stays usable.
  class Liar extends Float64Array { get length() { return 2 ** 31; } }
  class Thrower extends Float64Array { get buffer() { throw new Error('boom'); } }
  const detached = new Float64Array(4);
  structuredClone(detached.buffer, { transfer: [detached.buffer] });
  const hostile = [new Liar(4), new Thrower(4), new Proxy(new Float64Array(4), {}), detached];
  for (let round = 0; round < 300; round++) {
    for (const h of hostile) {
      assert.throws(() => c.evalMany(h), (e) => e instanceof TypeError && /ts must be a Float64Array/.test(e.message));
      assert.throws(() => c.evalManyInto(h, new Float64Array(8)), TypeError);
      assert.throws(() => c.derivManyInto(ts.subarray(0, 4), h), (e) => e instanceof TypeError && /out must be a Float64Array/.test(e.message));
    }
  }
  assert.deepEqual(c.evalMany(ts), many);
});

/** [description, thunk, error class, message pattern] for every error path. */
const c0 = () => new AlphaCurve(P(), 0.5);
const withNaN = (i, v = NaN) => { const p = P(); p[i] = v; return p; };
const ERRORS = [
  ['AlphaCurve: too short', () => new AlphaCurve(new Float64Array(13), 0.5), RangeError, /points has length 13; expected 14 .* or 21/],
  ['AlphaCurve: 4D', () => new AlphaCurve(new Float64Array(28), 0.5), RangeError, /points has length 28/],
  ['AlphaCurve: empty', () => new AlphaCurve(new Float64Array(0), 0.5), RangeError, /points has length 0/],
  ['AlphaCurve: NaN point', () => new AlphaCurve(withNaN(3), 0.5), RangeError, /points\[3\] is not finite/],
  ['AlphaCurve: ∞ point', () => new AlphaCurve(withNaN(0, -Infinity), 0.5), RangeError, /points\[0\] is not finite/],
  ['AlphaCurve: α > 1', () => new AlphaCurve(P(), 1.5), RangeError, /alpha = 1.5 is outside the admissible interval \(-2\/3 .*, 1\] for degree 6/],
  ['AlphaCurve: α = −0.7', () => new AlphaCurve(P(), -0.7), RangeError, /alpha = -0.7/],
  ['AlphaCurve: α NaN', () => new AlphaCurve(P(), NaN), RangeError, /alpha = NaN/],
  ['AlphaCurve: α missing', () => new AlphaCurve(P()), RangeError, /alpha = NaN/],
  ['BetaCurve: β = −2', () => new BetaCurve(P(), -2), RangeError, /beta = -2 is outside the admissible interval \(-2, 1\] for degree 6/],
  ['BetaCurve: β ∞', () => new BetaCurve(P3(), Infinity), RangeError, /beta = inf/],
  ['BetaCurve: NaN point 3D', () => new BetaCurve(P3().map((x, i) => (i === 20 ? NaN : x)), 0), RangeError, /points\[20\]/],
  ['alpha setter', () => { c0().alpha = 2; }, RangeError, /alpha = 2/],
  ['beta setter', () => { new BetaCurve(P(), 0).beta = -3; }, RangeError, /beta = -3/],
  ['eval(NaN)', () => c0().eval(NaN), RangeError, /t = NaN is out of range; allowed: a finite number/],
  ['eval()', () => c0().eval(), RangeError, /t = NaN/],
  ['deriv(∞)', () => c0().deriv(Infinity), RangeError, /t = inf/],
  ['construction(NaN)', () => c0().construction(NaN), RangeError, /t = NaN/],
  ['split(−∞)', () => c0().split(-Infinity), RangeError, /t = -inf/],
  ['evalMany NaN', () => c0().evalMany(new Float64Array([0, 0.5, NaN])), RangeError, /ts\[2\] is not finite/],
  ['derivMany ∞', () => c0().derivMany([Infinity]), RangeError, /ts\[0\] is not finite/],
  ['evalMany strings', () => c0().evalMany(['a']), RangeError, /ts\[0\]/],
  ['Curve: unknown family', () => new Curve('bezier', 3, new Float64Array(8)), RangeError, /family = "bezier" is not supported; allowed: "bernstein", "said-ball", "wang-ball", "alpha", "beta"/],
  ['Curve: family not a string', () => new Curve(3, 3, new Float64Array(8)), TypeError, /family must be a string/],
  ['Curve: family undefined', () => new Curve(undefined, 3, new Float64Array(8)), TypeError, /family must be a string/],
  ['Curve: degree 0', () => new Curve('bernstein', 0, new Float64Array(2)), RangeError, /degree = 0 is not supported; allowed: an integer in 1..=24/],
  ['Curve: degree 25', () => new Curve('bernstein', 25, new Float64Array(52)), RangeError, /degree = 25/],
  ['Curve: degree 2.5', () => new Curve('bernstein', 2.5, new Float64Array(6)), RangeError, /degree = 2.5/],
  ['Curve: degree −1', () => new Curve('bernstein', -1, new Float64Array(6)), RangeError, /degree = -1/],
  ['Curve: degree NaN', () => new Curve('bernstein', NaN, new Float64Array(6)), RangeError, /degree = NaN/],
  ['Curve: length', () => new Curve('wang-ball', 3, new Float64Array(7)), RangeError, /points has length 7; expected 8 \(4 points in 2D\) or 12/],
  ['Curve: missing α', () => new Curve('alpha', 6, P()), TypeError, /parameter is required for family "alpha"; allowed: a number in \(-2\/3, 1\] for degree 6/],
  ['Curve: superfluous parameter', () => new Curve('bernstein', 6, P(), 0.5), TypeError, /family "bernstein" has no shape parameter/],
  ['Curve: β out of range at degree 7', () => new Curve('beta', 7, new Float64Array(16), -1), RangeError, /beta = -1 is outside the admissible interval \(-10\/11 .*, 1\] for degree 7/],
  ['Curve: parameter setter, classic', () => { new Curve('said-ball', 2, new Float64Array(6)).parameter = 0.5; }, TypeError, /no shape parameter/],
  ['Curve: parameter setter, range', () => { new Curve('alpha', 8, new Float64Array(18), 0).parameter = -0.5; }, RangeError, /alpha = -0.5 .*\(-8\/27/],
  ['alphaBasis: α', () => alphaBasis(2, 0.5), RangeError, /alpha = 2/],
  ['alphaBasis: t', () => alphaBasis(0.5, NaN), RangeError, /t = NaN/],
  ['betaBasis: β', () => betaBasis(-5, 0.5), RangeError, /beta = -5/],
  ['alphaMatrix', () => alphaMatrix(-1), RangeError, /alpha = -1/],
  ['betaMatrix', () => betaMatrix(NaN), RangeError, /beta = NaN/],
  ['basis: family', () => basis('Bernstein', 3, 0.5), RangeError, /family = "Bernstein"/],
  ['basis: degree', () => basis('bernstein', 30, 0.5), RangeError, /degree = 30/],
  ['basis: t', () => basis('bernstein', 3, Infinity), RangeError, /t = inf/],
  ['basis: parameter', () => basis('beta', 6, 0.5, 2), RangeError, /beta = 2/],
  ['basis: missing parameter', () => basis('beta', 6, 0.5), TypeError, /parameter is required/],
  ['basisDeriv: family type', () => basisDeriv(null, 3, 0.5), TypeError, /family must be a string/],
  ['basisMatrix: parameter', () => basisMatrix('alpha', 4, -2), RangeError, /alpha = -2 is outside the admissible interval \(-2, 1\] for degree 4/],
  ['admissibleInterval: classic', () => admissibleInterval('wang-ball', 6), TypeError, /"wang-ball" has no shape parameter/],
  ['admissibleInterval: degree', () => admissibleInterval('alpha', 0), RangeError, /degree = 0/],
  ['alphaGeometry: length', () => alphaGeometry(new Float64Array(12), 0.5), RangeError, /points has length 12/],
  ['alphaGeometry: α', () => alphaGeometry(P(), 3), RangeError, /alpha = 3/],
  ['betaGeometry: NaN', () => betaGeometry(withNaN(5), 0), RangeError, /points\[5\]/],
  ['AlphaCurve: points undefined', () => new AlphaCurve(undefined, 0.5), TypeError, /points must be a Float64Array or an array of numbers/],
  ['BetaCurve: points a number', () => new BetaCurve(14, 0.5), TypeError, /points must be a Float64Array/],
  ['Curve: points null', () => new Curve('bernstein', 2, null), TypeError, /points must be a Float64Array/],
  ['Curve: points Float32Array', () => new Curve('bernstein', 2, new Float32Array(6)), TypeError, /points must be a Float64Array/],
  ['evalMany: ts a number', () => c0().evalMany(5), TypeError, /ts must be a Float64Array or an array of numbers/],
  ['derivMany: ts a string', () => c0().derivMany('0.5'), TypeError, /ts must be a Float64Array/],
  ['alphaGeometry: points missing', () => alphaGeometry(), TypeError, /points must be a Float64Array/],
];

for (const [name, thunk, cls, pattern] of ERRORS) {
  test(`throws ${cls.name}: ${name}`, () => {
    assert.throws(thunk, (e) => {
      assert.ok(e instanceof cls, `${e} is not a ${cls.name}`);
      assert.match(e.message, pattern);
      return true;
    });
  });
}

test('the module stays usable after every error, and failed setters change nothing', () => {
  const c = new AlphaCurve(P(), 0.5);
  const before = c.evalMany([0, 0.3, 0.5, 1]);
  for (const [, thunk] of ERRORS) assert.throws(thunk);
  assert.throws(() => { c.alpha = 5; }, RangeError);
  assert.equal(c.alpha, 0.5);
  assert.deepEqual(c.evalMany([0, 0.3, 0.5, 1]), before);
  const g = new Curve('beta', 6, P(), 0.5);
  assert.throws(() => { g.parameter = -2; }, RangeError);
  assert.equal(g.parameter, 0.5);
  close(new AlphaCurve(P(), 0.5).eval(0.5), [3, 30 / 32], 1e-15);
  assert.deepEqual(Array.from(alphaBasis(1, 0.5)), [4, 8, 10, 20, 10, 8, 4].map((x) => x / 64));
});

test('a freed curve throws a JS Error instead of trapping', () => {
  const c = new AlphaCurve(P(), 0.5);
  c.free();
  assert.throws(() => c.eval(0.5), Error);
  close(new AlphaCurve(P(), 0.5).eval(0.5), [3, 30 / 32], 1e-15);
});

test('Samples: evalSamples / derivSamples equal evalMany / derivMany bit for bit, every class and dimension', () => {
  const curves = [
    new AlphaCurve(P(), 0.3), new BetaCurve(P3(), -0.5),
    new Curve('wang-ball', 6, P()), new Curve('bernstein', 20, new Float64Array(63).map((_, i) => Math.sin(i))),
    new Curve('said-ball', 3, new Float64Array([1e6, 1e6, 1e6 + 1, 1e6 + 2, 1e6 + 3, 1e6, 1e6 + 4, 1e6 + 1])),
  ];
  for (const n of [0, 1, 7, 8, 9, 4095, 4096, 4097, 10000]) {
    const ts = new Float64Array(n).map((_, i) => (i * 0.6180339887498949) % 1.25 - 0.125);
    for (const c of curves) {
      const s = new Samples(n, c.dim);
      assert.equal(s.dim, c.dim);
      assert.equal(s.ts.length, n);
      assert.equal(s.points.length, n * c.dim);
      assert.ok(s.points.every((v) => v === 0), 'zeroed at first');
      s.ts.set(ts);
      c.evalSamples(s);
      assert.deepEqual(s.points, c.evalMany(ts), `evalSamples n = ${n}`);
      c.derivSamples(s);
      assert.deepEqual(s.points, c.derivMany(ts), `derivSamples n = ${n}`);
      // evalManyInto with the Samples' own views as ts and out (no allocation detaches them).
      const want = c.evalMany(ts);
      const views = [s.ts, s.points];
      c.evalManyInto(...views);
      assert.deepEqual(views[1], want, `evalManyInto on the views, n = ${n}`);
      s.free();
    }
  }
});

test('Samples: errors name the input, leave points unchanged, and the module stays usable', () => {
  for (const [args, re] of [
    [[-1], /length = -1 is out of range; allowed: an integer in \[0, 268435456\]/],
    [[1.5], /length = 1\.5 is out of range/],
    [[NaN], /length = NaN is out of range/],
    [[2 ** 28 + 1], /length = 268435457 is out of range/],
    [[10, 4], /dim = 4 is out of range; allowed: 2 or 3/],
    [[10, 2.5], /dim = 2\.5 is out of range/],
  ]) {
    assert.throws(() => new Samples(...args), (e) => e instanceof RangeError && re.test(e.message), String(args));
  }
  const c = new AlphaCurve(P(), 0.5);
  const s = new Samples(5000);
  assert.equal(s.dim, 2);
  const ts = s.ts;
  for (let i = 0; i < ts.length; i++) ts[i] = i / 4999;
  c.evalSamples(s);
  const good = s.points.slice();
  s.ts[4321] = NaN;
  assert.throws(() => c.evalSamples(s), (e) => e instanceof RangeError && /^samples\.ts\[4321\] is not finite/.test(e.message));
  assert.deepEqual(s.points, good, 'points unchanged');
  s.ts[4321] = -Infinity;
  assert.throws(() => c.derivSamples(s), /samples\.ts\[4321\] is not finite/);
  assert.deepEqual(s.points, good, 'points unchanged');
  s.ts[4321] = 4321 / 4999;
  const s3 = new Samples(3, 3);
  assert.throws(() => c.evalSamples(s3), (e) => e instanceof RangeError && /^samples\.dim = 3 is out of range; allowed: the curve's dim$/.test(e.message));
  assert.throws(() => new BetaCurve(P3(), 0).evalSamples(s), /samples\.dim = 2 is out of range/);
  assert.throws(() => c.evalSamples({}), Error);
  assert.throws(() => c.evalSamples(c), Error);
  c.evalSamples(s);
  assert.deepEqual(s.points, good, 'usable after the errors');
  s3.free();
  s.free();
  assert.throws(() => c.evalSamples(s), Error, 'a freed Samples throws');
  assert.deepEqual(c.eval(0.5), new AlphaCurve(P(), 0.5).eval(0.5));
});

test('Samples: views detach when the memory grows and are taken afresh; stale views never harm the module', () => {
  const c = new AlphaCurve(P(), 0.25);
  const n = 1000;
  const ts = new Float64Array(n).map((_, i) => i / (n - 1));
  const want = c.evalMany(ts);
  const s = new Samples(n);
  const old = s.ts;
  old.set(ts);
  // Enough allocation to grow the memory: the old view is detached (length 0), the data stays.
  const big = new Samples(4_000_000);
  assert.equal(old.length, 0, 'detached');
  assert.deepEqual(s.ts, ts, 'a fresh view sees the same numbers');
  c.evalSamples(s);
  assert.deepEqual(s.points, want);
  big.free();
  // Views kept past free(): writing through them only ever reaches sample buffers (kept for
  // later Samples), never a curve or the allocator.
  for (let round = 0; round < 50; round++) {
    const a = new Samples(300 + round);
    const stale = [a.ts, a.points];
    a.free();
    stale[0].fill(NaN);
    stale[1].fill(1e300);
    const b = new Samples(300 + round);
    assert.ok(b.points.every((v) => v === 0), 'a new Samples is zeroed');
    const d = new Curve('bernstein', 6, P());
    // Bézier zigzag at t = 1/2: x = 3, y = 2·(C(6,1) + C(6,3) + C(6,5))/64 = 1.
    assert.deepEqual(Array.from(d.eval(0.5)), [3, 1]);
    b.free();
    d.free();
  }
  c.evalSamples(s);
  assert.deepEqual(s.points, want, 'usable after stale writes');
});
