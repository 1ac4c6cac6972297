// The built package's second module, `ballcurve/fit` (its Node entry; run `npm run build`
// first): the curves as in `load.mjs` plus fitting and splines, in its own .wasm.
export * from '../pkg/node-fit.js';
export { default } from '../pkg/node-fit.js';
