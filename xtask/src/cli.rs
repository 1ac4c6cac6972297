//! A tiny hand-written argument parser (no dependencies).

use std::path::PathBuf;

use crate::Result;

/// Default port of `cargo xtask demo` and `cargo xtask serve`.
pub const DEFAULT_PORT: u16 = 8000;

/// A parsed command line.
#[derive(Debug, PartialEq, Eq)]
pub enum Command {
    /// `cargo xtask help` (or no command, `-h`, `--help`).
    Help,
    /// `cargo xtask test …`.
    Test(TestOptions),
    /// `cargo xtask demo …`.
    Demo(DemoOptions),
    /// `cargo xtask figures`.
    Figures,
    /// `cargo xtask bench-compare …` (options parsed by [`crate::bench_compare::run`]).
    BenchCompare(Vec<String>),
    /// `cargo xtask accuracy …` (options parsed by [`crate::accuracy::run`]).
    Accuracy(Vec<String>),
    /// `cargo xtask serve [--dir DIR] [--port N]`.
    Serve {
        /// Directory to serve (default `target/demo`).
        dir: Option<PathBuf>,
        /// Port on 127.0.0.1 (0 = any free port).
        port: u16,
    },
}

/// Options of `cargo xtask test`.
#[derive(Debug, Default, PartialEq, Eq)]
pub struct TestOptions {
    /// Skip the install steps and the steps marked slow.
    pub quick: bool,
    /// Skip the install steps.
    pub no_install: bool,
    /// Print the steps and exit.
    pub list: bool,
    /// Run only the steps with these names (empty = all).
    pub only: Vec<String>,
    /// Never run the steps with these names.
    pub skip: Vec<String>,
}

/// Options of `cargo xtask demo`.
#[derive(Debug, PartialEq, Eq)]
pub struct DemoOptions {
    /// Port on 127.0.0.1.
    pub port: u16,
    /// Serve `target/demo/` as it is, without writing figures or assembling it.
    pub no_build: bool,
    /// Write the figures and assemble `target/demo/`, then exit without serving.
    pub build_only: bool,
}

impl Default for DemoOptions {
    fn default() -> Self {
        DemoOptions {
            port: DEFAULT_PORT,
            no_build: false,
            build_only: false,
        }
    }
}

/// Splits `--name=value` into `("--name", Some("value"))`.
fn split_flag(arg: &str) -> (&str, Option<&str>) {
    match arg.split_once('=') {
        Some((flag, value)) if flag.starts_with("--") => (flag, Some(value)),
        _ => (arg, None),
    }
}

/// The value of a flag: the `=value` part or the next argument.
fn value(
    flag: &str,
    inline: Option<&str>,
    rest: &mut impl Iterator<Item = String>,
) -> Result<String> {
    match inline {
        Some(v) => Ok(v.to_string()),
        None => rest
            .next()
            .ok_or_else(|| format!("{flag} needs a value").into()),
    }
}

fn port(flag: &str, text: &str) -> Result<u16> {
    text.parse()
        .map_err(|_| format!("{flag}: expected a port number 0..=65535, got {text:?}").into())
}

fn names(text: &str) -> impl Iterator<Item = String> + '_ {
    text.split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(String::from)
}

/// Parses the arguments after `cargo xtask`.
pub fn parse(args: impl IntoIterator<Item = String>) -> Result<Command> {
    let mut args = args.into_iter();
    let Some(command) = args.next() else {
        return Ok(Command::Help);
    };
    match command.as_str() {
        "help" | "-h" | "--help" => Ok(Command::Help),
        "bench-compare" => Ok(Command::BenchCompare(args.collect())),
        "accuracy" => Ok(Command::Accuracy(args.collect())),
        "test" => {
            let mut opts = TestOptions::default();
            while let Some(arg) = args.next() {
                match split_flag(&arg) {
                    ("--quick", None) => opts.quick = true,
                    ("--no-install", None) => opts.no_install = true,
                    ("--list", None) => opts.list = true,
                    ("--only", v) => opts.only.extend(names(&value("--only", v, &mut args)?)),
                    ("--skip", v) => opts.skip.extend(names(&value("--skip", v, &mut args)?)),
                    _ => return Err(format!("test: unknown argument {arg:?}").into()),
                }
            }
            Ok(Command::Test(opts))
        }
        "demo" => {
            let mut opts = DemoOptions::default();
            while let Some(arg) = args.next() {
                match split_flag(&arg) {
                    ("--port", v) => opts.port = port("--port", &value("--port", v, &mut args)?)?,
                    ("--no-build", None) => opts.no_build = true,
                    ("--build-only", None) => opts.build_only = true,
                    _ => return Err(format!("demo: unknown argument {arg:?}").into()),
                }
            }
            Ok(Command::Demo(opts))
        }
        "figures" => match args.next() {
            None => Ok(Command::Figures),
            Some(arg) => Err(format!("figures: unknown argument {arg:?}").into()),
        },
        "serve" => {
            let (mut dir, mut p) = (None, DEFAULT_PORT);
            while let Some(arg) = args.next() {
                match split_flag(&arg) {
                    ("--port", v) => p = port("--port", &value("--port", v, &mut args)?)?,
                    ("--dir", v) => dir = Some(PathBuf::from(value("--dir", v, &mut args)?)),
                    _ => return Err(format!("serve: unknown argument {arg:?}").into()),
                }
            }
            Ok(Command::Serve { dir, port: p })
        }
        other => Err(format!("unknown command {other:?}").into()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn p(args: &[&str]) -> Result<Command> {
        parse(args.iter().map(|s| s.to_string()))
    }

    #[test]
    fn no_command_is_help() {
        assert_eq!(p(&[]).unwrap(), Command::Help);
        assert_eq!(p(&["--help"]).unwrap(), Command::Help);
    }

    #[test]
    fn test_options() {
        let Command::Test(o) = p(&[
            "test",
            "--quick",
            "--only",
            "fmt,clippy",
            "--skip=test",
            "--only=x",
        ])
        .unwrap() else {
            panic!("not a test command")
        };
        assert!(o.quick && !o.list && !o.no_install);
        assert_eq!(o.only, ["fmt", "clippy", "x"]);
        assert_eq!(o.skip, ["test"]);
    }

    #[test]
    fn demo_port_both_spellings() {
        let want = Command::Demo(DemoOptions {
            port: 9000,
            no_build: false,
            build_only: false,
        });
        assert_eq!(p(&["demo", "--port", "9000"]).unwrap(), want);
        assert_eq!(p(&["demo", "--port=9000"]).unwrap(), want);
        assert_eq!(p(&["demo"]).unwrap(), Command::Demo(DemoOptions::default()));
        let build_only = Command::Demo(DemoOptions {
            port: 0,
            no_build: false,
            build_only: true,
        });
        assert_eq!(
            p(&["demo", "--build-only", "--port", "0"]).unwrap(),
            build_only
        );
    }

    #[test]
    fn bad_arguments_are_errors() {
        assert!(p(&["demo", "--port"]).is_err());
        assert!(p(&["demo", "--port", "70000"]).is_err());
        assert!(p(&["demo", "--bogus"]).is_err());
        assert!(p(&["test", "--quick=yes"]).is_err());
        assert!(p(&["figures", "x"]).is_err());
        assert!(p(&["frobnicate"]).is_err());
    }

    #[test]
    fn serve_options() {
        assert_eq!(
            p(&["serve", "--dir", "site", "--port", "0"]).unwrap(),
            Command::Serve {
                dir: Some(PathBuf::from("site")),
                port: 0
            }
        );
    }
}
