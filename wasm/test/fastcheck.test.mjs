// Property tests (fast-check) driving the whole package API with arbitrary arguments: wrong
// types and lengths, NaN, ±Infinity, −0, huge numbers, strings, BigInts, Symbols, objects,
// detached ArrayBuffers, SharedArrayBuffer-backed and other typed arrays.
//
// Every call must either return a result of the documented shape, or throw an `Error` (never a
// `WebAssembly.RuntimeError`, never a non-Error value). Results must be finite whenever the
// inputs are in range — the core's definition (ACCURACY.md, "Fuzzing"): coordinates
// |x| ≤ 1e100, |t| ≤ 16, the shape parameter admissible (and |p| ≤ 1e6). After thousands of
// such calls the module must still compute correct values, and replaying the same calls must
// not grow the wasm memory.
//
// The package's two modules each get their properties: `ballcurve` every curve, basis and
// geometry call; `ballcurve/fit` (its own .wasm, a superset) the fitting and spline calls.
//
// Deterministic: fixed seeds (FASTCHECK_RUNS overrides the number of runs per property).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fc from 'fast-check';
import init, * as mainModule from './load.mjs';
import initFit, * as fitModule from './load-fit.mjs';

const modules = [
  { name: 'ballcurve', bc: mainModule, wasm: await init(), fit: false },
  { name: 'ballcurve/fit', bc: fitModule, wasm: await initFit(), fit: true },
];
/** The module under test (the properties call through it). */
let bc = mainModule;
const RUNS = Number(process.env.FASTCHECK_RUNS ?? 1000);
const SEED = 20261213;

const FAMILIES = ['bernstein', 'said-ball', 'wang-ball', 'alpha', 'beta'];
const XMAX = 1e100;
const TMAX = 16;
const PMAX = 1e6;

// ---------------------------------------------------------------------------------------------
// Arbitraries
// ---------------------------------------------------------------------------------------------

const specialNumber = fc.constantFrom(
  NaN, Infinity, -Infinity, -0, 0, 1, -1, 0.5, 1e308, -1e308, Number.MAX_VALUE,
  Number.MIN_VALUE, 2 ** 53, 1e100, -1e100, 1e-300,
);
const anyNumber = fc.oneof(fc.double(), specialNumber, fc.integer());

/** A typed array, in every flavour a caller might pass. */
function typedArray(len) {
  return fc.oneof(
    fc.array(fc.double({ min: -10, max: 10, noNaN: true }), { minLength: len, maxLength: len })
      .map((a) => Float64Array.from(a)),
    fc.constant(null).map(() => {
      // A detached buffer: the view has length 0 afterwards.
      const ab = new ArrayBuffer(8 * len);
      const view = new Float64Array(ab);
      structuredClone(ab, { transfer: [ab] });
      view[fc.toStringMethod] = () => `detached Float64Array(${len})`;
      return view;
    }),
    fc.array(fc.double({ min: -10, max: 10, noNaN: true }), { minLength: len, maxLength: len })
      .map((a) => {
        const v = new Float64Array(new SharedArrayBuffer(8 * len));
        v.set(a);
        return v;
      }),
    fc.constant(null).map(() => new Float32Array(len).fill(0.5)),
    fc.constant(null).map(() => new Int32Array(len).fill(1)),
    fc.constant(null).map(() => new Float64Array(new ArrayBuffer(8 * len + 16), 16, len)),
  );
}

/** Anything at all. */
const anything = fc.oneof(
  anyNumber,
  fc.string(),
  fc.constantFrom(undefined, null, true, false, Symbol('s'), 10n, -1n, () => 1),
  fc.object(),
  fc.array(anyNumber, { maxLength: 30 }),
  fc.array(fc.oneof(anyNumber, fc.string(), fc.constant(null)), { maxLength: 30 }),
  fc.integer({ min: 0, max: 40 }).chain(typedArray),
  fc.constant({ length: 14 }),
);

/** In-range coordinates, flat, for `count` points in 2D or 3D. */
const goodPoints = (count) =>
  fc.constantFrom(2, 3).chain((dim) =>
    fc.array(
      fc.oneof(
        fc.double({ min: -1, max: 1, noNaN: true }),
        fc.double({ min: -XMAX, max: XMAX, noNaN: true }),
        fc.double({ min: 1e6 - 1, max: 1e6 + 1, noNaN: true }),
      ),
      { minLength: dim * count, maxLength: dim * count },
    ).chain((a) => fc.constantFrom(Float64Array.from(a), a)),
  );

