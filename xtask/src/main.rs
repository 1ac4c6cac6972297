//! `cargo xtask`: see the `xtask` library for the commands.

fn main() -> std::process::ExitCode {
    xtask::main_with_args(std::env::args().skip(1))
}
