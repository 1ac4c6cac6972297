// Interactive demo of the ballcurve package: the paper's α-B and β-B curves (Tu & Yan 2022)
// and the general-degree families, drawn as SVG. Every curve point, Bézier polygon,
// construction and matrix comes from the WebAssembly package; this file only draws.
import init, {
  Curve,
  admissibleInterval,
  alphaGeometry,
  basisMatrix,
  betaGeometry,
} from './pkg/web/ballcurve.js';
import { installFit } from './fit.js'; // fitting tools: energy button and plot, spline lab

const SVG_NS = 'http://www.w3.org/2000/svg';
const SAMPLES = 400;
const DEGREES = [2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12];
/** The paper's parameter values of Figures 2 and 5. */
const PAPER_VALUES = {
  alpha: [[0, '0'], [0.25, '1/4'], [0.5, '2/4'], [0.75, '3/4'], [1, '1']],
  beta: [[0, '0'], [1 / 3, '1/3'], [2 / 3, '2/3'], [1, '1']],
};
const CLASSIC = [['wang-ball', 'Wang-Ball'], ['said-ball', 'Said-Ball'], ['bernstein', 'Bézier']];
const FAMILY_NAMES = {
  alpha: 'α-B', beta: 'β-B', 'wang-ball': 'Wang-Ball', 'said-ball': 'Said-Ball', bernstein: 'Bézier',
};
const SYMBOL = { alpha: 'α', beta: 'β' };
/** The figures' zig-zag polygon (xtask/src/figures.rs), in world units (y up). */
const PAPER_POLYGON = [[0, 0.5], [1.4, 4.4], [3, 0.3], [4.1, 4.8], [6, 0.2], [7.6, 3.9], [9, 1]];

const INK = '#222222';
const BEZIER = '#1f6fb4';
const CURVE = '#c0282d';
const CONSTRUCT = '#2a9d3c';
/** Curves of a family (colour-blind safe order). */
const PALETTE = ['#0072b2', '#e69f00', '#009e73', '#cc79a7', '#d55e00', '#56b4e9'];
/** de Casteljau level k of n: from dark to light purple, so levels read as one ladder. */
const levelColor = (k, n) => {
  const u = n > 2 ? (k - 1) / (n - 2) : 0;
  const mix = (a, b) => Math.round(a + u * (b - a));
  return `rgb(${mix(84, 190)},${mix(39, 150)},${mix(143, 220)})`;
};

// World (x right, y up; the polygon spans about [0, 9] × [0, 5]) → SVG user units.
// The top band (y < 120) holds the legend.
const VIEW = { w: 1000, h: 690 };
const toSvg = ([x, y]) => [60 + x * 98, 640 - y * 98];
const fromSvg = ([X, Y]) => [(X - 60) / 98, (640 - Y) / 98];

const $ = (id) => document.getElementById(id);
const svg = $('drawing');

// ------------------------------------------------------------------------------------------
// State (mirrored in the URL hash)

const state = {
  family: 'alpha',
  degree: 6,
  param: 0.5,
  t: 0.5,
  show: { bezier: false, family: false, casteljau: false },
  points: PAPER_POLYGON.map((p) => [...p]),
};

const hasParam = (family) => family === 'alpha' || family === 'beta';

/** A zig-zag of n + 1 points spanning the same width as the paper's polygon. */
function zigzag(n) {
  if (n === 6) return PAPER_POLYGON.map((p) => [...p]);
  return Array.from({ length: n + 1 }, (_, i) => [(9 * i) / n, i % 2 ? 4.4 : 0.5]);
}

