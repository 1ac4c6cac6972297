//! The steps of `cargo xtask test`, in the order they run.
//!
//! **To add a step**, push it in [`all`] at the right place:
//!
//! ```
//! use xtask::cmd::Cmd;
//! use xtask::runner::{Gate, Step};
//!
//! let step = Step::check("my-check", |ctx| {
//!     Cmd::cargo().args(["test", "-p", "foo"]).dir(&ctx.root).run()
//! })
//! .when(|ctx| Gate::when(ctx.exists("foo/Cargo.toml"), "no foo/ crate yet"))
//! .slow(); // optional: `--quick` skips it
//! # let _ = step;
//! ```
//!
//! A step that tests something another part of the project adds (a directory, a script in a
//! `package.json`, a dev-dependency) must be gated on it with `.when(...)`, so that it is
//! skipped, not failed, until that part lands. Install steps (`Step::install`) must check
//! before installing, so that a second run is fast.

use std::path::Path;

use crate::cmd::{self, Cmd};
use crate::runner::{Ctx, Gate, Step};
use crate::Result;

/// The wasm-bindgen version the CLI and the wasm crate are pinned to.
pub const WASM_BINDGEN_VERSION: &str = "0.2.130";
/// Rust targets the checks build for.
pub const RUST_TARGETS: [&str; 2] = ["wasm32-unknown-unknown", "x86_64-unknown-none"];
/// Directories with a `package.json` whose npm dependencies, `build` and `test` scripts are
/// installed and run (in this order) when the `package.json` exists. `bench`'s test is the
/// geometry comparison's quick set against the built `wasm/pkg` (every result of ours within
/// its tolerance of the 40-digit reference; timings printed, not judged).
pub const NPM_DIRS: [&str; 3] = ["wasm", "demo", "bench"];
/// The consumer apps of the npm package (its own `package.json` and lockfile): installed with
/// the other npm directories, tested after the package is built.
pub const CONSUMER_DIR: &str = "wasm/consumer";
/// Executions per fuzz target in the smoke run.
pub const FUZZ_SMOKE_RUNS: u32 = 20_000;

/// The no_std target the MSRV toolchain also builds for.
const MSRV_NO_STD_TARGET: &str = "x86_64-unknown-none";

const CHROMIUM: &str = "/usr/bin/chromium";
const CHROMEDRIVER: &str = "/usr/bin/chromedriver";

