// SVG helpers shared by the demo's modules (demo.js, fit.js): presentation attributes only,
// so an exported file stands alone.

export const SVG_NS = 'http://www.w3.org/2000/svg';

/** A new SVG element `tag` with attributes `attrs`, appended to `parent`, with `text`. */
export function el(tag, attrs = {}, parent = null, text = null) {
  const e = document.createElementNS(SVG_NS, tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, String(v));
  if (text !== null) e.textContent = text;
  if (parent) parent.appendChild(e);
  return e;
}
