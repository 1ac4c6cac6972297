// Packaging test: `npm pack` the built package, install the tarball into a fresh temporary
// project (offline: the package has no dependencies), import it by name from Node (ESM and
// CommonJS), and load it in headless Chromium (Playwright, /usr/bin/chromium) from a page
// served on 127.0.0.1, reading computed values from the DOM.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { existsSync, mkdtempSync, readFileSync, rmSync, writeFileSync } from 'node:fs';
import { createServer } from 'node:http';
import { tmpdir } from 'node:os';
import { extname, join, normalize, sep } from 'node:path';
import { fileURLToPath } from 'node:url';
import { gzipSync } from 'node:zlib';
import { chromium } from 'playwright-core';

const pkgDir = fileURLToPath(new URL('../pkg/', import.meta.url));
const CHROMIUM = '/usr/bin/chromium';
const CHROMIUM_ARGS = ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync'];

// The value every environment must compute: p(1/2) of the α-B curve on the zig-zag polygon
// with α = 1/2 is (3, 30/32) (SPEC §2: b(1/2) = [5, 4, 3.5, 7, 3.5, 4, 5]/32), and with
// β = 1 the β-B curve is the Bézier curve, q(1/2) = Σ C(6,i)/64 Qᵢ = (3, (6 + 20 + 6)·2/64) = (3, 1).
const ZIGZAG = [0, 0, 1, 2, 2, 0, 3, 2, 4, 0, 5, 2, 6, 0];
const EXPECT = { alpha: [3, 30 / 32], beta: [3, 1] };
const near = (a, b) => a.length === b.length && a.every((x, i) => Math.abs(x - b[i]) <= 1e-14);

let project;
let tarball;

const npm = (args, cwd) =>
  execFileSync('npm', args, { cwd, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });

before(() => {
  assert.ok(existsSync(join(pkgDir, 'package.json')), 'run `npm run build` first');
  project = mkdtempSync(join(tmpdir(), 'ballcurve-pack-'));
  const packed = JSON.parse(npm(['pack', '--json', '--pack-destination', project], pkgDir));
  tarball = join(project, packed[0].filename);
  writeFileSync(join(project, 'package.json'), JSON.stringify({ name: 'consumer', private: true, version: '1.0.0' }));
  npm(['install', '--offline', '--no-audit', '--no-fund', tarball], project);
});

after(() => {
  if (project) rmSync(project, { recursive: true, force: true });
});

test('the tarball holds the package files and nothing else', () => {
  const files = JSON.parse(npm(['pack', '--dry-run', '--json'], pkgDir))[0].files.map((f) => f.path).sort();
  const module = (dir, name) => [`${dir}/${name}.d.ts`, `${dir}/${name}.js`, `${dir}/${name}_bg.wasm`, `${dir}/${name}_bg.wasm.d.ts`];
  assert.deepEqual(files, [
    'README.md', ...module('cjs', 'ballcurve'), ...module('cjs', 'ballcurve_fit'), 'cjs/package.json',
    'node-fit.js', 'node.js', 'package.json', ...module('web', 'ballcurve'), ...module('web', 'ballcurve_fit'),
  ].sort());
  const meta = JSON.parse(readFileSync(join(project, 'node_modules/ballcurve/package.json'), 'utf8'));
  assert.equal(meta.name, 'ballcurve');
  assert.match(meta.version, /^\d+\.\d+\.\d+/);
  assert.equal(meta.license, 'MIT OR Apache-2.0');
  assert.equal(meta.sideEffects, false);
  assert.ok(meta.keywords.includes('webassembly') && meta.keywords.includes('bezier'), `${meta.keywords}`);
  assert.match(meta.engines.node, /^>=\d+$/);
  assert.equal(meta.repository, undefined, 'no invented repository URL');
  for (const types of [meta.types, meta.exports['.'].types, meta.exports['.'].node.require.types,
    meta.exports['./fit'].types, meta.exports['./fit'].node.require.types]) {
    assert.ok(existsSync(join(project, 'node_modules/ballcurve', types)), types);
  }
});

