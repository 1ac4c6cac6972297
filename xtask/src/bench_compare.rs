//! `cargo xtask bench-compare`: ballcurve's batch evaluation against its peers, in one run.
//!
//! The same sextic α-B curve (its Bézier polygon for the Bézier-only peers) is evaluated at
//! `tᵢ = i/(N−1)` for N from 10² to 10⁷ by:
//!
//! | method | where | what |
//! |---|---|---|
//! | `buffer_pass` | Rust (`examples/bench_batch.rs`) | read `t`, write a point: the floor |
//! | `eval_many` | Rust | `AlphaCurve::eval_many` (the batch kernels, `src/batch.rs`) |
//! | `eval_loop` | Rust | `AlphaCurve::eval` in a loop |
//! | `python_bezier` | Python (`bench/compare_python.py`) | `bezier.Curve.evaluate_multi` |
//! | `bezier_js` | Node (`bench/compare_node.mjs`) | bezier-js `compute` per point (N ≤ 10⁵) |
//! | `js_horner` | Node | a hand-written Horner loop on `Float64Array` |
//! | `wasm_simd128`, `wasm_scalar` | Node | ballcurve's wasm `AlphaCurve.evalManyInto` (the caller's `Float64Array`s, copied in chunks) |
//! | `wasm_simd128_new_array`, `wasm_scalar_new_array` | Node | `evalMany` (a new result array per call) |
//! | `wasm_simd128_samples`, `wasm_scalar_samples` | Node | `evalSamples` on a `Samples` (zero-copy: parameters and points in the module's memory) |
//!
//! Each tool interleaves its methods rep by rep and reports the median, min and max ns/point
//! of `--reps` samples of ~1 ms; before each timed sample the method runs once untimed, so
//! that it is timed in its own steady state (as a caller evaluating repeatedly sees it; the
//! Python tool times one method, so its samples follow each other anyway). Ratios are formed
//! between methods measured in the same invocation. Node runs once per wasm build (simd128
//! with the peers; scalar with a JS-loop baseline of its own, `js_horner_scalar_run`); in
//! each, all methods share the same parameter and output buffers (views of the build's
//! `Samples`). The targets are judged on best-sample ratios (on a shared machine the slow
//! samples are the preempted ones); median ratios are printed next to them.
//! Python `bezier` (with its compiled extension) is installed into `target/bench-venv`,
//! bezier-js into `target/bench-node`, the wasm builds go to `target/bench-wasm/`. Before
//! timing, every method's points at N = 1001 are cross-checked against `eval_many`
//! (`≤ 1e−12 ×` polygon size). Output: a table on stdout, `target/bench-compare/results.md`,
//! and the scaling plot `target/bench-compare/bench_scaling.svg` (or `--svg PATH`).
//!
//! **Geometry table** (issue 13): `bench/compare_geometry.mjs` runs the same 1000 random cubic
//! Béziers (100 × 100 box, fixed seed) through bezier-js and through the simd128 package's
//! `length`, `project`, `bbox`, `intersectLine` and curve–curve `intersect`, timing each call
//! and measuring its error against the 40-digit reference of `bench/geometry_reference.py`
//! (`bench/data/geometry_cubics.json`, computed in mpmath); [`GEOMETRY_TARGETS`] are judged
//! on the median time per call, and on every result of ours being within its tolerance.
//!
//! Options: `--quick` (N ∈ {10³, 10⁶}, 7 reps; default 15; the geometry on its quick set),
//! `--reps R`, `--sizes N,N,…`, `--no-python`, `--no-node`, `--no-wasm`, `--geometry-only`
//! (only the geometry table: the simd128 build, no evaluation timings), `--svg PATH`,
//! `--strict` (fail when a target is missed).

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The issue-6 targets, checked at N = 10⁶ (bezier-js: at its largest N, 10⁵; its cost per
/// point is flat): `(description, numerator, denominator, bound, at_most)`:
/// `numerator / denominator ≤ bound` when `at_most`, else `≥ bound`.
const TARGETS: [(&str, &str, &str, f64, bool); 4] = [
    (
        "eval_many ≤ 2.0 × buffer pass",
        "eval_many",
        "buffer_pass",
        2.0,
        true,
    ),
    (
        "eval_many ≥ 10 × faster than Python bezier",
        "python_bezier",
        "eval_many",
        10.0,
        false,
    ),
    (
        "wasm simd128 batch evaluation (evalSamples, zero-copy) ≥ 5 × the JS Horner loop",
        "js_horner",
        "wasm_simd128_samples",
        5.0,
        false,
    ),
    (
        "wasm simd128 evalManyInto ≥ 200 × bezier-js",
        "bezier_js",
        "wasm_simd128",
        200.0,
        false,
    ),
];

/// The issue-13 targets of the geometry table: `(operation, bezier-js time / ours ≥ bound)`;
/// `length` must be no slower (≥ 1) while guaranteeing 1e−9.
const GEOMETRY_TARGETS: [(&str, f64); 5] = [
    ("bbox", 20.0),
    ("project", 10.0),
    ("intersect", 100.0),
    ("intersectLine", 2.0),
    ("length", 1.0),
];

/// Ratios printed next to the targets, at N = 10⁶, not judged: the wasm batch calls on
/// JavaScript-owned arrays, `(description, numerator, denominator)`.
const REFERENCE: [(&str, &str, &str); 2] = [
    (
        "wasm simd128 evalManyInto (the caller's arrays, copied) vs the JS Horner loop",
        "js_horner",
        "wasm_simd128",
    ),
    (
        "wasm simd128 evalMany (a new array per call) vs the JS Horner loop",
        "js_horner",
        "wasm_simd128_new_array",
    ),
];

/// N of the cross-check (includes t = 1/2 exactly).
const CHECK_N: usize = 1001;
/// Largest N timed for bezier-js (≈ 1 µs/point).
const BEZIER_JS_MAX_N: usize = 100_000;

struct Options {
    sizes: Vec<usize>,
    reps: usize,
    python: bool,
    node: bool,
    wasm: bool,
    svg: Option<PathBuf>,
    strict: bool,
    quick: bool,
    geometry_only: bool,
}

fn parse(args: &[String]) -> Result<Options, String> {
    let mut o = Options {
        sizes: vec![100, 1_000, 10_000, 100_000, 1_000_000, 10_000_000],
        reps: 15,
        python: true,
        node: true,
        wasm: true,
        svg: None,
        strict: false,
        quick: false,
        geometry_only: false,
    };
    use lexopt::prelude::*;
    let err = |e: lexopt::Error| format!("bench-compare: {e}");
    let mut parser = lexopt::Parser::from_args(args);
    let value = |parser: &mut lexopt::Parser| -> Result<String, String> {
        parser.value().map_err(err)?.string().map_err(err)
    };
    while let Some(arg) = parser.next().map_err(err)? {
        match arg {
            Long("quick") => {
                o.sizes = vec![1_000, 1_000_000];
                o.reps = 7;
                o.quick = true;
            }
            Long("geometry-only") => o.geometry_only = true,
            Long("reps") => {
                o.reps = value(&mut parser)?
                    .parse()
                    .map_err(|e| format!("--reps: {e}"))?;
            }
            Long("sizes") => {
                o.sizes = value(&mut parser)?
                    .split(',')
                    .map(|s| s.trim().parse::<usize>())
                    .collect::<Result<_, _>>()
                    .map_err(|e| format!("--sizes: {e}"))?;
            }
            Long("no-python") => o.python = false,
            Long("no-node") => o.node = false,
            Long("no-wasm") => o.wasm = false,
            Long("svg") => o.svg = Some(PathBuf::from(value(&mut parser)?)),
            Long("strict") => o.strict = true,
            _ => return Err(err(arg.unexpected())),
        }
    }
    if o.reps == 0 || o.sizes.iter().any(|&n| n < 2) {
        return Err("bench-compare: --reps ≥ 1 and every size ≥ 2".into());
    }
    Ok(o)
}

/// Runs `cmd`, returns its stdout; an error with its stderr when it fails.
fn output(cmd: &mut Command) -> Result<String, String> {
    let shown = format!("{cmd:?}");
    let out = cmd.output().map_err(|e| format!("{shown}: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "{shown} failed ({}):\n{}{}",
            out.status,
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    Ok(String::from_utf8_lossy(&out.stdout).into_owned())
}

/// Runs `cmd` with inherited output (builds, installs).
fn status(cmd: &mut Command) -> Result<(), String> {
    let shown = format!("{cmd:?}");
    let st = cmd.status().map_err(|e| format!("{shown}: {e}"))?;
    if st.success() {
        Ok(())
    } else {
        Err(format!("{shown} failed ({st})"))
    }
}

/// The repository root (parent of the xtask crate).
fn root() -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    dir.parent().map(PathBuf::from).unwrap_or(dir)
}

/// The comparison curve as printed by `bench_batch curve`.
struct CurveData {
    points: String,
    alpha: String,
    bezier: String,
    bezier_vals: Vec<f64>,
}

fn curve_data(native: &Path) -> Result<CurveData, String> {
    let text = output(Command::new(native).arg("curve"))?;
    let field = |key: &str| {
        text.lines()
            .find_map(|l| l.strip_prefix(key))
            .map(|v| v.trim().to_string())
            .ok_or_else(|| format!("bench_batch curve: no {key}"))
    };
    let bezier = field("BEZIER ")?;
    let bezier_vals = bezier
        .split(',')
        .map(|v| {
            v.parse::<f64>()
                .map_err(|e| format!("bezier value {v}: {e}"))
        })
        .collect::<Result<_, _>>()?;
    Ok(CurveData {
        points: field("POINTS ")?,
        alpha: field("ALPHA ")?,
        bezier,
        bezier_vals,
    })
}

/// Python with `bezier` (compiled extension) and numpy in `target/bench-venv`.
fn python_env(root: &Path) -> Result<(PathBuf, String), String> {
    let venv = root.join("target").join("bench-venv");
    let py = venv.join("bin").join("python");
    if !py.exists() {
        status(Command::new("python3").arg("-m").arg("venv").arg(&venv))?;
    }
    // bezier's compiled extension is `bezier._speedup`; without it bezier is pure Python.
    let probe =
        "import bezier, numpy, bezier._speedup; print(bezier.__version__, numpy.__version__)";
    let versions = match output(Command::new(&py).arg("-c").arg(probe)) {
        Ok(v) => v,
        Err(_) => {
            status(Command::new(&py).args(["-m", "pip", "install", "--quiet", "bezier", "numpy"]))?;
            output(Command::new(&py).arg("-c").arg(probe))
                .map_err(|e| format!("bezier installed without its compiled extension? {e}"))?
        }
    };
    Ok((py, versions.trim().to_string()))
}

/// `bench/node_modules` with bezier-js (pinned in `bench/package.json`; `npm ci` when missing).
fn node_env(root: &Path) -> Result<(PathBuf, String), String> {
    let dir = root.join("bench");
    let modules = dir.join("node_modules");
    let pkg = modules.join("bezier-js").join("package.json");
    if !pkg.exists() {
        status(Command::new("npm").current_dir(&dir).args([
            "ci",
            "--no-audit",
            "--no-fund",
            "--silent",
        ]))?;
    }
    let text = std::fs::read_to_string(&pkg).map_err(|e| format!("{}: {e}", pkg.display()))?;
    let version = text
        .lines()
        .find_map(|l| l.trim().strip_prefix("\"version\":"))
        .map(|v| v.trim().trim_matches(|c| c == '"' || c == ',').to_string())
        .unwrap_or_else(|| "?".into());
    Ok((modules, version))
}

/// Builds the npm package twice with its own build script (`wasm/scripts/build.mjs`: the
/// shipped flags, wasm-opt), simd128 and scalar (`BALLCURVE_WASM_SIMD=0`), into
/// `target/bench-wasm/<label>/` (separate cargo target dirs); the `--target nodejs` builds
/// (`<label>/cjs/`) with their labels. Installs `wasm/node_modules` (binaryen) if missing.
/// `simd_only`: the simd128 build alone.
fn wasm_builds(root: &Path, simd_only: bool) -> Result<Vec<(PathBuf, &'static str)>, String> {
    let wasm_dir = root.join("wasm");
    if !wasm_dir
        .join("node_modules")
        .join(".bin")
        .join("wasm-opt")
        .exists()
    {
        status(
            Command::new("npm")
                .current_dir(&wasm_dir)
                .args(["ci", "--no-audit", "--no-fund"]),
        )?;
    }
    let base = root.join("target").join("bench-wasm");
    let mut pkgs = Vec::new();
    for (label, simd) in [("scalar", "0"), ("simd128", "1")] {
        if simd_only && simd == "0" {
            continue;
        }
        let out = base.join(label);
        let mut build = Command::new("node");
        build
            .current_dir(&wasm_dir)
            .arg(wasm_dir.join("scripts").join("build.mjs"))
            .env("BALLCURVE_WASM_SIMD", simd)
            .env("BALLCURVE_WASM_OUT", &out)
            .env("CARGO_TARGET_DIR", base.join(format!("{label}-target")));
        status(&mut build)?;
        pkgs.push((out.join("cjs"), label));
    }
    Ok(pkgs)
}

/// `RESULT method n median min max` lines into `table[(method, n)]`.
fn collect(text: &str, table: &mut BTreeMap<(String, usize), [f64; 3]>) {
    for line in text.lines() {
        let f: Vec<&str> = line.split_whitespace().collect();
        if let ["RESULT", name, n, med, lo, hi] = f[..] {
            if let (Ok(n), Ok(med), Ok(lo), Ok(hi)) =
                (n.parse(), med.parse(), lo.parse(), hi.parse())
            {
                table.insert((name.to_string(), n), [med, lo, hi]);
            }
        }
    }
}

fn read_points(file: &Path) -> Result<Vec<f64>, String> {
    let bytes = std::fs::read(file).map_err(|e| format!("{}: {e}", file.display()))?;
    Ok(bytes
        .chunks_exact(8)
        .map(|b| {
            let mut a = [0u8; 8];
            a.copy_from_slice(b);
            f64::from_le_bytes(a)
        })
        .collect())
}

/// Runs the whole comparison (see the module docs). Entry point of `cargo xtask
/// bench-compare ARGS…`.
pub fn run(args: &[String]) -> Result<(), String> {
    let opts = parse(args)?;
    let root = root();
    let work = root.join("target").join("bench-compare");
    std::fs::create_dir_all(&work).map_err(|e| format!("{}: {e}", work.display()))?;
    if opts.geometry_only {
        println!("== bezier-js (bench/node_modules) and the simd128 wasm build");
        let (modules, version) = node_env(&root)?;
        let builds = wasm_builds(&root, true)?;
        let simd = builds
            .iter()
            .find(|b| b.1 == "simd128")
            .ok_or("no simd128 build")?;
        let (section, missed) = geometry(&modules, &version, &simd.0, opts.quick)?;
        print!("{section}");
        let md = work.join("geometry.md");
        std::fs::write(&md, &section).map_err(|e| format!("{}: {e}", md.display()))?;
        println!("wrote {}", md.display());
        if opts.strict && missed > 0 {
            return Err(format!("{missed} geometry target(s) missed"));
        }
        return Ok(());
    }

    println!("== building the native timing harness (examples/bench_batch.rs, release)");
    status(Command::new("cargo").current_dir(&root).args([
        "build",
        "--release",
        "--quiet",
        "--example",
        "bench_batch",
    ]))?;
    let native = root
        .join("target")
        .join("release")
        .join("examples")
        .join("bench_batch");
    let curve = curve_data(&native)?;
    let size = curve
        .bezier_vals
        .iter()
        .fold(0.0_f64, |m, v| m.max(v.abs()));

    let mut notes: Vec<String> = Vec::new();
    let python = if opts.python {
        println!("== Python bezier (target/bench-venv)");
        match python_env(&root) {
            Ok((py, v)) => {
                notes.push(format!(
                    "Python bezier {v} (bezier, numpy), compiled extension loaded"
                ));
                Some(py)
            }
            Err(e) => {
                notes.push(format!("Python bezier not measured: {e}"));
                None
            }
        }
    } else {
        None
    };
    let node = if opts.node {
        println!("== bezier-js (bench/node_modules)");
        match node_env(&root) {
            Ok((m, v)) => {
                notes.push(format!("bezier-js {v}"));
                Some(m)
            }
            Err(e) => {
                notes.push(format!("Node peers not measured: {e}"));
                None
            }
        }
    } else {
        None
    };
    let wasm = if opts.wasm && node.is_some() {
        println!("== ballcurve wasm (scalar and simd128 builds)");
        match wasm_builds(&root, opts.geometry_only) {
            Ok(p) => p,
            Err(e) => {
                notes.push(format!("wasm not measured: {e}"));
                Vec::new()
            }
        }
    } else {
        Vec::new()
    };
    let node_script = root.join("bench").join("compare_node.mjs");
    let py_script = root.join("bench").join("compare_python.py");
    // `builds`: the wasm packages loaded by this invocation.
    let node_cmd =
        |modules: &Path, mode: &str, n: usize, third: &str, builds: &[(PathBuf, &'static str)]| {
            let mut c = Command::new("node");
            c.env("NODE_PATH", modules)
                .arg(&node_script)
                .arg(mode)
                .arg(n.to_string())
                .arg(third)
                .arg(&curve.bezier)
                .arg(&curve.points)
                .arg(&curve.alpha);
            for (dir, label) in builds {
                c.arg(format!("{}={label}", dir.display()));
            }
            c
        };
    let bez_args: Vec<String> = curve.bezier.split(',').map(String::from).collect();

    // Cross-check: every method's points against eval_many.
    println!("== cross-check at N = {CHECK_N} (≤ 1e-12 × polygon size {size})");
    let prefix = work.join("check");
    let p = prefix.display().to_string();
    output(
        Command::new(&native)
            .arg("dump")
            .arg(CHECK_N.to_string())
            .arg(&p),
    )?;
    if let Some(py) = &python {
        output(
            Command::new(py)
                .arg(&py_script)
                .arg("dump")
                .arg(CHECK_N.to_string())
                .arg(format!("{p}.python_bezier.bin"))
                .args(&bez_args),
        )?;
    }
    if let Some(m) = &node {
        output(&mut node_cmd(m, "dump", CHECK_N, &p, &wasm))?;
    }
    let reference = read_points(&PathBuf::from(format!("{p}.eval_many.bin")))?;
    let mut methods = vec!["eval_loop".to_string()];
    if python.is_some() {
        methods.push("python_bezier".into());
    }
    if node.is_some() {
        methods.push("bezier_js".into());
        methods.push("js_horner".into());
    }
    for (_, label) in &wasm {
        methods.push(format!("wasm_{label}"));
        methods.push(format!("wasm_{label}_new_array"));
        methods.push(format!("wasm_{label}_samples"));
    }
    let mut check_lines = Vec::new();
    for m in &methods {
        let pts = read_points(&PathBuf::from(format!("{p}.{m}.bin")))?;
        if pts.len() != reference.len() {
            return Err(format!(
                "{m}: {} values, expected {}",
                pts.len(),
                reference.len()
            ));
        }
        let worst = pts
            .iter()
            .zip(&reference)
            .map(|(a, b)| (a - b).abs() / size)
            .fold(
                0.0_f64,
                |w, e| if e.is_nan() { f64::INFINITY } else { w.max(e) },
            );
        let ok = worst <= 1e-12;
        let line = format!(
            "{m:>14}: max |Δ| / size = {worst:.2e} {}",
            if ok { "ok" } else { "MISMATCH" }
        );
        println!("{line}");
        check_lines.push(line);
        if !ok {
            return Err(format!("cross-check failed for {m}: {worst:e} > 1e-12"));
        }
    }

    // Timings.
    let mut table: BTreeMap<(String, usize), [f64; 3]> = BTreeMap::new();
    let mut mem: BTreeMap<usize, u64> = BTreeMap::new();
    let load_before = std::fs::read_to_string("/proc/loadavg").unwrap_or_default();
    for &n in &opts.sizes {
        println!("== N = {n}");
        let text = output(
            Command::new(&native)
                .arg("time")
                .arg(n.to_string())
                .arg(opts.reps.to_string()),
        )?;
        collect(&text, &mut table);
        for line in text.lines() {
            if let Some(rest) = line.strip_prefix("MEM ") {
                let f: Vec<&str> = rest.split_whitespace().collect();
                if let [n, b] = f[..] {
                    if let (Ok(n), Ok(b)) = (n.parse(), b.parse()) {
                        mem.insert(n, b);
                    }
                }
            }
        }
        if let Some(py) = &python {
            let text = output(
                Command::new(py)
                    .arg(&py_script)
                    .arg("time")
                    .arg(n.to_string())
                    .arg(opts.reps.to_string())
                    .args(&bez_args),
            )?;
            collect(&text, &mut table);
        }
        if let Some(m) = &node {
            // One Node process per wasm build (a user loads one of them; two modules with
            // their buffers in one process compete for the cache): the simd128 build with the
            // peers, the scalar build with its own JS-loop baseline (`js_horner_scalar_run`).
            let reps = opts.reps.to_string();
            let simd: Vec<_> = wasm.iter().filter(|w| w.1 == "simd128").cloned().collect();
            let mut c = node_cmd(m, "time", n, &reps, &simd);
            c.env("BENCH_BEZIER_JS_MAX_N", BEZIER_JS_MAX_N.to_string());
            collect(&output(&mut c)?, &mut table);
            for build in wasm.iter().filter(|w| w.1 != "simd128") {
                let mut c = node_cmd(m, "time", n, &reps, std::slice::from_ref(build));
                c.env("BENCH_JS_LABEL", format!("{}_run", build.1));
                collect(&output(&mut c)?, &mut table);
            }
        }
    }
    let load_after = std::fs::read_to_string("/proc/loadavg").unwrap_or_default();

    let mut report = report(
        &opts,
        &table,
        &mem,
        &notes,
        &check_lines,
        &load_before,
        &load_after,
    );
    let mut geometry_missed = 0;
    if let (Some(m), Some(simd)) = (&node, wasm.iter().find(|w| w.1 == "simd128")) {
        println!("== geometry: bezier-js against the simd128 package");
        let version = notes
            .iter()
            .find_map(|n| n.strip_prefix("bezier-js "))
            .unwrap_or("?")
            .to_string();
        let (section, missed) = geometry(m, &version, &simd.0, opts.quick)?;
        report.push_str(&section);
        geometry_missed = missed;
    }
    print!("{report}");
    let md = work.join("results.md");
    std::fs::write(&md, &report).map_err(|e| format!("{}: {e}", md.display()))?;
    let svg_path = opts
        .svg
        .clone()
        .unwrap_or_else(|| work.join("bench_scaling.svg"));
    std::fs::write(&svg_path, svg(&table)).map_err(|e| format!("{}: {e}", svg_path.display()))?;
    println!("wrote {} and {}", md.display(), svg_path.display());

    let missed = target_lines(&table)
        .iter()
        .filter(|(_, ok)| *ok == Some(false))
        .count();
    if opts.strict && missed + geometry_missed > 0 {
        return Err(format!("{} target(s) missed", missed + geometry_missed));
    }
    Ok(())
}

/// The CPU's model name from `/proc/cpuinfo`.
fn cpu_model() -> String {
    std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|s| {
            s.lines()
                .find_map(|l| l.strip_prefix("model name"))
                .map(|v| v.trim_start_matches([' ', '\t', ':']).to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into())
}

/// One `GEO` line of `bench/compare_geometry.mjs`.
struct GeoRow {
    op: String,
    lib: String,
    median_ns: f64,
    best_ns: f64,
    max_err: String,
    median_err: String,
    violations: usize,
    mismatches: usize,
    cases: usize,
}

/// Runs the geometry comparison on the `--target nodejs` package `cjs` with bezier-js from
/// `modules`; returns the report section and the number of missed [`GEOMETRY_TARGETS`].
fn geometry(
    modules: &Path,
    bezier_js: &str,
    cjs: &Path,
    quick: bool,
) -> Result<(String, usize), String> {
    let script = root().join("bench").join("compare_geometry.mjs");
    let mut cmd = Command::new("node");
    cmd.env("NODE_PATH", modules).arg(&script).arg(cjs);
    if quick {
        cmd.arg("--quick");
    }
    let text = output(&mut cmd)?;
    let rows: Vec<GeoRow> = text
        .lines()
        .filter_map(|l| {
            let f: Vec<&str> = l.split_whitespace().collect();
            match f[..] {
                ["GEO", op, lib, med, best, max, mederr, viol, mism, cases] => Some(GeoRow {
                    op: op.into(),
                    lib: lib.into(),
                    median_ns: med.parse().ok()?,
                    best_ns: best.parse().ok()?,
                    max_err: max.into(),
                    median_err: mederr.into(),
                    violations: viol.parse().ok()?,
                    mismatches: mism.parse().ok()?,
                    cases: cases.parse().ok()?,
                }),
                _ => None,
            }
        })
        .collect();
    let cpu = cpu_model();
    let mut s = String::new();
    let _ = writeln!(
        s,
        "\n## Geometry: bezier-js {bezier_js} against ballcurve's wasm (simd128) in Node {}\n",
        output(Command::new("node").arg("--version"))
            .unwrap_or_default()
            .trim()
    );
    let _ = writeln!(
        s,
        "Machine: {cpu}. Random cubic Béziers in a 100 × 100 box (bench/data/geometry_cubics.json{}); \
         time per call, median [best] of the timed passes; error against the 40-digit mpmath \
         reference (bench/geometry_reference.py), absolute: length units, parameters for the \
         crossings. ballcurve at tol 1e-9.\n",
        if quick { ", quick set" } else { "" }
    );
    let _ = writeln!(s, "| operation | bezier-js µs/call | ballcurve µs/call | speed-up | bezier-js max / median error | ballcurve max / median error | ballcurve outside tol | wrong count (bezier-js / ballcurve) | cases |");
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|---|");
    let mut missed = 0;
    let mut targets = Vec::new();
    for (op, bound) in GEOMETRY_TARGETS {
        let find = |lib: &str| rows.iter().find(|r| r.op == op && r.lib == lib);
        let (Some(b), Some(o)) = (find("bezier-js"), find("ballcurve")) else {
            targets.push(format!("- {op}: not measured"));
            missed += 1;
            continue;
        };
        let ratio = b.median_ns / o.median_ns;
        let _ = writeln!(
            s,
            "| {op} | {:.3} [{:.3}] | {:.3} [{:.3}] | {ratio:.1}× | {} / {} | {} / {} | {} | {} / {} | {} |",
            b.median_ns / 1e3,
            b.best_ns / 1e3,
            o.median_ns / 1e3,
            o.best_ns / 1e3,
            b.max_err,
            b.median_err,
            o.max_err,
            o.median_err,
            o.violations,
            b.mismatches,
            o.mismatches,
            o.cases
        );
        let ok = ratio >= bound && o.violations == 0;
        if !ok {
            missed += 1;
        }
        targets.push(format!(
            "- {op}: ≥ {bound} × bezier-js with every result within tol: {ratio:.1}×, {} result(s) outside tol: {}",
            o.violations,
            if ok { "MET" } else { "MISSED" }
        ));
    }
    let _ = writeln!(s, "\nTargets (median time per call):\n");
    for t in targets {
        let _ = writeln!(s, "{t}");
    }
    Ok((s, missed))
}

/// The order and labels of the methods in tables and plots.
const METHODS: [(&str, &str); 11] = [
    ("buffer_pass", "buffer pass (Rust)"),
    ("eval_many", "ballcurve eval_many"),
    ("eval_loop", "ballcurve eval loop"),
    ("wasm_simd128_samples", "wasm simd128 evalSamples"),
    ("wasm_simd128", "wasm simd128 evalManyInto"),
    ("wasm_simd128_new_array", "wasm simd128 evalMany"),
    ("wasm_scalar_samples", "wasm scalar evalSamples"),
    ("wasm_scalar", "wasm scalar evalManyInto"),
    ("js_horner", "JS Horner loop"),
    ("python_bezier", "Python bezier"),
    ("bezier_js", "bezier-js"),
];

fn get(table: &BTreeMap<(String, usize), [f64; 3]>, m: &str, n: usize) -> Option<[f64; 3]> {
    table.get(&(m.to_string(), n)).copied()
}

/// Each target with its measured ratios at N = 10⁶ (`None` when not measured). Judged on
/// the ratio of the best samples (min/min): on a shared machine the slower samples are
/// preempted ones; the ratio of the medians is shown too.
fn target_lines(table: &BTreeMap<(String, usize), [f64; 3]>) -> Vec<(String, Option<bool>)> {
    const N: usize = 1_000_000;
    TARGETS
        .iter()
        .map(|&(what, num, den, bound, at_most)| {
            let n = if num == "bezier_js" { BEZIER_JS_MAX_N } else { N };
            match (get(table, num, n), get(table, den, n)) {
                (Some(a), Some(b)) => {
                    let best = a[1] / b[1];
                    let median = a[0] / b[0];
                    let ok = if at_most { best <= bound } else { best >= bound };
                    (
                        format!(
                            "{what}: {num}/{den} = {best:.2} best/best, {median:.2} median/median at N = {n} {}",
                            if ok { "MET" } else { "MISSED" }
                        ),
                        Some(ok),
                    )
                }
                _ => (format!("{what}: not measured"), None),
            }
        })
        .collect()
}

/// The [`REFERENCE`] ratios at N = 10⁶.
fn reference_lines(table: &BTreeMap<(String, usize), [f64; 3]>) -> Vec<String> {
    const N: usize = 1_000_000;
    REFERENCE
        .iter()
        .map(
            |&(what, num, den)| match (get(table, num, N), get(table, den, N)) {
                (Some(a), Some(b)) => format!(
                    "{what}: {num}/{den} = {:.2} best/best, {:.2} median/median at N = {N}",
                    a[1] / b[1],
                    a[0] / b[0]
                ),
                _ => format!("{what}: not measured"),
            },
        )
        .collect()
}

fn report(
    opts: &Options,
    table: &BTreeMap<(String, usize), [f64; 3]>,
    mem: &BTreeMap<usize, u64>,
    notes: &[String],
    check: &[String],
    load_before: &str,
    load_after: &str,
) -> String {
    let cpu = cpu_model();
    let cores = std::thread::available_parallelism().map_or(0, |n| n.get());
    let mut s = String::new();
    let _ = writeln!(s, "\n## bench-compare results\n");
    let _ = writeln!(
        s,
        "Machine: {cpu}, {cores} cores; load average before {} / after {}; {} reps per size \
         (median, [min–max]).",
        load_before
            .split_whitespace()
            .take(3)
            .collect::<Vec<_>>()
            .join(" "),
        load_after
            .split_whitespace()
            .take(3)
            .collect::<Vec<_>>()
            .join(" "),
        opts.reps
    );
    for n in notes {
        let _ = writeln!(s, "- {n}");
    }
    let _ = writeln!(s, "\nCross-check at N = {CHECK_N} against eval_many:\n");
    for c in check {
        let _ = writeln!(s, "    {c}");
    }
    let _ = writeln!(s, "\nns/point (sextic α-B curve, 2D f64, tᵢ = i/(N−1)):\n");
    let mut head = "| method |".to_string();
    let mut rule = "|---|".to_string();
    for n in &opts.sizes {
        let _ = write!(head, " N = {n:.0e} |", n = *n as f64);
        rule.push_str("---|");
    }
    let _ = writeln!(s, "{head}\n{rule}");
    for (m, label) in METHODS {
        if !opts.sizes.iter().any(|&n| get(table, m, n).is_some()) {
            continue;
        }
        let mut row = format!("| {label} |");
        for &n in &opts.sizes {
            match get(table, m, n) {
                Some([med, lo, hi]) => {
                    let _ = write!(row, " {med:.2} [{lo:.2}–{hi:.2}] |");
                }
                None => row.push_str(" — |"),
            }
        }
        let _ = writeln!(s, "{row}");
    }
    let _ = writeln!(
        s,
        "\nRatios, best sample / best sample (median / median in parentheses):\n"
    );
    let _ = writeln!(s, "| N | eval_many / buffer pass | Python bezier / eval_many | eval loop / eval_many | JS Horner / wasm evalSamples | JS Horner / wasm evalManyInto | bezier-js / wasm evalManyInto | JS Horner / wasm scalar evalSamples (its run) |");
    let _ = writeln!(s, "|---|---|---|---|---|---|---|---|");
    let ratio = |a: &str, b: &str, n: usize| match (get(table, a, n), get(table, b, n)) {
        (Some(x), Some(y)) => format!("{:.2} ({:.2})", x[1] / y[1], x[0] / y[0]),
        _ => "—".into(),
    };
    for &n in &opts.sizes {
        let _ = writeln!(
            s,
            "| {n} | {} | {} | {} | {} | {} | {} | {} |",
            ratio("eval_many", "buffer_pass", n),
            ratio("python_bezier", "eval_many", n),
            ratio("eval_loop", "eval_many", n),
            ratio("js_horner", "wasm_simd128_samples", n),
            ratio("js_horner", "wasm_simd128", n),
            ratio("bezier_js", "wasm_simd128", n),
            ratio("js_horner_scalar_run", "wasm_scalar_samples", n),
        );
    }
    let _ = writeln!(
        s,
        "\nPeak-RSS (VmHWM) growth over three eval_many calls, buffers already touched (native):\n"
    );
    for (n, b) in mem {
        let _ = writeln!(s, "- N = {n}: {b} bytes (buffers: {} bytes)", n * 24);
    }
    let _ = writeln!(
        s,
        "\nTargets (N = 10⁶; bezier-js at N = {BEZIER_JS_MAX_N}):\n"
    );
    for (line, _) in target_lines(table) {
        let _ = writeln!(s, "- {line}");
    }
    let _ = writeln!(s, "\nFor reference (not targets):\n");
    for line in reference_lines(table) {
        let _ = writeln!(s, "- {line}");
    }
    s
}

/// Log-log plot of ns/point against N, one polyline per method.
fn svg(table: &BTreeMap<(String, usize), [f64; 3]>) -> String {
    const W: f64 = 720.0;
    const H: f64 = 440.0;
    const L: f64 = 70.0;
    const R: f64 = 210.0;
    const T: f64 = 30.0;
    const B: f64 = 50.0;
    let colors = [
        "#555555", "#d62728", "#ff7f0e", "#1f77b4", "#aec7e8", "#6baed6", "#17becf", "#9edae5",
        "#2ca02c", "#9467bd", "#8c564b",
    ];
    let (x0, x1) = (2.0_f64, 7.0_f64); // log10 N
    let vals: Vec<f64> = table.values().map(|v| v[0]).filter(|v| *v > 0.0).collect();
    let ymin = vals
        .iter()
        .fold(f64::INFINITY, |a, &b| a.min(b))
        .log10()
        .floor()
        .min(0.0);
    let ymax = vals
        .iter()
        .fold(0.0_f64, |a, &b| a.max(b))
        .log10()
        .ceil()
        .max(ymin + 1.0);
    let px = |n: f64| L + (n.log10() - x0) / (x1 - x0) * (W - L - R);
    let py = |v: f64| T + (ymax - v.log10()) / (ymax - ymin) * (H - T - B);
    let mut s = String::new();
    let _ = writeln!(s, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{W}\" height=\"{H}\" viewBox=\"0 0 {W} {H}\" font-family=\"sans-serif\" font-size=\"12\">");
    let _ = writeln!(s, "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>");
    let _ = writeln!(s, "<text x=\"{}\" y=\"18\" text-anchor=\"middle\" font-size=\"14\">Sextic α-B curve, 2D f64: cost per point against N</text>", (W - R + L) / 2.0);
    for e in (x0 as i32)..=(x1 as i32) {
        let x = px(10f64.powi(e));
        let _ = writeln!(s, "<line x1=\"{x:.1}\" y1=\"{T}\" x2=\"{x:.1}\" y2=\"{:.1}\" stroke=\"#ddd\"/><text x=\"{x:.1}\" y=\"{:.1}\" text-anchor=\"middle\">10<tspan dy=\"-5\" font-size=\"9\">{e}</tspan></text>", H - B, H - B + 18.0);
    }
    for e in (ymin as i32)..=(ymax as i32) {
        let y = py(10f64.powi(e));
        let _ = writeln!(s, "<line x1=\"{L}\" y1=\"{y:.1}\" x2=\"{:.1}\" y2=\"{y:.1}\" stroke=\"#ddd\"/><text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"end\">10<tspan dy=\"-5\" font-size=\"9\">{e}</tspan></text>", W - R, L - 6.0, y + 4.0);
    }
    let _ = writeln!(
        s,
        "<text x=\"{:.1}\" y=\"{:.1}\" text-anchor=\"middle\">N (parameters per call)</text>",
        (W - R + L) / 2.0,
        H - 12.0
    );
    let _ = writeln!(s, "<text transform=\"translate(18 {:.1}) rotate(-90)\" text-anchor=\"middle\">ns per point (median)</text>", (H - B + T) / 2.0);
    let mut legend_y = T + 10.0;
    for ((m, label), color) in METHODS.iter().zip(colors) {
        let pts: Vec<(f64, f64)> = table
            .iter()
            .filter(|((name, _), _)| name == m)
            .map(|((_, n), v)| (px(*n as f64), py(v[0].max(1e-3))))
            .collect();
        if pts.is_empty() {
            continue;
        }
        let path: Vec<String> = pts.iter().map(|(x, y)| format!("{x:.1},{y:.1}")).collect();
        let _ = writeln!(
            s,
            "<polyline fill=\"none\" stroke=\"{color}\" stroke-width=\"2\" points=\"{}\"/>",
            path.join(" ")
        );
        for (x, y) in &pts {
            let _ = writeln!(
                s,
                "<circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"3\" fill=\"{color}\"/>"
            );
        }
        let lx = W - R + 15.0;
        let _ = writeln!(s, "<line x1=\"{lx}\" y1=\"{legend_y}\" x2=\"{}\" y2=\"{legend_y}\" stroke=\"{color}\" stroke-width=\"2\"/><text x=\"{}\" y=\"{}\">{label}</text>", lx + 20.0, lx + 26.0, legend_y + 4.0);
        legend_y += 20.0;
    }
    let _ = writeln!(s, "</svg>");
    s
}
