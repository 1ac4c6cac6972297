// The built package's Node entry (run `npm run build` first). The packaging test imports the
// installed tarball by its name `ballcurve` instead.
export * from '../pkg/node.js';
export { default } from '../pkg/node.js';
