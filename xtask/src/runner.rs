//! The step machinery of `cargo xtask test`: a [`Step`] is a name, a gate that says whether
//! it applies to the repository as it is now, and an action. [`run`] executes a list of
//! steps in order, prints a header per step, stops at the first failure and prints a
//! summary. The list itself lives in [`crate::steps`].

use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use crate::cli::TestOptions;
use crate::Result;

/// What a step needs to know about the run.
pub struct Ctx {
    /// The repository root; every step starts from here.
    pub root: PathBuf,
}

impl Ctx {
    /// `root/rel`.
    pub fn path(&self, rel: impl AsRef<Path>) -> PathBuf {
        self.root.join(rel)
    }

    /// Whether `root/rel` exists.
    pub fn exists(&self, rel: impl AsRef<Path>) -> bool {
        self.path(rel).exists()
    }

    /// The text of `root/rel`, or `None` if it cannot be read.
    pub fn read(&self, rel: impl AsRef<Path>) -> Option<String> {
        std::fs::read_to_string(self.path(rel)).ok()
    }
}

/// Whether a step applies now.
#[derive(Debug, PartialEq, Eq)]
pub enum Gate {
    /// Run the step.
    Run,
    /// Skip it, for this reason (e.g. "no fuzz/ directory yet").
    Skip(String),
}

impl Gate {
    /// `Run` if `cond`, else `Skip(reason)`.
    pub fn when(cond: bool, reason: impl Into<String>) -> Gate {
        if cond {
            Gate::Run
        } else {
            Gate::Skip(reason.into())
        }
    }
}

/// The two phases: installs first, then checks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// Installs a missing tool (skipped by `--quick` and `--no-install`); must be idempotent
    /// and fast when the tool is already there.
    Install,
    /// Runs a check.
    Check,
}

type GateFn = Box<dyn Fn(&Ctx) -> Gate>;
type RunFn = Box<dyn Fn(&Ctx) -> Result>;

/// One step of `cargo xtask test`.
pub struct Step {
    /// Short unique name, used by `--only` / `--skip` and in the summary.
    pub name: String,
    /// Install or check.
    pub kind: Kind,
    /// Slow steps are skipped by `--quick`.
    pub slow: bool,
    gate: GateFn,
    action: RunFn,
}

impl Step {
    fn new(kind: Kind, name: impl Into<String>, action: impl Fn(&Ctx) -> Result + 'static) -> Self {
        Step {
            name: name.into(),
            kind,
            slow: false,
            gate: Box::new(|_| Gate::Run),
            action: Box::new(action),
        }
    }

    /// An install step.
    pub fn install(name: impl Into<String>, action: impl Fn(&Ctx) -> Result + 'static) -> Self {
        Step::new(Kind::Install, name, action)
    }

    /// A check step.
    pub fn check(name: impl Into<String>, action: impl Fn(&Ctx) -> Result + 'static) -> Self {
        Step::new(Kind::Check, name, action)
    }

    /// Runs the step only when `gate` says so (e.g. when the directory it tests exists).
    pub fn when(mut self, gate: impl Fn(&Ctx) -> Gate + 'static) -> Self {
        self.gate = Box::new(gate);
        self
    }

    /// Marks the step slow: `--quick` skips it.
    pub fn slow(mut self) -> Self {
        self.slow = true;
        self
    }
}

/// How a step ended.
enum Outcome {
    Passed(Duration),
    Skipped(String),
    Failed(Duration, String),
}

/// Why `opts` leaves `step` out, if it does.
fn filtered_out(step: &Step, opts: &TestOptions) -> Option<&'static str> {
    if opts.skip.contains(&step.name) {
        Some("--skip")
    } else if !opts.only.is_empty() && !opts.only.contains(&step.name) {
        Some("not in --only")
    } else if step.kind == Kind::Install && (opts.quick || opts.no_install) {
        Some(if opts.quick {
            "--quick: no installs"
        } else {
            "--no-install"
        })
    } else if step.slow && opts.quick {
        Some("--quick: slow step")
    } else {
        None
    }
}

fn fmt_duration(d: Duration) -> String {
    let secs = d.as_secs_f64();
    if secs < 60.0 {
        format!("{secs:.1}s")
    } else {
        format!("{}m{:02}s", d.as_secs() / 60, d.as_secs() % 60)
    }
}

