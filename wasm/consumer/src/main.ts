// A tiny app as a new user writes it: the package by name, Vite's production build. It goes
// through every entry of the package's `exports` map a bundler resolves: "." (the browser
// condition), "./web", "./ballcurve_bg.wasm" (as an asset URL) and "./package.json"; then it
// loads the second module "./fit" on demand (a dynamic import: its own chunk and .wasm, found
// by its default init through `import.meta.url`).
import init, { AlphaCurve, BetaCurve, Curve, admissibleInterval } from 'ballcurve';
import * as web from 'ballcurve/web';
import wasmUrl from 'ballcurve/ballcurve_bg.wasm?url';
import meta from 'ballcurve/package.json';

const out = document.querySelector<HTMLOutputElement>('#result');
if (!out) throw new Error('no #result element');

try {
  await init({ module_or_path: wasmUrl });
  const zigzag = new Float64Array([0, 0, 1, 2, 2, 0, 3, 2, 4, 0, 5, 2, 6, 0]);
  const alpha = new AlphaCurve(zigzag, 0.5);
  const beta = new BetaCurve(zigzag, 1);
  const bezier = new Curve('bernstein', 2, new Float64Array([0, 0, 1, 2, 2, 0]));
  const result = {
    alpha: Array.from(alpha.eval(0.5)),
    beta: Array.from(beta.eval(0.5)),
    bezier: Array.from(bezier.eval(0.5)),
    many: Array.from(alpha.evalMany(new Float64Array([0, 1]))),
    interval: admissibleInterval('alpha', 6).text,
    sameModule: web.AlphaCurve === AlphaCurve,
    version: meta.version,
  };
  alpha.free();
  beta.free();
  bezier.free();
  const fit = await import('ballcurve/fit');
  await fit.default();
  const spline = fit.Spline.interpolate('alpha', 6, [0, 0, 1, 1, 2, 0], 'C2', 'natural', 0.5);
  const fitted = {
    through: Array.from(spline.eval(1)),
    optimum: fit.minEnergyParameter('alpha', zigzag),
    separate: fit.AlphaCurve !== AlphaCurve,
  };
  spline.free();
  out.textContent = JSON.stringify({ ...result, fitted });
} catch (e) {
  out.textContent = JSON.stringify({ error: String(e) });
}
out.dataset.done = 'true';
