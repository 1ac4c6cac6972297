// Interactive demo of the ballcurve package: the paper's α-B and β-B curves (Tu & Yan 2022)
// and the general-degree families, drawn as SVG, edited the way a vector editor does (hover
// hit-testing, split on click, measurements). Every curve point, Bézier polygon,
// construction, matrix, SVG path, box, length, area, curvature, nearest point, crossing and
// flattening comes from the WebAssembly package; this file only draws.
import init, {
  Curve,
  admissibleInterval,
  alphaGeometry,
  basisMatrix,
  betaGeometry,
} from './pkg/web/ballcurve.js';
import { installFit } from './fit.js'; // fitting tools: energy button and plot, spline lab
import { SVG_NS, el } from './svg.js';

/** Tolerance of the drawn SVG paths, in SVG user units (≈ px): sub-pixel. */
const PATH_TOL = 0.1;
/** Hover hit radius, SVG user units. */
const HOVER_RADIUS = 14;
/** Teeth of the curvature comb per piece. */
const COMB_TEETH = 96;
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
const GEO = '#7b3294';
const LINE = '#e08214';
const SECOND = '#4d9221';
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
  show: {
    bezier: false, family: false, casteljau: false,
    bbox: false, extrema: false, inflections: false, comb: false, line: false, second: false, flatten: false,
  },
  /** The unique control points of all pieces: piece i is points[i·n … i·n + n]. */
  points: PAPER_POLYGON.map((p) => [...p]),
  /** Number of curve pieces (each split adds one). */
  pieces: 1,
  /** log₁₀ of the flatten tolerance (world units). */
  flatTol: -2,
  /** The draggable line's two points (world units). */
  line: [[0.5, 1.2], [8.5, 3.6]],
};
/** The second curve (a cubic Bézier, world units), for the intersections. */
const SECOND_CURVE = [[0.4, 4.6], [3.2, -1.6], [5.8, 6.6], [8.6, 0.6]];
/** Earlier (points, pieces), for undo (Escape). */
const undo = [];
/** The last pointer position over the drawing (client coordinates), or null. */
let pointer = null;
/** What the last render measured: the hover, length, area, flatten segments, marks. */
let measured = { hover: null, length: NaN, area: NaN, segments: 0, crossings: 0, intersections: 0 };

/** The control points of piece i. */
const piecePoints = (i) => state.points.slice(i * state.degree, (i + 1) * state.degree + 1);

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
/** Control points are kept (and written to the hash) to 1e-9: a split is exact to that. */
const roundPt = (x) => Math.round(x * 1e9) / 1e9;

