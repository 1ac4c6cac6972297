// Every export of `ballcurve/fit` that `ballcurve` does not have (fitting and splines), and
// the curve methods only that module's classes carry, used with their declared types as a
// strict TypeScript user would (checked by test/tsc.test.mjs; not part of the Vite app). The
// import list must name every such export of web/ballcurve_fit.d.ts: the test compares them.
import initFit, {
  AlphaCurve,
  Curve,
  type CurveJSON,
  type Family,
  Spline,
  bestParameter,
  fitCurve,
  fitSpline,
  minEnergyParameter,
  type Continuity,
  type CurveFit,
  type Ends,
  type Energy,
  type SplineFit,
  type SplineNearest,
} from 'ballcurve/fit';

/** The fitting and spline exports (issue 16), with their declared types. */
export async function fitting(url: URL): Promise<number> {
  await initFit({ module_or_path: url });
  const zigzag = new Float64Array([0, 0, 1, 2, 2, 0, 3, 2, 4, 0, 5, 2, 6, 0]);
  const energy: Energy = 'jerk';
  let sum = minEnergyParameter('alpha', zigzag) + minEnergyParameter('beta', Array.from(zigzag), energy, 2);
  sum += bestParameter('beta', zigzag, [0.5, 3, 1]);
  const a = new AlphaCurve(zigzag, 0.5);
  const m: AlphaCurve = a.withMinEnergy();
  sum += a.energy() + m.energy('bending');
  const json: CurveJSON = a.toJSON();
  sum += json.points.length + AlphaCurve.fromJSON(json).degree;
  const fit: CurveFit = fitCurve(zigzag, 'alpha', 6, 1e-3, 0.5);
  const curve: Curve = fit.curve;
  const ts: Float64Array = fit.ts;
  sum += fit.maxError + ts.length + curve.degree;
  const splineFit: SplineFit = fitSpline(zigzag, 'beta', 6, 1e-3, 0.5, 2);
  const continuity: Continuity = 'C2';
  const ends: Ends = [1, 0, 1, 0];
  const s: Spline = Spline.interpolate('alpha', 6, zigzag, continuity, ends, 0.5);
  const natural = Spline.interpolate('bernstein', 3, zigzag, 'C1');
  s.setParameter(1, 0.25);
  const near: SplineNearest = s.nearest([3, 1]);
  const curves: Curve[] = s.toCurves();
  const seg: Curve = s.segment(0);
  const c: Continuity = s.continuity;
  const f: Family = s.family;
  sum += near.u + near.distance + near.point[0] + curves.length + seg.degree + c.length + f.length;
  sum += s.eval(1)[0] + s.deriv(1)[1] + s.evalMany([0, 1]).length + s.segmentCount + s.knots.length;
  sum += s.parameters[0] + Number(s.closed) + s.degree + s.dim + s.boundingBox()[0];
  sum += s.length() + s.length(1e-6) + s.flatten(0.01).length + s.toCubics(0.01).length;
  const path: string = s.toSVGPath(0.01) + s.toSVGPath(0.01, 3);
  sum += path.length;
  sum += splineFit.maxError + splineFit.spline.segmentCount + natural.segmentCount;
  for (const x of [a, m, curve, seg, ...curves]) x.free();
  for (const x of [s, natural, splineFit.spline]) x.free();
  return sum;
}
