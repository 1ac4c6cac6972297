//! `cargo xtask figures`: the paper's Figures 1–6 as SVG files in `target/figures/`.
//!
//! Placeholder: the figure generator (issue 5) replaces the body of [`generate`].

use std::path::{Path, PathBuf};

use crate::Result;

/// Where the figures go: `target/figures/` under the repository root.
pub fn figures_dir(root: &Path) -> PathBuf {
    root.join("target").join("figures")
}

/// Writes the figures and returns their directory.
pub fn generate(root: &Path) -> Result<PathBuf> {
    let dir = figures_dir(root);
    std::fs::create_dir_all(&dir)?;
    println!(
        "figures: the figure generator is not written yet (issue 5); nothing written to {}",
        dir.display()
    );
    Ok(dir)
}
