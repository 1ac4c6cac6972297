//! `cargo xtask demo [--port N] [--build-only]`: writes the paper's figures, builds the npm
//! package if needed, assembles `target/demo/` and serves it on `http://127.0.0.1:N/`.
//!
//! `target/demo/` is
//! - the page: every file of `demo/` except its test harness and notes (`test/`,
//!   `node_modules/`, `package.json`, `package-lock.json`, `README.md`);
//! - `pkg/web/`: the web build (ES module + `init`) of the npm package `wasm/pkg/`, built by
//!   `npm ci && npm run build` in `wasm/` when it is missing or older than the Rust sources;
//!   the page imports `./pkg/web/ballcurve.js`;
//! - `figures/`: `fig1.svg … fig6.svg` from [`crate::figures`].
//!
//! `--build-only` assembles and exits (what `cargo xtask test` runs before the browser test
//! `node --test demo/test/`); `--port 0` picks any free port.

use std::path::{Path, PathBuf};
use std::time::SystemTime;

use crate::cli::DemoOptions;
use crate::cmd::Cmd;
use crate::{figures, serve, Result};

/// The package's web build, relative to `wasm/pkg/` and to `target/demo/pkg/`.
const WEB_BUILD: &str = "web";
/// The WebAssembly files of the web build: the main module and `ballcurve/fit` (built last by
/// `npm run build`, so its presence and age decide whether to rebuild).
const WASM_FILES: [&str; 2] = ["ballcurve_bg.wasm", "ballcurve_fit_bg.wasm"];

/// Entries of `demo/` that belong to the browser test or document it, not to the page.
const NOT_SERVED: [&str; 5] = [
    "test",
    "node_modules",
    "package.json",
    "package-lock.json",
    "README.md",
];

/// The directory the demo is served from: `target/demo/` under `root`.
pub fn demo_dir(root: &Path) -> PathBuf {
    root.join("target").join("demo")
}

/// Runs `cargo xtask demo`: builds `target/demo/` (unless `--no-build`), then serves it
/// (unless `--build-only`).
pub fn run(root: &Path, opts: &DemoOptions) -> Result {
    let dir = demo_dir(root);
    if !opts.no_build {
        build(root)?;
    }
    if opts.build_only {
        println!("demo: assembled {}", dir.display());
        return Ok(());
    }
    serve::serve_dir(&dir, opts.port)
}

/// Writes the figures, builds the npm package if needed and assembles `target/demo/`.
pub fn build(root: &Path) -> Result<PathBuf> {
    let figs = figures::generate(root)?;
    build_package(root)?;
    let out = demo_dir(root);
    assemble(root, &out, &figs)?;
    Ok(out)
}

/// Builds `wasm/pkg/` with npm when it is missing or older than the Rust sources.
fn build_package(root: &Path) -> Result {
    let wasm = root.join("wasm");
    let marker = wasm.join("pkg").join("web").join(WASM_FILES[1]);
    let sources = [
        root.join("src"),
        wasm.join("src"),
        root.join("Cargo.toml"),
        wasm.join("Cargo.toml"),
        wasm.join("package.json"),
    ];
    let newest_source = sources.iter().filter_map(|p| newest(p)).max();
    let built = modified(&marker);
    if matches!((built, newest_source), (Some(b), Some(s)) if b >= s) {
        return Ok(());
    }
    if !wasm.join("package.json").is_file() {
        return Err(format!(
            "{} is missing: the npm package cannot be built",
            wasm.join("package.json").display()
        )
        .into());
    }
    if !wasm.join("node_modules").is_dir() {
        let install = if wasm.join("package-lock.json").is_file() {
            "ci"
        } else {
            "install"
        };
        npm(&wasm, &[install])?;
    }
    npm(&wasm, &["run", "build"])
}

fn npm(dir: &Path, args: &[&str]) -> Result {
    Cmd::new("npm").args(args).dir(dir).run()
}

fn modified(path: &Path) -> Option<SystemTime> {
    std::fs::metadata(path).and_then(|m| m.modified()).ok()
}