/// Every step, installs first.
pub fn all() -> Vec<Step> {
    let mut steps = vec![
        // ---- installs (skipped by --quick / --no-install) ----
        Step::install("rustup", |_| install_rustup_parts()),
        Step::install("wasm-bindgen-cli", |_| install_wasm_bindgen()),
        Step::install("chromium", |_| install_chromium()),
        Step::install("rust-msrv", install_msrv_toolchain).when(has_msrv),
        Step::install("cargo-fuzz", |_| install_cargo_fuzz()).when(has_fuzz),
    ];
    for dir in NPM_DIRS.into_iter().chain([CONSUMER_DIR]) {
        steps.push(
            Step::install(format!("npm-install:{dir}"), move |ctx| {
                npm_install(&ctx.path(dir))
            })
            .when(move |ctx| has_package_json(ctx, dir)),
        );
    }
    steps.extend([
        // ---- the core checks ----
        Step::check("fmt", |ctx| cargo(ctx, "fmt --all --check")),
        Step::check("clippy", |ctx| {
            cargo(
                ctx,
                "clippy --workspace --all-targets --all-features -- -D warnings",
            )
        }),
        Step::check("test", |ctx| cargo(ctx, "test --workspace")),
        // The feature-gated integrations (issue 14): tests/approx.rs, tests/serde.rs (their
        // `required-features` leave them out of the plain `test`) and the modules' doc tests.
        Step::check("test:features", |ctx| {
            // `compact` too (the npm package's geometry: one array capacity for every degree),
            // with the exact root-finder references of geometry_roots.
            let features = "-p ballcurve --features approx,serde,kurbo,compact";
            cargo(
                ctx,
                &format!(
                    "test {features} --test approx --test serde --test kurbo --test geometry_roots"
                ),
            )?;
            cargo(
                ctx,
                &format!("test {features} --doc -- interop ReadmeDoctests"),
            )
        })
        .when(has_interop_tests),
        Step::check("no_std:wasm32", |ctx| {
            no_std_build(ctx, "wasm32-unknown-unknown")
        }),
        Step::check("no_std:x86_64-none", |ctx| {
            no_std_build(ctx, "x86_64-unknown-none")
        }),
        // ---- the published crate (issue 14) ----
        // rustdoc with every feature, warnings denied (what docs.rs builds).
        Step::check("doc", |ctx| {
            Cmd::cargo()
                .env("RUSTDOCFLAGS", "-D warnings")
                .args(["doc", "-p", "ballcurve", "--no-deps", "--all-features"])
                .dir(&ctx.root)
                .run()
        }),
        // The stated `rust-version`: the core (default features) and its no_std build with
        // that toolchain, in a target directory of its own.
        Step::check("msrv", msrv_build).when(has_msrv),
        // `cargo package` builds the packaged crate (only what `include` lists) on its own;
        // `package-test` runs the tests shipped in it, outside the workspace.
        Step::check("package", |ctx| {
            cargo(ctx, "package -p ballcurve --allow-dirty")
        }),
        Step::check("package-test", package_test).slow(),
        Step::check("bench-build", |ctx| {
            cargo(ctx, "bench -p ballcurve --no-run")
        })
        .when(has_benches),
        // ---- the wasm wrapper (issue 4) ----
        // wasm/tests/node.rs runs in Node, wasm/tests/browser.rs (run_in_browser) in
        // headless Chromium through chromedriver: one cargo call covers both.
        Step::check("wasm-bindgen-test", wasm_bindgen_test).when(has_wasm_bindgen_tests),
    ]);
    // ---- npm packages: `npm run build` then `npm test` (issues 4, 5, 7) ----
    for dir in NPM_DIRS {
        steps.push(
            Step::check(format!("npm-build:{dir}"), move |ctx| {
                npm(ctx, dir, "run build")
            })
            .when(move |ctx| has_npm_script(ctx, dir, "build")),
        );
        steps.push(
            Step::check(format!("npm-test:{dir}"), move |ctx| npm(ctx, dir, "test"))
                .when(move |ctx| has_npm_script(ctx, dir, "test")),
        );
    }
    // ---- Rust → JSON → the npm package → JSON → Rust, bit for bit (issue 14) ----
    steps.push(Step::check("json-roundtrip", json_roundtrip).when(has_json_roundtrip));
    // ---- the npm package as a new user meets it (issue 14): its packed tarball in a Vite
    // production build loaded in headless Chromium, and under `tsc --strict` ----
    for (name, script) in [("consumer-vite", "test:vite"), ("consumer-tsc", "test:tsc")] {
        steps.push(
            Step::check(name, move |ctx| {
                npm(ctx, CONSUMER_DIR, &format!("run {script}"))
            })
            .when(move |ctx| has_npm_script(ctx, CONSUMER_DIR, script)),
        );
    }
    steps.extend([
        // ---- slow smoke runs (issues 6, 7) ----
        Step::check("bench-smoke", |ctx| {
            // Criterion's `--test`: run every benchmark once, without measuring.
            cargo(ctx, "bench -p ballcurve --benches -- --test")
        })
        .when(has_benches)
        .slow(),
        Step::check("fuzz-smoke", fuzz_smoke).when(has_fuzz).slow(),
    ]);
    steps
}

// ---------------------------------------------------------------- gates

fn has_benches(ctx: &Ctx) -> Gate {
    let any_rs = std::fs::read_dir(ctx.path("benches"))
        .map(|dir| {
            dir.filter_map(|e| e.ok())
                .any(|e| e.path().extension().is_some_and(|x| x == "rs"))
        })
        .unwrap_or(false);
    Gate::when(any_rs, "no benches/*.rs yet")
}

fn has_fuzz(ctx: &Ctx) -> Gate {
    Gate::when(ctx.exists("fuzz/Cargo.toml"), "no fuzz/Cargo.toml yet")
}

fn has_wasm_bindgen_tests(ctx: &Ctx) -> Gate {
    let deps = ctx
        .read("wasm/Cargo.toml")
        .is_some_and(|t| t.contains("wasm-bindgen-test"));
    Gate::when(
        deps,
        "wasm/Cargo.toml has no wasm-bindgen-test dev-dependency yet",
    )
}

fn has_interop_tests(ctx: &Ctx) -> Gate {
    Gate::when(
        ctx.exists("tests/approx.rs")
            && ctx.exists("tests/serde.rs")
            && ctx.exists("tests/kurbo.rs"),
        "no tests/approx.rs, tests/serde.rs, tests/kurbo.rs yet",
    )
}

