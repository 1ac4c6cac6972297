//! The numbers the documents quote that the code produces, compared with the code: the
//! admissible-interval table in the rustdoc of `src/domain.rs`, and the README's facts (the
//! sextic intervals, the degree limit, the minimum Rust version). The wasm size quoted in
//! `wasm/README.md` is checked by `wasm/test/pack.test.mjs`.

use ballcurve::basis::MAX_DEGREE;
use ballcurve::domain::{self, Bound, Interval, Ratio};

const README: &str = include_str!("../README.md");
const DOMAIN: &str = include_str!("../src/domain.rs");

/// `−16/215` (U+2212, as the documents write it).
fn ratio(r: Ratio) -> String {
    let s = if r.den == 1 {
        format!("{}", r.num)
    } else {
        format!("{}/{}", r.num, r.den)
    };
    s.replace('-', "−")
}

/// An interval as the documents write it: `ℝ`, `(−2/3, 1]`.
fn written(i: Interval) -> String {
    let lo = match i.lo {
        Bound::Unbounded => {
            return if i.hi == Bound::Unbounded {
                "ℝ".into()
            } else {
                panic!()
            }
        }
        Bound::Open(r) => format!("({}", ratio(r)),
        Bound::Closed(r) => format!("[{}", ratio(r)),
    };
    let hi = match i.hi {
        Bound::Unbounded => "∞)".into(),
        Bound::Open(r) => format!("{})", ratio(r)),
        Bound::Closed(r) => format!("{}]", ratio(r)),
    };
    format!("{lo}, {hi}")
}

/// The degrees a table cell names: `13`, `1–2`, `23, 24`.
fn degrees(cell: &str) -> Vec<usize> {
    if let Some((a, b)) = cell.split_once('–') {
        (a.trim().parse().unwrap()..=b.trim().parse().unwrap()).collect()
    } else {
        cell.split(',').map(|n| n.trim().parse().unwrap()).collect()
    }
}

/// The intervals a cell gives for `k` degrees: one for all, or `k` separated by `, ` after
/// each closing bracket.
fn intervals(cell: &str, k: usize) -> Vec<String> {
    let parts: Vec<String> = cell
        .split_inclusive(['[', ']', ')'])
        .collect::<String>()
        .replace("], ", "]\n")
        .replace("), ", ")\n")
        .lines()
        .map(|s| s.trim().to_string())
        .collect();
    let parts = if parts.len() == 1 && k > 1 {
        vec![parts[0].clone(); k]
    } else {
        parts
    };
    assert_eq!(parts.len(), k, "cell {cell:?} for {k} degrees");
    parts
}

#[test]
fn the_domain_table_is_the_code_s_intervals() {
    let mut seen = vec![false; MAX_DEGREE + 1];
    let rows = DOMAIN
        .lines()
        .filter_map(|l| l.strip_prefix("//! |"))
        .filter(|l| l.trim_start().starts_with(|c: char| c.is_ascii_digit()));
    for row in rows {
        let cells: Vec<&str> = row.split('|').map(str::trim).collect();
        // `n | α | β | | n | α | β |`: one or two triples.
        for triple in cells.split(|c| c.is_empty()).filter(|t| t.len() == 3) {
            let ns = degrees(triple[0]);
            let alphas = intervals(triple[1], ns.len());
            let betas = intervals(triple[2], ns.len());
            for (k, &n) in ns.iter().enumerate() {
                assert_eq!(alphas[k], written(domain::alpha(n)), "α row of n = {n}");
                assert_eq!(betas[k], written(domain::beta(n)), "β row of n = {n}");
                seen[n] = true;
            }
        }
    }
    assert!(
        seen[1..].iter().all(|&s| s),
        "degrees missing from the table: {seen:?}"
    );
}

/// The README with line breaks and repeated spaces collapsed.
fn readme() -> String {
    README.split_whitespace().collect::<Vec<_>>().join(" ")
}

#[test]
fn the_readme_quotes_the_code() {
    let text = readme();
    let sextic = format!(
        "n = 6: α ∈ {}, β ∈ {}",
        written(domain::alpha(6)),
        written(domain::beta(6))
    );
    assert!(text.contains(&sextic), "README lacks {sextic:?}");
    for limit in [
        format!("every degree 1 ≤ n ≤ {MAX_DEGREE}"),
        format!("degree `1..={MAX_DEGREE}`"),
        format!("tested up to n = {MAX_DEGREE}"),
    ] {
        assert!(text.contains(&limit), "README lacks {limit:?}");
    }
    let msrv = format!("Minimum supported Rust: {}", env!("CARGO_PKG_RUST_VERSION"));
    assert!(text.contains(&msrv), "README lacks {msrv:?}");
}
