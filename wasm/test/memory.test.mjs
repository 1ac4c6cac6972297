// 100 000 create/evaluate/free cycles (including failed constructors and thrown errors; every
// tenth also runs every geometry export and its refusals) leave the wasm memory size flat. Bound: after a warm-up of 1 000 cycles, the memory does not grow
// at all (`memory.buffer.byteLength` is unchanged; wasm memory can only grow, never shrink).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import init, { AlphaCurve, BetaCurve, Curve, Samples, basis } from './load.mjs';

test('100 000 create/evaluate/geometry/free cycles: wasm memory stays flat', async () => {
  const wasm = await init(); // already initialised: returns the wasm exports at once
  const bytes = () => wasm.memory.buffer.byteLength;
  const P = new Float64Array([0, 0, 1, 2, 2, 0, 3, 2, 4, 0, 5, 2, 6, 0]);
  const Q = new Float64Array(30).map((_, i) => (i * 7) % 11);
  const bad = new Float64Array(13);
  const S = new Float64Array([-1, 0, 2, 1, -2, 1, 1, 0]); // a cubic with a loop
  const P3 = new Float64Array([0, 0, 0, 1, 2, 1, 2, 0, 2, 3, 2, 3, 4, 0, 4, 5, 2, 5, 6, 0, 6]);
  const l3 = new Curve('said-ball', 2, [0, 0.5, 1, -1, 2, 0.5]);
  const ts = new Float64Array(16).map((_, i) => i / 15);
  let sink = 0;
  const cycle = (i) => {
    const t = (i % 101) / 100;
    const a = new AlphaCurve(P, 0.5);
    sink += a.eval(t)[0] + a.evalMany(ts)[5] + a.construction(t)[3];
    a.alpha = (i % 3) / 3;
    const [l, r] = a.split(t);
    sink += l.deriv(t)[1] + r.toBezier()[2];
    l.free();
    r.free();
    a.free();
    const b = new BetaCurve(P, 0.25);
    sink += b.derivMany(ts)[7];
    b.free();
    const c = new Curve('beta', 9, Q, 0.25);
    sink += c.evalMany(ts)[9] + c.points[0];
    c.free();
    sink += basis('alpha', 6, t, 0.5)[3];
    // The geometry (every tenth cycle): every export, its objects and arrays, its refusals.
    if (i % 10 !== 0) return;
    const g = new Curve('bernstein', 3, S);
    const bb = g.bbox();
    sink += bb.min[0] + bb.max[1] + g.extrema().length + g.length() + g.lengthRange(0, t, 1e-6);
    sink += g.tAtLength(0.5) + g.area() + g.curvature(t) + g.inflections().length;
    sink += g.project([1, 0.5]).distance + g.intersectLine([0, 0], [1, 0]).length;
    sink += g.intersect(l3).length + g.selfIntersections().length;
    sink += g.flatten(0.05).length + g.toCubics(0.01).length + g.toSVGPath(0.01, 3).length;
    const a3 = new AlphaCurve(P3, 0.5);
    sink += a3.bbox().max[2] + a3.length(1e-6) + a3.project([1, 1, 1]).t + a3.curvature(t) + a3.flatten(0.1).length;
    assert.throws(() => a3.area(), TypeError);
    assert.throws(() => g.intersect(a3), TypeError);
    assert.throws(() => g.length(0), RangeError);
    assert.throws(() => g.project([1]), RangeError);
    a3.free();
    g.free();
    assert.throws(() => l3.intersect(g), TypeError); // g is freed now
    assert.throws(() => new AlphaCurve(bad, 0.5), RangeError);
    assert.throws(() => new Curve('nope', 3, Q), RangeError);
  };
  for (let i = 0; i < 1000; i++) cycle(i);
  const before = bytes();
  for (let i = 0; i < 100000; i++) cycle(i);
  const after = bytes();
  assert.ok(Number.isFinite(sink));
  assert.equal(after, before, `wasm memory grew from ${before} to ${after} bytes`);
  l3.free();
});

test('100 000 calls on freed curves and Samples throw TypeError; the module stays usable', () => {
  const P = new Float64Array([0, 0, 1, 2, 2, 0, 3, 2, 4, 0, 5, 2, 6, 0]);
  const gone = [new AlphaCurve(P, 0.5), new BetaCurve(P, 0.5), new Curve('bernstein', 6, P)];
  for (const c of gone) c.free();
  const samples = new Samples(4, 2);
  samples.free();
  const live = new AlphaCurve(P, 0.5);
  const fresh = new Samples(1, 2);
  const calls = [
    (c) => c.eval(0.5), (c) => c.evalMany([0.5]), (c) => c.toBezier(), (c) => c.points,
    (c) => c.split(0.5), (c) => c.evalSamples(fresh), () => live.evalSamples(samples),
    () => samples.ts, () => AlphaCurve.prototype.eval.call({}, 0.5),
  ];
  let typeErrors = 0;
  for (let i = 0; i < 100000; i++) {
    try {
      calls[i % calls.length](gone[i % 3]);
    } catch (e) {
      if (e instanceof TypeError) typeErrors++;
    }
  }
  assert.equal(typeErrors, 100000);
  assert.deepEqual(Array.from(live.eval(0.5)), [3, 0.9375]);
  live.free();
  fresh.free();
});
