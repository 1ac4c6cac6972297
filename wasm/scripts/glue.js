// The geometry calls whose results are small objects: bbox(), project(q, tol),
// intersectLine(a, b). Appended by scripts/build.mjs to both generated modules (web/ and
// cjs/), where `wasm`, `AlphaCurve`, `BetaCurve` and `Curve` are in scope. The wasm side
// (`__bbox`, `__project`, `__intersectLine`, src/geometry.rs) checks every argument and
// writes plain numbers into a scratch buffer; this reads them through a view of the module's
// memory (re-made when the memory grows) and builds the result. Making the objects and
// arrays in Rust, through the boundary, was most of the time of these calls.
let __bcScratchView = null;
function __bcScratch() {
    if (__bcScratchView === null || __bcScratchView.buffer !== wasm.memory.buffer) {
        __bcScratchView = new Float64Array(wasm.memory.buffer, wasm.__scratchAddress(), 32);
    }
    return __bcScratchView;
}
/** The length of `v` if it is an array or a Float64Array, else -1 (refused by the wasm side). */
function __bcLength(v) {
    return Array.isArray(v) || v instanceof Float64Array ? v.length : -1;
}
const __bcGeometry = {
    bbox() {
        const dim = this.__bbox();
        const s = __bcScratch();
        return { min: s.slice(0, dim), max: s.slice(3, 3 + dim) };
    },
    project(q, tol) {
        const n = __bcLength(q);
        const dim = n < 0 ? this.__project(n, NaN, NaN, NaN, tol) : this.__project(n, q[0], q[1], q[2], tol);
        const s = __bcScratch();
        return { t: s[0], distance: s[1], point: s.slice(2, 2 + dim) };
    },
    intersectLine(a, b) {
        const na = __bcLength(a);
        const nb = __bcLength(b);
        const count = this.__intersectLine(
            na, na < 0 ? NaN : a[0], na < 0 ? NaN : a[1],
            nb, nb < 0 ? NaN : b[0], nb < 0 ? NaN : b[1],
        );
        return __bcScratch().slice(0, count);
    },
};
for (const C of [AlphaCurve, BetaCurve, Curve]) {
    for (const [name, f] of Object.entries(__bcGeometry)) {
        Object.defineProperty(C.prototype, name, { value: f, writable: true, configurable: true });
    }
}