fn has_json_roundtrip(ctx: &Ctx) -> Gate {
    if !ctx.exists(JSON_ROUNDTRIP[0]) || !ctx.exists(JSON_ROUNDTRIP[1]) {
        return Gate::Skip(format!("no {} yet", JSON_ROUNDTRIP.join(", ")));
    }
    Gate::when(
        ctx.exists("wasm/pkg/node.js"),
        "no wasm/pkg/node.js (npm-build:wasm did not run)",
    )
}

fn has_msrv(ctx: &Ctx) -> Gate {
    Gate::when(
        ctx.read("Cargo.toml")
            .and_then(|m| rust_version(&m))
            .is_some(),
        "no rust-version in Cargo.toml",
    )
}

fn has_package_json(ctx: &Ctx, dir: &str) -> Gate {
    Gate::when(
        ctx.exists(Path::new(dir).join("package.json")),
        format!("no {dir}/package.json yet"),
    )
}

fn has_npm_script(ctx: &Ctx, dir: &str, script: &str) -> Gate {
    let json = ctx.read(Path::new(dir).join("package.json"));
    Gate::when(
        json.is_some_and(|j| npm_script_defined(&j, script)),
        format!("no \"{script}\" script in {dir}/package.json yet"),
    )
}

// ---------------------------------------------------------------- installs

fn install_rustup_parts() -> Result {
    let installed = Cmd::new("rustup")
        .args(["target", "list", "--installed"])
        .read()
        .unwrap_or_default();
    let missing: Vec<&str> = RUST_TARGETS
        .into_iter()
        .filter(|t| !installed.lines().any(|l| l.trim() == *t))
        .collect();
    if missing.is_empty() {
        println!("targets {} already installed", RUST_TARGETS.join(", "));
    } else {
        Cmd::new("rustup")
            .args(["target", "add"])
            .args(&missing)
            .run()?;
    }
    let mut components = Vec::new();
    if Cmd::cargo().args(["fmt", "--version"]).read().is_none() {
        components.push("rustfmt");
    }
    if Cmd::cargo().args(["clippy", "--version"]).read().is_none() {
        components.push("clippy");
    }
    if components.is_empty() {
        println!("rustfmt and clippy already installed");
        Ok(())
    } else {
        Cmd::new("rustup")
            .args(["component", "add"])
            .args(&components)
            .run()
    }
}

fn install_wasm_bindgen() -> Result {
    let want = format!("wasm-bindgen {WASM_BINDGEN_VERSION}");
    let have = Cmd::new("wasm-bindgen").arg("--version").read();
    if have.as_deref().map(str::trim) == Some(want.as_str()) {
        println!("{want} already installed");
        return Ok(());
    }
    // No `--locked`: the registry here lacks one locked dependency version (TOOLCHAIN.md).
    Cmd::cargo()
        .args([
            "install",
            "wasm-bindgen-cli",
            "--version",
            WASM_BINDGEN_VERSION,
        ])
        .run()
}

fn install_chromium() -> Result {
    if Path::new(CHROMIUM).exists() && Path::new(CHROMEDRIVER).exists() {
        println!("{CHROMIUM} and {CHROMEDRIVER} already installed");
        return Ok(());
    }
    let apt = |args: &[&str]| {
        let c = if cmd::is_root() {
            Cmd::new("apt-get")
        } else {
            Cmd::new("sudo").args(["-n", "apt-get"])
        };
        c.env("DEBIAN_FRONTEND", "noninteractive").args(args).run()
    };
    apt(&["update"])?;
    apt(&[
        "install",
        "-y",
        "--no-install-recommends",
        "chromium",
        "chromium-driver",
    ])
}

/// The toolchain of the stated `rust-version` (minimal profile) with the no_std target.
fn install_msrv_toolchain(ctx: &Ctx) -> Result {
    let version = msrv(ctx)?;
    let toolchains = Cmd::new("rustup")
        .args(["toolchain", "list"])
        .read()
        .unwrap_or_default();
    let installed = toolchains
        .lines()
        .any(|l| l.starts_with(&format!("{version}-")));
    let targets = Cmd::new("rustup")
        .args(["target", "list", "--installed", "--toolchain", &version])
        .read()
        .unwrap_or_default();
    if installed && targets.lines().any(|l| l.trim() == MSRV_NO_STD_TARGET) {
        println!("Rust {version} (with {MSRV_NO_STD_TARGET}) already installed");
        return Ok(());
    }
    Cmd::new("rustup")
        .args(["toolchain", "install", &version, "--profile", "minimal"])
        .args(["--target", MSRV_NO_STD_TARGET])
        .run()
}

