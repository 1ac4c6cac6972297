// Fitting tools of the demo (issue 16): the "minimize energy" button with the plot of the
// bending energy E(α) / E(β) over the admissible interval, and the spline lab below the main
// view — a spline mode (click to add points, drag them, per-segment tension, continuity
// selector) and a freehand mode (draw a stroke, see it fitted: pieces and maximum error).
// Every energy, optimum, spline and fit comes from the WebAssembly package.
//
// demo.js calls `installFit(host)` once after `init()`, with
//   host.curve()      → { family, degree, points: [[x, y], …], param, pieces } of the main
//                       view (after a split, `pieces` > 1 and `points` holds every piece's)
//   host.setParam(v)  sets the main view's shape parameter (slider, curve, URL)
// The energy plot follows the main view by watching its SVG for re-renders, so demo.js needs
// no other hook.
// The package's second module, `ballcurve/fit` (its own .wasm; the main view uses the first).
import initFit, {
  Curve, Spline, admissibleInterval, fitSpline, minEnergyParameter,
} from './pkg/web/ballcurve_fit.js';

import { el } from './svg.js';

await initFit();

const SYMBOL = { alpha: 'α', beta: 'β' };
const PLOT = { w: 320, h: 96, pad: 6 };
const LAB = { w: 1000, h: 460 };
const SEGMENT_COLORS = ['#c0282d', '#0072b2', '#e69f00', '#009e73', '#cc79a7', '#d55e00'];

const $ = (id) => document.getElementById(id);
const hasParam = (family) => family === 'alpha' || family === 'beta';
const fmt = (v) => (Math.abs(v) < 5e-13 ? 0 : v).toFixed(3);


function html(tag, attrs = {}, parent = null, text = null) {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  if (text !== null) e.textContent = text;
  if (parent) parent.appendChild(e);
  return e;
}

/** `M x,y L x,y …` of flat coordinates. */
function pathOf(flat) {
  let d = '';
  for (let i = 0; i + 1 < flat.length; i += 2) {
    d += `${i ? 'L' : 'M'}${flat[i].toFixed(2)},${flat[i + 1].toFixed(2)} `;
  }
  return d.trim();
}

/** A function that runs `f` once on the next animation frame, however often it is called. */
function everyFrame(f) {
  let pending = false;
  return () => {
    if (pending) return;
    pending = true;
    requestAnimationFrame(() => {
      pending = false;
      f();
    });
  };
}

/** `count + 1` parameters evenly spaced in [lo, hi]. */
const grid = (lo, hi, count) => Float64Array.from({ length: count + 1 }, (_, i) => lo + ((hi - lo) * i) / count);

// ------------------------------------------------------------------------------------------
// Minimize energy: button + E(α) plot next to the main view's parameter slider

/** The plotted parameter range: the admissible interval, its open end nudged inside, an
 *  unbounded end cut at −2. */
function plotRange(family, n) {
  const iv = admissibleInterval(family, n);
  const lo = Number.isFinite(iv.lo) ? iv.lo + (iv.hi - iv.lo) * (iv.loClosed ? 0 : 2e-3) : -2;
  return [lo, iv.hi];
}