/** n + 1 points at equal arc length along the polygon `pts` (ends kept). */
function resample(pts, n) {
  const seg = [];
  let total = 0;
  for (let i = 1; i < pts.length; i++) {
    const len = Math.hypot(pts[i][0] - pts[i - 1][0], pts[i][1] - pts[i - 1][1]);
    seg.push(len);
    total += len;
  }
  if (!(total > 0)) return zigzag(n);
  const out = [];
  let k = 0;
  let acc = 0;
  for (let j = 0; j <= n; j++) {
    const s = (total * j) / n;
    while (k < seg.length - 1 && acc + seg[k] < s) acc += seg[k++];
    const u = seg[k] > 0 ? Math.min(1, Math.max(0, (s - acc) / seg[k])) : 0;
    const a = pts[k];
    const b = pts[k + 1];
    out.push([round(a[0] + u * (b[0] - a[0])), round(a[1] + u * (b[1] - a[1]))]);
  }
  return out;
}

const round = (x) => Math.round(x * 1000) / 1000;

function writeHash() {
  const show = Object.keys(state.show).filter((k) => state.show[k]).join(',');
  const pts = state.points.map(([x, y]) => `${round(x)},${round(y)}`).join(';');
  const parts = [`family=${state.family}`, `n=${state.degree}`];
  if (hasParam(state.family)) parts.push(`param=${round(state.param)}`);
  parts.push(`t=${round(state.t)}`, `show=${show}`, `pts=${pts}`);
  const hash = `#${parts.join('&')}`;
  if (location.hash !== hash) history.replaceState(null, '', hash);
}

/** Reads the hash into `state`; invalid or missing entries keep their current values. */
function readHash() {
  const q = new URLSearchParams(location.hash.slice(1));
  const family = q.get('family');
  if (family && family in FAMILY_NAMES) state.family = family;
  const n = Number(q.get('n'));
  if (DEGREES.includes(n)) state.degree = n;
  const param = Number.parseFloat(q.get('param'));
  if (Number.isFinite(param)) state.param = param;
  const t = Number.parseFloat(q.get('t'));
  if (t >= 0 && t <= 1) state.t = t;
  if (q.has('show')) {
    const on = new Set(q.get('show').split(','));
    for (const k of Object.keys(state.show)) state.show[k] = on.has(k);
  }
  const pts = (q.get('pts') || '').split(';').map((s) => s.split(',').map(Number));
  const ok = pts.length === state.degree + 1 && pts.every((p) => p.length === 2 && p.every(Number.isFinite));
  if (ok) state.points = pts;
  else if (state.points.length !== state.degree + 1) state.points = zigzag(state.degree);
  if (hasParam(state.family) && !admissible(state.family, state.degree, state.param)) state.param = 0.5;
}

// ------------------------------------------------------------------------------------------
// The library calls

/** Whether `value` lies in the family's admissible interval at degree n. */
function admissible(family, n, value) {
  const iv = admissibleInterval(family, n);
  const aboveLo = iv.loClosed ? value >= iv.lo : value > iv.lo;
  const belowHi = iv.hiClosed ? value <= iv.hi : value < iv.hi;
  return aboveLo && belowHi;
}

const flat = (pts) => Float64Array.from(pts.flat());

function makeCurve(family, n, pts, param) {
  return hasParam(family) ? new Curve(family, n, flat(pts), param) : new Curve(family, n, flat(pts));
}

/** Pairs of a flat Float64Array [x0, y0, x1, y1, …] as [[x0, y0], …]. */
function pairs(a) {
  const out = [];
  for (let i = 0; i + 1 < a.length; i += 2) out.push([a[i], a[i + 1]]);
  return out;
}

const TS = Float64Array.from({ length: SAMPLES + 1 }, (_, i) => i / SAMPLES);

function sampled(curve) {
  return pairs(curve.evalMany(TS));
}

// ------------------------------------------------------------------------------------------
// SVG helpers (presentation attributes only, so an exported file stands alone)

