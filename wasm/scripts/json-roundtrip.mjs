// The JavaScript half of the JSON round trip Rust → JSON → JavaScript → JSON → Rust
// (`cargo xtask test`, step `json-roundtrip`; the Rust half is examples/json_curves.rs).
//
// Usage: node wasm/scripts/json-roundtrip.mjs IN.json OUT.json   (after `npm run build`)
//
// Reads the curves Rust wrote (`JSON.parse`), builds each with the package's `fromJSON` (the
// object, or every other one its JSON text), checks that the curve holds exactly the numbers
// read (`points`, the parameter, `toJSON()`: `Object.is` per number), and writes them back
// with `JSON.stringify` (which calls `toJSON()`), for Rust to compare bit for bit.

import { readFileSync, writeFileSync } from 'node:fs';
import { AlphaCurve, BetaCurve, Curve } from '../pkg/node.js';

const [input, output] = process.argv.slice(2);
if (!input || !output) throw new Error('usage: node json-roundtrip.mjs IN.json OUT.json');

const lists = JSON.parse(readFileSync(input, 'utf8'));
const classes = { curve2: Curve, curve3: Curve, alpha: AlphaCurve, beta: BetaCurve };

function same(a, b, where) {
  if (!Object.is(a, b)) throw new Error(`${where}: ${a} read as ${b}`);
}

const out = {};
let count = 0;
for (const [name, cls] of Object.entries(classes)) {
  const list = lists[name];
  if (!Array.isArray(list) || list.length === 0) throw new Error(`${input}: no "${name}" list`);
  out[name] = list.map((obj, i) => {
    const where = `${name}[${i}]`;
    const curve = cls.fromJSON(i % 2 === 0 ? obj : JSON.stringify(obj));
    const flat = curve.points;
    const dim = obj.points[0].length;
    same(curve.dim, dim, `${where}.dim`);
    obj.points.flat().forEach((x, k) => same(flat[k], x, `${where}.points[${k}]`));
    const json = curve.toJSON();
    same(json.family, obj.family, `${where}.family`);
    same(json.parameter, obj.parameter, `${where}.parameter`);
    same(JSON.stringify(json), JSON.stringify(obj), `${where}.toJSON()`);
    count += 1;
    return curve;
  });
}
writeFileSync(output, JSON.stringify(out));
console.log(`${input} → ${output}: ${count} curves through fromJSON/toJSON`);