function installEnergy(host) {
  const block = $('param-block');
  if (!block) return null;
  const box = html('div', { class: 'fit-energy', id: 'fit-energy' }, block);
  const row = html('div', { class: 'fit-energy-row' }, box);
  const button = html('button', { type: 'button', id: 'min-energy' }, row, 'Minimize energy');
  const out = html('span', { class: 'note', id: 'min-energy-out' }, row);
  const plot = el('svg', {
    id: 'energy-plot', viewBox: `0 0 ${PLOT.w} ${PLOT.h}`, role: 'img',
    'aria-label': 'bending energy over the admissible parameter interval',
  }, box);

  function update() {
    const { family, degree, points, param, pieces } = host.curve();
    box.hidden = !hasParam(family);
    plot.replaceChildren();
    if (box.hidden) return;
    if (pieces > 1) {
      // The energy tools take one curve's control points; a split view has several curves.
      out.textContent = 'energy tools: one piece only (Escape undoes the split)';
      button.disabled = true;
      delete button.dataset.optimum;
      return;
    }
    const flat = Float64Array.from(points.flat());
    const [lo, hi] = plotRange(family, degree);
    const xs = grid(lo, hi, 120);
    const es = Array.from(xs, (p) => {
      const c = new Curve(family, degree, flat, p);
      try {
        return c.energy('bending');
      } finally {
        c.free();
      }
    });
    let best = null;
    try {
      best = minEnergyParameter(family, flat);
    } catch (e) {
      out.textContent = e.message;
    }
    // E is a quadratic in the parameter (the families are affine in it): finite everywhere
    const eMin = Math.min(...es);
    const eMax = Math.max(...es);
    const X = (p) => PLOT.pad + ((p - lo) / (hi - lo)) * (PLOT.w - 2 * PLOT.pad);
    const Y = (e) => PLOT.h - PLOT.pad - 12 - ((Math.min(e, eMax) - eMin) / (eMax - eMin || 1)) * (PLOT.h - 2 * PLOT.pad - 16);
    el('rect', { width: PLOT.w, height: PLOT.h, fill: '#fff' }, plot);
    const d = es.map((e, i) => `${i ? 'L' : 'M'}${X(xs[i]).toFixed(1)},${Y(e).toFixed(1)}`).join(' ');
    el('path', { d, fill: 'none', stroke: '#1f6fb4', 'stroke-width': 1.6, id: 'energy-curve' }, plot);
    const sym = SYMBOL[family];
    el('text', { x: PLOT.pad, y: PLOT.h - 2, 'font-size': 10, fill: '#666' }, plot, `${sym} = ${fmt(lo)}`);
    el('text', { x: PLOT.w - PLOT.pad, y: PLOT.h - 2, 'font-size': 10, fill: '#666', 'text-anchor': 'end' }, plot, `${fmt(hi)}`);
    el('text', { x: PLOT.pad, y: 12, 'font-size': 10, fill: '#666' }, plot, `E(${sym}) = ∫|p″|² dt`);
    if (param >= lo && param <= hi) {
      const c = new Curve(family, degree, flat, param);
      const e = c.energy();
      c.free();
      el('circle', { cx: X(param).toFixed(1), cy: Y(e).toFixed(1), r: 3.5, fill: '#c0282d', id: 'energy-current' }, plot);
    }
    if (best !== null) {
      const x = X(best).toFixed(1);
      el('line', { x1: x, x2: x, y1: PLOT.pad, y2: PLOT.h - PLOT.pad - 12, stroke: '#2a9d3c', 'stroke-dasharray': '3 2', id: 'energy-optimum' }, plot);
      const c = new Curve(family, degree, flat, best);
      const e = c.energy();
      c.free();
      out.textContent = `optimum ${sym} = ${fmt(best)}, E = ${e.toPrecision(4)}`;
      button.dataset.optimum = String(best);
    } else {
      delete button.dataset.optimum;
    }
    button.disabled = best === null;
  }

  button.addEventListener('click', () => {
    const { family, points, pieces } = host.curve();
    if (pieces > 1) return;
    try {
      host.setParam(minEnergyParameter(family, Float64Array.from(points.flat())));
    } catch (e) {
      out.textContent = `${e.name}: ${e.message}`;
    }
  });
  return update;
}

// ------------------------------------------------------------------------------------------
// The spline lab: spline mode and freehand mode on their own drawing

const lab = {
  mode: 'spline',
  family: 'alpha',
  degree: 6,
  continuity: 'C2',
  ends: 'natural',
  base: 0.5,
  points: [[120, 330], [300, 140], [520, 300], [720, 120], [880, 280]],
  tension: new Map(), // segment index → its own shape parameter
  selected: -1,
  stroke: [],
  tol: 1.5,
  result: null, // what the last drawing showed, for the readout and the test hook
};

function labUi(section) {
  html('h2', {}, section, 'Splines and fitting');
  const bar = html('div', { class: 'fit-bar' }, section);
  const select = (id, label, options, value) => {
    const l = html('label', { id: `${id}-label` }, bar, `${label} `);
    const s = html('select', { id }, l);
    for (const [v, text] of options) html('option', { value: v }, s, text).selected = v === value;
    return s;
  };
  const mode = select('lab-mode', 'Mode', [['spline', 'spline (click, drag)'], ['freehand', 'freehand (draw, fit)']], lab.mode);
  const family = select('lab-family', 'Family', [['alpha', 'α-B'], ['beta', 'β-B']], lab.family);
  const degree = select('lab-degree', 'Degree', [4, 5, 6, 7, 8].map((n) => [String(n), String(n)]), String(lab.degree));
  const continuity = select('lab-continuity', 'Continuity', ['G0', 'G1', 'C1', 'G2', 'C2'].map((c) => [c, c]), lab.continuity);
  const ends = select('lab-ends', 'Ends', [['natural', 'natural'], ['periodic', 'closed']], lab.ends);
  const tol = select('lab-tol', 'Tolerance', [['0.5', '0.5 px'], ['1.5', '1.5 px'], ['4', '4 px']], String(lab.tol));
  const clear = html('button', { type: 'button', id: 'lab-clear' }, bar, 'Clear');
  const tensionRow = html('label', { class: 'fit-tension', id: 'lab-tension-row' }, bar);
  const tensionName = html('span', { id: 'lab-tension-name' }, tensionRow, 'tension');
  const tension = html('input', { id: 'lab-tension', type: 'range', min: '0', max: '1', step: '0.01' }, tensionRow);
  const svg = el('svg', {
    id: 'lab', viewBox: `0 0 ${LAB.w} ${LAB.h}`, role: 'img', 'aria-label': 'spline lab',
  }, section);
  const readout = html('p', { class: 'note', id: 'lab-readout', role: 'status' }, section);
  return { mode, family, degree, continuity, ends, tol, clear, tensionRow, tensionName, tension, svg, readout };
}