function el(tag, attrs = {}, parent = null, text = null) {
  const e = document.createElementNS(SVG_NS, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  if (text !== null) e.textContent = text;
  if (parent) parent.appendChild(e);
  return e;
}

const fmt2 = (v) => v.toFixed(2);
function pathD(pts) {
  return pts.map((p, i) => {
    const [x, y] = toSvg(p);
    return `${i ? 'L' : 'M'}${fmt2(x)},${fmt2(y)}`;
  }).join(' ');
}

function polyline(parent, pts, stroke, width, extra = {}) {
  return el('path', {
    d: pathD(pts), fill: 'none', stroke, 'stroke-width': width,
    'stroke-linejoin': 'round', 'stroke-linecap': 'round', ...extra,
  }, parent);
}

function dot(parent, p, r, fill, stroke = fill, extra = {}) {
  const [x, y] = toSvg(p);
  return el('circle', { cx: fmt2(x), cy: fmt2(y), r, fill, stroke, 'stroke-width': 1.3, ...extra }, parent);
}

/** A label `base` with subscript `sub` at world point p, shifted (dx, dy) in SVG units. */
function label(parent, p, base, sub, dx, dy, color, extra = {}) {
  const [x, y] = toSvg(p);
  const t = el('text', {
    x: fmt2(x + dx), y: fmt2(y + dy), fill: color, 'font-size': 16, 'font-style': 'italic',
    'text-anchor': 'middle', 'font-family': 'DejaVu Sans, Helvetica, Arial, sans-serif', ...extra,
  }, parent);
  el('tspan', {}, t, base);
  if (sub !== '') el('tspan', { dy: 5, 'font-size': 11 }, t, sub);
  return t;
}

function note(parent, x, y, text, color, size = 13, anchor = 'start') {
  return el('text', {
    x, y, fill: color, 'font-size': size, 'text-anchor': anchor,
    'font-family': 'DejaVu Sans, Helvetica, Arial, sans-serif',
  }, parent, text);
}

/** Whether vertex i of a polygon is a local peak (labels above) rather than a valley. */
function isPeak(pts, i) {
  const a = pts[i - 1] ?? pts[i + 1];
  const b = pts[i + 1] ?? pts[i - 1];
  return !a || pts[i][1] >= (a[1] + b[1]) / 2;
}

const sub = (a, b) => [a[0] - b[0], a[1] - b[1]];
const add = (a, b) => [a[0] + b[0], a[1] + b[1]];
const scale = (a, s) => [a[0] * s, a[1] * s];

/**
 * The parallelogram on `o` with edges along `da` and `db` whose far corner is `corner`
 * (the paper's reading of eq. 8, 16, 17): the edges are the components of `corner − o`
 * along `da` and `db`.
 */
function parallelogram(parent, o, da, db, corner) {
  const w = sub(corner, o);
  const det = da[0] * db[1] - da[1] * db[0];
  if (Math.abs(det) < 1e-12) return;
  const a = scale(da, (w[0] * db[1] - w[1] * db[0]) / det);
  const b = scale(db, (da[0] * w[1] - da[1] * w[0]) / det);
  polyline(parent, [o, add(o, a), add(add(o, a), b), add(o, b), o], CONSTRUCT, 1.4,
    { 'stroke-dasharray': '4 3', class: 'construction' });
}

// ------------------------------------------------------------------------------------------
// Drawing

const layers = {};
function setupLayers() {
  svg.setAttribute('viewBox', `0 0 ${VIEW.w} ${VIEW.h}`);
  const defs = el('defs', {}, svg);
  const marker = el('marker', {
    id: 'arrow', viewBox: '0 0 10 10', refX: 9, refY: 5, markerWidth: 7, markerHeight: 7,
    orient: 'auto-start-reverse',
  }, defs);
  el('path', { d: 'M0,0 L10,5 L0,10 z', fill: CURVE }, marker);
  el('rect', { width: VIEW.w, height: VIEW.h, fill: '#ffffff' }, svg);
  const grid = el('g', { stroke: '#eeeeee', 'stroke-width': 1 }, svg);
  for (let x = -1; x <= 10; x++) {
    const [X] = toSvg([x, 0]);
    el('line', { x1: X, y1: 0, x2: X, y2: VIEW.h }, grid);
  }
  for (let y = 0; y <= 6; y++) {
    const [, Y] = toSvg([0, y]);
    el('line', { x1: 0, y1: Y, x2: VIEW.w, y2: Y }, grid);
  }
  for (const name of ['family', 'bezier', 'polygon', 'curve', 'casteljau', 'point', 'labels', 'handles', 'legend']) {
    layers[name] = el('g', { id: `layer-${name}` }, svg);
  }
}

let handles = [];
let drag = null;

/** (Re)creates the draggable handles when the number of points changes. */
function syncHandles() {
  const n = state.points.length;
  if (handles.length === n) return;
  layers.handles.replaceChildren();
  handles = state.points.map((_, i) => {
    const g = el('g', {
      class: 'handle', 'data-index': i, tabindex: 0, role: 'button',
      'aria-label': `control point ${i}: drag it, or use the arrow keys (Shift: larger steps)`,
    }, layers.handles);
    el('circle', { r: 18, fill: '#ffffff', 'fill-opacity': 0, stroke: 'none' }, g);
    el('circle', { r: 7, fill: '#ffffff', stroke: INK, 'stroke-width': 2, class: 'knob' }, g);
    g.addEventListener('pointerdown', (e) => {
      e.preventDefault();
      g.setPointerCapture(e.pointerId);
      g.classList.add('dragging');
      drag = { index: i, pointer: e.pointerId };
    });
    g.addEventListener('pointermove', (e) => {
      if (!drag || drag.pointer !== e.pointerId) return;
      state.points[drag.index] = clientToWorld(e.clientX, e.clientY);
      scheduleRender();
    });
    const end = (e) => {
      if (!drag || drag.pointer !== e.pointerId) return;
      drag = null;
      g.classList.remove('dragging');
      writeHash();
    };
    g.addEventListener('pointerup', end);
    g.addEventListener('pointercancel', end);
    g.addEventListener('keydown', (e) => {
      const step = e.shiftKey ? 0.25 : 0.05;
      const move = { ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, step], ArrowDown: [0, -step] }[e.key];
      if (!move) return;
      e.preventDefault();
      const [x, y] = state.points[i];
      state.points[i] = [round(x + move[0]), round(y + move[1])];
      changed();
    });
    return g;
  });
}