/** Points: usually valid, sometimes of the wrong length, type or content. */
const points = (count) =>
  fc.oneof(
    { weight: 4, arbitrary: goodPoints(count) },
    { weight: 1, arbitrary: fc.integer({ min: 0, max: 4 * count + 3 }).chain(typedArray) },
    { weight: 1, arbitrary: goodPoints(count).map((a) => { const b = Array.from(a); b[b.length >> 1] = NaN; return b; }) },
    { weight: 1, arbitrary: anything },
  );

const tArb = fc.oneof(
  { weight: 3, arbitrary: fc.double({ min: 0, max: 1, noNaN: true }) },
  { weight: 1, arbitrary: fc.double({ min: -TMAX, max: TMAX, noNaN: true }) },
  { weight: 1, arbitrary: anyNumber },
  { weight: 1, arbitrary: anything },
);

/** A shape parameter for a family and degree: at, next to or inside its interval, or anything. */
function paramArb(family, degree) {
  let lo = -3;
  let hi = 1;
  try {
    const iv = bc.admissibleInterval(family, degree);
    lo = Math.max(iv.lo, -3);
    hi = Math.min(iv.hi, 3);
  } catch {
    // not a family with an interval: any number
  }
  return fc.oneof(
    { weight: 3, arbitrary: fc.double({ min: lo, max: hi, noNaN: true }) },
    { weight: 1, arbitrary: fc.constantFrom(lo, hi, lo + 1e-12, hi + 1e-12, 0) },
    { weight: 1, arbitrary: anyNumber },
    { weight: 1, arbitrary: anything },
  );
}

const familyArb = fc.oneof(
  { weight: 5, arbitrary: fc.constantFrom(...FAMILIES) },
  { weight: 1, arbitrary: anything },
);
const degreeArb = fc.oneof(
  { weight: 5, arbitrary: fc.integer({ min: 1, max: 24 }) },
  { weight: 1, arbitrary: fc.integer({ min: -2, max: 30 }) },
  { weight: 1, arbitrary: anyNumber },
  { weight: 1, arbitrary: anything },
);

// ---------------------------------------------------------------------------------------------
// Oracles
// ---------------------------------------------------------------------------------------------

let calls = 0;
let thrown = 0;

/** Runs `f`: its value, or `undefined` if it threw an acceptable `Error`. */
function call(what, f) {
  calls++;
  try {
    return { value: f() };
  } catch (e) {
    thrown++;
    assert.ok(!(e instanceof WebAssembly.RuntimeError), `${what}: wasm trap ${e?.stack}`);
    assert.ok(e instanceof Error, `${what}: threw a non-Error ${String(e)}`);
    assert.ok(typeof e.message === 'string' && e.message.length > 0, `${what}: empty message`);
    return undefined;
  }
}

/** `+v` as the wasm boundary converts it, NaN where the conversion throws. */
function toNumber(v) {
  try {
    return typeof v === 'bigint' ? NaN : Number(v);
  } catch {
    return NaN;
  }
}
function describe(v) {
  try {
    return String(v);
  } catch {
    return typeof v;
  }
}
const num = (v) => (typeof v === 'number' ? v : NaN);
const inRangeT = (t) => Number.isFinite(num(t)) && Math.abs(t) <= TMAX;
const inRangeP = (p) => typeof p === 'number' && Number.isFinite(p) && Math.abs(p) <= PMAX;
function inRangePoints(p) {
  if (!(p instanceof Float64Array) && !Array.isArray(p)) return false;
  if (p.length === 0) return false;
  for (let i = 0; i < p.length; i++) {
    const x = p[i];
    if (typeof x !== 'number' || !Number.isFinite(x) || Math.abs(x) > XMAX) return false;
  }
  return true;
}

function shape(what, v, len) {
  assert.ok(v instanceof Float64Array, `${what}: not a Float64Array but ${v}`);
  assert.equal(v.length, len, `${what}: length`);
}