fn install_cargo_fuzz() -> Result {
    if Cmd::cargo().args(["fuzz", "--version"]).read().is_some() {
        println!("cargo-fuzz already installed");
        return Ok(());
    }
    Cmd::cargo().args(["install", "cargo-fuzz"]).run()
}

/// `npm ci` (with a lock file) or `npm install`, unless `node_modules` is newer than both
/// `package.json` and the lock file.
fn npm_install(dir: &Path) -> Result {
    let mtime = |p: &Path| std::fs::metadata(p).and_then(|m| m.modified()).ok();
    let lock = dir.join("package-lock.json");
    let installed = mtime(&dir.join("node_modules/.package-lock.json"));
    let inputs = [mtime(&dir.join("package.json")), mtime(&lock)];
    if installed.is_some_and(|i| inputs.iter().flatten().all(|t| *t <= i)) {
        println!("{}/node_modules is up to date", dir.display());
        return Ok(());
    }
    let verb = if lock.exists() { "ci" } else { "install" };
    Cmd::new("npm")
        .args([verb, "--no-audit", "--no-fund"])
        .dir(dir)
        .run()
}

// ---------------------------------------------------------------- checks

/// `cargo ARGS` in the repository root; `args` is split on whitespace.
fn cargo(ctx: &Ctx, args: &str) -> Result {
    Cmd::cargo()
        .args(args.split_whitespace())
        .dir(&ctx.root)
        .run()
}

/// The no_std build of the core for `target`.
fn no_std_build(ctx: &Ctx, target: &str) -> Result {
    let features = "--no-default-features --features libm";
    cargo(
        ctx,
        &format!("build -p ballcurve {features} --target {target}"),
    )
}

/// The `rust-version` of the workspace manifest.
fn msrv(ctx: &Ctx) -> Result<String> {
    ctx.read("Cargo.toml")
        .and_then(|m| rust_version(&m))
        .ok_or_else(|| "no rust-version in Cargo.toml".into())
}

/// `cargo build -p ballcurve` (default features: the features other issues add stay out of
/// the MSRV promise unless they build) and the no_std build, with the `rust-version`
/// toolchain.
fn msrv_build(ctx: &Ctx) -> Result {
    let version = msrv(ctx)?;
    let target_dir = ctx.path("target").join("msrv");
    let build = |extra: &[&str]| {
        Cmd::new("rustup")
            .args(["run", &version, "cargo", "build", "-p", "ballcurve"])
            .args(extra)
            .env("CARGO_TARGET_DIR", &target_dir)
            .dir(&ctx.root)
            .run()
    };
    build(&[])?;
    build(&[
        "--no-default-features",
        "--features",
        "libm",
        "--target",
        MSRV_NO_STD_TARGET,
    ])
}