function clientToWorld(cx, cy) {
  const pt = svg.createSVGPoint();
  pt.x = cx;
  pt.y = cy;
  const p = pt.matrixTransform(svg.getScreenCTM().inverse());
  const X = Math.min(VIEW.w - 10, Math.max(10, p.x));
  const Y = Math.min(VIEW.h - 10, Math.max(128, p.y));
  return fromSvg([X, Y]).map(round);
}

function drawHandles() {
  syncHandles();
  state.points.forEach((p, i) => {
    const [x, y] = toSvg(p);
    handles[i].setAttribute('transform', `translate(${fmt2(x)},${fmt2(y)})`);
  });
}

function drawLabels(pts, name, coincide = []) {
  const g = layers.labels;
  pts.forEach((p, i) => {
    const up = isPeak(pts, i);
    const t = label(g, p, name, String(i), 0, up ? -16 : 28, INK);
    if (coincide[i]) {
      el('tspan', { dy: -5 }, t, ' = V');
      el('tspan', { dy: 5, 'font-size': 11 }, t, String(i));
    }
  });
}

/** The legend in the top band: two columns of up to five entries. */
function legendBox(entries) {
  const g = layers.legend;
  g.replaceChildren();
  el('rect', { x: 0, y: 0, width: VIEW.w, height: 118, fill: '#ffffff' }, g);
  el('line', { x1: 0, y1: 118, x2: VIEW.w, y2: 118, stroke: '#e4e4e4' }, g);
  entries.forEach(([text, color, dash], k) => {
    const x = 16 + Math.floor(k / 5) * 490;
    const y = 24 + (k % 5) * 21;
    el('line', {
      x1: x, y1: y - 5, x2: x + 30, y2: y - 5, stroke: color, 'stroke-width': 3,
      ...(dash ? { 'stroke-dasharray': dash } : {}),
    }, g);
    note(g, x + 40, y, text, INK, 14);
  });
}