function finite(what, v) {
  for (let i = 0; i < v.length; i++) {
    assert.ok(Number.isFinite(v[i]), `${what}: entry ${i} = ${v[i]} for in-range input`);
  }
}

/** Every method of a live curve with arbitrary arguments; frees what it creates. */
function exercise(c, ok, args) {
  const n = c.degree;
  const dim = c.dim;
  assert.ok(dim === 2 || dim === 3);
  assert.ok(Number.isInteger(n) && n >= 1 && n <= 24);
  shape('points', c.points, (n + 1) * dim);
  const v = c.toBezier();
  shape('toBezier', v, (n + 1) * dim);
  if (ok) finite('toBezier', v);
  const { t, ts } = args;
  const okT = ok && inRangeT(t);
  for (const [name, f] of [
    ['eval', () => c.eval(t)], ['deriv', () => c.deriv(t)],
    ['evalAccurate', () => c.evalAccurate(t)], ['derivAccurate', () => c.derivAccurate(t)],
  ]) {
    const r = call(name, f);
    if (r) {
      shape(name, r.value, dim);
      if (okT) finite(name, r.value);
    } else {
      // Only a t that is not a finite number (after JavaScript's own conversion) is refused.
      assert.ok(!Number.isFinite(toNumber(t)), `${name}(${describe(t)}) refused`);
    }
  }
  // evalWithErrorBound: [evalAccurate bit for bit, nonnegative bounds, a boolean]
  const eb = call('evalWithErrorBound', () => c.evalWithErrorBound(t));
  if (eb) {
    const [p, b, f] = eb.value;
    shape('evalWithErrorBound point', p, dim);
    shape('evalWithErrorBound bound', b, dim);
    assert.equal(typeof f, 'boolean');
    assert.deepEqual(p, c.evalAccurate(t), 'evalWithErrorBound ≡ evalAccurate');
    if (okT) {
      finite('evalWithErrorBound', p);
      assert.ok(Array.from(b).every((x) => x >= 0), 'bound ≥ 0');
    }
  }
  const r = call('construction', () => c.construction(t));
  if (r) {
    shape('construction', r.value, ((n + 1) * (n + 2) / 2) * dim);
    if (okT) finite('construction', r.value);
  }
  for (const [name, f] of [['evalMany', () => c.evalMany(ts)], ['derivMany', () => c.derivMany(ts)]]) {
    const m = call(name, f);
    if (m) {
      shape(name, m.value, ts.length * dim);
      if (ok && Array.from(ts).every(inRangeT)) finite(name, m.value);
    }
  }
  // Samples of the curve's dim (or an arbitrary one): evalSamples ≡ evalMany bit for bit when
  // accepted, refused only for another dim or a non-finite t; anything else as the argument
  // throws an Error.
  let tf = new Float64Array(3).fill(0.5);
  try {
    tf = Float64Array.from(ts);
  } catch {
    // a hostile or detached array: the default parameters
  }
  const sdim = args.sdim === undefined ? dim : args.sdim;
  const sr = call('new Samples', () => new bc.Samples(tf.length, sdim));
  if (sr) {
    const smp = sr.value;
    assert.ok(smp.dim === 2 || smp.dim === 3, 'Samples dim');
    smp.ts.set(tf);
    for (const [name, f, many] of [
      ['evalSamples', () => c.evalSamples(smp), () => c.evalMany(tf)],
      ['derivSamples', () => c.derivSamples(smp), () => c.derivMany(tf)],
    ]) {
      if (call(name, f)) {
        assert.equal(smp.dim, dim, `${name} accepted another dim`);
        assert.deepEqual(smp.points, many(), `${name} ≡ evalMany`);
      } else {
        assert.ok(smp.dim !== dim || !Array.from(tf).every(Number.isFinite), `${name} refused`);
      }
    }
    smp.free();
  }
  call('evalSamples(t)', () => c.evalSamples(t));
  geometry(c, ok, args);
  const s = call('split', () => c.split(t));
  if (s) {
    assert.ok(Array.isArray(s.value) && s.value.length === 2, 'split: [left, right]');
    for (const piece of s.value) {
      assert.equal(piece.constructor, c.constructor, 'split: same class');
      assert.equal(piece.degree, n);
      finite('split pieces', piece.points);
      piece.free();
    }
  }
}

