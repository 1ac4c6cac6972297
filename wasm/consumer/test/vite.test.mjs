// Vite consumer test: a production `vite build` of the app in this directory (index.html,
// src/main.ts: imports `ballcurve` by name, through every browser entry of its `exports` map),
// served by Vite's own `preview` server on 127.0.0.1 and loaded in headless Chromium
// (playwright-core, /usr/bin/chromium); the page writes what it computed into the DOM.
import { after, before, test } from 'node:test';
import assert from 'node:assert/strict';
import { existsSync, readdirSync, readFileSync, rmSync } from 'node:fs';
import { join } from 'node:path';
import { fileURLToPath } from 'node:url';
import { chromium } from 'playwright-core';
import { build, preview } from 'vite';

const root = fileURLToPath(new URL('..', import.meta.url));
const outDir = join(root, 'dist');
const CHROMIUM = '/usr/bin/chromium';
const CHROMIUM_ARGS = ['--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
  '--disable-background-networking', '--disable-component-update', '--disable-sync'];

// p(1/2) of the α-B curve on the zig-zag polygon with α = 1/2 is (3, 30/32) (SPEC §2:
// b(1/2) = [5, 4, 3.5, 7, 3.5, 4, 5]/32); with β = 1 the β-B curve is the Bézier curve,
// q(1/2) = (3, Σ C(6,i)/64 · yᵢ) = (3, 1); the quadratic Bézier (0,0) (1,2) (2,0) at 1/2 is
// (1, 1). evalMany at t = 0, 1 returns the end points exactly.
const near = (a, b) => a.length === b.length && a.every((x, i) => Math.abs(x - b[i]) <= 1e-14);

let server;

before(async () => {
  assert.ok(existsSync(join(root, 'node_modules', 'ballcurve', 'package.json')),
    'ballcurve is not installed: run `npm test` (its pretest installs the packed tarball)');
  rmSync(outDir, { recursive: true, force: true });
  await build({ root, mode: 'production', logLevel: 'warn', build: { outDir } });
  server = await preview({
    root,
    logLevel: 'warn',
    build: { outDir },
    preview: { host: '127.0.0.1', port: 0, strictPort: false, open: false },
  });
});

after(async () => {
  await server?.close();
  rmSync(outDir, { recursive: true, force: true });
});

test('vite build: the two modules\' hashed .wasm assets, a chunk for ballcurve/fit, minified JS, no source maps', () => {
  const assets = readdirSync(join(outDir, 'assets'));
  const wasm = assets.filter((f) => f.endsWith('.wasm')).sort();
  assert.equal(wasm.length, 2, `assets: ${assets}`);
  assert.match(wasm[0], /^ballcurve_bg-[\w-]+\.wasm$/);
  assert.match(wasm[1], /^ballcurve_fit_bg-[\w-]+\.wasm$/);
  const js = assets.filter((f) => f.endsWith('.js'));
  assert.equal(js.length, 2, `assets (the app, and the dynamically imported ballcurve/fit): ${assets}`);
  assert.ok(!assets.some((f) => f.endsWith('.map')), 'production build without source maps');
  for (const f of js) {
    const code = readFileSync(join(outDir, 'assets', f), 'utf8');
    assert.ok(code.split('\n').length < 20, `${f} minified`);
  }
  for (const [asset, name] of [[wasm[0], 'ballcurve_bg.wasm'], [wasm[1], 'ballcurve_fit_bg.wasm']]) {
    const bytes = readFileSync(join(outDir, 'assets', asset));
    const original = readFileSync(join(root, 'node_modules', 'ballcurve', 'web', name));
    assert.ok(bytes.equals(original), `the asset ${asset} is the package's ${name}, unchanged`);
  }
});

test('the built page computes the curves in headless Chromium', async () => {
  const url = server.resolvedUrls.local[0];
  const origin = new URL(url).origin;
  const browser = await chromium.launch({ executablePath: CHROMIUM, args: CHROMIUM_ARGS });
  try {
    const page = await browser.newPage();
    const problems = [];
    page.on('pageerror', (e) => problems.push(`page error: ${e}`));
    page.on('console', (m) => m.type() === 'error' && problems.push(`console: ${m.text()}`));
    const wasmTypes = [];
    page.on('response', (r) => {
      if (new URL(r.url()).origin !== origin) problems.push(`request outside the server: ${r.url()}`);
      if (r.status() >= 400) problems.push(`${r.status()} for ${r.url()}`);
      if (r.url().endsWith('.wasm')) wasmTypes.push(r.headers()['content-type']);
    });
    await page.goto(url);
    await page.waitForSelector('#result[data-done="true"]', { timeout: 30000 });
    const result = JSON.parse(await page.textContent('#result'));
    assert.deepEqual(problems, []);
    assert.equal(result.error, undefined, result.error);
    assert.ok(near(result.alpha, [3, 30 / 32]), `${result.alpha}`);
    assert.ok(near(result.beta, [3, 1]), `${result.beta}`);
    assert.ok(near(result.bezier, [1, 1]), `${result.bezier}`);
    assert.deepEqual(result.many, [0, 0, 6, 0]);
    assert.equal(result.interval, '(-2/3, 1]');
    assert.equal(result.sameModule, true, '"." and "./web" are one module');
    const meta = JSON.parse(readFileSync(join(root, 'node_modules', 'ballcurve', 'package.json'), 'utf8'));
    assert.equal(result.version, meta.version);
    assert.deepEqual(result.fitted.through, [1, 1], 'the spline passes through the data');
    assert.ok(result.fitted.optimum > -2 / 3 && result.fitted.optimum <= 1, `${result.fitted.optimum}`);
    assert.equal(result.fitted.separate, true, 'ballcurve/fit is its own module');
    assert.deepEqual(wasmTypes, ['application/wasm', 'application/wasm']);
  } finally {
    await browser.close();
  }
});