const paramText = (family, value) => `${SYMBOL[family]} = ${round(value)}`;

function drawFamily(legend) {
  const g = layers.family;
  const n = state.degree;
  const list = hasParam(state.family)
    ? PAPER_VALUES[state.family].map(([v, text]) => [state.family, v, `${SYMBOL[state.family]} = ${text}`])
    : CLASSIC.map(([f, name]) => [f, undefined, name]);
  list.forEach(([family, value, text], k) => {
    const color = PALETTE[k % PALETTE.length];
    const c = makeCurve(family, n, state.points, value);
    try {
      polyline(g, sampled(c), color, 2, { class: 'family-curve', 'data-param': value ?? family, opacity: 0.9 });
    } finally {
      c.free();
    }
    legend.push([`curve ${k + 1}: ${text}`, color, '']);
  });
}

function drawBezier(curve, legend) {
  const g = layers.bezier;
  const n = state.degree;
  const v = pairs(curve.toBezier());
  const P = state.points;
  polyline(g, v, BEZIER, 1.6, { 'stroke-dasharray': '8 5', class: 'bezier-polygon' });
  v.forEach((q, i) => {
    dot(g, q, 3.5, BEZIER);
    const same = Math.hypot(q[0] - P[i][0], q[1] - P[i][1]) < 1e-9;
    if (!same) label(g, q, 'V', String(i), 14, isPeak(v, i) ? 26 : -12, BEZIER);
  });
  legend.push(['equivalent Bézier polygon V', BEZIER, '8 5']);
  if (n !== 6 || !hasParam(state.family)) {
    note(g, VIEW.w - 12, VIEW.h - 12,
      'V₁/V₅ ratios and the V₃ (α) or V₂, V₄ (β) constructions: sextic α-B / β-B curves',
      '#777777', 12, 'end');
    return;
  }
  const ring = (p) => dot(g, p, 8, 'none', CONSTRUCT, { 'stroke-width': 1.8, class: 'construction-point' });
  const ratioNote = (p, text, side) => {
    const [x, y] = toSvg(p);
    note(g, side < 0 ? x - 14 : x + 14, y + 4, text, CONSTRUCT, 13, side < 0 ? 'end' : 'start');
  };
  const f = flat(P);
  if (state.family === 'alpha') {
    const geo = alphaGeometry(f, state.param);
    const [v1, v3, v5, q1, q2] = [geo.v1, geo.v3, geo.v5, geo.q1, geo.q2].map((a) => [a[0], a[1]]);
    const [r1, r2] = geo.ratio;
    const dotted = { 'stroke-dasharray': '2 4', class: 'construction' };
    polyline(g, [P[0], P[6]], CONSTRUCT, 1, dotted);
    polyline(g, [P[1], P[5]], CONSTRUCT, 1, dotted);
    polyline(g, [P[3], q1], CONSTRUCT, 1, dotted);
    polyline(g, [P[3], q2], CONSTRUCT, 1, dotted);
    parallelogram(g, P[3], sub(q1, P[3]), sub(q2, P[3]), v3);
    for (const [q, s] of [[q1, '1'], [q2, '2']]) {
      dot(g, q, 3.5, CONSTRUCT);
      const t = label(g, q, 'Q', s, 20, 18, CONSTRUCT);
      el('tspan', { dy: -5 }, t, '′');
    }
    [v1, v3, v5].forEach(ring);
    ratioNote(v1, `${round(r1)} : ${round(r2)}`, -1);
    ratioNote(v5, `${round(r2)} : ${round(r1)}`, 1);
    legend.push(['V₁ divides P₀P₁ in (1+α):(2−α); V₃ on the parallelogram', CONSTRUCT, '4 3']);
  } else {
    const geo = betaGeometry(f, state.param);
    const [v1, v2, v4, v5] = [geo.v1, geo.v2, geo.v4, geo.v5].map((a) => [a[0], a[1]]);
    const [r1, r2] = geo.ratio;
    parallelogram(g, P[1], sub(P[0], P[1]), sub(P[2], P[1]), v2);
    parallelogram(g, P[5], sub(P[4], P[5]), sub(P[6], P[5]), v4);
    [v1, v2, v4, v5].forEach(ring);
    ratioNote(v1, `${round(r1)} : ${round(r2)}`, -1);
    ratioNote(v5, `${round(r2)} : ${round(r1)}`, 1);
    legend.push(['V₁ divides Q₀Q₁ in (2+β):(1−β); V₂, V₄ parallelograms', CONSTRUCT, '4 3']);
  }
}