/** A tolerance the geometry accepts: a finite number > 0 (or omitted: the default). */
const okTol = (tol) => tol === undefined || (typeof tol === 'number' && Number.isFinite(tol) && tol > 0);
const inUnit = (v) => Array.from(v).every((x) => x >= 0 && x <= 1);
const ascending = (v) => Array.from(v).every((x, i, a) => i === 0 || a[i - 1] <= x);

/**
 * Every geometry method with arbitrary arguments. Oracles: a refused tolerance or point
 * always throws; an accepted call returns its documented shape; parameters lie in [0, 1]
 * (ascending where documented) and numbers are finite for in-range curves; 2D-only methods
 * refuse 3D curves (TypeError), `other` must be a live curve.
 */
function geometry(c, ok, { tol, q, other, digits }) {
  const dim = c.dim;
  const planar = dim === 2;
  const b = call('bbox', () => c.bbox());
  assert.ok(b, 'bbox never throws');
  shape('bbox.min', b.value.min, dim);
  shape('bbox.max', b.value.max, dim);
  if (ok) {
    finite('bbox', b.value.min);
    for (let k = 0; k < dim; k++) assert.ok(b.value.min[k] <= b.value.max[k], 'bbox min ≤ max');
  }
  const e = call('extrema', () => c.extrema());
  assert.ok(e, 'extrema never throws');
  assert.ok(e.value instanceof Float64Array && inUnit(e.value) && ascending(e.value), 'extrema in [0, 1], ascending');
  // The work of the searches (intersections, exports) grows as tol shrinks against the
  // curve's size: they get tolerances no smaller than 1e-6 of it (and any refused one).
  const size = Math.max(1e-300, ...Array.from(b.value.max).map((v, i) => Math.abs(v - b.value.min[i])));
  const searchTol = okTol(tol) && tol !== undefined ? Math.max(tol, 1e-6 * size) : tol;
  for (const [name, f] of [
    ['length', () => c.length(tol)],
    ['lengthRange', () => c.lengthRange(0.25, 0.75, tol)],
    ['tAtLength', () => c.tAtLength(0, tol)],
    ['selfIntersections', () => c.selfIntersections(searchTol)],
  ]) {
    const r = call(name, f);
    if (!okTol(tol)) assert.ok(!r, `${name} accepted tol = ${describe(tol)}`);
    if (!r) continue;
    if (name === 'selfIntersections') {
      assert.ok(planar, 'selfIntersections on a 3D curve');
      assert.ok(r.value instanceof Float64Array && r.value.length % 2 === 0 && inUnit(r.value));
    } else if (ok) {
      assert.ok(Number.isFinite(r.value) && r.value >= 0, `${name} = ${r.value}`);
    }
  }
  for (const [name, f] of [['area', () => c.area()], ['inflections', () => c.inflections()]]) {
    const r = call(name, f);
    assert.equal(Boolean(r), planar, `${name} on dim ${dim}`);
    if (r && name === 'inflections') assert.ok(inUnit(r.value) && ascending(r.value));
    if (r && name === 'area' && ok) assert.ok(Number.isFinite(r.value));
  }
  const k = call('curvature', () => c.curvature(0.5));
  assert.ok(k && typeof k.value === 'number', 'curvature(0.5)');
  const qn = (() => { try { return Float64Array.from(q); } catch { return null; } })();
  const okQ = qn && (q instanceof Float64Array || Array.isArray(q)) && qn.length === dim &&
    Array.from(qn).every(Number.isFinite);
  const p = call('project', () => c.project(q, tol));
  if (!okQ || !okTol(tol)) assert.ok(!p, `project accepted q = ${describe(q)}, tol = ${describe(tol)}`);
  if (p) {
    const { t, distance, point } = p.value;
    assert.ok(t >= 0 && t <= 1 && distance >= 0, `project: t = ${t}, distance = ${distance}`);
    shape('project.point', point, dim);
  }
  const l = call('intersectLine', () => c.intersectLine(q, [1, 2]));
  if (!planar || !okQ) assert.ok(!l, 'intersectLine accepted');
  if (l) assert.ok(inUnit(l.value) && ascending(l.value));
  const x = call('intersect', () => c.intersect(other, searchTol));
  if (!planar || !okTol(searchTol)) assert.ok(!x, 'intersect accepted');
  if (x) {
    assert.ok(x.value instanceof Float64Array && x.value.length % 2 === 0 && inUnit(x.value));
    assert.ok(other && other.dim === 2, 'intersect with a non-curve');
  }
  for (const [name, f, per] of [
    ['flatten', () => c.flatten(searchTol), dim],
    ['toCubics', () => c.toCubics(searchTol), 4 * dim],
    ['toSVGPath', () => c.toSVGPath(searchTol, digits), 0],
  ]) {
    const r = call(name, f);
    if (!okTol(searchTol) || searchTol === undefined) assert.ok(!r, `${name} accepted tol = ${describe(searchTol)}`);
    if (!r) continue;
    if (per) {
      assert.ok(r.value instanceof Float64Array && r.value.length % per === 0 && r.value.length >= per, name);
    } else {
      assert.ok(planar, 'toSVGPath on a 3D curve');
      assert.match(r.value, /^M \S+ \S+( C( \S+)+)?$/, 'toSVGPath syntax');
    }
    if (ok) finite(name, per ? r.value : []);
  }
}

