// The geometry calls whose results are small objects: bbox(), project(q, tol),
// intersectLine(a, b). Appended by scripts/build.mjs to both generated modules (web/ and
// cjs/), where `wasm`, `AlphaCurve`, `BetaCurve` and `Curve` are in scope. The wasm side
// (`__bbox`, `__project`, `__intersectLine`, src/geometry.rs) checks every argument and
// writes plain numbers into a scratch buffer; this reads them through a view of the module's
// memory (re-made when the memory grows) and builds the result. Making the objects and
// arrays in Rust, through the boundary, was most of the time of these calls.
let __bcScratchView = null;
function __bcScratch() {
    // A grown memory detaches the old buffer, and a view of a detached buffer has length 0:
    // cheaper to test than comparing `wasm.memory.buffer` (a getter) on every call.
    if (__bcScratchView === null || __bcScratchView.length === 0) {
        __bcScratchView = new Float64Array(wasm.memory.buffer, wasm.__scratchAddress(), 32);
    }
    return __bcScratchView;
}
/**
 * `tol` as two numbers for the wasm side (src/geometry.rs, `Tol`): `[tol, 0]` for a number,
 * `[0, 1]` for `undefined` (the default), `[0, 2]` for anything else (a TypeError there, after
 * the other arguments' checks). A JsValue argument cost a twentieth of a length() call.
 */
function __bcTolKind(tol) {
    return typeof tol === 'number' ? 0 : tol === undefined ? 1 : 2;
}
/** The length of `v` if it is an array or a Float64Array, else -1 (refused by the wasm side). */
function __bcLength(v) {
    return Array.isArray(v) || v instanceof Float64Array ? v.length : -1;
}
/**
 * A new Float64Array of `s[from]`, …, `s[from + count - 1]`: for these few numbers a filled
 * `new Float64Array(count)` costs about half of `s.slice(from, from + count)`.
 */
function __bcCopy(s, from, count) {
    const r = new Float64Array(count);
    for (let k = 0; k < count; k++) r[k] = s[from + k];
    return r;
}
const __bcGeometry = {
    bbox() {
        const dim = this.__bbox();
        const s = __bcScratch();
        return { min: __bcCopy(s, 0, dim), max: __bcCopy(s, 3, dim) };
    },
    project(q, tol) {
        const n = __bcLength(q);
        const k = __bcTolKind(tol);
        const x = k === 0 ? tol : 0;
        const dim = n < 0 ? this.__project(n, NaN, NaN, NaN, x, k) : this.__project(n, q[0], q[1], q[2], x, k);
        const s = __bcScratch();
        return { t: s[0], distance: s[1], point: __bcCopy(s, 2, dim) };
    },
    length(tol) {
        const k = __bcTolKind(tol);
        return this.__length(k === 0 ? tol : 0, k);
    },
    lengthRange(t0, t1, tol) {
        const k = __bcTolKind(tol);
        return this.__lengthRange(t0, t1, k === 0 ? tol : 0, k);
    },
    tAtLength(s, tol) {
        const k = __bcTolKind(tol);
        return this.__tAtLength(s, k === 0 ? tol : 0, k);
    },
    intersectLine(a, b) {
        const na = __bcLength(a);
        const nb = __bcLength(b);
        const count = this.__intersectLine(
            na, na < 0 ? NaN : a[0], na < 0 ? NaN : a[1],
            nb, nb < 0 ? NaN : b[0], nb < 0 ? NaN : b[1],
        );
        return __bcCopy(__bcScratch(), 0, count);
    },
};
for (const C of [AlphaCurve, BetaCurve, Curve]) {
    for (const [name, f] of Object.entries(__bcGeometry)) {
        Object.defineProperty(C.prototype, name, { value: f, writable: true, configurable: true });
    }
}