/// Runs `steps` in order under `opts`; an error at the first failing step.
pub fn run(root: &Path, steps: &[Step], opts: &TestOptions) -> Result {
    for name in opts.only.iter().chain(&opts.skip) {
        if !steps.iter().any(|s| s.name == *name) {
            let known: Vec<&str> = steps.iter().map(|s| s.name.as_str()).collect();
            return Err(format!("no step named {name:?}; steps: {}", known.join(", ")).into());
        }
    }
    let ctx = Ctx {
        root: root.to_path_buf(),
    };
    if opts.list {
        for step in steps {
            let kind = match step.kind {
                Kind::Install => "install",
                Kind::Check => "check",
            };
            let gate = match (step.gate)(&ctx) {
                Gate::Run => String::new(),
                Gate::Skip(why) => format!("  (would skip: {why})"),
            };
            let slow = if step.slow { " slow" } else { "" };
            println!("{:<28} {kind}{slow}{gate}", step.name);
        }
        return Ok(());
    }

    let start = Instant::now();
    let mut results: Vec<(&str, Outcome)> = Vec::new();
    let total = steps.len();
    for (i, step) in steps.iter().enumerate() {
        let header = format!("[{}/{total}] {}", i + 1, step.name);
        let skip = match filtered_out(step, opts) {
            Some(why) => Some(why.to_string()),
            None => match (step.gate)(&ctx) {
                Gate::Run => None,
                Gate::Skip(why) => Some(why),
            },
        };
        if let Some(why) = skip {
            println!("==> {header}: skipped ({why})");
            results.push((&step.name, Outcome::Skipped(why)));
            continue;
        }
        println!("\n==> {header}");
        let t = Instant::now();
        let outcome = match (step.action)(&ctx) {
            Ok(()) => Outcome::Passed(t.elapsed()),
            Err(e) => Outcome::Failed(t.elapsed(), e.to_string()),
        };
        let failed = matches!(outcome, Outcome::Failed(..));
        results.push((&step.name, outcome));
        if failed {
            break;
        }
    }

    let (mut passed, mut skipped, mut failed) = (0, 0, None);
    let mut table = String::new();
    for (name, outcome) in &results {
        let line = match outcome {
            Outcome::Passed(d) => {
                passed += 1;
                format!("  ok      {name:<28} {}", fmt_duration(*d))
            }
            Outcome::Skipped(why) => {
                skipped += 1;
                format!("  skip    {name:<28} {why}")
            }
            Outcome::Failed(d, e) => {
                failed = Some((*name, e.clone()));
                format!("  FAILED  {name:<28} {}  {e}", fmt_duration(*d))
            }
        };
        let _ = writeln!(table, "{line}");
    }
    let not_run = total - results.len();
    println!("\n==> summary\n{table}");
    let elapsed = fmt_duration(start.elapsed());
    match failed {
        None => {
            println!("xtask test: all steps passed in {elapsed}");
            println!("steps: {passed} passed, 0 failed, {skipped} skipped");
            Ok(())
        }
        Some((name, e)) => {
            println!("xtask test: FAILED at step {name} ({not_run} not run) in {elapsed}");
            println!("steps: {passed} passed, 1 failed, {skipped} skipped");
            Err(format!("step {name} failed: {e}").into())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::cell::RefCell;
    use std::rc::Rc;

    type Log = Rc<RefCell<Vec<String>>>;

    fn recorder() -> (Log, impl Fn(&str, bool) -> Step) {
        let log = Rc::new(RefCell::new(Vec::new()));
        let log2 = log.clone();
        let make = move |name: &str, ok: bool| {
            let log = log2.clone();
            let n = name.to_string();
            Step::check(name, move |_| {
                log.borrow_mut().push(n.clone());
                if ok {
                    Ok(())
                } else {
                    Err("boom".into())
                }
            })
        };
        (log, make)
    }

    #[test]
    fn runs_in_order_and_stops_at_first_failure() {
        let (log, step) = recorder();
        let steps = vec![step("a", true), step("b", false), step("c", true)];
        let err = run(Path::new("."), &steps, &TestOptions::default()).unwrap_err();
        assert!(err.to_string().contains("step b failed"), "{err}");
        assert_eq!(*log.borrow(), ["a", "b"]);
    }

    #[test]
    fn gates_filters_and_quick() {
        let (log, step) = recorder();
        let steps = vec![
            step("gated", true).when(|_| Gate::when(false, "not yet")),
            step("slow", true).slow(),
            Step::install("inst", |_| Err("must not run".into())),
            step("plain", true),
            step("skipped", false),
        ];
        let opts = TestOptions {
            quick: true,
            skip: vec!["skipped".into()],
            ..TestOptions::default()
        };
        run(Path::new("."), &steps, &opts).unwrap();
        assert_eq!(*log.borrow(), ["plain"]);
    }

    #[test]
    fn only_selects_and_unknown_names_are_errors() {
        let (log, step) = recorder();
        let steps = vec![step("a", true), step("b", true)];
        let opts = TestOptions {
            only: vec!["b".into()],
            ..TestOptions::default()
        };
        run(Path::new("."), &steps, &opts).unwrap();
        assert_eq!(*log.borrow(), ["b"]);
        let bad = TestOptions {
            only: vec!["zzz".into()],
            ..TestOptions::default()
        };
        assert!(run(Path::new("."), &steps, &bad).is_err());
    }
}
