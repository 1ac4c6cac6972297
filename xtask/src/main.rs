mod accuracy;
mod fuzz;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("accuracy") => accuracy::run(&args[1..]),
        Some("fuzz-smoke") => fuzz::smoke(),
        _ => Err("usage: cargo xtask accuracy [--cases N] [--seed S] [--threads K] \
                  [--check-only] [--worst] | cargo xtask fuzz-smoke"
            .into()),
    };
    if let Err(e) = result {
        eprintln!("xtask: {e}");
        std::process::exit(1);
    }
}
