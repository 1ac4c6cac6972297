// 100 000 create/evaluate/free cycles (including failed constructors and thrown errors) leave
// the wasm memory size flat. Bound: after a warm-up of 1 000 cycles, the memory does not grow
// at all (`memory.buffer.byteLength` is unchanged; wasm memory can only grow, never shrink).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import init, { AlphaCurve, BetaCurve, Curve, basis } from './load.mjs';

test('100 000 create/evaluate/free cycles: wasm memory stays flat', async () => {
  const wasm = await init(); // already initialised: returns the wasm exports at once
  const bytes = () => wasm.memory.buffer.byteLength;
  const P = new Float64Array([0, 0, 1, 2, 2, 0, 3, 2, 4, 0, 5, 2, 6, 0]);
  const Q = new Float64Array(30).map((_, i) => (i * 7) % 11);
  const bad = new Float64Array(13);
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
    assert.throws(() => new AlphaCurve(bad, 0.5), RangeError);
    assert.throws(() => new Curve('nope', 3, Q), RangeError);
  };
  for (let i = 0; i < 1000; i++) cycle(i);
  const before = bytes();
  for (let i = 0; i < 100000; i++) cycle(i);
  const after = bytes();
  assert.ok(Number.isFinite(sink));
  assert.equal(after, before, `wasm memory grew from ${before} to ${after} bytes`);
});
