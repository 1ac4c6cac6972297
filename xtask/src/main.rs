//! `cargo xtask`: project automation. Commands: `figures`, `demo [--port N] [--build-only]`.

mod demo;
mod figures;
mod serve;

use std::process::ExitCode;

fn main() -> ExitCode {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let root = demo::repo_root();
    let result = match args.first().map(String::as_str) {
        Some("figures") => figures::generate(&root).map(|_| ()),
        Some("demo") => demo::run(args.get(1..).unwrap_or(&[])),
        _ => Err("usage: cargo xtask figures | demo [--port N] [--build-only]".to_string()),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("xtask: error: {e}");
            ExitCode::FAILURE
        }
    }
}
