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

/** Vertices of an `M x,y L x,y …` path. */
function pathPoints(d) {
  return d.split(/[ML]/).map((s) => s.trim()).filter(Boolean).map((s) => s.split(',').map(Number));
}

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
    assert.equal(pathPoints(await attr('#curve', 'd')).length, 401);
    assert.equal(pathPoints(await attr('#control-polygon', 'd')).length, 7);
    assert.match(await page.locator('#r-param').textContent(), /^0\.500 .*\(−2\/3, 1\]/);
    assert.match(await page.locator('#r-p').textContent(), /^\(-?\d+\.\d{3}, -?\d+\.\d{3}\)$/);
    assert.equal(await count('#matrix tr'), 7);
    assert.match(await page.locator('#matrix-title').textContent(), /M\(α\)/);
    // The curve starts at P0 and ends at P6.
    const curve = pathPoints(await attr('#curve', 'd'));
    const poly = pathPoints(await attr('#control-polygon', 'd'));
    assert.deepEqual(curve[0], poly[0]);
    assert.deepEqual(curve.at(-1), poly.at(-1));
    assertClean();
  });

  it('moving the parameter slider changes the curve and the readouts', async () => {
    const before = await attr('#curve', 'd');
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
    assert.ok(Math.max(...a.map((p, i) => Math.hypot(p[0] - b[i][0], p[1] - b[i][1]))) > 3);
    assert.match(page.url(), /param=0\.9/);
    assertClean();
  });

  it('dragging a control point with the mouse moves it and the curve follows', async () => {
    const handles = await page.evaluate(() => window.__ballcurveDemo.handles());
    assert.equal(handles.length, 7);
    const h = handles[3];
    const beforeCurve = pathPoints(await attr('#curve', 'd'));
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
    const mid = middleIndex(beforeCurve);
    assert.ok(afterCurve[mid][1] > beforeCurve[mid][1] + 5,
      `curve middle ${beforeCurve[mid][1]} -> ${afterCurve[mid][1]}`);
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

  it('saves a screenshot of the page with the overlays on', async () => {
    await openPage('#family=alpha&n=6&param=0.5&t=0.5&show=bezier,casteljau');
    await mkdir(dirname(SCREENSHOT), { recursive: true });
    await page.screenshot({ path: SCREENSHOT, fullPage: true });
    assert.ok((await stat(SCREENSHOT)).size > 10000);
    assertClean();
  });
});

/** Index of the middle sample of a sampled curve. */
function middleIndex(curve) {
  return Math.floor(curve.length / 2);
}