function drawCasteljau(curve, legend) {
  const g = layers.casteljau;
  const n = state.degree;
  const all = pairs(curve.construction(state.t));
  let start = 0;
  const levels = [];
  for (let k = 0; k <= n; k++) {
    levels.push(all.slice(start, start + n + 1 - k));
    start += n + 1 - k;
  }
  if (!state.show.bezier) {
    polyline(g, levels[0], BEZIER, 1.2, { 'stroke-dasharray': '8 5', class: 'casteljau-level', 'data-level': 0 });
  }
  for (let k = 1; k < n; k++) {
    const color = levelColor(k, n);
    polyline(g, levels[k], color, 1.4, { class: 'casteljau-level', 'data-level': k });
    for (const q of levels[k]) dot(g, q, 3, color);
  }
  legend.push([`de Casteljau levels 1…${n - 1} at t = ${round(state.t)}; the last is p(t)`, levelColor(1, n), '']);
}

function drawPoint(curve) {
  const g = layers.point;
  const p = curve.eval(state.t);
  const d = curve.deriv(state.t);
  const n = state.degree;
  const P = [p[0], p[1]];
  const tip = add(P, scale([d[0], d[1]], 1 / n));
  const [x1, y1] = toSvg(P);
  const [x2, y2] = toSvg(tip);
  el('line', {
    x1: fmt2(x1), y1: fmt2(y1), x2: fmt2(x2), y2: fmt2(y2), stroke: CURVE, 'stroke-width': 2,
    'marker-end': 'url(#arrow)', id: 'tangent',
  }, g);
  dot(g, P, 6, CURVE, INK, { id: 'curve-point' });
  return { p, d };
}

let pending = false;
function scheduleRender() {
  if (pending) return;
  pending = true;
  requestAnimationFrame(() => {
    pending = false;
    render();
  });
}

const errorBox = $('error');
function showError(message) {
  errorBox.hidden = !message;
  errorBox.textContent = message || '';
}

function render() {
  for (const name of ['family', 'bezier', 'polygon', 'curve', 'casteljau', 'point', 'labels']) {
    layers[name].replaceChildren();
  }
  const { family, degree: n, points } = state;
  let curve;
  try {
    curve = makeCurve(family, n, points, state.param);
  } catch (e) {
    showError(`${e.name}: ${e.message}`);
    drawHandles();
    return;
  }
  showError('');
  const name = family === 'beta' ? 'Q' : 'P';
  const legend = [[`control polygon ${name}₀…${name}${subscript(n)}`, INK, '']];
  try {
    if (state.show.family) drawFamily(legend);
    if (state.show.bezier) drawBezier(curve, legend);
    polyline(layers.polygon, points, INK, 1.6, { id: 'control-polygon' });
    polyline(layers.curve, sampled(curve), CURVE, 3, { id: 'curve' });
    const curveName = hasParam(family)
      ? `${FAMILY_NAMES[family]} curve, ${paramText(family, state.param)}`
      : `${FAMILY_NAMES[family]} curve`;
    legend.splice(1, 0, [`${curveName} (n = ${n})`, CURVE, '']);
    if (state.show.casteljau) drawCasteljau(curve, legend);
    const v = state.show.bezier || state.show.casteljau ? pairs(curve.toBezier()) : [];
    const coincide = points.map((p, i) => v[i] && Math.hypot(p[0] - v[i][0], p[1] - v[i][1]) < 1e-9);
    drawLabels(points, name, coincide);
    const { p, d } = drawPoint(curve);
    legendBox(legend);
    drawHandles();
    readouts(p, d);
    matrix();
  } catch (e) {
    showError(`${e.name}: ${e.message}`);
  } finally {
    curve.free();
  }
}

