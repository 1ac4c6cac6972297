//! Gauss–Legendre quadrature: the node tables and the rigorous error bound for analytic
//! integrands, shared by the geometry operations (arc length).
//!
//! The `m`-point rule `∫₋₁¹ f ≈ Σᵢ wᵢ f(xᵢ)` is exact for polynomials of degree `2m − 1`.
//! For `f` analytic in the open Bernstein ellipse `E_ρ` (foci ±1, semi-axes summing to
//! `ρ > 1`) with `|f| ≤ M` there, its error is at most (Trefethen, *Approximation Theory
//! and Approximation Practice*, Thm 19.3, in the form of fungrim's *Gaussian quadrature*
//! page, which is the larger of the two published constants)
//!
//! ```text
//! |∫₋₁¹ f − Σᵢ wᵢ f(xᵢ)|  ≤  64 M / (15 (1 − ρ⁻²) ρ²ᵐ).
//! ```
//!
//! The tables come from `tests/geometry_measure_support/gauss_legendre.py` (mpmath, 40
//! digits: the roots of `P_m` by Newton and `wᵢ = 2 / ((1 − xᵢ²) P_m′(xᵢ)²)`), printed to 25
//! digits and rounded to the nearest `f64` by the compiler; the unit tests check the
//! exactness on monomials independently.

/// The rule sizes available, ascending (all even: the tables hold the positive half).
pub(crate) const SIZES: [usize; 8] = [4, 6, 8, 12, 16, 20, 24, 32];

/// The positive nodes `xᵢ` (descending) and their weights `wᵢ` of the `SIZES[k]`-point rule;
/// the rule is `Σᵢ wᵢ (f(xᵢ) + f(−xᵢ))`.
pub(crate) const RULES: [&[(f64, f64)]; 8] = [&GL4, &GL6, &GL8, &GL12, &GL16, &GL20, &GL24, &GL32];

/// The error bound `64 M / (15 (1 − ρ⁻²) ρ²ᵐ)` of the `m`-point rule on `[−1, 1]` for an
/// integrand analytic in `E_ρ` and bounded by `M` there; `rho2m` is `ρ²ᵐ`, `rho2` is `ρ²`.
#[inline]
pub(crate) fn error_bound(big_m: f64, rho2: f64, rho2m: f64) -> f64 {
    64.0 * big_m / (15.0 * (1.0 - 1.0 / rho2) * rho2m)
}

/// 4-point rule: positive nodes and their weights.
#[allow(clippy::excessive_precision)]
const GL4: [(f64, f64); 2] = [
    (0.8611363115940525752239465, 0.3478548451374538573730639),
    (0.3399810435848562648026658, 0.6521451548625461426269361),
];
/// 6-point rule: positive nodes and their weights.
#[allow(clippy::excessive_precision)]
const GL6: [(f64, f64); 3] = [
    (0.9324695142031520278123016, 0.1713244923791703450402961),
    (0.6612093864662645136613996, 0.3607615730481386075698335),
    (0.2386191860831969086305017, 0.4679139345726910473898703),
];
/// 8-point rule: positive nodes and their weights.
#[allow(clippy::excessive_precision)]
const GL8: [(f64, f64); 4] = [
    (0.9602898564975362316835609, 0.1012285362903762591525314),
    (0.7966664774136267395915539, 0.2223810344533744705443560),
    (0.5255324099163289858177390, 0.3137066458778872873379622),
    (0.1834346424956498049394761, 0.3626837833783619829651504),
];
/// 12-point rule: positive nodes and their weights.
#[allow(clippy::excessive_precision)]
const GL12: [(f64, f64); 6] = [
    (0.9815606342467192506905491, 0.04717533638651182719461596),
    (0.9041172563704748566784659, 0.1069393259953184309602547),
    (0.7699026741943046870368938, 0.1600783285433462263346525),
    (0.5873179542866174472967024, 0.2031674267230659217490645),
    (0.3678314989981801937526915, 0.2334925365383548087608499),
    (0.1252334085114689154724414, 0.2491470458134027850005624),
];
/// 16-point rule: positive nodes and their weights.
#[allow(clippy::excessive_precision)]
const GL16: [(f64, f64); 8] = [
    (0.9894009349916499325961542, 0.02715245941175409485178057),
    (0.9445750230732325760779884, 0.06225352393864789286284384),
    (0.8656312023878317438804679, 0.09515851168249278480992511),
    (0.7554044083550030338951012, 0.1246289712555338720524763),
    (0.6178762444026437484466718, 0.1495959888165767320815017),
    (0.4580167776572273863424194, 0.1691565193950025381893121),
    (0.2816035507792589132304605, 0.1826034150449235888667637),
    (0.09501250983763744018531934, 0.1894506104550684962853967),
];
/// 20-point rule: positive nodes and their weights.
#[allow(clippy::excessive_precision)]
const GL20: [(f64, f64); 10] = [
    (0.9931285991850949247861224, 0.01761400713915211831186196),
    (0.9639719272779137912676661, 0.04060142980038694133103995),
    (0.9122344282513259058677524, 0.06267204833410906356950654),
    (0.8391169718222188233945291, 0.08327674157670474872475814),
    (0.7463319064601507926143051, 0.1019301198172404350367501),
    (0.6360536807265150254528367, 0.1181945319615184173123774),
    (0.5108670019508270980043641, 0.1316886384491766268984945),
    (0.3737060887154195606725482, 0.1420961093183820513292983),
    (0.2277858511416450780804962, 0.1491729864726037467878287),
    (0.07652652113349733375464041, 0.1527533871307258506980843),
];
/// 24-point rule: positive nodes and their weights.
#[allow(clippy::excessive_precision)]
const GL24: [(f64, f64); 12] = [
    (0.9951872199970213601799974, 0.01234122979998719954680567),
    (0.9747285559713094981983920, 0.02853138862893366318130782),
    (0.9382745520027327585236490, 0.04427743881741980616860275),
    (0.8864155270044010342131543, 0.05929858491543678074636776),
    (0.8200019859739029219539499, 0.07334648141108030573403362),
    (0.7401241915785543642438281, 0.08619016153195327591718520),
    (0.6480936519369755692524958, 0.09761865210411388826988066),
    (0.5454214713888395356583756, 0.1074442701159656347825773),
    (0.4337935076260451384870842, 0.1155056680537256013533445),
    (0.3150426796961633743867933, 0.1216704729278033912044632),
    (0.1911188674736163091586398, 0.1258374563468282961213754),
    (0.06405689286260562608504308, 0.1279381953467521569740562),
];
/// 32-point rule: positive nodes and their weights.
#[allow(clippy::excessive_precision)]
const GL32: [(f64, f64); 16] = [
    (0.9972638618494815635449811, 0.007018610009470096600407064),
    (0.9856115115452683354001750, 0.01627439473090567060517056),
    (0.9647622555875064307738119, 0.02539206530926205945575259),
    (0.9349060759377396891709191, 0.03427386291302143310268773),
    (0.8963211557660521239653072, 0.04283589802222668065687865),
    (0.8493676137325699701336930, 0.05099805926237617619616324),
    (0.7944837959679424069630973, 0.05868409347853554714528364),
    (0.7321821187402896803874267, 0.06582222277636184683765006),
    (0.6630442669302152009751152, 0.07234579410884850622539936),
    (0.5877157572407623290407455, 0.07819389578707030647174092),
    (0.5068999089322293900237475, 0.08331192422694675522219907),
    (0.4213512761306353453641194, 0.08765209300440381114277146),
    (0.3318686022821276497799168, 0.09117387869576388471286858),
    (0.2392873622521370745446032, 0.09384439908080456563918024),
    (0.1444719615827964934851864, 0.09563872007927485941908200),
    (0.04830766568773831623481257, 0.09654008851472780056676483),
];

