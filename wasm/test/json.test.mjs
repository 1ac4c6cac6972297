// toJSON() / fromJSON() of the curve classes: the shape of the Rust crate's `serde` feature
// ({family, parameter, points}), exact numbers both ways, and validation like the
// constructors (the bit-for-bit Rust ↔ JavaScript round trip is `cargo xtask test`'s
// json-roundtrip step).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { AlphaCurve, BetaCurve, Curve } from './load.mjs';

const ZIGZAG = [0, 0, 1, 2, 2, 0, 3, 2, 4, 0, 5, 2, 6, 0];
const pairs = (flat, d) => Array.from({ length: flat.length / d }, (_, i) => flat.slice(i * d, i * d + d));

test('toJSON: {family, parameter, points} as plain objects, the same numbers', () => {
  const a = new AlphaCurve(ZIGZAG, 0.25);
  assert.deepEqual(a.toJSON(), { family: 'alpha', parameter: 0.25, points: pairs(ZIGZAG, 2) });
  assert.equal(Object.getPrototypeOf(a.toJSON()), Object.prototype);
  assert.ok(Array.isArray(a.toJSON().points[0]));
  assert.deepEqual(Object.keys(a.toJSON()), ['family', 'parameter', 'points']);
  const b3 = [0, 0, 0, 1, 2, 1, 2, 0, 2, 3, 2, 3, 4, 0, 4, 5, 2, 5, 6, 0, 6];
  assert.deepEqual(new BetaCurve(b3, -1.5).toJSON(), { family: 'beta', parameter: -1.5, points: pairs(b3, 3) });
  // Classic families have no parameter field at all.
  const c = new Curve('wang-ball', 2, [0, 0, 1, 2, 2, 0]);
  assert.deepEqual(Object.keys(c.toJSON()), ['family', 'points']);
  assert.equal(JSON.stringify(c), '{"family":"wang-ball","points":[[0,0],[1,2],[2,0]]}');
  assert.equal(JSON.stringify(new Curve('alpha', 1, [0.1, 1 / 3, 5e-324, -1e300], 0.5)),
    '{"family":"alpha","parameter":0.5,"points":[[0.1,0.3333333333333333],[5e-324,-1e+300]]}');
  // split halves and a set parameter are what toJSON reports.
  a.alpha = -0.5;
  assert.equal(a.toJSON().parameter, -0.5);
  const [l] = a.split(0.5);
  assert.deepEqual(l.toJSON().points.flat(), Array.from(l.points));
});

test('fromJSON: object or JSON text, back to the same curve, every class', () => {
  const cases = [
    [AlphaCurve, new AlphaCurve(ZIGZAG, 1 / 3)],
    [BetaCurve, new BetaCurve(ZIGZAG.map((x) => x / 7), -1.9)],
    [Curve, new Curve('beta', 8, Array.from({ length: 27 }, (_, i) => Math.sin(i)), 0.5)],
    [Curve, new Curve('bernstein', 1, [1, 2, 3, 4])],
    [Curve, new Curve('said-ball', 24, Array.from({ length: 50 }, (_, i) => i * 1e-7))],
  ];
  for (const [cls, c] of cases) {
    for (const json of [c.toJSON(), JSON.stringify(c), JSON.parse(JSON.stringify(c))]) {
      const back = cls.fromJSON(json);
      assert.ok(back instanceof cls);
      assert.deepEqual(Array.from(back.points), Array.from(c.points));
      assert.equal(back.degree, c.degree);
      assert.equal(back.dim, c.dim);
      assert.deepEqual(back.toJSON(), c.toJSON());
      assert.deepEqual(Array.from(back.eval(0.3)), Array.from(c.eval(0.3)));
    }
  }
  // A sextic curve's JSON is a Curve's too.
  const a = Curve.fromJSON(new AlphaCurve(ZIGZAG, 0.5).toJSON());
  assert.equal(a.family, 'alpha');
  assert.equal(a.parameter, 0.5);
  // Field order does not matter; `parameter: null` is no parameter.
  assert.equal(Curve.fromJSON('{"points":[[0,0],[1,1]],"family":"bernstein","parameter":null}').family, 'bernstein');
});

test('-0 survives toJSON/fromJSON but not JSON.stringify (JavaScript writes -0 as 0)', () => {
  const c = new Curve('bernstein', 1, [-0, 1, 2, 3]);
  assert.ok(Object.is(c.toJSON().points[0][0], -0));
  assert.ok(Object.is(Curve.fromJSON(c.toJSON()).points[0], -0));
  assert.equal(JSON.stringify(c), '{"family":"bernstein","points":[[0,1],[2,3]]}');
});

/** `f()` throws an instance of `cls` whose message matches `re`. */
function throwsWith(f, cls, re) {
  assert.throws(f, (e) => e instanceof cls && re.test(e.message), `${cls.name} ${re}`);
}

