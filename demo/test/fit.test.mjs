// Browser test of the demo's fitting tools (fit.js): the "minimize energy" button and E(α)
// plot, the spline lab's spline mode (click to add, drag, per-segment tension, continuity)
// and freehand mode (draw, fit: pieces and max error). Any console error, page error, failed
// request or HTTP error fails the run.
//
//   cargo xtask demo --build-only && (cd demo && npm ci && npm test)
import { after, before, describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { stat } from 'node:fs/promises';
import { join } from 'node:path';
import { clean, launch, serve, SITE, watch } from './harness.mjs';

let browser;
let page;
let site;
const problems = [];

const assertClean = () => clean(problems);

const result = () => page.evaluate(() => window.__ballcurveFit.result());
/** Page coordinates of the lab's point (x, y) in its own units. */
const at = (x, y) => page.evaluate(([a, b]) => window.__ballcurveFit.toPage(a, b), [x, y]);
/** Waits until the lab's result satisfies `pred` (a function source over `r`). */
async function labShows(pred, what) {
  try {
    await page.waitForFunction(`(() => { const r = window.__ballcurveFit.result(); return ${pred}; })()`, null, { timeout: 5000 });
  } catch {
    assert.fail(`${what}: lab shows ${JSON.stringify(await result())}`);
  }
}

describe('demo fitting tools', () => {
  before(async () => {
    await stat(join(SITE, 'fit.js')).catch(() => {
      throw new Error(`${SITE} is not assembled: run \`cargo xtask demo --build-only\` first`);
    });
    site = await serve(SITE);
    browser = await launch();
    const context = await browser.newContext({ viewport: { width: 1360, height: 1400 } });
    page = await context.newPage();
    watch(page, site.url, problems);
    await page.goto(site.url);
    await page.waitForFunction(() => window.__ballcurveDemo?.ready === true && window.__ballcurveFit, null, { timeout: 15000 });
  });

  after(async () => {
    await browser?.close();
    site?.server.close();
  });

  it('minimize energy: plots E(α) and sets the slider to the optimum', async () => {
    await page.waitForSelector('#energy-curve');
    const d = await page.locator('#energy-curve').getAttribute('d');
    assert.ok(d.split('L').length > 100, 'the energy curve is sampled');
    const optimum = Number(await page.locator('#min-energy').getAttribute('data-optimum'));
    assert.ok(Number.isFinite(optimum) && optimum > -2 / 3 && optimum <= 1, String(optimum));
    // the optimum marker sits at the lowest sampled energy (a convex parabola; SVG y is down)
    const pts = d.split(/[ML]/).filter(Boolean).map((s) => s.split(',').map(Number));
    const lowest = Math.max(...pts.map((p) => p[1]));
    const marker = Number(await page.locator('#energy-optimum').getAttribute('x1'));
    const under = pts.reduce((m, p) => (Math.abs(p[0] - marker) < Math.abs(m[0] - marker) ? p : m));
    assert.ok(lowest - under[1] <= 0.3, `energy at the marker ${under[1]} vs lowest ${lowest}`);
    await page.click('#min-energy');
    await page.waitForFunction((v) => Math.abs(Number(document.getElementById('param').value) - v) < 1e-9, optimum);
    assert.match(await page.locator('#min-energy-out').textContent(), /optimum α = /);
    // the current-parameter dot moved onto the optimum line
    await page.waitForFunction(() => {
      const c = document.getElementById('energy-current');
      const l = document.getElementById('energy-optimum');
      return c && l && Math.abs(Number(c.getAttribute('cx')) - Number(l.getAttribute('x1'))) < 0.2;
    });
    // β-B too
    await page.selectOption('#family', 'beta');
    await page.waitForFunction(() => /optimum β/.test(document.getElementById('min-energy-out').textContent));
    // A split view has several curves: the energy tools say so and wait for the undo.
    const p = await page.evaluate(() => window.__ballcurveDemo.curvePoint(0, 0.4));
    await page.mouse.move(p.x, p.y);
    await page.mouse.click(p.x, p.y);
    await page.waitForFunction(() => window.__ballcurveDemo.state().pieces === 2, null, { timeout: 5000 });
    await page.waitForFunction(() => document.getElementById('min-energy').disabled
      && /one piece only/.test(document.getElementById('min-energy-out').textContent), null, { timeout: 5000 });
    await page.keyboard.press('Escape');
    await page.waitForFunction(() => !document.getElementById('min-energy').disabled
      && /optimum β/.test(document.getElementById('min-energy-out').textContent), null, { timeout: 5000 });
    assertClean();
  });

  it('spline mode: click to add points, drag, per-segment tension, continuity', async () => {
    await page.locator('#fit-lab').scrollIntoViewIfNeeded();
    await page.click('#lab-clear');
    await labShows('r.segments === 0', 'cleared');
    for (const [x, y] of [[100, 300], [300, 120], [500, 320], [700, 140], [900, 300]]) {
      const p = await at(x, y);
      await page.mouse.click(p.x, p.y);
    }
    await labShows('r.segments === 4 && r.continuity === "C2"', 'four C2 segments');
    assert.equal(await page.locator('#lab .lab-handle').count(), 5);
    // drag point 2
    const before = await page.locator('#lab path[data-segment="1"]').getAttribute('d');
    const from = await at(500, 320);
    const to = await at(520, 400);
    await page.mouse.move(from.x, from.y);
    await page.mouse.down();
    await page.mouse.move(to.x, to.y, { steps: 5 });
    await page.mouse.up();
    await page.waitForFunction((d) => document.querySelector('#lab path[data-segment="1"]')?.getAttribute('d') !== d, before);
    assert.equal((await result()).segments, 4, 'dragging adds no point');
    // select segment 2 by clicking on it, then set its tension
    const seg = page.locator('#lab path[data-segment="2"]');
    const pts = (await seg.getAttribute('d')).split(/[ML]/).filter(Boolean).map((s) => s.split(',').map(Number));
    const mid = pts[Math.floor(pts.length / 2)];
    const p = await at(mid[0], mid[1]);
    await page.mouse.click(p.x, p.y);
    await page.waitForSelector('#lab-tension-row:not([hidden])');
    assert.match(await page.locator('#lab-tension-name').textContent(), /segment 2/);
    const shape = await seg.getAttribute('d');
    await page.locator('#lab-tension').fill('0.95');
    await labShows('r.parameters[2] === 0.95 && r.parameters[1] === 0.5', 'tension on segment 2 only');
    assert.notEqual(await page.locator('#lab path[data-segment="2"]').getAttribute('d'), shape);
    for (const c of ['G0', 'G1', 'C1', 'G2', 'C2']) {
      await page.selectOption('#lab-continuity', c);
      await labShows(`r.continuity === "${c}" && r.segments === 4`, c);
    }
    await page.selectOption('#lab-ends', 'periodic');
    await labShows('r.closed === true && r.segments === 5', 'closed');
    await page.selectOption('#lab-ends', 'natural');
    assertClean();
  });

  it('freehand mode: a drawn stroke is fitted within the tolerance', async () => {
    await page.selectOption('#lab-mode', 'freehand');
    await labShows('r.mode === "freehand" && r.pieces === 0', 'freehand mode');
    const start = await at(80, 230);
    await page.mouse.move(start.x, start.y);
    await page.mouse.down();
    for (let i = 1; i <= 120; i++) {
      const x = 80 + i * 7;
      const y = 230 + 150 * Math.sin(i / 12) * Math.exp(-i / 200);
      const q = await at(x, y);
      await page.mouse.move(q.x, q.y);
    }
    await page.mouse.up();
    await labShows('r.pieces >= 1 && r.maxError <= r.tol', 'fitted within tol');
    const r = await result();
    assert.ok(r.samples > 50, `${r.samples} stroke points`);
    assert.equal(await page.locator('#lab .lab-fit').count(), r.pieces);
    assert.match(await page.locator('#lab-readout').textContent(), new RegExp(`fitted by ${r.pieces} α-B pieces? .* max error \\d+\\.\\d{3} px \\(tolerance 1\\.5 px\\)`));
    // a finer tolerance needs at least as many pieces
    await page.selectOption('#lab-tol', '0.5');
    await labShows(`r.tol === 0.5 && r.pieces >= ${r.pieces} && r.maxError <= 0.5`, 'finer tolerance');
    assertClean();
  });
});