test('Node ESM: import { AlphaCurve } from "ballcurve" works without an init call', () => {
  writeFileSync(join(project, 'esm.mjs'), `
    import { AlphaCurve, BetaCurve, admissibleInterval } from 'ballcurve';
    import init from 'ballcurve';
    const P = new Float64Array(${JSON.stringify(ZIGZAG)});
    let error;
    try { new AlphaCurve(P, 7); } catch (e) { error = e.constructor.name + ': ' + e.message; }
    const out = {
      alpha: Array.from(new AlphaCurve(P, 0.5).eval(0.5)),
      beta: Array.from(new BetaCurve(P, 1).eval(0.5)),
      text: admissibleInterval('alpha', 6).text,
      error,
      init: typeof (await init()).memory,
    };
    console.log(JSON.stringify(out));
  `);
  const out = JSON.parse(execFileSync('node', ['esm.mjs'], { cwd: project, encoding: 'utf8' }));
  assert.ok(near(out.alpha, EXPECT.alpha), `${out.alpha}`);
  assert.ok(near(out.beta, EXPECT.beta), `${out.beta}`);
  assert.equal(out.text, '(-2/3, 1]');
  assert.match(out.error, /^RangeError: alpha = 7 is outside/);
  assert.equal(out.init, 'object');
});

test('Node CommonJS: require("ballcurve") works', () => {
  writeFileSync(join(project, 'cjs.cjs'), `
    const { AlphaCurve } = require('ballcurve');
    const c = new AlphaCurve(new Float64Array(${JSON.stringify(ZIGZAG)}), 0.5);
    console.log(JSON.stringify(Array.from(c.eval(0.5))));
  `);
  const out = JSON.parse(execFileSync('node', ['cjs.cjs'], { cwd: project, encoding: 'utf8' }));
  assert.ok(near(out, EXPECT.alpha), `${out}`);
});

// The zig-zag's least-bending α (β = 1 polygon's energy is the same quadratic in any module):
// what `ballcurve/fit` returns from ESM and CommonJS alike, and the main module has no fitting.
test('Node ESM and CommonJS: "ballcurve/fit" (the second module) fits; "ballcurve" has no fitting', () => {
  writeFileSync(join(project, 'fit.mjs'), `
    import { AlphaCurve, minEnergyParameter, Spline } from 'ballcurve/fit';
    import * as main from 'ballcurve';
    const P = new Float64Array(${JSON.stringify(ZIGZAG)});
    const a = minEnergyParameter('alpha', P);
    const s = Spline.interpolate('alpha', 6, [0, 0, 1, 1, 2, 0], 'C2', 'natural', 0.5);
    console.log(JSON.stringify({ a, same: new AlphaCurve(P, a).withMinEnergy().alpha === a,
      end: Array.from(s.eval(2)), main: 'minEnergyParameter' in main || 'Spline' in main }));
  `);
  writeFileSync(join(project, 'fit.cjs'), `
    const { minEnergyParameter } = require('ballcurve/fit');
    console.log(JSON.stringify({ a: minEnergyParameter('alpha', new Float64Array(${JSON.stringify(ZIGZAG)})) }));
  `);
  const esm = JSON.parse(execFileSync('node', ['fit.mjs'], { cwd: project, encoding: 'utf8' }));
  const cjs = JSON.parse(execFileSync('node', ['fit.cjs'], { cwd: project, encoding: 'utf8' }));
  assert.equal(typeof esm.a, 'number');
  assert.equal(esm.a, cjs.a);
  assert.equal(esm.same, true);
  assert.deepEqual(esm.end, [2, 0]);
  assert.equal(esm.main, false);
});

const MIME = { '.html': 'text/html', '.js': 'text/javascript', '.mjs': 'text/javascript', '.wasm': 'application/wasm', '.json': 'application/json' };

/** A static file server for `root` on 127.0.0.1 (random port). */
function serve(root) {
  const server = createServer((req, res) => {
    const path = normalize(join(root, decodeURIComponent(new URL(req.url, 'http://x').pathname)));
    if (!path.startsWith(root + sep) || !existsSync(path)) {
      res.writeHead(404).end();
      return;
    }
    res.writeHead(200, { 'content-type': MIME[extname(path)] ?? 'application/octet-stream' });
    res.end(readFileSync(path));
  });
  return new Promise((resolve) => server.listen(0, '127.0.0.1', () => resolve(server)));
}

