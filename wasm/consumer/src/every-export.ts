// Every export of `ballcurve`, used with its declared types, as a strict TypeScript user would
// (checked by test/tsc.test.mjs; not part of the Vite app). The import list must name every
// export of web/ballcurve.d.ts: the test compares them.
import init, {
  AlphaCurve,
  BetaCurve,
  Curve,
  Samples,
  admissibleInterval,
  alphaBasis,
  alphaGeometry,
  alphaMatrix,
  basis,
  basisDeriv,
  basisMatrix,
  betaBasis,
  betaGeometry,
  betaMatrix,
  initSync,
  type AdmissibleInterval,
  type AlphaGeometry,
  type BetaGeometry,
  type BoundingBox,
  type CurveJSON,
  type Family,
  type InitInput,
  type InitOutput,
  type Projection,
  type SyncInitInput,
} from 'ballcurve';

export async function everything(bytes: SyncInitInput, url: InitInput): Promise<number> {
  const sync: InitOutput = initSync({ module: bytes });
  const output: InitOutput = await init({ module_or_path: url });
  const memory: WebAssembly.Memory = output.memory ?? sync.memory;

  const zigzag = new Float64Array([0, 0, 1, 2, 2, 0, 3, 2, 4, 0, 5, 2, 6, 0]);
  const a = new AlphaCurve(zigzag, 0.5);
  const b = new BetaCurve(Array.from(zigzag), 0);
  const family: Family = 'wang-ball';
  const c = new Curve(family, 6, zigzag);
  const d = new Curve('alpha', 6, zigzag, 0.25);
  a.alpha = 1;
  b.beta = -1;
  d.parameter = 0.5;
  const p: number | undefined = d.parameter;
  const fam: Family = d.family;

  const ts = new Float64Array([0, 0.5, 1]);
  const samples = new Samples(ts.length, 2);
  samples.ts.set(ts);
  const out = new Float64Array(ts.length * a.dim);
  let sum = 0;
  for (const curve of [a, b, c, d]) {
    const point: Float64Array = curve.eval(0.5);
    const tangent: Float64Array = curve.deriv(0.5);
    const many: Float64Array = curve.evalMany(ts);
    const derivs: Float64Array = curve.derivMany([0, 1]);
    curve.evalManyInto(ts, out);
    curve.derivManyInto(ts, out);
    curve.evalSamples(samples);
    curve.derivSamples(samples);
    const bezier: Float64Array = curve.toBezier();
    const triangle: Float64Array = curve.construction(0.5);
    sum += point[0] + tangent[1] + many.length + derivs.length + bezier.length + triangle.length;
    sum += curve.degree + curve.dim + curve.points.length + samples.points[0] + samples.dim;
  }
  // The geometry toolkit, with its declared result types.
  for (const curve of [a, b, c, d]) {
    const box: BoundingBox = curve.bbox();
    const near: Projection = curve.project([1, 1], 1e-9);
    const crossings: Float64Array = curve.intersectLine([0, 1], new Float64Array([6, 1]));
    const hits: Float64Array = curve.intersect(a);
    const lists: Float64Array[] = [
      curve.extrema(),
      curve.inflections(),
      curve.selfIntersections(),
      curve.flatten(1e-3),
      curve.toCubics(1e-3),
    ];
    const measures: number[] = [
      curve.length(),
      curve.lengthRange(0.25, 0.75, 1e-6),
      curve.tAtLength(1),
      curve.area(),
      curve.curvature(0.5),
    ];
    const path: string = curve.toSVGPath(1e-3, 3) + curve.toSVGPath(1e-3);
    sum += box.min[0] + box.max[1] + near.t + near.distance + near.point[0] + crossings.length;
    sum += hits.length + lists.length + measures.length + path.length;
  }
  const json: CurveJSON = a.toJSON();
  const copies: [AlphaCurve, BetaCurve, Curve] = [
    AlphaCurve.fromJSON(json),
    BetaCurve.fromJSON(JSON.stringify(b)),
    Curve.fromJSON(c.toJSON()),
  ];
  sum += json.points.length + copies[0].degree + copies[1].degree + copies[2].degree;
  const [left, right]: [AlphaCurve, AlphaCurve] = a.split(0.5);
  const halves: [BetaCurve, BetaCurve] = b.split(0.25);
  const pieces: [Curve, Curve] = c.split(0.75);

  const interval: AdmissibleInterval = admissibleInterval('beta', 6);
  const ga: AlphaGeometry = alphaGeometry(zigzag, 0.5);
  const gb: BetaGeometry = betaGeometry(Array.from(zigzag), 0.5);
  const tables: Float64Array[] = [
    alphaBasis(0.5, 0.3),
    betaBasis(0.5, 0.3),
    alphaMatrix(0.5),
    betaMatrix(0.5),
    basis('said-ball', 8, 0.3),
    basisDeriv('alpha', 8, 0.3, 0.25),
    basisMatrix('beta', 8, null),
  ];
  sum += interval.lo + interval.hi + Number(interval.loClosed && interval.hiClosed) + interval.text.length;
  sum += ga.v1[0] + ga.v3[0] + ga.v5[0] + ga.q1[0] + ga.q2[0] + ga.ratio[0];
  sum += gb.v1[0] + gb.v2[0] + gb.v4[0] + gb.v5[0] + gb.ratio[0];
  sum += tables.reduce((s, t) => s + t.length, 0) + (p ?? 0) + fam.length + memory.buffer.byteLength;

  {
    // Explicit resource management: `using` calls [Symbol.dispose]() (= free()).
    using scoped = new Samples(4);
    sum += scoped.ts.length;
  }
  for (const x of [a, b, c, d, left, right, ...halves, ...pieces]) x.free();
  samples[Symbol.dispose]();
  return sum;
}