// ---------------------------------------------------------------------------------------------
// Properties
// ---------------------------------------------------------------------------------------------

const tolArb = fc.oneof(
  { weight: 4, arbitrary: fc.constantFrom(undefined, 1e-9, 1e-6, 1e-3, 0.25, 1) },
  { weight: 1, arbitrary: fc.double({ min: 1e-12, max: 10, noNaN: true }) },
  { weight: 1, arbitrary: anyNumber },
  { weight: 1, arbitrary: anything },
);
const digitsArb = fc.oneof(fc.constantFrom(undefined, 0, 2, 6, 15), fc.integer({ min: -2, max: 20 }), anyNumber, anything);
const qArb = fc.oneof(
  { weight: 3, arbitrary: fc.constantFrom(2, 3).chain((d) => fc.array(fc.double({ min: -10, max: 10, noNaN: true }), { minLength: d, maxLength: d })) },
  { weight: 1, arbitrary: anything },
);
/** The `other` of intersect: a live 2D or 3D curve, a freed one, or anything. */
const otherArb = fc.oneof(
  { weight: 3, arbitrary: fc.constantFrom('2d', '3d', 'freed') },
  { weight: 1, arbitrary: anything },
);
function makeOther(kind) {
  if (kind === '2d') return new bc.Curve('bernstein', 3, [0, 1, 2, -1, 4, 3, 6, 0]);
  if (kind === '3d') return new bc.Curve('wang-ball', 2, [0, 0, 0, 1, 1, 1, 2, 0, 1]);
  if (kind === 'freed') {
    const c = new bc.Curve('bernstein', 1, [0, 0, 1, 1]);
    c.free();
    return c;
  }
  return kind;
}
const withOther = (args, f) => {
  const other = makeOther(args.other);
  try {
    return f({ ...args, other });
  } finally {
    if (other && typeof other === 'object' && other.__wbg_ptr) other.free();
  }
};

const tsArb = fc.oneof(
  fc.array(fc.double({ min: 0, max: 1, noNaN: true }), { maxLength: 40 }).map((a) => Float64Array.from(a)),
  fc.array(anyNumber, { maxLength: 40 }),
  anything,
);

