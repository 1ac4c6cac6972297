// Browser test of the demo page: serves target/demo/ (assembled by
// `cargo xtask demo --build-only`) on 127.0.0.1 and drives it in /usr/bin/chromium with
// playwright-core. Any console error, page error, failed request or HTTP error fails the run.
//
//   cargo xtask demo --build-only && (cd demo && npm ci && npm test)
import { after, before, describe, it } from 'node:test';
import assert from 'node:assert/strict';
import { mkdir, readFile, stat } from 'node:fs/promises';
import { join, dirname } from 'node:path';
import { clean, launch, ROOT, serve, SITE, watch } from './harness.mjs';

const SCREENSHOT = join(ROOT, 'target', 'demo-screenshot.png');

let browser;
let context;
let page;
let site;
const problems = [];

const assertClean = () => clean(problems);

const attr = (selector, name) => page.locator(selector).getAttribute(name);
const count = (selector) => page.locator(selector).count();

/** The coordinate pairs of a path (`M x,y L x,y …` or `M x y C x y …`), in order: the
 *  first is the start point, the last the end point. */
function pathPoints(d) {
  const nums = (d.match(/-?\d*\.?\d+(?:e[-+]?\d+)?/gi) ?? []).map(Number);
  const out = [];
  for (let i = 0; i + 1 < nums.length; i += 2) out.push([nums[i], nums[i + 1]]);
  return out;
}

const hook = (f, ...args) => page.evaluate(([name, a]) => window.__ballcurveDemo[name](...a), [f, args]);
const dist = (a, b) => Math.hypot(a[0] - b[0], a[1] - b[1]);

/** Waits until the attribute differs from `old` (rendering happens on the next frame). */
async function changedAttr(selector, name, old) {
  await page.waitForFunction(
    ([s, n, o]) => document.querySelector(s)?.getAttribute(n) !== o,
    [selector, name, old],
    { timeout: 5000 },
  );
  return attr(selector, name);
}

/** Waits until handle `i` is within 3 px of (x, y) (rendering follows on the next frame). */
async function handleNear(i, x, y) {
  try {
    await page.waitForFunction(([k, hx, hy]) => {
      const h = window.__ballcurveDemo.handles()[k];
      return Math.abs(h.x - hx) < 3 && Math.abs(h.y - hy) < 3;
    }, [i, x, y], { timeout: 5000 });
  } catch {
    const at = (await page.evaluate(() => window.__ballcurveDemo.handles()))[i];
    assert.fail(`handle ${i} is at ${at.x},${at.y}, expected near ${x},${y}`);
  }
}

async function openPage(hash = '') {
  await page.goto(site.url + hash);
  await page.waitForFunction(() => window.__ballcurveDemo?.ready === true, null, { timeout: 15000 });
}