test('browser: the web ES module from <script type="module"> in headless Chromium', async () => {
  const page = `<!doctype html><meta charset="utf-8"><title>ballcurve</title>
<pre id="alpha"></pre><pre id="beta"></pre><pre id="error"></pre><pre id="after"></pre><pre id="fit"></pre>
<script type="importmap">{ "imports": { "ballcurve": "./node_modules/ballcurve/web/ballcurve.js",
  "ballcurve/fit": "./node_modules/ballcurve/web/ballcurve_fit.js" } }</script>
<script type="module">
  import init, { AlphaCurve, BetaCurve } from 'ballcurve';
  import initFit, { Spline } from 'ballcurve/fit';
  await init();
  await initFit();
  document.getElementById('fit').textContent = JSON.stringify(Array.from(Spline.interpolate('alpha', 6, [0, 0, 1, 1, 2, 0], 'C2', 'natural', 0.5).eval(1)));
  const P = new Float64Array(${JSON.stringify(ZIGZAG)});
  document.getElementById('alpha').textContent = JSON.stringify(Array.from(new AlphaCurve(P, 0.5).eval(0.5)));
  document.getElementById('beta').textContent = JSON.stringify(Array.from(new BetaCurve(P, 1).evalMany([0.5])));
  try { new AlphaCurve(P.subarray(1), 0.5); } catch (e) {
    document.getElementById('error').textContent = e.constructor.name + ': ' + e.message;
  }
  document.getElementById('after').textContent = JSON.stringify(Array.from(new AlphaCurve(P, 0.5).eval(1)));
  document.body.dataset.done = 'yes';
</script>`;
  writeFileSync(join(project, 'index.html'), page);
  const server = await serve(project);
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS });
  try {
    const tab = await browser.newPage();
    const errors = [];
    tab.on('pageerror', (e) => errors.push(String(e)));
    await tab.goto(`http://127.0.0.1:${server.address().port}/index.html`);
    await tab.waitForSelector('body[data-done="yes"]', { timeout: 20000 });
    const text = async (id) => tab.textContent(`#${id}`);
    assert.deepEqual(errors, []);
    assert.ok(near(JSON.parse(await text('alpha')), EXPECT.alpha), await text('alpha'));
    assert.ok(near(JSON.parse(await text('beta')), EXPECT.beta), await text('beta'));
    assert.match(await text('error'), /^RangeError: points has length 13; expected 14/);
    assert.deepEqual(JSON.parse(await text('after')), [6, 0]);
    assert.deepEqual(JSON.parse(await text('fit')), [1, 1]);
  } finally {
    await browser.close();
    server.close();
  }
});

test('wasm/README.md quotes the size of both built .wasm files', () => {
  // The default build (simd128, opt-level 3) is what the README describes; other builds
  // (BALLCURVE_WASM_SIMD=0, BALLCURVE_WASM_OPT_LEVEL) skip this check.
  if (process.env.BALLCURVE_WASM_SIMD === '0' || process.env.BALLCURVE_WASM_OPT_LEVEL) return;
  const readme = readFileSync(new URL('../README.md', import.meta.url), 'utf8').replace(/\s+/g, ' ');
  const group = (n) => String(n).replace(/\B(?=(\d{3})+(?!\d))/g, ' ');
  for (const [name, what] of [['ballcurve', 'The `.wasm`'], ['ballcurve_fit', 'The `ballcurve/fit` `.wasm`']]) {
    const bytes = readFileSync(join(pkgDir, 'web', `${name}_bg.wasm`));
    const gzip = gzipSync(bytes, { level: 9 }).length;
    const quoted = `${what} is ${group(bytes.length)} bytes raw, ${group(gzip)} gzipped`;
    assert.ok(readme.includes(quoted), `wasm/README.md should say "${quoted}" (Performance)`);
  }
});
