// Native ↔ wasm agreement: the inputs and outputs written by the Rust test
// `tests/agreement.rs` (target/agreement/native.json, every f64 as its bit pattern) are fed to
// the npm package, and every output must be bit-identical: same curves, bases and matrices,
// same `eval`, `deriv`, `evalMany`, `toBezier`, `construction`, `split`. The file is written
// by `cargo test --test agreement`, which this test runs first.
import { test } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';
import * as bc from './load.mjs';

const root = join(dirname(fileURLToPath(import.meta.url)), '..', '..');
const target = process.env.CARGO_TARGET_DIR ?? join(root, 'target');
const file = join(target, 'agreement', 'native.json');

// Always (re)written, so that it matches the current sources (cargo only rebuilds what changed).
execFileSync('cargo', ['test', '--quiet', '--test', 'agreement'], { cwd: root, stdio: ['ignore', 'ignore', 'inherit'] });
assert.ok(existsSync(file), `cargo test --test agreement did not write ${file}`);
const { cases } = JSON.parse(readFileSync(file, 'utf8'));

const bits = new BigUint64Array(1);
const f64 = new Float64Array(bits.buffer);
const fromHex = (h) => {
  bits[0] = BigInt(h);
  return f64[0];
};
const toHex = (x) => {
  f64[0] = x;
  return `0x${bits[0].toString(16).padStart(16, '0')}`;
};
const arr = (hs) => Float64Array.from(hs, fromHex);

let compared = 0;
let differing = 0;
const examples = [];

/** Compares a JS result with the native bit patterns, entry by entry. */
function same(what, js, native) {
  assert.equal(js.length, native.length, `${what}: length`);
  for (let i = 0; i < js.length; i++) {
    compared++;
    if (toHex(js[i]) !== native[i]) {
      differing++;
      if (examples.length < 10) examples.push(`${what}[${i}]: wasm ${js[i]} (${toHex(js[i])}), native ${fromHex(native[i])} (${native[i]})`);
    }
  }
}

test(`native and wasm agree bit for bit on ${cases.length} curves`, () => {
  for (const [k, c] of cases.entries()) {
    const pts = arr(c.points);
    const ts = arr(c.ts);
    const p = c.param === null ? undefined : fromHex(c.param);
    const curve =
      c.kind === 'alpha' ? new bc.AlphaCurve(pts, p)
        : c.kind === 'beta' ? new bc.BetaCurve(pts, p)
          : p === undefined ? new bc.Curve(c.family, c.degree, pts)
            : new bc.Curve(c.family, c.degree, pts, p);
    const id = `case ${k} (${c.kind} ${c.family} n=${c.degree} dim=${c.dim})`;
    assert.equal(curve.dim, c.dim);
    same(`${id} toBezier`, curve.toBezier(), c.bezier);
    ts.forEach((t, j) => {
      same(`${id} eval(${t})`, curve.eval(t), c.eval[j]);
      same(`${id} deriv(${t})`, curve.deriv(t), c.deriv[j]);
      same(`${id} basis(${t})`, bc.basis(c.family, c.degree, t, p), c.basis[j]);
      same(`${id} basisDeriv(${t})`, bc.basisDeriv(c.family, c.degree, t, p), c.basisDeriv[j]);
    });
    same(`${id} evalMany`, curve.evalMany(ts), c.evalMany);
    same(`${id} derivMany`, curve.derivMany(ts), c.derivMany);
    same(`${id} construction(${ts[0]})`, curve.construction(ts[0]), c.construction);
    same(`${id} basisMatrix`, bc.basisMatrix(c.family, c.degree, p), c.matrix);
    if (c.split !== null) {
      const [l, r] = curve.split(ts[0]);
      same(`${id} split left`, l.points, c.split[0]);
      same(`${id} split right`, r.points, c.split[1]);
      l.free();
      r.free();
    }
    curve.free();
  }
  console.log(`agreement: ${compared} numbers compared, ${differing} differ`);
  assert.equal(differing, 0, `not bit-identical:\n${examples.join('\n')}`);
});