describe('demo page', () => {
  before(async () => {
    await stat(join(SITE, 'index.html')).catch(() => {
      throw new Error(`${SITE} is not assembled: run \`cargo xtask demo --build-only\` first`);
    });
    site = await serve(SITE);
    browser = await launch();
    context = await browser.newContext({ viewport: { width: 1360, height: 900 }, acceptDownloads: true, hasTouch: true });
    page = await context.newPage();
    watch(page, site.url, problems);
  });

  after(async () => {
    await browser?.close();
    site?.server.close();
  });

  it('loads without errors and draws the sextic α-B curve', async () => {
    await openPage();
    assert.equal(await count('#layer-handles .handle'), 7);
    // The curve is the package's toSVGPath: one M, then cubic pieces (C), not a polyline.
    assert.match(await attr('#curve', 'd'), /^M -?[\d.]+ -?[\d.]+ C( -?[\d.]+)+$/);
    assert.equal((pathPoints(await attr('#curve', 'd')).length - 1) % 3, 0);
    assert.equal(pathPoints(await attr('#control-polygon', 'd')).length, 7);
    assert.match(await page.locator('#r-param').textContent(), /^0\.500 .*\(−2\/3, 1\]/);
    assert.match(await page.locator('#r-p').textContent(), /^\(-?\d+\.\d{3}, -?\d+\.\d{3}\)$/);
    assert.equal(await count('#matrix tr'), 7);
    assert.match(await page.locator('#matrix-title').textContent(), /M\(α\)/);
    // The curve starts at P0 and ends at P6.
    const curve = pathPoints(await attr('#curve', 'd'));
    const poly = pathPoints(await attr('#control-polygon', 'd'));
    assert.ok(dist(curve[0], poly[0]) < 0.011 && dist(curve.at(-1), poly.at(-1)) < 0.011);
    assertClean();
  });

  it('moving the parameter slider changes the curve and the readouts', async () => {
    const before = await attr('#curve', 'd');
    const mid = await hook('curvePoint', 0, 0.5);
    const readout = await page.locator('#r-param').textContent();
    const box = await page.locator('#param').boundingBox();
    await page.mouse.click(box.x + box.width * 0.95, box.y + box.height / 2);
    const after = await changedAttr('#curve', 'd', before);
    assert.notEqual(after, before);
    assert.notEqual(await page.locator('#r-param').textContent(), readout);
    // Ends stay fixed (endpoint interpolation), the interior moves.
    const [a, b] = [pathPoints(before), pathPoints(after)];
    assert.deepEqual(a[0], b[0]);
    assert.deepEqual(a.at(-1), b.at(-1));
    const mid2 = await hook('curvePoint', 0, 0.5);
    assert.ok(Math.hypot(mid.x - mid2.x, mid.y - mid2.y) > 3, 'p(1/2) moves');
    assert.match(page.url(), /param=0\.9/);
    assertClean();
  });

  it('dragging a control point with the mouse moves it and the curve follows', async () => {
    const handles = await page.evaluate(() => window.__ballcurveDemo.handles());
    assert.equal(handles.length, 7);
    const h = handles[3];
    const beforeCurve = pathPoints(await attr('#curve', 'd'));
    const beforeMid = await hook('curvePoint', 0, 0.5);
    const beforePoly = await attr('#control-polygon', 'd');
    await page.mouse.move(h.x, h.y);
    await page.mouse.down();
    await page.mouse.move(h.x + 30, h.y + 150, { steps: 8 });
    await page.mouse.up();
    await handleNear(3, h.x + 30, h.y + 150);
    assert.notEqual(await attr('#control-polygon', 'd'), beforePoly);
    const afterCurve = pathPoints(await attr('#curve', 'd'));
    // P3 went down the page, so the middle of the curve goes down too (p(1/2) is an
    // affine combination with a positive weight on P3).
    const afterMid = await hook('curvePoint', 0, 0.5);
    assert.ok(afterMid.y > beforeMid.y + 5, `curve middle ${beforeMid.y} -> ${afterMid.y}`);
    assert.deepEqual(afterCurve[0], beforeCurve[0]);
    assertClean();
  });

  it('a focused control point moves with the arrow keys', async () => {
    const before = await attr('#control-polygon', 'd');
    const y = pathPoints(before)[5][1];
    await page.locator('#layer-handles .handle[data-index="5"]').focus();
    await page.keyboard.press('Shift+ArrowUp');
    const after = pathPoints(await changedAttr('#control-polygon', 'd', before));
    assert.ok(after[5][1] < y - 5, `P5 should move up the page: ${y} -> ${after[5][1]}`);
    assertClean();
  });

  it('dragging a control point by touch moves it', async () => {
    const h = (await page.evaluate(() => window.__ballcurveDemo.handles()))[1];
    const before = await attr('#control-polygon', 'd');
    const cdp = await context.newCDPSession(page);
    const touch = (type, x, y) => cdp.send('Input.dispatchTouchEvent', {
      type, touchPoints: type === 'touchEnd' ? [] : [{ x, y }],
    });
    await touch('touchStart', h.x, h.y);
    for (let k = 1; k <= 6; k++) await touch('touchMove', h.x + 10 * k, h.y + 8 * k);
    await touch('touchEnd');
    await handleNear(1, h.x + 60, h.y + 48);
    assert.notEqual(await attr('#control-polygon', 'd'), before);
    await cdp.detach();
    assertClean();
  });

  it('toggles the Bézier polygon with the V1/V3/V5 constructions (Figure 1)', async () => {
    assert.equal(await count('.bezier-polygon'), 0);
    await page.locator('#show-bezier').check();
    await page.waitForSelector('.bezier-polygon');
    assert.equal(pathPoints(await attr('.bezier-polygon', 'd')).length, 7);
    assert.equal(await count('.construction-point'), 3); // V1, V3, V5
    assert.ok(await count('.construction') >= 5); // chords, Q′ segments, parallelogram
    assert.match(page.url(), /show=bezier/);
    await page.locator('#show-bezier').uncheck();
    await page.waitForFunction(() => !document.querySelector('.bezier-polygon'));
    assertClean();
  });

  it('toggles the family of curves at the paper\'s α values (Figure 2)', async () => {
    await page.locator('#show-family').check();
    await page.waitForSelector('.family-curve');
    const curves = await page.locator('.family-curve').evaluateAll((els) => els.map((e) => ({
      param: e.getAttribute('data-param'), d: e.getAttribute('d'),
    })));
    assert.deepEqual(curves.map((c) => c.param), ['0', '0.25', '0.5', '0.75', '1']);
    assert.equal(new Set(curves.map((c) => c.d)).size, 5);
    await page.locator('#show-family').uncheck();
    await page.waitForFunction(() => !document.querySelector('.family-curve'));
    assertClean();
  });

  it('toggles the de Casteljau triangle and follows the t slider (Figure 3)', async () => {
    await page.locator('#show-casteljau').check();
    await page.waitForSelector('[data-level="1"]');
    for (let k = 1; k <= 5; k++) {
      assert.equal(pathPoints(await attr(`[data-level="${k}"]`, 'd')).length, 7 - k, `level ${k}`);
    }
    const level1 = await attr('[data-level="1"]', 'd');
    const point = await attr('#curve-point', 'cx');
    await page.locator('#t').fill('0.2');
    await changedAttr('[data-level="1"]', 'd', level1);
    assert.notEqual(await attr('#curve-point', 'cx'), point);
    assert.equal(await page.locator('#r-t').textContent(), '0.200');
    assertClean();
  });

  it('switches to β-B: constructions of V1, V2, V4, V5 (Figure 4) and four curves (Figure 5)', async () => {
    await page.locator('#family').selectOption('beta');
    await page.locator('#show-bezier').check();
    await page.locator('#show-family').check();
    await page.waitForSelector('.family-curve');
    assert.equal(await count('.construction-point'), 4);
    assert.equal(await count('.family-curve'), 4);
    assert.match(await page.locator('#matrix-title').textContent(), /N\(β\)/);
    assert.equal(await page.locator('#param').getAttribute('min'), String(-2 + 0.001));
    assertClean();
  });

  it('changes the degree: the polygon is re-sampled and the general families are used', async () => {
    await page.locator('#degree').selectOption('9');
    await page.waitForFunction(() => window.__ballcurveDemo.handles().length === 10);
    assert.equal(await count('#matrix tr'), 10);
    assert.equal(await count('.construction-point'), 0); // sextic only
    assert.equal(pathPoints(await attr('.bezier-polygon', 'd')).length, 10);
    for (const family of ['wang-ball', 'said-ball', 'bernstein', 'alpha']) {
      const before = await attr('#curve', 'd');
      await page.locator('#family').selectOption(family);
      await changedAttr('#curve', 'd', before);
    }
    assert.match(page.url(), /family=alpha&n=9/);
    assertClean();
  });

  it('restores the view from the URL hash', async () => {
    const url = page.url();
    const d = await attr('#curve', 'd');
    await page.goto('about:blank');
    await openPage(url.slice(url.indexOf('#')));
    assert.ok(await attr('#curve', 'd') === d, 'the curve differs after reloading the URL');
    assert.equal(await page.locator('#family').inputValue(), 'alpha');
    assert.equal(await page.locator('#degree').inputValue(), '9');
    assert.equal(await page.locator('#show-family').isChecked(), true);
    assertClean();
  });

  it('exports the drawing as a standalone SVG file', async () => {
    const [download] = await Promise.all([page.waitForEvent('download'), page.locator('#export').click()]);
    const text = await readFile(await download.path(), 'utf8');
    const parsed = await page.evaluate((t) => {
      const doc = new DOMParser().parseFromString(t, 'image/svg+xml');
      return {
        error: doc.querySelector('parsererror')?.textContent ?? null,
        root: doc.documentElement.localName,
        curve: doc.getElementById('curve')?.getAttribute('d') ?? null,
      };
    }, text);
    assert.equal(parsed.error, null);
    assert.equal(parsed.root, 'svg');
    assert.equal(parsed.curve, await attr('#curve', 'd'));
    assertClean();
  });

  it('serves the six figures as well-formed SVG; Figure 2 has five distinct curves with shared ends', async () => {
    const figures = await page.evaluate(async () => {
      const out = [];
      for (let i = 1; i <= 6; i++) {
        const text = await (await fetch(`figures/fig${i}.svg`)).text();
        const doc = new DOMParser().parseFromString(text, 'image/svg+xml');
        out.push({
          error: doc.querySelector('parsererror')?.textContent ?? null,
          root: doc.documentElement.localName,
          viewBox: doc.documentElement.getAttribute('viewBox'),
          curves: [...doc.querySelectorAll('path.curve')].map((p) => p.getAttribute('d')),
          polygon: doc.querySelector('path.control-polygon')?.getAttribute('d') ?? null,
        });
      }
      return out;
    });
    figures.forEach((f, i) => {
      assert.equal(f.error, null, `fig${i + 1}`);
      assert.equal(f.root, 'svg');
      assert.match(f.viewBox, /^0 0 \d+ \d+$/);
      assert.ok(f.curves.length >= 1 && f.polygon);
    });
    const fig2 = figures[1].curves.map(pathPoints);
    const polygon = pathPoints(figures[1].polygon);
    assert.equal(fig2.length, 5);
    assert.equal(new Set(figures[1].curves).size, 5);
    for (const c of fig2) {
      assert.ok(Math.hypot(c[0][0] - polygon[0][0], c[0][1] - polygon[0][1]) < 0.02);
      assert.ok(Math.hypot(c.at(-1)[0] - polygon[6][0], c.at(-1)[1] - polygon[6][1]) < 0.02);
    }
    assertClean();
  });

  it('hover shows the nearest point: its t is project\'s for the same point', async () => {
    await openPage('#family=alpha&n=6&param=0.5&t=0.5&show=');
    assert.equal((await hook('state')).hover, null);
    const p = await hook('curvePoint', 0, 0.3);
    await page.mouse.move(p.x, p.y - 5);
    await page.waitForFunction(() => window.__ballcurveDemo.state().hover !== null, null, { timeout: 5000 });
    const st = await hook('state');
    // The package's project for the same query point, on a curve built from the page's state.
    const t = await page.evaluate(async (s) => {
      const m = await import('./pkg/web/ballcurve.js');
      const c = new m.Curve(s.family, s.degree, s.points.flat(), s.param);
      const r = c.project(s.hover.q, 1e-9);
      c.free();
      return r.t;
    }, st);
    assert.ok(Math.abs(st.hover.t - t) <= 1e-12, `readout t ${st.hover.t} vs project ${t}`);
    // 5 px off p(0.3): the nearest point is near t = 0.3 and about 5 px (5/98 units) away.
    assert.ok(Math.abs(st.hover.t - 0.3) < 0.02, `t = ${st.hover.t}`);
    assert.ok(st.hover.distance > 0 && st.hover.distance < 6 / 98, `distance ${st.hover.distance}`);
    assert.match(await page.locator('#r-hover').textContent(), new RegExp(`^t = ${st.hover.t.toFixed(6)} `));
    assert.equal(await count('#hover-point'), 1);
    assert.ok(Number.isFinite(st.length) && st.length > 9 && Number.isFinite(st.area));
    await page.mouse.move(5, 5);
    await page.waitForFunction(() => window.__ballcurveDemo.state().hover === null, null, { timeout: 5000 });
    assertClean();
  });

  it('a click on the curve splits it there (one more piece); Escape undoes it', async () => {
    const before = await hook('state');
    const d = await attr('#curve', 'd');
    const p = await hook('curvePoint', 0, 0.4);
    await page.mouse.move(p.x, p.y);
    await page.mouse.click(p.x, p.y);
    await page.waitForFunction(() => window.__ballcurveDemo.state().pieces === 2, null, { timeout: 5000 });
    assert.equal((await hook('handles')).length, 13);
    // The new piece starts at the clicked point; the whole curve keeps its ends and length.
    const q = await hook('curvePoint', 1, 0);
    assert.ok(Math.hypot(q.x - p.x, q.y - p.y) < 1, 'the split point is the clicked point');
    const after = await hook('state');
    assert.ok(Math.abs(after.length - before.length) < 1e-6, `length ${before.length} -> ${after.length}`);
    assert.ok(Math.abs(after.area - before.area) < 1e-6, `area ${before.area} -> ${after.area}`);
    const [a, b] = [pathPoints(d), pathPoints(await attr('#curve', 'd'))];
    assert.deepEqual(a[0], b[0]);
    assert.deepEqual(a.at(-1), b.at(-1));
    assert.match(page.url(), /pieces=2/);
    await page.keyboard.press('Escape');
    await page.waitForFunction(() => window.__ballcurveDemo.state().pieces === 1, null, { timeout: 5000 });
    assert.equal((await hook('handles')).length, 7);
    assert.equal(await attr('#curve', 'd'), d);
    assertClean();
  });

  it('the curve path works as a Path2D: p(1/2) is in its stroke', async () => {
    const inStroke = await page.evaluate(() => {
      const demo = window.__ballcurveDemo;
      const c = demo.curvePoint(0, 0.5);
      const svg = document.getElementById('drawing');
      const pt = svg.createSVGPoint();
      pt.x = c.x;
      pt.y = c.y;
      const u = pt.matrixTransform(svg.getScreenCTM().inverse());
      const ctx = document.createElement('canvas').getContext('2d');
      ctx.lineWidth = 0.5;
      const path = new Path2D(document.getElementById('curve').getAttribute('d'));
      return [ctx.isPointInStroke(path, u.x, u.y), ctx.isPointInStroke(path, u.x, u.y + 5)];
    });
    assert.deepEqual(inStroke, [true, false]);
    assertClean();
  });

  it('each geometry toggle changes the drawing', async () => {
    const marks = {
      bbox: '#bbox', extrema: '.extremum', inflections: '#layer-legend', comb: '#comb',
      line: '#line', second: '#second-curve', flatten: '.flatten',
    };
    for (const [k, selector] of Object.entries(marks)) {
      const before = await page.locator('#drawing').screenshot();
      await page.locator(`#show-${k}`).check();
      await page.waitForSelector(selector, { state: 'attached' });
      await page.waitForFunction((key) => location.hash.includes(key), k);
      const after = await page.locator('#drawing').screenshot();
      assert.notEqual(Buffer.compare(before, after), 0, `${k}: the drawing did not change`);
      await page.locator(`#show-${k}`).uncheck();
    }
    assertClean();
  });

  it('bbox touches the curve on every side; crossings lie on the line; intersections on the second curve', async () => {
    for (const k of ['bbox', 'line', 'second', 'extrema']) await page.locator(`#show-${k}`).check();
    await page.waitForSelector('.intersection');
    const st = await hook('state');
    assert.ok(st.crossings >= 1 && st.intersections >= 1, `${st.crossings} crossings, ${st.intersections} intersections`);
    const geo = await page.evaluate(() => {
      const demo = window.__ballcurveDemo;
      const pts = Array.from({ length: 1001 }, (_, i) => demo.curvePoint(0, i / 1000));
      const circles = (sel) => [...document.querySelectorAll(sel)].map((c) => [Number(c.getAttribute('cx')), Number(c.getAttribute('cy'))]);
      const line = document.getElementById('line').getAttribute('d');
      const box = document.getElementById('bbox').getAttribute('d');
      const svg = document.getElementById('drawing');
      const toUser = ({ x, y }) => {
        const pt = svg.createSVGPoint();
        pt.x = x;
        pt.y = y;
        const u = pt.matrixTransform(svg.getScreenCTM().inverse());
        return [u.x, u.y];
      };
      return { pts: pts.map(toUser), crossings: circles('.crossing'), intersections: circles('.intersection'), line, box };
    });
    const xs = geo.pts.map((p) => p[0]);
    const ys = geo.pts.map((p) => p[1]);
    const corners = pathPoints(geo.box);
    const [bx0, bx1] = [Math.min(...corners.map((c) => c[0])), Math.max(...corners.map((c) => c[0]))];
    const [by0, by1] = [Math.min(...corners.map((c) => c[1])), Math.max(...corners.map((c) => c[1]))];
    for (const [lo, hi, v] of [[bx0, bx1, xs], [by0, by1, ys]]) {
      assert.ok(Math.min(...v) >= lo - 0.02 && Math.max(...v) <= hi + 0.02, 'the box contains the curve');
      assert.ok(Math.min(...v) - lo < 0.1 && hi - Math.max(...v) < 0.1, 'and touches it on both sides');
    }
    const [a, b] = pathPoints(geo.line);
    for (const c of geo.crossings) {
      const cross = Math.abs((b[0] - a[0]) * (c[1] - a[1]) - (b[1] - a[1]) * (c[0] - a[0])) / dist(a, b);
      assert.ok(cross < 0.02, `crossing ${c} is ${cross} off the line`);
      assert.ok(Math.min(...geo.pts.map((p) => dist(p, c))) < 0.5, `crossing ${c} on the curve`);
    }
    // The second curve's closed form (cubic Bézier, world → SVG units: x·98 + 60, 640 − y·98).
    const S = [[0.4, 4.6], [3.2, -1.6], [5.8, 6.6], [8.6, 0.6]].map(([x, y]) => [60 + 98 * x, 640 - 98 * y]);
    const second = Array.from({ length: 2001 }, (_, i) => {
      const u = i / 2000;
      const w = [(1 - u) ** 3, 3 * u * (1 - u) ** 2, 3 * u * u * (1 - u), u ** 3];
      return [0, 1].map((k) => w.reduce((s, wi, j) => s + wi * S[j][k], 0));
    });
    for (const c of geo.intersections) {
      assert.ok(Math.min(...second.map((p) => dist(p, c))) < 0.5, `intersection ${c} on the second curve`);
      assert.ok(Math.min(...geo.pts.map((p) => dist(p, c))) < 0.5, `intersection ${c} on the curve`);
    }
    // Dragging the line's square moves the line.
    const sq = await page.locator('.line-handle[data-index="1"]').boundingBox();
    await page.mouse.move(sq.x + sq.width / 2, sq.y + sq.height / 2);
    await page.mouse.down();
    await page.mouse.move(sq.x + sq.width / 2 - 200, sq.y + sq.height / 2 + 120, { steps: 6 });
    await page.mouse.up();
    await changedAttr('#line', 'd', geo.line);
    assert.equal((await hook('state')).pieces, 1, 'dragging the line does not split the curve');
    for (const k of ['bbox', 'line', 'second', 'extrema']) await page.locator(`#show-${k}`).uncheck();
    assertClean();
  });

  it('flatten: the segment count follows the tolerance slider', async () => {
    await page.locator('#show-flatten').check();
    await page.waitForSelector('.flatten', { state: 'attached' });
    await page.locator('#flat-tol').fill('-1');
    await page.waitForFunction(() => location.hash.includes('tol=-1&'));
    const coarse = (await hook('state')).segments;
    await page.locator('#flat-tol').fill('-3');
    await page.waitForFunction(() => location.hash.includes('tol=-3&'));
    const fine = (await hook('state')).segments;
    assert.ok(coarse >= 2 && fine > 3 * coarse, `${coarse} segments at 0.1, ${fine} at 0.001`);
    assert.equal(await page.locator('#r-segments').textContent(), String(fine));
    await page.locator('#show-flatten').uncheck();
    assertClean();
  });

  it('saves a screenshot of the page with the overlays on', async () => {
    await openPage('#family=alpha&n=6&param=0.5&t=0.5&show=bezier,casteljau,bbox,comb,line,second');
    const p = await hook('curvePoint', 0, 0.62);
    await page.mouse.move(p.x + 3, p.y + 3);
    await page.waitForFunction(() => window.__ballcurveDemo.state().hover !== null, null, { timeout: 5000 });
    await mkdir(dirname(SCREENSHOT), { recursive: true });
    await page.screenshot({ path: SCREENSHOT, fullPage: true });
    assert.ok((await stat(SCREENSHOT)).size > 10000);
    assertClean();
  });
});