const properties = [
  ['AlphaCurve / BetaCurve: constructors, every method, the parameter setter',
    fc.record({
      which: fc.constantFrom('alpha', 'beta'),
      pts: points(7),
      p: paramArb('alpha', 6),
      q: paramArb('beta', 6),
      setTo: anything,
      t: tArb,
      ts: tsArb,
      sdim: fc.oneof(fc.constant(undefined), fc.constantFrom(2, 3), anything),
      tol: tolArb, qp: qArb, other: otherArb, digits: digitsArb,
    }),
    ({ which, pts, p, q, setTo, t, ts, sdim, ...geo }) => {
      const Cls = which === 'alpha' ? bc.AlphaCurve : bc.BetaCurve;
      const param = which === 'alpha' ? p : q;
      const r = call(`new ${Cls.name}`, () => new Cls(pts, param));
      if (!r) return;
      const c = r.value;
      const iv = bc.admissibleInterval(which, 6);
      assert.ok(param >= iv.lo && param <= iv.hi, `accepted ${which} = ${String(param)}`);
      withOther(geo, (g) => exercise(c, inRangePoints(pts), { t, ts, sdim, ...g, q: g.qp }));
      const before = c[which];
      if (!call(`set ${which}`, () => { c[which] = setTo; })) {
        assert.equal(c[which], before, 'failed setter changed the curve');
      }
      c.free();
    }],
  ['Curve: constructor with any family, degree, points and parameter; every method',
    fc.record({
      family: familyArb, degree: degreeArb, t: tArb, ts: tsArb, setTo: anything,
      tol: tolArb, qp: qArb, other: otherArb, digits: digitsArb,
    })
      .chain((r) => {
        const n = Number.isInteger(r.degree) && r.degree >= 0 && r.degree <= 30 ? r.degree : 6;
        return fc.record({
          ...Object.fromEntries(Object.entries(r).map(([k, v]) => [k, fc.constant(v)])),
          pts: points(n + 1),
          param: fc.oneof(paramArb(typeof r.family === 'string' ? r.family : 'alpha', n), fc.constant(undefined)),
        });
      }),
    ({ family, degree, pts, param, t, ts, setTo, ...geo }) => {
      const r = call('new Curve', () => (param === undefined ? new bc.Curve(family, degree, pts) : new bc.Curve(family, degree, pts, param)));
      if (!r) return;
      const c = r.value;
      assert.equal(c.family, family);
      assert.equal(c.degree, toNumber(degree));
      withOther(geo, (g) => exercise(c, inRangePoints(pts) && (param === undefined || inRangeP(param)), { t, ts, sdim: undefined, ...g, q: g.qp }));
      const before = c.parameter;
      if (!call('set parameter', () => { c.parameter = setTo; })) {
        assert.equal(c.parameter, before, 'failed setter changed the curve');
      }
      c.free();
    }],
  ['basis functions, derivatives, matrices and intervals',
    fc.record({ family: familyArb, degree: degreeArb, t: tArb, p: anything, q: paramArb('alpha', 6), r: paramArb('beta', 6) }),
    ({ family, degree, t, p, q, r }) => {
      const n = toNumber(degree);
      for (const [name, f, len] of [
        ['basis', () => bc.basis(family, degree, t, p), n + 1],
        ['basis (no parameter)', () => bc.basis(family, degree, t), n + 1],
        ['basisDeriv', () => bc.basisDeriv(family, degree, t, p), n + 1],
        ['basisMatrix', () => bc.basisMatrix(family, degree, p), (n + 1) ** 2],
        ['basisMatrix (no parameter)', () => bc.basisMatrix(family, degree), (n + 1) ** 2],
        ['alphaBasis', () => bc.alphaBasis(q, t), 7],
        ['betaBasis', () => bc.betaBasis(r, t), 7],
        ['alphaMatrix', () => bc.alphaMatrix(q), 49],
        ['betaMatrix', () => bc.betaMatrix(r), 49],
      ]) {
        const res = call(name, f);
        if (res) {
          shape(name, res.value, len);
          const okT = name.includes('Matrix') || inRangeT(t);
          const okP = name.startsWith('alpha') ? inRangeP(q) : name.startsWith('beta') ? inRangeP(r) : (p === undefined || inRangeP(p) || name.includes('no parameter'));
          if (okT && okP) finite(name, res.value);
        }
      }
      const iv = call('admissibleInterval', () => bc.admissibleInterval(family, degree));
      if (iv) {
        const { lo, hi, loClosed, hiClosed, text } = iv.value;
        assert.ok(typeof lo === 'number' && typeof hi === 'number' && lo < hi);
        assert.ok(typeof loClosed === 'boolean' && typeof hiClosed === 'boolean');
        assert.ok(typeof text === 'string' && text.length > 0);
      }
    }],
  ['alphaGeometry / betaGeometry',
    fc.record({ pts: points(7), p: paramArb('alpha', 6), q: paramArb('beta', 6) }),
    ({ pts, p, q }) => {
      const ok = inRangePoints(pts);
      for (const [name, f, keys, param] of [
        ['alphaGeometry', () => bc.alphaGeometry(pts, p), ['v1', 'v3', 'v5', 'q1', 'q2'], p],
        ['betaGeometry', () => bc.betaGeometry(pts, q), ['v1', 'v2', 'v4', 'v5'], q],
      ]) {
        const res = call(name, f);
        if (!res) continue;
        const dim = pts.length / 7;
        for (const k of keys) {
          shape(`${name}.${k}`, res.value[k], dim);
          if (ok && inRangeP(param)) finite(`${name}.${k}`, res.value[k]);
        }
      }
    }],
  ['minEnergyParameter / bestParameter / withMinEnergy', 'fit',
    fc.record({
      family: fc.oneof(fc.constantFrom('alpha', 'beta'), familyArb),
      pts: fc.integer({ min: 1, max: 26 }).chain(points),
      energy: fc.oneof(fc.constantFrom(undefined, 'bending', 'jerk'), anything),
      samples: fc.oneof(fc.array(fc.double({ min: -2, max: 2, noNaN: true }), { maxLength: 30 }), anything),
      dim: fc.oneof(fc.constant(undefined), fc.constantFrom(2, 3), anything),
    }),
    ({ family, pts, energy, samples, dim }) => {
      for (const [name, f] of [
        ['minEnergyParameter', () => bc.minEnergyParameter(family, pts, energy, dim)],
        ['bestParameter', () => bc.bestParameter(family, pts, samples, dim)],
      ]) {
        const r = call(name, f);
        if (r) {
          assert.equal(typeof r.value, 'number');
          const n = pts.length / (dim ?? 2) - 1;
          // admissible (checked exactly by the package: the f64 nearest an open end may be inside)
          assert.ok(call('basis', () => bc.basis(family, n, 0.5, r.value)), `${name} = ${r.value} refused`);
        }
      }
      const c = call('new AlphaCurve', () => new bc.AlphaCurve(pts, 0.5));
      if (c) {
        const m = call('withMinEnergy', () => c.value.withMinEnergy());
        if (m) m.value.free();
        c.value.free();
      }
    }],
  ['fitCurve / fitSpline / Spline.interpolate and every Spline method', 'fit',
    fc.record({
      family: familyArb,
      degree: fc.oneof(fc.integer({ min: 1, max: 9 }), degreeArb),
      data: fc.oneof(
        { weight: 4, arbitrary: fc.integer({ min: 2, max: 12 }).chain(points) },
        { weight: 1, arbitrary: anything },
      ),
      tol: fc.oneof(fc.double({ min: 1e-6, max: 1, noNaN: true }), anyNumber, anything),
      param: fc.oneof(fc.double({ min: -0.5, max: 1, noNaN: true }), fc.constant(undefined), anything),
      continuity: fc.oneof(fc.constantFrom('G0', 'G1', 'C1', 'G2', 'C2'), anything),
      ends: fc.oneof(fc.constantFrom(undefined, 'natural', 'periodic'), typedArray(4), anything),
      dim: fc.oneof(fc.constant(undefined), fc.constantFrom(2, 3), anything),
      u: tArb,
      i: fc.oneof(fc.integer({ min: -1, max: 12 }), anything),
      setTo: anything,
    }),
    ({ family, degree, data, tol, param, continuity, ends, dim, u, i, setTo }) => {
      const f = call('fitCurve', () => bc.fitCurve(data, family, degree, tol, param, dim));
      if (f) {
        assert.ok(f.value.curve instanceof bc.Curve);
        assert.ok(f.value.maxError >= 0);
        f.value.curve.free();
      }
      const splines = [];
      const g = call('fitSpline', () => bc.fitSpline(data, family, degree, tol, param, dim));
      if (g) {
        assert.ok(g.value.maxError <= tol, `fitSpline maxError ${g.value.maxError} > tol ${tol}`);
        splines.push(g.value.spline);
      }
      const h = call('Spline.interpolate', () => bc.Spline.interpolate(family, degree, data, continuity, ends, param, dim));
      if (h) splines.push(h.value);
      for (const s of splines) {
        const d = s.dim;
        const k = s.segmentCount;
        assert.ok((d === 2 || d === 3) && k >= 1);
        shape('knots', s.knots, k + 1);
        shape('parameters', s.parameters, k);
        for (const [name, fn, len] of [['eval', () => s.eval(u), d], ['deriv', () => s.deriv(u), d],
          ['evalMany', () => s.evalMany([u, 0]), 2 * d], ['boundingBox', () => s.boundingBox(), 2 * d]]) {
          const r = call(`Spline.${name}`, fn);
          if (r) shape(`Spline.${name}`, r.value, len);
        }
        const seg = call('Spline.segment', () => s.segment(i));
        if (seg) seg.value.free();
        for (const c of s.toCurves()) c.free();
        const near = call('Spline.nearest', () => s.nearest(data.slice?.(0, d) ?? data, tol));
        if (near) assert.ok(near.value.distance >= 0);
        // Exports at a tolerance no finer than 1e-6 of the data's size (a finer one is valid
        // but only makes more output).
        const size = Math.max(1, ...Array.from(s.boundingBox(), Math.abs));
        const exportTol = typeof tol === 'number' && tol > 0 ? Math.max(tol, 1e-6 * size) : tol;
        const len = call('Spline.length', () => s.length(exportTol));
        if (len) assert.ok(Number.isFinite(len.value) && len.value >= 0, `Spline.length = ${len.value}`);
        for (const [name, fn, per] of [['flatten', () => s.flatten(exportTol), d],
          ['toCubics', () => s.toCubics(exportTol), 4 * d], ['toSVGPath', () => s.toSVGPath(exportTol, 3), 0]]) {
          const r = call(`Spline.${name}`, fn);
          if (!okTol(exportTol) || exportTol === undefined) assert.ok(!r, `Spline.${name} accepted tol = ${describe(exportTol)}`);
          if (!r) continue;
          if (per) assert.ok(r.value instanceof Float64Array && r.value.length % per === 0 && r.value.length >= per, name);
          else assert.ok(d === 2 && /^M \S+ \S+( C( \S+)+)?$/.test(r.value), 'Spline.toSVGPath');
        }
        const before = Array.from(s.parameters);
        if (!call('Spline.setParameter', () => s.setParameter(i, setTo))) {
          assert.deepEqual(Array.from(s.parameters), before, 'failed setParameter changed the spline');
        }
        s.free();
      }
    }],
];

