//! `cargo xtask demo`: write the figures, assemble `target/demo/`, serve it.
//!
//! The assembler here is a stand-in until the demo builder (issue 5) lands: it copies
//! `demo/` (if present) and the npm package `wasm/pkg/` (if built) into `target/demo/`,
//! the figures into `target/demo/figures/`, and writes a placeholder `index.html` when
//! there is none.

use std::path::{Path, PathBuf};

use crate::cli::DemoOptions;
use crate::{figures, serve, Result};

/// The directory the demo is served from: `target/demo/` under the repository root.
pub fn demo_dir(root: &Path) -> PathBuf {
    root.join("target").join("demo")
}

/// Runs `cargo xtask demo`.
pub fn run(root: &Path, opts: &DemoOptions) -> Result {
    let out = demo_dir(root);
    if !opts.no_build {
        let figs = figures::generate(root)?;
        assemble(root, &out, &figs)?;
    }
    serve::serve_dir(&out, opts.port)
}

/// Assembles the served directory `out` from `demo/`, `wasm/pkg/` and the figures.
pub fn assemble(root: &Path, out: &Path, figures: &Path) -> Result {
    if out.exists() {
        std::fs::remove_dir_all(out)?;
    }
    std::fs::create_dir_all(out)?;
    copy_dir(&root.join("demo"), out)?;
    copy_dir(&root.join("wasm").join("pkg"), &out.join("pkg"))?;
    copy_dir(figures, &out.join("figures"))?;
    let index = out.join("index.html");
    if !index.exists() {
        std::fs::write(&index, PLACEHOLDER)?;
    }
    Ok(())
}

/// Copies the tree `from` into `to` (nothing if `from` does not exist).
fn copy_dir(from: &Path, to: &Path) -> Result {
    if !from.is_dir() {
        return Ok(());
    }
    std::fs::create_dir_all(to)?;
    for entry in std::fs::read_dir(from)? {
        let entry = entry?;
        let target = to.join(entry.file_name());
        if entry.file_type()?.is_dir() {
            copy_dir(&entry.path(), &target)?;
        } else {
            std::fs::copy(entry.path(), &target)?;
        }
    }
    Ok(())
}

const PLACEHOLDER: &str = "<!doctype html>
<html lang=\"en\">
<head>
<meta charset=\"utf-8\">
<title>ballcurve demo</title>
<link rel=\"icon\" href=\"data:,\">
</head>
<body>
<h1>ballcurve</h1>
<p>The interactive demo is not built yet. Figures, when generated, are under
<a href=\"figures/\">figures/</a>.</p>
</body>
</html>
";

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn assemble_copies_and_writes_placeholder() {
        let base = std::env::temp_dir().join(format!("xtask-demo-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&base);
        std::fs::create_dir_all(base.join("demo/js")).unwrap();
        std::fs::write(base.join("demo/js/app.js"), "x").unwrap();
        let figs = base.join("figs");
        std::fs::create_dir_all(&figs).unwrap();
        std::fs::write(figs.join("fig1.svg"), "<svg/>").unwrap();
        let out = base.join("out");
        std::fs::create_dir_all(&out).unwrap();
        std::fs::write(out.join("stale.txt"), "old").unwrap();

        assemble(&base, &out, &figs).unwrap();
        assert_eq!(std::fs::read_to_string(out.join("js/app.js")).unwrap(), "x");
        assert!(out.join("figures/fig1.svg").is_file());
        assert!(out.join("index.html").is_file());
        assert!(!out.join("stale.txt").exists());
        assert!(!out.join("pkg").exists());
        std::fs::remove_dir_all(&base).unwrap();
    }
}
