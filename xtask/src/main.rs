mod accuracy;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let result = match args.first().map(String::as_str) {
        Some("accuracy") => accuracy::run(&args[1..]),
        _ => Err(
            "usage: cargo xtask accuracy [--cases N] [--seed S] [--threads K] [--check-only]"
                .into(),
        ),
    };
    if let Err(e) = result {
        eprintln!("xtask: {e}");
        std::process::exit(1);
    }
}
