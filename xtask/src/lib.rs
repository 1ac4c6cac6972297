//! Project automation for `ballcurve`, run as `cargo xtask <command>`.
//!
//! * `cargo xtask test [--quick] [--list] [--only NAMES] [--skip NAMES] [--no-install]` —
//!   installs what is missing, then runs every check (see [`steps`]).
//! * `cargo xtask demo [--port N] [--no-build] [--build-only]` — writes the figures, assembles
//!   `target/demo/` and serves it on `http://127.0.0.1:N/` (default 8000).
//! * `cargo xtask figures` — writes the paper's figures to `target/figures/`.
//! * `cargo xtask serve [--dir DIR] [--port N]` — serves a directory (port 0 = any free port;
//!   the first line printed is `Serving DIR at URL`).
//!
//! Dependencies: the core crate (figures), `ballcurve-exact` (the accuracy study's exact
//! reference), `lexopt` (the command line), `tiny_http` and `percent-encoding` (`serve`);
//! few and small, because CI builds the xtask from scratch. The library half exists so that
//! tests (and other tools) can reach the pieces, e.g. [`serve::Server`].

pub mod accuracy;
pub mod accuracy_compensated;
pub mod bench_compare;
pub mod cli;
pub mod cmd;
pub mod demo;
pub mod figures;
pub mod runner;
pub mod serve;
pub mod steps;

use std::path::PathBuf;
use std::process::ExitCode;

/// The error type of every xtask operation: a message for the user.
pub type Error = Box<dyn std::error::Error>;
/// `Result` with the xtask [`Error`].
pub type Result<T = ()> = std::result::Result<T, Error>;

/// The help text.
pub const USAGE: &str = "\
usage: cargo xtask <command> [options]

commands:
  test      install what is missing, then run every check (fmt, clippy, tests, no_std, ...)
              --quick        skip installs and slow steps
              --no-install   skip the install steps only
              --list         list the steps and exit
              --only A,B     run only these steps (repeatable)
              --skip A,B     skip these steps (repeatable)
  demo      write the figures, assemble target/demo/ and serve it
              --port N       port on 127.0.0.1 (default 8000)
              --no-build     serve target/demo/ as it is
              --build-only   write the figures, assemble target/demo/ and exit
  figures   write the paper's figures to target/figures/
  serve     serve a directory over HTTP on 127.0.0.1
              --dir DIR      directory (default target/demo)
              --port N       port (default 8000; 0 = any free port)
  bench-compare  measure eval_many, wasm and the peers (Python bezier, bezier-js) in one run
              --quick, --reps N, --sizes A,B, --no-python, --no-node, --no-wasm,
              --svg PATH, --strict (fail when a target is missed)
  accuracy  measure every evaluation path against exact arithmetic; writes ACCURACY.md
  help      print this message
";

/// The repository root (the parent of the xtask crate).
pub fn repo_root() -> PathBuf {
    let manifest_dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    manifest_dir
        .parent()
        .map(PathBuf::from)
        .unwrap_or(manifest_dir)
}

/// Runs the command line `args` (without the program name); the process exit code.
pub fn main_with_args(args: impl IntoIterator<Item = String>) -> ExitCode {
    cmd::ensure_cargo_bin_on_path();
    let root = repo_root();
    let result = match cli::parse(args) {
        Ok(cli::Command::Help) => {
            print!("{USAGE}");
            Ok(())
        }
        Ok(cli::Command::Test(opts)) => runner::run(&root, &steps::all(), &opts),
        Ok(cli::Command::Demo(opts)) => demo::run(&root, &opts),
        Ok(cli::Command::Figures) => figures::generate(&root).map(|_| ()),
        Ok(cli::Command::BenchCompare(args)) => bench_compare::run(&args).map_err(Into::into),
        Ok(cli::Command::Accuracy(args)) => accuracy::run(&args).map_err(Into::into),
        Ok(cli::Command::Serve { dir, port }) => {
            let dir = dir.unwrap_or_else(|| root.join("target").join("demo"));
            serve::serve_dir(&dir, port)
        }
        Err(e) => {
            eprint!("{USAGE}");
            Err(e)
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: error: {e}");
            ExitCode::FAILURE
        }
    }
}
