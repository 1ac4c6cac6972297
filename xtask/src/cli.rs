//! The command line of `cargo xtask`, parsed with `lexopt` (a small, dependency-free
//! parser: the option syntax, `--name=value` and the error messages are its).

use std::path::PathBuf;

use lexopt::prelude::*;
use lexopt::Parser;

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

fn names(text: &str) -> impl Iterator<Item = String> + '_ {
    text.split(',')
        .map(str::trim)
        .filter(|s| !s.is_empty())
        .map(String::from)
}

/// The value of the option just read, as a string.
fn string(parser: &mut Parser) -> Result<String> {
    Ok(parser.value()?.string()?)
}

/// The value of `--port`: a port number.
fn port(parser: &mut Parser) -> Result<u16> {
    let text = string(parser)?;
    text.parse()
        .map_err(|_| format!("--port: expected a port number 0..=65535, got {text:?}").into())
}

/// Parses the arguments after `cargo xtask` (with `lexopt`: `--name value` and
/// `--name=value`, an error for an unknown argument or a value given to a switch).
pub fn parse(args: impl IntoIterator<Item = String>) -> Result<Command> {
    let mut parser = Parser::from_args(args);
    let command = match parser.next()? {
        None | Some(Long("help") | Short('h')) => return Ok(Command::Help),
        Some(Value(command)) => command.string()?,
        Some(other) => return Err(other.unexpected().into()),
    };
    let rest = |parser: &mut Parser| -> Result<Vec<String>> {
        Ok(parser
            .raw_args()?
            .map(|a| a.to_string_lossy().into_owned())
            .collect())
    };
    match command.as_str() {
        "help" => Ok(Command::Help),
        "bench-compare" => Ok(Command::BenchCompare(rest(&mut parser)?)),
        "accuracy" => Ok(Command::Accuracy(rest(&mut parser)?)),
        "test" => {
            let mut opts = TestOptions::default();
            while let Some(arg) = parser.next()? {
                match arg {
                    Long("quick") => opts.quick = true,
                    Long("no-install") => opts.no_install = true,
                    Long("list") => opts.list = true,
                    Long("only") => opts.only.extend(names(&string(&mut parser)?)),
                    Long("skip") => opts.skip.extend(names(&string(&mut parser)?)),
                    _ => return Err(format!("test: {}", arg.unexpected()).into()),
                }
            }
            Ok(Command::Test(opts))
        }
        "demo" => {
            let mut opts = DemoOptions::default();
            while let Some(arg) = parser.next()? {
                match arg {
                    Long("port") => opts.port = port(&mut parser)?,
                    Long("no-build") => opts.no_build = true,
                    Long("build-only") => opts.build_only = true,
                    _ => return Err(format!("demo: {}", arg.unexpected()).into()),
                }
            }
            Ok(Command::Demo(opts))
        }
        "figures" => match parser.next()? {
            None => Ok(Command::Figures),
            Some(arg) => Err(format!("figures: {}", arg.unexpected()).into()),
        },
        "serve" => {
            let (mut dir, mut p) = (None, DEFAULT_PORT);
            while let Some(arg) = parser.next()? {
                match arg {
                    Long("port") => p = port(&mut parser)?,
                    Long("dir") => dir = Some(PathBuf::from(parser.value()?)),
                    _ => return Err(format!("serve: {}", arg.unexpected()).into()),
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
        assert!(p(&["test", "extra"]).is_err());
        assert!(p(&["--bogus"]).is_err());
    }

    #[test]
    fn rest_goes_to_the_subcommand() {
        assert_eq!(
            p(&["accuracy", "--cases", "10", "--check-only"]).unwrap(),
            Command::Accuracy(vec!["--cases".into(), "10".into(), "--check-only".into()])
        );
        assert_eq!(
            p(&["bench-compare", "--quick"]).unwrap(),
            Command::BenchCompare(vec!["--quick".into()])
        );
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