/// The newest modification time of `path` or anything under it.
fn newest(path: &Path) -> Option<SystemTime> {
    let own = modified(path);
    if !path.is_dir() {
        return own;
    }
    let children = std::fs::read_dir(path).ok()?;
    children
        .filter_map(|e| e.ok())
        .filter_map(|e| newest(&e.path()))
        .chain(own)
        .max()
}

/// Assembles `out` (emptied first) from `demo/`, `wasm/pkg/` and the figures in `figs`.
pub fn assemble(root: &Path, out: &Path, figs: &Path) -> Result {
    let io = |what: &str, p: &Path, e: std::io::Error| format!("{what} {}: {e}", p.display());
    if out.exists() {
        std::fs::remove_dir_all(out).map_err(|e| io("cannot remove", out, e))?;
    }
    std::fs::create_dir_all(out).map_err(|e| io("cannot create", out, e))?;
    let page = root.join("demo");
    if !page.join("index.html").is_file() {
        return Err(format!("{} is missing", page.join("index.html").display()).into());
    }
    copy_dir(&page, out, &NOT_SERVED)?;
    let pkg = root.join("wasm").join("pkg").join(WEB_BUILD);
    for file in WASM_FILES {
        if !pkg.join(file).is_file() {
            return Err(format!(
                "{} is missing (run `npm run build` in wasm/)",
                pkg.join(file).display()
            )
            .into());
        }
    }
    copy_dir(&pkg, &out.join("pkg").join(WEB_BUILD), &[])?;
    copy_dir(figs, &out.join("figures"), &[])
}

/// Copies the tree `from` into `to`, leaving out the top-level entries named in `skip`.
fn copy_dir(from: &Path, to: &Path, skip: &[&str]) -> Result {
    let io = |what: &str, p: &Path, e: std::io::Error| format!("{what} {}: {e}", p.display());
    std::fs::create_dir_all(to).map_err(|e| io("cannot create", to, e))?;
    let entries = std::fs::read_dir(from).map_err(|e| io("cannot read", from, e))?;
    for entry in entries {
        let entry = entry.map_err(|e| io("cannot read", from, e))?;
        let name = entry.file_name();
        if skip.iter().any(|s| name == *s) {
            continue;
        }
        let src = entry.path();
        let dst = to.join(&name);
        if src.is_dir() {
            copy_dir(&src, &dst, &[])?;
        } else {
            std::fs::copy(&src, &dst).map_err(|e| io("cannot copy", &src, e))?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn assemble_leaves_out_the_test_harness() {
        let base = std::env::temp_dir().join(format!("xtask-demo-asm-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&base);
        let mk = |rel: &str| {
            let p = base.join(rel);
            std::fs::create_dir_all(p.parent().unwrap()).unwrap();
            std::fs::write(p, rel).unwrap();
        };
        mk("demo/index.html");
        mk("demo/demo.js");
        mk("demo/test/demo.test.mjs");
        mk("demo/package.json");
        mk("demo/README.md");
        mk("demo/node_modules/x/index.js");
        mk("wasm/pkg/web/ballcurve.js");
        mk("wasm/pkg/web/ballcurve_bg.wasm");
        mk("wasm/pkg/web/ballcurve_fit.js");
        mk("wasm/pkg/web/ballcurve_fit_bg.wasm");
        mk("wasm/pkg/cjs/ballcurve.js");
        mk("figs/fig1.svg");
        mk("out/stale.txt");
        let out = base.join("out");
        assemble(&base, &out, &base.join("figs")).unwrap();
        assert!(out.join("index.html").is_file());
        assert!(out.join("demo.js").is_file());
        assert!(out.join("pkg/web/ballcurve.js").is_file());
        assert!(out.join("pkg/web/ballcurve_bg.wasm").is_file());
        assert!(out.join("pkg/web/ballcurve_fit_bg.wasm").is_file());
        assert!(out.join("figures/fig1.svg").is_file());
        for gone in [
            "test",
            "package.json",
            "README.md",
            "node_modules",
            "pkg/cjs",
            "stale.txt",
        ] {
            assert!(!out.join(gone).exists(), "{gone} should not be served");
        }
        std::fs::remove_dir_all(&base).unwrap();
    }
}