test('fromJSON validates like the constructors, naming the field', () => {
  const p7 = pairs(ZIGZAG, 2);
  const alpha = (over) => ({ family: 'alpha', parameter: 0.5, points: p7, ...over });
  // The constructors' own messages for values.
  const ctor = (f) => { try { f(); } catch (e) { return e; } throw new Error('accepted'); };
  for (const x of [2, -0.7, NaN, Infinity]) {
    const want = ctor(() => new AlphaCurve(ZIGZAG, x));
    assert.ok(want instanceof RangeError);
    throwsWith(() => AlphaCurve.fromJSON(alpha({ parameter: x })), RangeError, new RegExp(`^${want.message.replace(/[()[\]]/g, '\\$&')}$`));
    throwsWith(() => Curve.fromJSON(alpha({ parameter: x })), RangeError, /^alpha = .* is outside the admissible interval/);
  }
  throwsWith(() => AlphaCurve.fromJSON(alpha({ points: [...p7.slice(0, 3), [3, NaN], ...p7.slice(4)] })), RangeError, /^points\[3\] is not finite/);
  throwsWith(() => Curve.fromJSON({ family: 'bernstein', points: [[0, 0], [1, -Infinity]] }), RangeError, /^points\[1\] is not finite/);
  throwsWith(() => AlphaCurve.fromJSON(alpha({ points: p7.slice(1) })), RangeError, /^points has length 6; expected 7$/);
  throwsWith(() => Curve.fromJSON({ family: 'bernstein', points: [] }), RangeError, /^points has length 0; expected 2$/);
  throwsWith(() => Curve.fromJSON({ family: 'bernstein', points: [[1, 2]] }), RangeError, /^degree = 0 is not supported/);
  throwsWith(() => Curve.fromJSON({ family: 'bernstein', points: Array(26).fill([1, 2]) }), RangeError, /^degree = 25 is not supported/);
  assert.equal(Curve.fromJSON({ family: 'bernstein', points: Array(25).fill([1, 2]) }).degree, 24);
  // Family and parameter fields.
  throwsWith(() => Curve.fromJSON({ family: 'bezier', points: p7 }), RangeError, /^family = "bezier" is not supported/);
  throwsWith(() => Curve.fromJSON({ family: 1, points: p7 }), TypeError, /^family must be a string/);
  throwsWith(() => Curve.fromJSON({ points: p7 }), TypeError, /^family must be a string/);
  throwsWith(() => AlphaCurve.fromJSON({ family: 'beta', parameter: 0.5, points: p7 }), RangeError, /^family = "beta" is not supported by AlphaCurve; allowed: "alpha"$/);
  throwsWith(() => BetaCurve.fromJSON({ family: 'bernstein', points: p7 }), RangeError, /^family = "bernstein" is not supported by BetaCurve; allowed: "beta"$/);
  throwsWith(() => Curve.fromJSON({ family: 'alpha', points: p7 }), TypeError, /^parameter is required for family "alpha"/);
  throwsWith(() => Curve.fromJSON({ family: 'said-ball', parameter: 0, points: p7 }), TypeError, /^family "said-ball" has no shape parameter/);
  throwsWith(() => Curve.fromJSON(alpha({ parameter: '0.5' })), TypeError, /^parameter must be a number$/);
  // Points of the wrong type, mixed dimensions, null and strings.
  throwsWith(() => Curve.fromJSON(alpha({ points: 'x' })), TypeError, /^points must be an array of points/);
  throwsWith(() => Curve.fromJSON(alpha({ points: new Float64Array(ZIGZAG) })), TypeError, /^points must be an array/);
  throwsWith(() => Curve.fromJSON(alpha({ points: [...p7.slice(0, 6), 5] })), TypeError, /^points\[6\] must be an array of 2 or 3 numbers$/);
  throwsWith(() => Curve.fromJSON(alpha({ points: [...p7.slice(0, 6), [1, 2, 3]] })), RangeError, /^points\[6\] has length 3; expected 2 \(the length of points\[0\]\)$/);
  throwsWith(() => Curve.fromJSON(alpha({ points: [[1, 2, 3, 4], ...p7.slice(1)] })), RangeError, /^points\[0\] has length 4; expected 2 or 3$/);
  throwsWith(() => Curve.fromJSON(alpha({ points: [[1], ...p7.slice(1)] })), RangeError, /^points\[0\] has length 1; expected 2 or 3$/);
  throwsWith(() => Curve.fromJSON(alpha({ points: [...p7.slice(0, 2), [1, null], ...p7.slice(3)] })), TypeError, /^points\[2\]\[1\] must be a number$/);
  throwsWith(() => Curve.fromJSON(alpha({ points: [...p7.slice(0, 2), ['1', 0], ...p7.slice(3)] })), TypeError, /^points\[2\]\[0\] must be a number$/);
  // The object itself.
  throwsWith(() => Curve.fromJSON(alpha({ bezier: p7 })), TypeError, /^json has an unknown field "bezier"/);
  for (const bad of [null, undefined, 3, [], [1, 2], true, '[]', '3', 'null']) {
    throwsWith(() => Curve.fromJSON(bad), TypeError, /^json must be an object/);
  }
  assert.throws(() => Curve.fromJSON('{"family":'), SyntaxError);
  assert.throws(() => Curve.fromJSON('{"family":"bernstein","points":[[0,NaN],[1,1]]}'), SyntaxError);
  // The module stays usable.
  assert.equal(AlphaCurve.fromJSON(alpha({})).alpha, 0.5);
});