/// Unpacks the `.crate` that the `package` step wrote into a temporary directory outside the
/// workspace and runs `cargo test` there: the shipped tests and doc tests, on the shipped
/// files only. Shares the workspace's target directory (its dependencies are built already).
fn package_test(ctx: &Ctx) -> Result {
    let manifest = ctx.read("Cargo.toml").unwrap_or_default();
    let version = workspace_version(&manifest).ok_or("no version in Cargo.toml")?;
    let name = format!("ballcurve-{version}");
    let krate = ctx
        .path("target")
        .join("package")
        .join(format!("{name}.crate"));
    if !krate.exists() {
        cargo(ctx, "package -p ballcurve --allow-dirty --no-verify")?;
    }
    let dir = std::env::temp_dir().join(format!("ballcurve-package-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir)?;
    let result = Cmd::new("tar")
        .arg("-xzf")
        .arg(&krate)
        .dir(&dir)
        .run()
        .and_then(|()| {
            Cmd::cargo()
                .args(["test", "--locked"])
                .env("CARGO_TARGET_DIR", ctx.path("target"))
                .dir(dir.join(&name))
                .run()
        });
    let _ = std::fs::remove_dir_all(&dir);
    result
}

/// `npm ARGS` in `root/dir`; `args` is split on whitespace.
fn npm(ctx: &Ctx, dir: &str, args: &str) -> Result {
    Cmd::new("npm")
        .args(args.split_whitespace())
        .dir(ctx.path(dir))
        .run()
}

/// `cargo test` of the wasm crate on wasm32 through `wasm-bindgen-test-runner`. Test binaries
/// without `wasm_bindgen_test_configure!(run_in_browser)` run in Node, those with it in headless
/// Chromium (driven by chromedriver).
fn wasm_bindgen_test(ctx: &Ctx) -> Result {
    let manifest = ctx.read("wasm/Cargo.toml").unwrap_or_default();
    let name = package_name(&manifest).ok_or("wasm/Cargo.toml has no [package] name")?;
    Cmd::cargo()
        .env(
            "CARGO_TARGET_WASM32_UNKNOWN_UNKNOWN_RUNNER",
            "wasm-bindgen-test-runner",
        )
        .env("CHROMEDRIVER", CHROMEDRIVER)
        .args(["test", "-p", &name, "--target", "wasm32-unknown-unknown"])
        .dir(&ctx.root)
        .run()
}

/// The two halves of the JSON round trip: the Rust example and the Node script.
const JSON_ROUNDTRIP: [&str; 2] = ["examples/json_curves.rs", "wasm/scripts/json-roundtrip.mjs"];

/// Rust writes a fixed set of curves as JSON (serde), the npm package reads each with
/// `fromJSON` and writes them back with `JSON.stringify` (`toJSON`), Rust reads that and
/// compares every coordinate and parameter bit for bit; files in `target/json-roundtrip/`.
fn json_roundtrip(ctx: &Ctx) -> Result {
    let dir = ctx.root.join("target").join("json-roundtrip");
    std::fs::create_dir_all(&dir)?;
    let (rust, js) = (dir.join("rust.json"), dir.join("js.json"));
    let _ = std::fs::remove_file(&js);
    let example = |mode: &str, file: &Path| {
        Cmd::cargo()
            .args(["run", "-q", "-p", "ballcurve", "--features", "serde"])
            .args(["--example", "json_curves", "--", mode])
            .arg(file)
            .dir(&ctx.root)
            .run()
    };
    example("write", &rust)?;
    Cmd::new("node")
        .arg(ctx.path(JSON_ROUNDTRIP[1]))
        .args([&rust, &js])
        .dir(&ctx.root)
        .run()?;
    example("check", &js)
}

/// `rustup run nightly cargo …`: cargo-fuzz needs the nightly toolchain. (`$CARGO` is the
/// stable toolchain's own binary, which does not understand `+nightly`.)
fn nightly_cargo() -> Cmd {
    Cmd::new("rustup").args(["run", "nightly", "cargo"])
}

/// A short fixed-seed run of every fuzz target (`cargo +nightly fuzz list`), each from an empty
/// corpus under `target/fuzz-smoke/` so that the run does not depend on what earlier local
/// fuzzing left in `fuzz/corpus`.
fn fuzz_smoke(ctx: &Ctx) -> Result {
    let list = nightly_cargo()
        .args(["fuzz", "list"])
        .dir(&ctx.root)
        .read()
        .ok_or("`cargo +nightly fuzz list` failed")?;
    let runs = format!("-runs={FUZZ_SMOKE_RUNS}");
    for target in list.lines().map(str::trim).filter(|t| !t.is_empty()) {
        let corpus = ctx.root.join("target").join("fuzz-smoke").join(target);
        let _ = std::fs::remove_dir_all(&corpus);
        std::fs::create_dir_all(&corpus)?;
        let corpus = corpus.to_string_lossy().into_owned();
        nightly_cargo()
            .args(["fuzz", "run", target, &corpus, "--", &runs, "-seed=1"])
            .dir(&ctx.root)
            .run()?;
    }
    Ok(())
}

// ---------------------------------------------------------------- tiny parsers

/// The string value of `key = "…"` in the first of `tables` (e.g. `"[package]"`) of a Cargo
/// manifest that sets it.
fn manifest_value(manifest: &str, tables: &[&str], key: &str) -> Option<String> {
    let mut found: Vec<(usize, String)> = Vec::new();
    let mut table = None;
    for line in manifest.lines().map(str::trim) {
        if line.starts_with('[') {
            table = tables.iter().position(|t| *t == line);
        } else if let (Some(rank), Some((k, v))) = (table, line.split_once('=')) {
            let v = v.trim();
            if k.trim() == key && v.starts_with('"') {
                found.push((rank, v.trim_matches('"').to_string()));
            }
        }
    }
    found
        .into_iter()
        .min_by_key(|(rank, _)| *rank)
        .map(|(_, v)| v)
}

/// The `name` in the `[package]` table of a Cargo manifest.
pub fn package_name(manifest: &str) -> Option<String> {
    manifest_value(manifest, &["[package]"], "name")
}

/// The `rust-version` of a Cargo manifest (workspace-wide or the package's own).
pub fn rust_version(manifest: &str) -> Option<String> {
    manifest_value(
        manifest,
        &["[workspace.package]", "[package]"],
        "rust-version",
    )
}

/// The `version` of a Cargo manifest (workspace-wide or the package's own).
pub fn workspace_version(manifest: &str) -> Option<String> {
    manifest_value(manifest, &["[workspace.package]", "[package]"], "version")
}

/// Whether the `"scripts"` object of a `package.json` has the key `script`.
pub fn npm_script_defined(package_json: &str, script: &str) -> bool {
    let Some(at) = package_json.find("\"scripts\"") else {
        return false;
    };
    let rest = &package_json[at + "\"scripts\"".len()..];
    let Some(open) = rest.find('{') else {
        return false;
    };
    // Walk the object, tracking strings and nesting; look for `"script"` as a key at depth 1.
    let body = &rest[open + 1..];
    let (mut depth, mut in_str, mut escaped, mut key_start) = (1, false, false, 0);
    let want = format!("\"{script}\"");
    for (i, c) in body.char_indices() {
        if in_str {
            match c {
                _ if escaped => escaped = false,
                '\\' => escaped = true,
                '"' => {
                    in_str = false;
                    let token = &body[key_start..=i];
                    let after = body[i + 1..].trim_start();
                    if depth == 1 && token == want && after.starts_with(':') {
                        return true;
                    }
                }
                _ => {}
            }
            continue;
        }
        match c {
            '"' => {
                in_str = true;
                key_start = i;
            }
            '{' | '[' => depth += 1,
            '}' | ']' => {
                depth -= 1;
                if depth == 0 {
                    return false;
                }
            }
            _ => {}
        }
    }
    false
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn step_names_are_unique() {
        let steps = all();
        let mut names: Vec<&str> = steps.iter().map(|s| s.name.as_str()).collect();
        names.sort_unstable();
        let len = names.len();
        names.dedup();
        assert_eq!(names.len(), len, "duplicate step names");
    }

    #[test]
    fn reads_package_name() {
        let manifest = "[workspace]\nname = \"no\"\n\n[package]\nversion = \"1\"\n\
                        name = \"ballcurve-wasm\"\n[dependencies]\nname = \"no\"\n";
        assert_eq!(package_name(manifest).as_deref(), Some("ballcurve-wasm"));
        assert_eq!(package_name("[workspace]\n"), None);
    }

    #[test]
    fn reads_rust_version_and_version() {
        let manifest = "[workspace]\nmembers = []\n[workspace.package]\nversion = \"0.3.1\"\n\
                        rust-version = \"1.85\"\n[package]\nname = \"x\"\nversion.workspace = true\n";
        assert_eq!(rust_version(manifest).as_deref(), Some("1.85"));
        assert_eq!(workspace_version(manifest).as_deref(), Some("0.3.1"));
        let own = "[package]\nname = \"x\"\nversion = \"2.0.0\"\nrust-version = \"1.70\"\n";
        assert_eq!(rust_version(own).as_deref(), Some("1.70"));
        assert_eq!(workspace_version(own).as_deref(), Some("2.0.0"));
        assert_eq!(rust_version("[package]\nname = \"x\"\n"), None);
    }

    #[test]
    fn finds_npm_scripts() {
        let json = r#"{
          "name": "ballcurve", "build": "not a script",
          "scripts": { "build": "node build.mjs", "test": "node --test", "x": "echo \"test\": {" },
          "files": ["test"]
        }"#;
        assert!(npm_script_defined(json, "build"));
        assert!(npm_script_defined(json, "test"));
        assert!(!npm_script_defined(json, "lint"));
        assert!(!npm_script_defined(r#"{"name": "a", "test": "x"}"#, "test"));
        assert!(!npm_script_defined(
            r#"{"scripts": {"pretest": "x"}, "test": 1}"#,
            "test"
        ));
    }
}