function writeHash() {
  const show = Object.keys(state.show).filter((k) => state.show[k]).join(',');
  const pts = state.points.map(([x, y]) => `${roundPt(x)},${roundPt(y)}`).join(';');
  const parts = [`family=${state.family}`, `n=${state.degree}`];
  if (hasParam(state.family)) parts.push(`param=${round(state.param)}`);
  parts.push(`t=${round(state.t)}`, `show=${show}`, `tol=${state.flatTol}`);
  if (state.pieces > 1) parts.push(`pieces=${state.pieces}`);
  parts.push(`line=${state.line.flat().map(round).join(',')}`, `pts=${pts}`);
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
  const tol = Number.parseFloat(q.get('tol'));
  if (tol >= -4 && tol <= 0) state.flatTol = tol;
  const line = (q.get('line') || '').split(',').map(Number);
  if (line.length === 4 && line.every(Number.isFinite)) state.line = [line.slice(0, 2), line.slice(2)];
  let pieces = Number(q.get('pieces') ?? 1);
  if (!Number.isInteger(pieces) || pieces < 1) pieces = 1;
  const pts = (q.get('pts') || '').split(';').map((s) => s.split(',').map(Number));
  const ok = pts.length === pieces * state.degree + 1 && pts.every((p) => p.length === 2 && p.every(Number.isFinite));
  if (ok) {
    state.points = pts;
  } else if (state.points.length !== pieces * state.degree + 1) {
    state.points = zigzag(state.degree);
    pieces = 1;
  }
  state.pieces = pieces;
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

/** The SVG path of a curve of `family` through world points `pts`, from the package's
 *  `toSVGPath` on the same curve in SVG user units (the families are affine invariant: the
 *  curve of the mapped points is the mapped curve), within PATH_TOL (sub-pixel). */
function svgPathOf(family, n, pts, param) {
  const c = makeCurve(family, n, pts.map(toSvg), param);
  try {
    return c.toSVGPath(PATH_TOL, 2);
  } finally {
    c.free();
  }
}

/** The curves of all pieces (the caller frees them). */
function pieceCurves(family = state.family, param = state.param) {
  const out = [];
  try {
    for (let i = 0; i < state.pieces; i++) out.push(makeCurve(family, state.degree, piecePoints(i), param));
  } catch (e) {
    for (const c of out) c.free();
    throw e;
  }
  return out;
}

// ------------------------------------------------------------------------------------------
// SVG helpers (presentation attributes only, so an exported file stands alone; `el` is in
// svg.js, shared with fit.js)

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
  for (const name of LAYERS) {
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
      pointer = null;
    });
    g.addEventListener('pointermove', (e) => {
      if (!drag || drag.pointer !== e.pointerId) return;
      state.points[drag.index] = clientToWorld(e.clientX, e.clientY);
      scheduleRender();
    });
    const end = (e) => {
      if (!drag || drag.pointer !== e.pointerId) return;
      drag = null;
      justDragged = true;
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
  const rows = Math.max(5, Math.ceil(entries.length / 2));
  const step = Math.min(21, 100 / (rows - 1));
  entries.forEach(([text, color, dash], k) => {
    const x = 16 + Math.floor(k / rows) * 490;
    const y = 24 + (k % rows) * step;
    el('line', {
      x1: x, y1: y - 5, x2: x + 30, y2: y - 5, stroke: color, 'stroke-width': 3,
      ...(dash ? { 'stroke-dasharray': dash } : {}),
    }, g);
    note(g, x + 40, y, text, INK, rows > 5 ? 12 : 14);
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
    const d = Array.from({ length: state.pieces }, (_, i) => svgPathOf(family, n, piecePoints(i), value)).join(' ');
    el('path', {
      d, fill: 'none', stroke: color, 'stroke-width': 2, 'stroke-linecap': 'round',
      class: 'family-curve', 'data-param': value ?? family, opacity: 0.9,
    }, g);
    legend.push([`curve ${k + 1}: ${text}`, color, '']);
  });
}

function drawBezier(curve, P, legend, first) {
  const g = layers.bezier;
  const n = state.degree;
  const v = pairs(curve.toBezier());
  polyline(g, v, BEZIER, 1.6, { 'stroke-dasharray': '8 5', class: 'bezier-polygon' });
  v.forEach((q, i) => {
    dot(g, q, 3.5, BEZIER);
    const same = Math.hypot(q[0] - P[i][0], q[1] - P[i][1]) < 1e-9;
    if (!same) label(g, q, 'V', String(i), 14, isPeak(v, i) ? 26 : -12, BEZIER);
  });
  if (first) legend.push(['equivalent Bézier polygon V', BEZIER, '8 5']);
  if (n !== 6 || !hasParam(state.family)) {
    if (!first) return;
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
    if (first) legend.push(['V₁ divides P₀P₁ in (1+α):(2−α); V₃ on the parallelogram', CONSTRUCT, '4 3']);
  } else {
    const geo = betaGeometry(f, state.param);
    const [v1, v2, v4, v5] = [geo.v1, geo.v2, geo.v4, geo.v5].map((a) => [a[0], a[1]]);
    const [r1, r2] = geo.ratio;
    parallelogram(g, P[1], sub(P[0], P[1]), sub(P[2], P[1]), v2);
    parallelogram(g, P[5], sub(P[4], P[5]), sub(P[6], P[5]), v4);
    [v1, v2, v4, v5].forEach(ring);
    ratioNote(v1, `${round(r1)} : ${round(r2)}`, -1);
    ratioNote(v5, `${round(r2)} : ${round(r1)}`, 1);
    if (first) legend.push(['V₁ divides Q₀Q₁ in (2+β):(1−β); V₂, V₄ parallelograms', CONSTRUCT, '4 3']);
  }
}