/** The module still computes the README's example exactly. */
function stillUsable() {
  const P = new Float64Array([0, 0, 1, 2, 2, 0, 3, 2, 4, 0, 5, 2, 6, 0]);
  const c = new bc.AlphaCurve(P, 0.5);
  assert.deepEqual(Array.from(c.eval(0.5)), [3, 0.9375]);
  c.free();
}

/** The properties of module `m`: the fitting ones (tagged 'fit') for the fit module, the rest
 *  for the main one. */
const propertiesOf = (m) => properties
  .map((p) => (p[1] === 'fit' ? { fit: true, arb: p[2], prop: p[3] } : { fit: false, arb: p[1], prop: p[2] }))
  .filter((p) => p.fit === m.fit);

const runAll = (m) => {
  bc = m.bc;
  for (const { arb, prop } of propertiesOf(m)) {
    fc.assert(fc.property(arb, prop), { seed: SEED, numRuns: RUNS, endOnFailure: true, includeErrorInReport: true });
    stillUsable();
  }
};

for (const m of modules) test(`${m.name}: every call returns a correct-shaped result or throws an Error; memory stays bounded`, () => {
  const { wasm } = m;
  calls = 0;
  thrown = 0;
  // A first pass, then the same calls again (same seeds) to settle the allocator: its free
  // lists after one pass can make the second pass's largest requests take one more page (seen:
  // 64 KiB once, then flat for four more passes). Then a third pass must not grow the memory:
  // a leak would (wasm memory never shrinks; the passes make tens of thousands of calls).
  runAll(m);
  runAll(m);
  const after1 = wasm.memory.buffer.byteLength;
  runAll(m);
  const after2 = wasm.memory.buffer.byteLength;
  assert.equal(after2, after1, `wasm memory grew from ${after1} to ${after2} bytes on replay`);
  assert.ok(after2 <= 64 * 2 ** 20, `wasm memory ${after2} bytes`);
  stillUsable();
  console.log(
    `fastcheck ${m.name}: ${propertiesOf(m).length} properties × ${RUNS} runs × 3 passes, ${calls} API calls ` +
      `(${thrown} threw an Error, none trapped), wasm memory ${after2} bytes, flat on replay`,
  );
});
