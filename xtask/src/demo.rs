//! `cargo xtask demo [--port N] [--build-only]`: writes the paper's figures, builds the npm
//! package if needed, assembles `target/demo/` and serves it on `http://127.0.0.1:N/`.
//!
//! `target/demo/` is
//! - the page: every file of `demo/` except its test harness (`test/`, `node_modules/`,
//!   `package.json`, `package-lock.json`);
//! - `pkg/`: the npm package `wasm/pkg/` (built by `npm ci && npm run build` in `wasm/` when
//!   it is missing or older than the Rust sources); the page loads its web ES module;
//! - `figures/`: `fig1.svg … fig6.svg` from [`crate::figures`].
//!
//! `--build-only` assembles and exits (what `cargo xtask test` runs before the browser test
//! `node --test demo/test/`); `--port 0` picks any free port.

use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::SystemTime;

use crate::{figures, serve};

/// Default port of the demo server.
pub const DEFAULT_PORT: u16 = 8000;

/// Entries of `demo/` that belong to the browser test, not to the page.
const NOT_SERVED: [&str; 4] = ["test", "node_modules", "package.json", "package-lock.json"];

/// The repository root (the parent of the xtask crate).
pub fn repo_root() -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    dir.parent().map(Path::to_path_buf).unwrap_or(dir)
}

/// The directory the demo is served from: `target/demo/` under `root`.
pub fn demo_dir(root: &Path) -> PathBuf {
    root.join("target").join("demo")
}

/// Options of `cargo xtask demo`.
#[derive(Debug, PartialEq, Eq)]
pub struct Options {
    /// Port on 127.0.0.1 (0 = any free port).
    pub port: u16,
    /// Assemble `target/demo/` and exit without serving.
    pub build_only: bool,
}

/// Parses `--port N` (or `--port=N`) and `--build-only`.
pub fn parse(args: &[String]) -> Result<Options, String> {
    let mut opts = Options {
        port: DEFAULT_PORT,
        build_only: false,
    };
    let mut it = args.iter();
    while let Some(arg) = it.next() {
        let (flag, inline) = match arg.split_once('=') {
            Some((f, v)) => (f, Some(v.to_string())),
            None => (arg.as_str(), None),
        };
        match flag {
            "--port" => {
                let text = inline
                    .or_else(|| it.next().cloned())
                    .ok_or("--port needs a value")?;
                opts.port = text
                    .parse()
                    .map_err(|_| format!("--port: expected 0..=65535, got {text:?}"))?;
            }
            "--build-only" | "--no-serve" if inline.is_none() => opts.build_only = true,
            _ => return Err(format!("demo: unknown argument {arg:?}")),
        }
    }
    Ok(opts)
}

/// Runs `cargo xtask demo` with the arguments after `demo`.
pub fn run(args: &[String]) -> Result<(), String> {
    let opts = parse(args)?;
    let root = repo_root();
    let dir = build(&root)?;
    if opts.build_only {
        println!("demo: assembled {}", dir.display());
        return Ok(());
    }
    serve::serve_dir(&dir, opts.port).map_err(|e| e.to_string())
}

/// Writes the figures, builds the npm package if needed and assembles `target/demo/`.
pub fn build(root: &Path) -> Result<PathBuf, String> {
    let figs = figures::generate(root)?;
    build_package(root)?;
    let out = demo_dir(root);
    assemble(root, &out, &figs)?;
    Ok(out)
}

/// Builds `wasm/pkg/` with npm when it is missing or older than the Rust sources.
fn build_package(root: &Path) -> Result<(), String> {
    let wasm = root.join("wasm");
    let marker = wasm.join("pkg").join("package.json");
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
        ));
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

fn npm(dir: &Path, args: &[&str]) -> Result<(), String> {
    println!("demo: npm {} (in {})", args.join(" "), dir.display());
    let status = Command::new("npm")
        .args(args)
        .current_dir(dir)
        .status()
        .map_err(|e| format!("cannot run npm: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!(
            "npm {} failed in {} ({status})",
            args.join(" "),
            dir.display()
        ))
    }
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
        .filter_map(Result::ok)
        .filter_map(|e| newest(&e.path()))
        .chain(own)
        .max()
}

/// Assembles `out` (emptied first) from `demo/`, `wasm/pkg/` and the figures in `figs`.
pub fn assemble(root: &Path, out: &Path, figs: &Path) -> Result<(), String> {
    let io = |what: &str, p: &Path, e: std::io::Error| format!("{what} {}: {e}", p.display());
    if out.exists() {
        std::fs::remove_dir_all(out).map_err(|e| io("cannot remove", out, e))?;
    }
    std::fs::create_dir_all(out).map_err(|e| io("cannot create", out, e))?;
    let page = root.join("demo");
    if !page.join("index.html").is_file() {
        return Err(format!("{} is missing", page.join("index.html").display()));
    }
    copy_dir(&page, out, &NOT_SERVED)?;
    let pkg = root.join("wasm").join("pkg");
    if !pkg.is_dir() {
        return Err(format!(
            "{} is missing (run npm run build in wasm/)",
            pkg.display()
        ));
    }
    copy_dir(&pkg, &out.join("pkg"), &["node_modules"])?;
    copy_dir(figs, &out.join("figures"), &[])
}

/// Copies the tree `from` into `to`, leaving out the top-level entries named in `skip`.
fn copy_dir(from: &Path, to: &Path, skip: &[&str]) -> Result<(), String> {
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

    fn args(s: &[&str]) -> Vec<String> {
        s.iter().map(|a| a.to_string()).collect()
    }

    #[test]
    fn parses_port_and_build_only() {
        assert_eq!(
            parse(&args(&[])),
            Ok(Options {
                port: 8000,
                build_only: false
            })
        );
        assert_eq!(parse(&args(&["--port", "0"])).map(|o| o.port), Ok(0));
        assert_eq!(parse(&args(&["--port=9001"])).map(|o| o.port), Ok(9001));
        assert_eq!(
            parse(&args(&["--build-only", "--port", "7"])),
            Ok(Options {
                port: 7,
                build_only: true
            })
        );
        assert!(parse(&args(&["--port"])).is_err());
        assert!(parse(&args(&["--port", "70000"])).is_err());
        assert!(parse(&args(&["--serve"])).is_err());
    }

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
        mk("demo/node_modules/x/index.js");
        mk("wasm/pkg/web/ballcurve.js");
        mk("wasm/pkg/node_modules/y.js");
        mk("figs/fig1.svg");
        mk("out/stale.txt");
        let out = base.join("out");
        assemble(&base, &out, &base.join("figs")).unwrap();
        assert!(out.join("index.html").is_file());
        assert!(out.join("demo.js").is_file());
        assert!(out.join("pkg/web/ballcurve.js").is_file());
        assert!(out.join("figures/fig1.svg").is_file());
        for gone in [
            "test",
            "package.json",
            "node_modules",
            "pkg/node_modules",
            "stale.txt",
        ] {
            assert!(!out.join(gone).exists(), "{gone} should not be served");
        }
        std::fs::remove_dir_all(&base).unwrap();
    }
}
