//! Temporary runner (not committed).
fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let r = match args.first().map(String::as_str) {
        Some("accuracy") => xtask::accuracy::run(&args[1..]),
        _ => Err("accuracy | fuzz-smoke".into()),
    };
    if let Err(e) = r {
        eprintln!("{e}");
        std::process::exit(1);
    }
}
