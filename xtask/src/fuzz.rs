//! The fuzz smoke run of `cargo xtask test`: every cargo-fuzz target in `fuzz/` for a fixed
//! number of executions from a fixed seed and an empty corpus, so the run is the same every
//! time. Installs cargo-fuzz when it is missing (`cargo install cargo-fuzz`, about a minute
//! on a 2-core machine); needs the nightly toolchain (`rustup toolchain install nightly`).
//!
//! The long campaigns (≥ 10⁶ executions per target) are run by hand, see ACCURACY.md:
//! `cd fuzz && cargo +nightly fuzz run <target> -- -runs=1000000 -seed=7`.

use std::path::{Path, PathBuf};
use std::process::Command;

/// The targets (`fuzz/fuzz_targets/<name>.rs`).
pub const TARGETS: [&str; 4] = ["basis", "eval", "sextic", "curve"];

/// Executions per target in the smoke run.
pub const SMOKE_RUNS: u32 = 20_000;

fn cargo() -> String {
    std::env::var("CARGO_HOME")
        .map(|h| format!("{h}/bin/cargo"))
        .ok()
        .filter(|p| Path::new(p).exists())
        .unwrap_or_else(|| "cargo".into())
}

fn has_cargo_fuzz() -> bool {
    Command::new(cargo())
        .args(["+nightly", "fuzz", "--version"])
        .output()
        .is_ok_and(|o| o.status.success())
}

/// Runs every fuzz target for [`SMOKE_RUNS`] executions with `-seed=1`; fails on the first
/// crash (a panic or a violated oracle) and names the artifact to reproduce it with.
pub fn smoke() -> Result<(), String> {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..");
    let fuzz_dir = root.join("fuzz");
    if !has_cargo_fuzz() {
        eprintln!("fuzz: cargo-fuzz not found; running `cargo install cargo-fuzz`");
        let st = Command::new(cargo())
            .args(["install", "cargo-fuzz"])
            .status()
            .map_err(|e| format!("cannot run cargo install cargo-fuzz: {e}"))?;
        if !st.success() || !has_cargo_fuzz() {
            return Err(
                "cargo-fuzz is still unavailable: it needs the nightly toolchain \
                 (`rustup toolchain install nightly`) and `cargo install cargo-fuzz`"
                    .into(),
            );
        }
    }
    for t in TARGETS {
        // A fresh corpus each time: the run depends on the seed only.
        let corpus = fuzz_dir.join("target").join("smoke-corpus").join(t);
        let _ = std::fs::remove_dir_all(&corpus);
        std::fs::create_dir_all(&corpus)
            .map_err(|e| format!("creating {}: {e}", corpus.display()))?;
        eprintln!("fuzz: {t}: {SMOKE_RUNS} runs, seed 1");
        let st = Command::new(cargo())
            .current_dir(&fuzz_dir)
            .args(["+nightly", "fuzz", "run", t])
            .arg(&corpus)
            .args([
                "--",
                &format!("-runs={SMOKE_RUNS}"),
                "-seed=1",
                "-print_final_stats=1",
            ])
            .status()
            .map_err(|e| format!("cannot run cargo fuzz: {e}"))?;
        if !st.success() {
            return Err(format!(
                "fuzz target {t} failed ({st}); the crashing input is in fuzz/artifacts/{t}/"
            ));
        }
    }
    Ok(())
}