function subscript(n) {
  return String(n).replace(/\d/g, (c) => '₀₁₂₃₄₅₆₇₈₉'[Number(c)]);
}

// ------------------------------------------------------------------------------------------
// Controls and readouts

const fmt = (v) => (Math.abs(v) < 5e-13 ? 0 : v).toFixed(3);
const vec = (a) => `(${fmt(a[0])}, ${fmt(a[1])})`;

function readouts(p, d) {
  const sym = SYMBOL[state.family];
  $('param-label').textContent = sym ?? 'parameter';
  $('r-param').textContent = sym
    ? `${fmt(state.param)}  ∈ ${prettyInterval(admissibleInterval(state.family, state.degree).text)} (admissible)`
    : '— (no shape parameter)';
  $('r-t').textContent = fmt(state.t);
  $('r-p').textContent = vec(p);
  $('r-dp').textContent = vec(d);
  $('param-out').textContent = sym ? fmt(state.param) : '';
  $('t-out').textContent = fmt(state.t);
}

const prettyInterval = (text) => text.replace(/-Infinity/g, '−∞').replace(/Infinity/g, '∞').replace(/-/g, '−');

function matrix() {
  const n = state.degree;
  const family = state.family;
  const m = hasParam(family) ? basisMatrix(family, n, state.param) : basisMatrix(family, n);
  const sym = SYMBOL[family];
  const name = n === 6 && family === 'alpha' ? 'M(α)' : n === 6 && family === 'beta' ? 'N(β)' : 'matrix';
  $('matrix-title').textContent = `${FAMILY_NAMES[family]} basis → Bernstein, ${name}` +
    (sym ? ` at ${sym} = ${fmt(state.param)}` : '') + `: row i is fᵢ = Σⱼ mᵢⱼ Bⱼ (degree ${n})`;
  const table = $('matrix');
  table.replaceChildren();
  for (let i = 0; i <= n; i++) {
    const tr = document.createElement('tr');
    for (let j = 0; j <= n; j++) {
      const td = document.createElement('td');
      const x = m[i * (n + 1) + j];
      td.textContent = Math.abs(x) < 5e-13 ? '0' : x.toFixed(3);
      if (Math.abs(x) < 5e-13) td.className = 'zero';
      tr.appendChild(td);
    }
    table.appendChild(tr);
  }
}

/** Configures the parameter slider for the family and degree (admissible interval, [0, 1]). */
function setupParamSlider() {
  const family = state.family;
  const has = hasParam(family);
  $('param-block').hidden = !has;
  $('no-param').hidden = has;
  if (!has) return;
  const iv = admissibleInterval(family, state.degree);
  const step = 0.001;
  let lo = Number.isFinite(iv.lo) ? iv.lo : -2;
  let hi = Number.isFinite(iv.hi) ? iv.hi : 2;
  if (Number.isFinite(iv.lo) && !iv.loClosed) lo += step;
  if (Number.isFinite(iv.hi) && !iv.hiClosed) hi -= step;
  lo = Math.min(lo, 0);
  hi = Math.max(hi, 1);
  const slider = $('param');
  slider.min = String(lo);
  slider.max = String(hi);
  slider.value = String(state.param);
  $('param-name').textContent = SYMBOL[family];
  const band = $('paper-band');
  band.style.left = `${((0 - lo) / (hi - lo)) * 100}%`;
  band.style.width = `${(1 / (hi - lo)) * 100}%`;
  const idle = (family === 'alpha' && state.degree <= 3) || (family === 'beta' && state.degree <= 2);
  $('param-note').textContent = `admissible ${SYMBOL[family]} ∈ ${prettyInterval(iv.text)} ` +
    '(nonnegative basis, linearly independent); the paper uses [0, 1].' +
    (idle ? ` At n = ${state.degree} ${SYMBOL[family]} has no effect.` : '');
}