#[cfg(test)]
mod tests {
    use super::*;

    /// `Σᵢ wᵢ (f(xᵢ) + f(−xᵢ))`: the rule `rule` (an entry of [`RULES`]) applied to `f` on
    /// `[−1, 1]`.
    fn integrate(rule: &[(f64, f64)], mut f: impl FnMut(f64) -> f64) -> f64 {
        let mut acc = 0.0;
        for &(x, w) in rule {
            acc += w * (f(x) + f(-x));
        }
        acc
    }

    /// Each rule integrates `x^(2j)` exactly (`2/(2j+1)`) for `2j ≤ 2m − 1`, and the odd
    /// powers vanish by symmetry; the weights sum to 2.
    #[test]
    fn rules_are_exact_to_degree_2m_minus_1() {
        for (k, rule) in RULES.iter().enumerate() {
            let m = SIZES[k];
            assert_eq!(rule.len() * 2, m);
            for j in 0..m {
                let got = integrate(rule, |x| x.powi(2 * j as i32));
                let exact = 2.0 / (2 * j + 1) as f64;
                assert!(
                    (got - exact).abs() <= 4e-16 * m as f64,
                    "m = {m}, x^{}",
                    2 * j
                );
            }
            // Not exact one degree higher: x^(2m) differs (the rule is the Gauss rule; the
            // difference is below rounding for the larger rules).
            if m <= 12 {
                let got = integrate(rule, |x| x.powi(2 * m as i32));
                assert!((got - 2.0 / (2 * m + 1) as f64).abs() > 1e-12, "m = {m}");
            }
        }
    }

    #[test]
    fn error_bound_holds_for_a_pole_outside_the_ellipse() {
        // f = 1/(2 − x): pole at 2, analytic in E_ρ for ρ < 2 + √3; ∫ = ln 3.
        let rho: f64 = 3.0;
        let a = (rho + 1.0 / rho) / 2.0; // semi-major axis: |f| ≤ 1/(2 − a) on E_ρ
        let big_m = 1.0 / (2.0 - a);
        for (k, rule) in RULES.iter().enumerate() {
            let m = SIZES[k] as i32;
            let err = (integrate(rule, |x| 1.0 / (2.0 - x)) - 3f64.ln()).abs();
            let bound = error_bound(big_m, rho * rho, rho.powi(2 * m));
            assert!(err <= bound + 1e-15, "m = {m}: {err} > {bound}");
        }
    }
}