function installLab() {
  const main = document.querySelector('main');
  if (!main) return;
  const section = html('section', { class: 'fit-lab', id: 'fit-lab' });
  main.after(section);
  const ui = labUi(section);
  const { svg } = ui;
  el('rect', { width: LAB.w, height: LAB.h, fill: '#fff', id: 'lab-bg' }, svg);
  const layer = el('g', {}, svg);
  let drag = null;

  const toLocal = (e) => {
    const pt = svg.createSVGPoint();
    pt.x = e.clientX;
    pt.y = e.clientY;
    const p = pt.matrixTransform(svg.getScreenCTM().inverse());
    return [Math.round(Math.min(LAB.w, Math.max(0, p.x)) * 10) / 10, Math.round(Math.min(LAB.h, Math.max(0, p.y)) * 10) / 10];
  };

  function setReadout(text, error = false) {
    ui.readout.textContent = text;
    ui.readout.classList.toggle('fit-error', error);
  }

  function drawSpline(s, cls) {
    const k = s.segmentCount;
    for (let i = 0; i < k; i++) {
      const pts = s.evalMany(grid(i, i + 1, 80));
      el('path', {
        d: pathOf(pts), fill: 'none', stroke: SEGMENT_COLORS[i % SEGMENT_COLORS.length],
        'stroke-width': i === lab.selected ? 5 : 3, class: cls, 'data-segment': i,
        'stroke-linecap': 'round',
      }, layer);
    }
    // joins
    for (const u of s.knots) {
      const p = s.eval(u);
      el('circle', { cx: p[0].toFixed(1), cy: p[1].toFixed(1), r: 2.5, fill: '#222', class: 'lab-join' }, layer);
    }
  }

  function renderSpline() {
    const n = lab.points.length;
    ui.tensionRow.hidden = lab.selected < 0;
    if (n < 2) {
      lab.result = { mode: 'spline', segments: 0 };
      setReadout('Click to add points (at least two); drag them; click a segment to set its tension.');
      return;
    }
    let s;
    try {
      s = Spline.interpolate(lab.family, lab.degree, Float64Array.from(lab.points.flat()), lab.continuity, lab.ends, lab.base);
    } catch (e) {
      lab.result = { mode: 'spline', segments: 0, error: e.message };
      setReadout(`${e.name}: ${e.message}`, true);
      return;
    }
    try {
      const failed = [];
      for (const [i, v] of lab.tension) {
        if (i >= s.segmentCount) continue;
        try {
          s.setParameter(i, v);
        } catch (e) {
          failed.push(`segment ${i}: ${e.message}`);
        }
      }
      drawSpline(s, 'lab-spline');
      const params = Array.from(s.parameters);
      lab.result = { mode: 'spline', segments: s.segmentCount, parameters: params, continuity: s.continuity, closed: s.closed };
      const sym = SYMBOL[lab.family];
      setReadout(`${s.segmentCount} segments, ${s.continuity}${s.closed ? ', closed' : ''}; ` +
        `${sym} per segment: ${params.map(fmt).join(', ')}` + (failed.length ? ` — ${failed.join('; ')}` : ''), failed.length > 0);
      if (lab.selected >= s.segmentCount) lab.selected = -1;
      ui.tensionRow.hidden = lab.selected < 0;
      if (lab.selected >= 0) {
        ui.tensionName.textContent = `${sym} of segment ${lab.selected}`;
        const [lo, hi] = plotRange(lab.family, lab.degree);
        ui.tension.min = String(Math.max(Math.ceil(lo * 100) / 100, -1)); // on the 0.01 grid
        ui.tension.max = String(hi);
        ui.tension.value = String(params[lab.selected]);
      }
    } finally {
      s.free();
    }
    lab.points.forEach(([x, y], i) => {
      const h = el('circle', {
        cx: x, cy: y, r: 7, fill: '#fff', stroke: '#222', 'stroke-width': 2, class: 'lab-handle', 'data-index': i,
      }, layer);
      h.addEventListener('pointerdown', (e) => {
        e.stopPropagation();
        e.preventDefault();
        svg.setPointerCapture(e.pointerId);
        drag = { index: i, pointer: e.pointerId };
      });
    });
  }

  function renderFreehand() {
    ui.tensionRow.hidden = true;
    const pts = lab.stroke;
    if (pts.length) {
      el('path', { d: pathOf(pts.flat()), fill: 'none', stroke: '#999', 'stroke-width': 1.2, id: 'lab-stroke' }, layer);
    }
    if (drag || pts.length < 2) {
      if (!drag) {
        lab.result = { mode: 'freehand', pieces: 0 };
        setReadout('Draw a stroke with the mouse, pen or finger: it is fitted by a G¹ spline within the tolerance.');
      }
      return;
    }
    let fit;
    try {
      fit = fitSpline(Float64Array.from(pts.flat()), lab.family, lab.degree, lab.tol, lab.base);
    } catch (e) {
      lab.result = { mode: 'freehand', pieces: 0, error: e.message };
      setReadout(`${e.name}: ${e.message}`, true);
      return;
    }
    const { spline, maxError } = fit;
    try {
      drawSpline(spline, 'lab-fit');
      lab.result = { mode: 'freehand', pieces: spline.segmentCount, maxError, tol: lab.tol, samples: pts.length };
      setReadout(`${pts.length} stroke points fitted by ${spline.segmentCount} ${SYMBOL[lab.family]}-B piece${spline.segmentCount === 1 ? '' : 's'} of degree ${lab.degree}; ` +
        `max error ${maxError.toFixed(3)} px (tolerance ${lab.tol} px)`);
    } finally {
      spline.free();
    }
  }

  const draw = everyFrame(() => {
    layer.replaceChildren();
    if (lab.mode === 'spline') renderSpline();
    else renderFreehand();
  });
  function render() {
    const spline = lab.mode === 'spline';
    for (const id of ['lab-continuity', 'lab-ends']) $(`${id}-label`).hidden = !spline;
    $('lab-tol-label').hidden = spline;
    draw();
  }

  svg.addEventListener('pointerdown', (e) => {
    const p = toLocal(e);
    if (lab.mode === 'freehand') {
      e.preventDefault();
      svg.setPointerCapture(e.pointerId);
      lab.stroke = [p];
      drag = { stroke: true, pointer: e.pointerId };
      render();
      return;
    }
    const seg = e.target.getAttribute?.('data-segment');
    if (seg !== null && seg !== undefined) {
      lab.selected = Number(seg);
      render();
      return;
    }
    lab.points.push(p);
    lab.selected = -1;
    render();
  });
  svg.addEventListener('pointermove', (e) => {
    if (!drag || drag.pointer !== e.pointerId) return;
    const p = toLocal(e);
    if (drag.stroke) {
      const last = lab.stroke[lab.stroke.length - 1];
      if (Math.hypot(p[0] - last[0], p[1] - last[1]) >= 2) lab.stroke.push(p);
    } else {
      const other = lab.points.some((q, i) => i !== drag.index && q[0] === p[0] && q[1] === p[1]);
      if (!other) lab.points[drag.index] = p;
    }
    render();
  });
  const end = (e) => {
    if (!drag || drag.pointer !== e.pointerId) return;
    drag = null;
    render();
  };
  svg.addEventListener('pointerup', end);
  svg.addEventListener('pointercancel', end);

  const on = (input, f) => input.addEventListener(input.tagName === 'SELECT' ? 'change' : 'input', (e) => {
    f(e.target.value);
    render();
  });
  on(ui.mode, (v) => { lab.mode = v; });
  on(ui.family, (v) => { lab.family = v; lab.tension.clear(); });
  on(ui.degree, (v) => { lab.degree = Number(v); });
  on(ui.continuity, (v) => { lab.continuity = v; });
  on(ui.ends, (v) => { lab.ends = v; });
  on(ui.tol, (v) => { lab.tol = Number(v); });
  on(ui.tension, (v) => { if (lab.selected >= 0) lab.tension.set(lab.selected, Number(v)); });
  ui.clear.addEventListener('click', () => {
    lab.points = [];
    lab.stroke = [];
    lab.tension.clear();
    lab.selected = -1;
    render();
  });
  render();
}

/** Installs the energy tools next to the main view's slider and the spline lab below it. */
export function installFit(host) {
  const update = installEnergy(host);
  if (update) {
    const schedule = everyFrame(update);
    const drawing = $('drawing');
    if (drawing) new MutationObserver(schedule).observe(drawing, { childList: true, subtree: true });
    schedule();
  }
  installLab();
  /** Test hook: what the lab shows, and the page coordinates of lab points. */
  window.__ballcurveFit = {
    result: () => lab.result,
    toPage(x, y) {
      const r = $('lab').getBoundingClientRect();
      return { x: r.left + (x / LAB.w) * r.width, y: r.top + (y / LAB.h) * r.height };
    },
  };
}