function syncControls() {
  $('family').value = state.family;
  $('degree').value = String(state.degree);
  $('t').value = String(state.t);
  $('show-bezier').checked = state.show.bezier;
  $('show-family').checked = state.show.family;
  $('show-casteljau').checked = state.show.casteljau;
  setupParamSlider();
}

function changed() {
  render();
  writeHash();
}

function exportSvg() {
  const copy = svg.cloneNode(true);
  copy.removeAttribute('id');
  copy.removeAttribute('class');
  copy.setAttribute('xmlns', SVG_NS);
  copy.setAttribute('width', String(VIEW.w));
  copy.setAttribute('height', String(VIEW.h));
  for (const h of copy.querySelectorAll('.handle')) {
    h.removeAttribute('class');
  }
  const text = `<?xml version="1.0" encoding="UTF-8"?>\n${new XMLSerializer().serializeToString(copy)}\n`;
  const url = URL.createObjectURL(new Blob([text], { type: 'image/svg+xml' }));
  const a = document.createElement('a');
  a.href = url;
  a.download = `ballcurve-${state.family}-n${state.degree}.svg`;
  document.body.appendChild(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

function wire() {
  const degree = $('degree');
  for (const n of DEGREES) {
    const o = document.createElement('option');
    o.value = String(n);
    o.textContent = n === 6 ? '6 (the paper)' : String(n);
    degree.appendChild(o);
  }
  $('family').addEventListener('change', (e) => {
    state.family = e.target.value;
    if (hasParam(state.family) && !admissible(state.family, state.degree, state.param)) state.param = 0.5;
    syncControls();
    changed();
  });
  degree.addEventListener('change', (e) => {
    state.degree = Number(e.target.value);
    state.points = resample(state.points, state.degree);
    if (hasParam(state.family) && !admissible(state.family, state.degree, state.param)) state.param = 0.5;
    syncControls();
    changed();
  });
  $('param').addEventListener('input', (e) => {
    const v = round(Number(e.target.value));
    if (admissible(state.family, state.degree, v)) state.param = v;
    changed();
  });
  $('t').addEventListener('input', (e) => {
    state.t = round(Number(e.target.value));
    changed();
  });
  for (const k of Object.keys(state.show)) {
    $(`show-${k}`).addEventListener('change', (e) => {
      state.show[k] = e.target.checked;
      changed();
    });
  }
  $('reset').addEventListener('click', () => {
    state.points = zigzag(state.degree);
    changed();
  });
  $('export').addEventListener('click', exportSvg);
  window.addEventListener('hashchange', () => {
    readHash();
    syncControls();
    render();
  });
}

// ------------------------------------------------------------------------------------------

/** Test hook: the page coordinates (clientX, clientY) of the draggable points. */
window.__ballcurveDemo = {
  handles() {
    return handles.map((h) => {
      const r = h.querySelector('.knob').getBoundingClientRect();
      return { x: r.left + r.width / 2, y: r.top + r.height / 2 };
    });
  },
  ready: false,
};

async function main() {
  try {
    await init();
  } catch (e) {
    showError(`Could not load the WebAssembly package: ${e.message}`);
    return;
  }
  setupLayers();
  wire();
  if (location.hash) readHash();
  syncControls();
  render();
  writeHash();
  // Fitting tools (fit.js): they read the main view's curve and set its parameter.
  installFit({
    curve: () => ({ family: state.family, degree: state.degree, points: state.points, param: state.param }),
    setParam: (v) => { state.param = v; syncControls(); changed(); },
  });
  window.__ballcurveDemo.ready = true;
}

main();