function drawCasteljau(curve, t, legend) {
  const g = layers.casteljau;
  const n = state.degree;
  const all = pairs(curve.construction(t));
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

function drawPoint(curve, t) {
  const g = layers.point;
  const p = curve.eval(t);
  const d = curve.deriv(t);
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

/** The piece that the slider's t falls in, and t on that piece. */
function activePiece() {
  const k = state.pieces;
  const i = Math.min(k - 1, Math.floor(state.t * k));
  return [i, Math.min(1, state.t * k - i)];
}

// ------------------------------------------------------------------------------------------
// Geometry: hit-testing, measurements and overlays, all through the package

/** The world point under client point (cx, cy), unclamped. */
function clientToWorldRaw(cx, cy) {
  const pt = svg.createSVGPoint();
  pt.x = cx;
  pt.y = cy;
  const p = pt.matrixTransform(svg.getScreenCTM().inverse());
  return fromSvg([p.x, p.y]);
}

/** The client point of world point p. */
function worldToClient(p) {
  const [X, Y] = toSvg(p);
  const pt = svg.createSVGPoint();
  pt.x = X;
  pt.y = Y;
  const c = pt.matrixTransform(svg.getScreenCTM());
  return { x: c.x, y: c.y };
}

/**
 * The nearest point of the curve (every piece, `project`: the global nearest point, not a
 * sampled lookup) to the world point q, if within HOVER_RADIUS: { piece, t, distance, q,
 * point, curvature }, distance in world units.
 */
function nearestOn(curves, q) {
  let best = null;
  curves.forEach((c, piece) => {
    const r = c.project(q, 1e-9);
    if (!best || r.distance < best.distance) {
      best = { piece, t: r.t, distance: r.distance, q, point: [r.point[0], r.point[1]], curvature: c.curvature(r.t) };
    }
  });
  return best && best.distance * 98 <= HOVER_RADIUS ? best : null;
}

function drawHover(h) {
  const g = layers.hover;
  if (!h) return;
  polyline(g, [h.q, h.point], GEO, 1.2, { 'stroke-dasharray': '3 3', id: 'hover-line' });
  dot(g, h.point, 5, '#ffffff', GEO, { id: 'hover-point', 'stroke-width': 2.4 });
}

/** Union of the pieces' bounding boxes (`bbox`), drawn dashed. */
function drawBbox(curves, legend) {
  let lo = [Infinity, Infinity];
  let hi = [-Infinity, -Infinity];
  for (const c of curves) {
    const { min, max } = c.bbox();
    lo = [Math.min(lo[0], min[0]), Math.min(lo[1], min[1])];
    hi = [Math.max(hi[0], max[0]), Math.max(hi[1], max[1])];
  }
  polyline(layers.geometry, [lo, [hi[0], lo[1]], hi, [lo[0], hi[1]], lo], GEO, 1.2,
    { 'stroke-dasharray': '6 4', id: 'bbox' });
  legend.push(['bounding box (bbox)', GEO, '6 4']);
}

/** Markers at the parameters `ts(curve)` of every piece; returns how many. */
function marks(curves, ts, cls, r, fill, stroke) {
  let count = 0;
  for (const c of curves) {
    for (const t of ts(c)) {
      const p = c.eval(t);
      dot(layers.geometry, [p[0], p[1]], r, fill, stroke, { class: cls, 'stroke-width': 2 });
      count++;
    }
  }
  return count;
}

/** The curvature comb: normals scaled by the signed curvature, and their envelope. */
function drawComb(curves, legend) {
  const g = layers.geometry;
  const teeth = [];
  let kmax = 0;
  for (const c of curves) {
    for (let j = 0; j <= COMB_TEETH; j++) {
      const t = j / COMB_TEETH;
      const p = c.eval(t);
      const d = c.deriv(t);
      const k = c.curvature(t);
      const len = Math.hypot(d[0], d[1]);
      if (!(len > 0) || !Number.isFinite(k)) continue;
      teeth.push([[p[0], p[1]], [d[1] / len, -d[0] / len], k]); // right-hand normal
      kmax = Math.max(kmax, Math.abs(k));
    }
  }
  if (!(kmax > 0)) return;
  const s = 0.7 / kmax; // the longest tooth: 0.7 world units
  const tips = teeth.map(([p, nrm, k]) => add(p, scale(nrm, k * s)));
  teeth.forEach(([p], j) => polyline(g, [p, tips[j]], GEO, 0.8, { class: 'comb-tooth', opacity: 0.7 }));
  polyline(g, tips, GEO, 1.4, { id: 'comb' });
  legend.push([`curvature comb (curvature; longest tooth κ = ${kmax.toFixed(3)})`, GEO, '']);
}

/** The draggable line through state.line, across the view, and its crossings. */
function drawLine(curves, legend) {
  const g = layers.line;
  const [a, b] = state.line;
  const dir = sub(b, a);
  const len = Math.hypot(...dir);
  if (!(len > 0)) return 0;
  const far = scale(dir, 40 / len);
  polyline(g, [sub(a, far), add(a, far)], LINE, 1.6, { id: 'line' });
  let count = 0;
  for (const c of curves) {
    for (const t of c.intersectLine(a, b)) {
      const p = c.eval(t);
      dot(g, [p[0], p[1]], 6, 'none', LINE, { class: 'crossing', 'stroke-width': 2.4 });
      count++;
    }
  }
  state.line.forEach((p, i) => {
    const [x, y] = toSvg(p);
    el('rect', {
      x: fmt2(x - 6), y: fmt2(y - 6), width: 12, height: 12, fill: '#ffffff', stroke: LINE,
      'stroke-width': 2, class: 'line-handle', 'data-index': i,
    }, g);
  });
  legend.push([`line (drag its squares): ${count} crossing${count === 1 ? '' : 's'} (intersectLine)`, LINE, '']);
  return count;
}

/** The second curve (a cubic Bézier) and its intersections with every piece. */
function drawSecond(curves, legend) {
  const g = layers.second;
  const other = makeCurve('bernstein', 3, SECOND_CURVE);
  let count = 0;
  try {
    el('path', {
      d: svgPathOf('bernstein', 3, SECOND_CURVE), fill: 'none', stroke: SECOND, 'stroke-width': 2.2, id: 'second-curve',
    }, g);
    for (const c of curves) {
      const tu = c.intersect(other, 1e-9);
      for (let k = 0; k < tu.length; k += 2) {
        const p = c.eval(tu[k]);
        dot(g, [p[0], p[1]], 6, 'none', SECOND, { class: 'intersection', 'stroke-width': 2.4 });
        count++;
      }
    }
  } finally {
    other.free();
  }
  legend.push([`second curve (cubic Bézier): ${count} intersection${count === 1 ? '' : 's'} (intersect)`, SECOND, '']);
  return count;
}

/** The flattened polyline at the slider's tolerance (`flatten`); returns its segments. */
function drawFlatten(curves, legend) {
  const g = layers.flatten;
  const tol = 10 ** state.flatTol;
  let segments = 0;
  for (const c of curves) {
    const pts = pairs(c.flatten(tol));
    segments += pts.length - 1;
    polyline(g, pts, '#111111', 1, { class: 'flatten' });
    for (const p of pts) dot(g, p, 2.2, '#111111');
  }
  legend.push([`flattened: ${segments} segments within ${tol.toPrecision(2)} (flatten)`, '#111111', '']);
  return segments;
}

/** Length and area of the whole curve: the pieces' lengths and their areas plus the polygon
 *  of the piece end points (the chord of the whole curve closes it). */
function measure(curves) {
  let length = 0;
  let area = 0;
  const ends = [];
  curves.forEach((c, i) => {
    length += c.length(1e-9);
    area += c.area();
    ends.push(piecePoints(i)[0]);
  });
  ends.push(state.points.at(-1));
  for (let i = 0; i + 1 < ends.length; i++) {
    area += (ends[i][0] * ends[i + 1][1] - ends[i + 1][0] * ends[i][1]) / 2;
  }
  const [a, b] = [ends.at(-1), ends[0]];
  area += (a[0] * b[1] - b[0] * a[1]) / 2;
  return { length, area };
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

const LAYERS = ['family', 'bezier', 'polygon', 'flatten', 'curve', 'geometry', 'second', 'line', 'casteljau', 'point', 'hover', 'labels', 'handles', 'legend'];

function render() {
  for (const name of LAYERS) {
    if (name !== 'handles' && name !== 'legend') layers[name].replaceChildren();
  }
  const { family, degree: n, points } = state;
  let curves;
  try {
    curves = pieceCurves();
  } catch (e) {
    showError(`${e.name}: ${e.message}`);
    drawHandles();
    return;
  }
  showError('');
  const name = family === 'beta' ? 'Q' : 'P';
  const legend = [[`control polygon ${name}₀…${name}${subscript(points.length - 1)}`, INK, '']];
  try {
    if (state.show.family) drawFamily(legend);
    if (state.show.bezier) curves.forEach((c, i) => drawBezier(c, piecePoints(i), legend, i === 0));
    polyline(layers.polygon, points, INK, 1.6, { id: 'control-polygon' });
    const d = curves.map((_, i) => svgPathOf(family, n, piecePoints(i), state.param)).join(' ');
    el('path', {
      d, fill: 'none', stroke: CURVE, 'stroke-width': 3, 'stroke-linejoin': 'round', 'stroke-linecap': 'round', id: 'curve',
    }, layers.curve);
    const curveName = hasParam(family)
      ? `${FAMILY_NAMES[family]} curve, ${paramText(family, state.param)}`
      : `${FAMILY_NAMES[family]} curve`;
    const piecesText = state.pieces > 1 ? `, ${state.pieces} pieces (Escape: undo a split)` : '';
    legend.splice(1, 0, [`${curveName} (n = ${n})${piecesText}`, CURVE, '']);
    const [active, t] = activePiece();
    if (state.show.casteljau) drawCasteljau(curves[active], t, legend);
    if (state.pieces === 1) {
      const v = state.show.bezier || state.show.casteljau ? pairs(curves[0].toBezier()) : [];
      const coincide = points.map((p, i) => v[i] && Math.hypot(p[0] - v[i][0], p[1] - v[i][1]) < 1e-9);
      drawLabels(points, name, coincide);
    }
    const { p, d: dp } = drawPoint(curves[active], t);
    const m = { hover: null, segments: 0, crossings: 0, intersections: 0, ...measure(curves) };
    if (state.show.bbox) drawBbox(curves, legend);
    if (state.show.extrema) {
      const k = marks(curves, (c) => c.extrema(), 'extremum', 4.5, GEO, GEO);
      legend.push([`extrema: ${k} (extrema)`, GEO, '']);
    }
    if (state.show.inflections) {
      const k = marks(curves, (c) => c.inflections(), 'inflection', 6, '#ffffff', GEO);
      legend.push([`inflections: ${k} (inflections)`, GEO, '2 2']);
    }
    if (state.show.comb) drawComb(curves, legend);
    if (state.show.line) m.crossings = drawLine(curves, legend);
    if (state.show.second) m.intersections = drawSecond(curves, legend);
    if (state.show.flatten) m.segments = drawFlatten(curves, legend);
    if (pointer && !drag && !lineDrag) m.hover = nearestOn(curves, clientToWorldRaw(pointer.x, pointer.y));
    drawHover(m.hover);
    measured = m;
    legendBox(legend);
    drawHandles();
    readouts(p, dp);
    geometryReadouts(m);
    matrix();
  } catch (e) {
    showError(`${e.name}: ${e.message}`);
  } finally {
    for (const c of curves) c.free();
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

const sci = (v) => (Number.isFinite(v) ? v.toPrecision(8) : '—');

function geometryReadouts(m) {
  $('r-length').textContent = sci(m.length);
  $('r-area').textContent = sci(m.area);
  const h = m.hover;
  $('r-hover').textContent = h
    ? `t = ${h.t.toFixed(6)} (piece ${h.piece + 1}), distance ${h.distance.toFixed(6)}`
    : '— (move the pointer near the curve)';
  $('r-kappa').textContent = h ? sci(h.curvature) : '—';
  $('r-segments').textContent = state.show.flatten ? String(m.segments) : '— (turn on "flattened")';
  $('flat-tol-out').textContent = (10 ** state.flatTol).toPrecision(2);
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
  for (const k of Object.keys(state.show)) $(`show-${k}`).checked = state.show[k];
  $('flat-tol').value = String(state.flatTol);
  setupParamSlider();
}

let lineDrag = null;
let justDragged = false;

/** Splits the piece under client point (cx, cy), if the curve is within the hover radius. */
function splitAt(cx, cy) {
  const curves = pieceCurves();
  try {
    const h = nearestOn(curves, clientToWorldRaw(cx, cy));
    if (!h || h.t < 1e-6 || h.t > 1 - 1e-6) return false;
    const [l, r] = curves[h.piece].split(h.t);
    const pts = [...pairs(l.points), ...pairs(r.points).slice(1)].map(([x, y]) => [roundPt(x), roundPt(y)]);
    l.free();
    r.free();
    undo.push({ points: state.points.map((p) => [...p]), pieces: state.pieces });
    const n = state.degree;
    state.points.splice(h.piece * n, n + 1, ...pts);
    state.pieces += 1;
  } finally {
    for (const c of curves) c.free();
  }
  changed();
  return true;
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
    state.pieces = 1;
    undo.length = 0;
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
    state.pieces = 1;
    undo.length = 0;
    changed();
  });
  $('flat-tol').addEventListener('input', (e) => {
    state.flatTol = Math.round(Number(e.target.value) * 100) / 100;
    changed();
  });
  // Hover: the nearest point through `project`, recomputed at each render from the pointer.
  svg.addEventListener('pointermove', (e) => {
    if (lineDrag && lineDrag.pointer === e.pointerId) {
      state.line[lineDrag.index] = clientToWorld(e.clientX, e.clientY);
      scheduleRender();
      return;
    }
    if (drag) return;
    pointer = { x: e.clientX, y: e.clientY };
    scheduleRender();
  });
  svg.addEventListener('pointerleave', () => {
    pointer = null;
    scheduleRender();
  });
  // The draggable line's squares (recreated at each render: the drawing holds the capture).
  svg.addEventListener('pointerdown', (e) => {
    const h = e.target.closest?.('.line-handle');
    if (!h) return;
    e.preventDefault();
    svg.setPointerCapture(e.pointerId);
    lineDrag = { index: Number(h.getAttribute('data-index')), pointer: e.pointerId };
    pointer = null;
  });
  const endLine = (e) => {
    if (!lineDrag || lineDrag.pointer !== e.pointerId) return;
    lineDrag = null;
    justDragged = true;
    writeHash();
  };
  svg.addEventListener('pointerup', endLine);
  svg.addEventListener('pointercancel', endLine);
  // A click on the curve splits it there (`split` at the `project`ed t); Escape undoes it.
  svg.addEventListener('click', (e) => {
    if (justDragged || e.target.closest?.('.handle, .line-handle')) {
      justDragged = false;
      return;
    }
    splitAt(e.clientX, e.clientY);
  });
  window.addEventListener('keydown', (e) => {
    if (e.key !== 'Escape' || undo.length === 0) return;
    const last = undo.pop();
    state.points = last.points;
    state.pieces = last.pieces;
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

/**
 * Test hook: `handles()` the page coordinates (clientX, clientY) of the draggable points,
 * `curvePoint(i, t)` those of p(t) on piece i, `state()` what the page shows: the number of
 * pieces, the hover readout ({ t, distance, piece, q } or null), length, area, the flatten
 * segment count, the crossings of the line, the intersections with the second curve, and
 * the control points and family (to recompute any of it through the package).
 */
window.__ballcurveDemo = {
  handles() {
    return handles.map((h) => {
      const r = h.querySelector('.knob').getBoundingClientRect();
      return { x: r.left + r.width / 2, y: r.top + r.height / 2 };
    });
  },
  curvePoint(i, t) {
    const c = makeCurve(state.family, state.degree, piecePoints(i), state.param);
    try {
      const p = c.eval(t);
      return worldToClient([p[0], p[1]]);
    } finally {
      c.free();
    }
  },
  state() {
    const h = measured.hover;
    return {
      pieces: state.pieces,
      hover: h ? { t: h.t, distance: h.distance, piece: h.piece, q: [...h.q] } : null,
      length: measured.length,
      area: measured.area,
      segments: measured.segments,
      crossings: measured.crossings,
      intersections: measured.intersections,
      family: state.family,
      degree: state.degree,
      param: hasParam(state.family) ? state.param : undefined,
      points: state.points.map((p) => [...p]),
    };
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
    curve: () => ({
      family: state.family, degree: state.degree, points: state.points, param: state.param, pieces: state.pieces,
    }),
    setParam: (v) => { state.param = v; syncControls(); changed(); },
  });
  window.__ballcurveDemo.ready = true;
}

main();
