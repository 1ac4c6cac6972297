//! Exact reference for the integration tests, written from SPEC.md §1–4 and independent of the
//! code under test: polynomials in `t` with `BigRational` coefficients (power basis), the three
//! classic bases from their closed forms, the α/β families as exact blends, Bernstein
//! conversion matrices obtained by *solving* the change of basis from the power basis (not
//! from the crate's closed form), exact determinants, and exact conversion of `f64` inputs.
//!
//! The classic bases come from [`crate::closed_forms`]; every test binary uses a different
//! subset of this module.

use core::cmp::Ordering;
use core::ops::{Add, Mul, Neg, Sub};

use num_bigint::BigInt;
use num_rational::BigRational;
use num_traits::{One, Signed, ToPrimitive, Zero};

use crate::closed_forms::f64_parts;
pub use crate::closed_forms::{binom, terms, Classic as Kind, Term};
pub use crate::Rng;

/// An exact rational number.
pub type Q = BigRational;

/// `num / den`.
pub fn q(num: i64, den: i64) -> Q {
    Q::new(BigInt::from(num), BigInt::from(den))
}

/// The integer `n`.
pub fn qi(n: i64) -> Q {
    Q::from_integer(BigInt::from(n))
}

/// Machine epsilon `2^-52` as an exact rational.
pub fn eps_q() -> Q {
    Q::new(BigInt::one(), BigInt::one() << 52usize)
}

/// The exact value of a finite `f64`: every finite double is `±mant · 2^e` (a dyadic
/// rational), [`f64_parts`]. Panics on NaN/∞ (test helper).
pub fn f64_to_q(x: f64) -> Q {
    let (m, e) = f64_parts(x);
    if e >= 0 {
        Q::from_integer(m << (e as usize))
    } else {
        Q::new(m, BigInt::one() << ((-e) as usize))
    }
}

/// The exact value of an `f32` (exactly representable as `f64`).
pub fn f32_to_q(x: f32) -> Q {
    f64_to_q(x as f64)
}

/// Nearest-ish `f64` of an exact rational (for messages and tolerances only).
pub fn q_to_f64(x: &Q) -> f64 {
    x.to_f64().unwrap_or(f64::NAN)
}

/// `C(n, k)` as a rational.
pub fn binom_q(n: usize, k: usize) -> Q {
    Q::from_integer(binom(n, k))
}

/// `|computed − exact| ≤ tol`, all exact; panics with a message naming `what`.
pub fn assert_within(computed: f64, exact: &Q, tol: &Q, what: &str) {
    assert!(
        computed.is_finite(),
        "{what}: computed {computed} is not finite (exact {})",
        q_to_f64(exact)
    );
    let err = (f64_to_q(computed) - exact).abs();
    assert!(
        &err <= tol,
        "{what}: computed {computed:e}, exact {:e}, |err| = {:e} > tol {:e}",
        q_to_f64(exact),
        q_to_f64(&err),
        q_to_f64(tol)
    );
}

/// `|computed − exact| ≤ ulps · 2^-52 · |exact|` (relative error in units of ε).
pub fn assert_rel(computed: f64, exact: &Q, ulps: i64, what: &str) {
    let tol = exact.abs() * eps_q() * qi(ulps);
    assert_within(computed, exact, &tol, what);
}

// ---------------------------------------------------------------------------------------------
// Polynomials
// ---------------------------------------------------------------------------------------------

/// A polynomial `Σ c[k] t^k` with exact coefficients (no trailing zeros).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Poly {
    c: Vec<Q>,
}

impl Poly {
    /// From power-basis coefficients `c[k]` of `t^k`.
    pub fn from_coeffs(mut c: Vec<Q>) -> Poly {
        while c.last().is_some_and(|x| x.is_zero()) {
            c.pop();
        }
        Poly { c }
    }
    /// 0.
    pub fn zero() -> Poly {
        Poly { c: Vec::new() }
    }
    /// The constant `a`.
    pub fn constant(a: Q) -> Poly {
        Poly::from_coeffs(vec![a])
    }
    /// `t`.
    pub fn t() -> Poly {
        Poly::from_coeffs(vec![Q::zero(), Q::one()])
    }
    /// `s = 1 − t`.
    pub fn s() -> Poly {
        Poly::from_coeffs(vec![Q::one(), -Q::one()])
    }
    /// `a + b t + c t²` style helper: the linear/quadratic factor from coefficients.
    pub fn lin(c: &[Q]) -> Poly {
        Poly::from_coeffs(c.to_vec())
    }
    /// Coefficient of `t^k`.
    pub fn coeff(&self, k: usize) -> Q {
        self.c.get(k).cloned().unwrap_or_else(Q::zero)
    }
    /// Degree (0 for the zero polynomial).
    pub fn degree(&self) -> usize {
        self.c.len().saturating_sub(1)
    }
    /// Is it the zero polynomial?
    pub fn is_zero(&self) -> bool {
        self.c.is_empty()
    }
    /// `self^k`.
    pub fn pow(&self, k: usize) -> Poly {
        let mut r = Poly::constant(Q::one());
        for _ in 0..k {
            r = &r * self;
        }
        r
    }
    /// `a · self`.
    pub fn scale(&self, a: &Q) -> Poly {
        Poly::from_coeffs(self.c.iter().map(|x| x * a).collect())
    }
    /// Exact value at `t = N/D`: with the coefficients over a common denominator `L`
    /// (`c_k = a_k / L`), homogeneous Horner in integers,
    /// `p(t) = (Σ a_k N^k D^(d−k)) / (L D^d)`, then one reduction.
    pub fn eval(&self, t: &Q) -> Q {
        if self.c.is_empty() {
            return Q::zero();
        }
        let l = self.c.iter().fold(BigInt::one(), |l, x| lcm(&l, x.denom()));
        let (num, den) = (t.numer(), t.denom());
        let mut acc = BigInt::zero();
        let mut dpow = BigInt::one();
        for c in self.c.iter().rev() {
            let a = c.numer() * (&l / c.denom());
            acc = acc * num + a * &dpow;
            dpow *= den;
        }
        // After d+1 steps dpow = D^(d+1); the sum is over D^d.
        Q::new(acc, l * (dpow / den))
    }
    /// The derivative `d/dt`.
    pub fn deriv(&self) -> Poly {
        Poly::from_coeffs(
            self.c
                .iter()
                .enumerate()
                .filter(|&(k, _)| k >= 1)
                .map(|(k, c)| c * qi(k as i64))
                .collect(),
        )
    }
    /// `self(1 − t)` (composition by Horner in `s`).
    pub fn mirror(&self) -> Poly {
        let s = Poly::s();
        let mut acc = Poly::zero();
        for c in self.c.iter().rev() {
            acc = &(&acc * &s) + &Poly::constant(c.clone());
        }
        acc
    }
}

impl Add for &Poly {
    type Output = Poly;
    fn add(self, o: &Poly) -> Poly {
        let k = self.c.len().max(o.c.len());
        Poly::from_coeffs((0..k).map(|i| self.coeff(i) + o.coeff(i)).collect())
    }
}
impl Sub for &Poly {
    type Output = Poly;
    fn sub(self, o: &Poly) -> Poly {
        let k = self.c.len().max(o.c.len());
        Poly::from_coeffs((0..k).map(|i| self.coeff(i) - o.coeff(i)).collect())
    }
}
impl Neg for &Poly {
    type Output = Poly;
    fn neg(self) -> Poly {
        self.scale(&-Q::one())
    }
}
impl Mul for &Poly {
    type Output = Poly;
    fn mul(self, o: &Poly) -> Poly {
        if self.is_zero() || o.is_zero() {
            return Poly::zero();
        }
        let mut c = vec![Q::zero(); self.c.len() + o.c.len() - 1];
        for (i, a) in self.c.iter().enumerate() {
            if a.is_zero() {
                continue;
            }
            for (j, b) in o.c.iter().enumerate() {
                c[i + j] += a * b;
            }
        }
        Poly::from_coeffs(c)
    }
}

/// `coeff · t^a · (1 − t)^b = Σ_k coeff · C(b, k) (−1)^k t^(a+k)` (binomial expansion).
pub fn monomial(coeff: Q, a: usize, b: usize) -> Poly {
    let mut c = vec![Q::zero(); a + b + 1];
    for k in 0..=b {
        let x = &coeff * binom_q(b, k);
        c[a + k] = if k % 2 == 0 { x } else { -x };
    }
    Poly::from_coeffs(c)
}

// ---------------------------------------------------------------------------------------------
// The classic bases (SPEC §1), written from the closed forms
// ---------------------------------------------------------------------------------------------

impl Term {
    /// As a power-basis polynomial.
    pub fn poly(&self) -> Poly {
        monomial(Q::from_integer(self.coeff.clone()), self.a, self.b)
    }
}

/// `x^k`.
pub fn pow_q(x: &Q, k: usize) -> Q {
    let mut r = Q::one();
    for _ in 0..k {
        r *= x;
    }
    r
}

/// Bernstein `B_i = C(n,i) t^i s^(n−i)`.
pub fn bernstein_terms(n: usize) -> Vec<Term> {
    terms(Kind::Bernstein, n)
}

/// Said-Ball (SPEC §1), [`crate::closed_forms::term`].
pub fn said_terms(n: usize) -> Vec<Term> {
    terms(Kind::Said, n)
}

/// Wang-Ball (SPEC §1), [`crate::closed_forms::term`].
pub fn wang_terms(n: usize) -> Vec<Term> {
    terms(Kind::Wang, n)
}

/// A classic basis as polynomials.
pub fn classic(kind: Kind, n: usize) -> Vec<Poly> {
    terms(kind, n).iter().map(Term::poly).collect()
}

/// A family of degree `n` as an exact blend `w0·K0 + w1·K1` of classic bases (SPEC §2, §3,
/// §6): α: `(1 − α) W + α S`; β: `(1 − β) S + β B`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Fam {
    /// A classic basis.
    Classic(Kind),
    /// `(1 − α) W + α S`.
    Alpha(Q),
    /// `(1 − β) S + β B`.
    Beta(Q),
}

impl Fam {
    /// The exact-reference twin of a crate family (the parameter decoded exactly).
    pub fn of(f: ballcurve::Family) -> Fam {
        match f {
            ballcurve::Family::Bernstein => Fam::Classic(Kind::Bernstein),
            ballcurve::Family::SaidBall => Fam::Classic(Kind::Said),
            ballcurve::Family::WangBall => Fam::Classic(Kind::Wang),
            ballcurve::Family::Alpha(a) => Fam::Alpha(f64_to_q(a)),
            ballcurve::Family::Beta(b) => Fam::Beta(f64_to_q(b)),
        }
    }

    /// `[(w0, K0), (w1, K1)]`.
    pub fn parts(&self) -> [(Q, Kind); 2] {
        match self {
            Fam::Classic(k) => [(Q::one(), *k), (Q::zero(), *k)],
            Fam::Alpha(a) => [(Q::one() - a, Kind::Wang), (a.clone(), Kind::Said)],
            Fam::Beta(b) => [(Q::one() - b, Kind::Said), (b.clone(), Kind::Bernstein)],
        }
    }

    /// The `n + 1` basis functions as exact polynomials.
    pub fn polys(&self, n: usize) -> Vec<Poly> {
        let [(w0, k0), (w1, k1)] = self.parts();
        let a = classic(k0, n);
        let b = classic(k1, n);
        a.iter()
            .zip(&b)
            .map(|(x, y)| &x.scale(&w0) + &y.scale(&w1))
            .collect()
    }

    /// The term tables behind [`Fam::value_scales`], built once for repeated use.
    pub fn scaler(&self, n: usize) -> Scaler {
        let [(w0, k0), (w1, k1)] = self.parts();
        Scaler {
            w: [q_to_f64(&w0.abs()), q_to_f64(&w1.abs())],
            terms: [terms(k0, n), terms(k1, n)],
        }
    }

    /// Error scale of the values at `t`: `|w0| |K0_i|(t) + |w1| |K1_i|(t)` per function
    /// (what a careful `f64` evaluation of the blend can be expected to be accurate to,
    /// relative to ε).
    pub fn value_scales(&self, n: usize, t: f64) -> Vec<f64> {
        self.scales(n, t, Term::value_scale)
    }

    /// The same for derivatives.
    pub fn deriv_scales(&self, n: usize, t: f64) -> Vec<f64> {
        self.scales(n, t, Term::deriv_scale)
    }

    fn scales(&self, n: usize, t: f64, f: fn(&Term, f64) -> f64) -> Vec<f64> {
        let [(w0, k0), (w1, k1)] = self.parts();
        let (w0, w1) = (q_to_f64(&w0.abs()), q_to_f64(&w1.abs()));
        let a = terms(k0, n);
        let b = terms(k1, n);
        a.iter()
            .zip(&b)
            .map(|(x, y)| w0 * f(x, t) + w1 * f(y, t))
            .collect()
    }
}

/// Precomputed error scales of a family (see [`Fam::value_scales`]).
pub struct Scaler {
    w: [f64; 2],
    terms: [Vec<Term>; 2],
}

impl Scaler {
    /// `|w0| |K0_i(t)| + |w1| |K1_i(t)|` for every `i`.
    pub fn values(&self, t: f64) -> Vec<f64> {
        self.apply(t, Term::value_scale)
    }
    /// The same for derivatives.
    pub fn derivs(&self, t: f64) -> Vec<f64> {
        self.apply(t, Term::deriv_scale)
    }
    fn apply(&self, t: f64, f: fn(&Term, f64) -> f64) -> Vec<f64> {
        self.terms[0]
            .iter()
            .zip(&self.terms[1])
            .map(|(x, y)| self.w[0] * f(x, t) + self.w[1] * f(y, t))
            .collect()
    }
}

/// A polynomial over a common denominator, `(Σ a_k t^k) / L` with integer `a_k`, `L > 0`: for
/// fast exact sign tests.
pub struct IntPoly {
    a: Vec<BigInt>,
}

impl IntPoly {
    /// The integer numerator polynomial of `p` (same sign as `p` everywhere).
    pub fn new(p: &Poly) -> IntPoly {
        let l = p.c.iter().fold(BigInt::one(), |l, x| lcm(&l, x.denom()));
        IntPoly {
            a: p.c.iter().map(|c| c.numer() * (&l / c.denom())).collect(),
        }
    }
    /// The sign of the polynomial at `t` (exact).
    pub fn sign_at(&self, t: &Q) -> Ordering {
        let (num, den) = (t.numer(), t.denom());
        let mut acc = BigInt::zero();
        let mut dpow = BigInt::one();
        for a in self.a.iter().rev() {
            acc = acc * num + a * &dpow;
            dpow *= den;
        }
        acc.cmp(&BigInt::zero())
    }
}

/// Values of polynomials at `t`.
pub fn eval_all(polys: &[Poly], t: &Q) -> Vec<Q> {
    polys.iter().map(|p| p.eval(t)).collect()
}

/// Derivatives of polynomials at `t`.
pub fn deriv_all(polys: &[Poly], t: &Q) -> Vec<Q> {
    polys.iter().map(|p| p.deriv().eval(t)).collect()
}

// ---------------------------------------------------------------------------------------------
// Conversion to Bernstein by solving the change of basis
// ---------------------------------------------------------------------------------------------

/// Power-basis coefficient table of the degree-`n` Bernstein polynomials: `T[j][k]` is the
/// coefficient of `t^k` in `B_j` (upper triangular: `B_j = O(t^j)`, `T[j][j] = C(n, j)`).
pub fn bernstein_power_table(n: usize) -> Vec<Vec<Q>> {
    bernstein_terms(n)
        .iter()
        .map(|b| {
            let p = b.poly();
            (0..=n).map(|k| p.coeff(k)).collect()
        })
        .collect()
}

/// Bernstein coefficients of polynomials of degree ≤ `n`: row `i` holds `m_ij` with
/// `polys[i] = Σ_j m_ij B_j`. Obtained by solving `Σ_j m_ij T[j][k] = p_ik` (the power
/// coefficients) exactly; `T` is triangular, so forward substitution in `k` solves it.
pub fn to_bernstein(polys: &[Poly], n: usize) -> Vec<Vec<Q>> {
    let tab = bernstein_power_table(n);
    polys
        .iter()
        .map(|p| {
            assert!(p.degree() <= n, "polynomial of degree > n");
            let mut m = vec![Q::zero(); n + 1];
            for k in 0..=n {
                let mut r = p.coeff(k);
                for j in 0..k {
                    if !m[j].is_zero() && !tab[j][k].is_zero() {
                        r -= &m[j] * &tab[j][k];
                    }
                }
                m[k] = r / &tab[k][k];
            }
            m
        })
        .collect()
}

/// The exact conversion matrix of a family (row `i` = Bernstein coefficients of function `i`).
pub fn matrix(fam: &Fam, n: usize) -> Vec<Vec<Q>> {
    to_bernstein(&fam.polys(n), n)
}

/// Exact determinant: rows scaled to integers (lcm of denominators), then fraction-free
/// Bareiss elimination on `BigInt` with row swaps.
pub fn det(m: &[Vec<Q>]) -> Q {
    let k = m.len();
    let mut scale = Q::one();
    let mut a: Vec<Vec<BigInt>> = m
        .iter()
        .map(|row| {
            let l = row.iter().fold(BigInt::one(), |l, x| lcm(&l, x.denom()));
            scale *= Q::from_integer(l.clone());
            row.iter()
                .map(|x| x.numer() * (&l / x.denom()))
                .collect::<Vec<_>>()
        })
        .collect();
    let mut sign = BigInt::one();
    let mut prev = BigInt::one();
    for c in 0..k {
        if a[c][c].is_zero() {
            match (c + 1..k).find(|&r| !a[r][c].is_zero()) {
                Some(r) => {
                    a.swap(c, r);
                    sign = -sign;
                }
                None => return Q::zero(),
            }
        }
        for r in c + 1..k {
            for j in c + 1..k {
                let v = (&a[r][j] * &a[c][c] - &a[r][c] * &a[c][j]) / &prev;
                a[r][j] = v;
            }
            a[r][c] = BigInt::zero();
        }
        prev = a[c][c].clone();
    }
    Q::from_integer(sign * prev) / scale
}

/// Least common multiple.
pub fn lcm(a: &BigInt, b: &BigInt) -> BigInt {
    let g = gcd(a, b);
    (a / &g) * b
}

/// Greatest common divisor (nonnegative).
pub fn gcd(a: &BigInt, b: &BigInt) -> BigInt {
    let (mut x, mut y) = (a.abs(), b.abs());
    while !y.is_zero() {
        let r = &x % &y;
        x = y;
        y = r;
    }
    x
}

// ---------------------------------------------------------------------------------------------
// Exact curves
// ---------------------------------------------------------------------------------------------

/// An exact point: its coordinates.
pub type QPoint = Vec<Q>;

/// `Σ_i P_i f_i(t)` coordinate by coordinate.
pub fn combine(points: &[QPoint], weights: &[Q]) -> QPoint {
    let d = points[0].len();
    (0..d)
        .map(|k| {
            points
                .iter()
                .zip(weights)
                .fold(Q::zero(), |acc, (p, w)| acc + &p[k] * w)
        })
        .collect()
}

/// `V = P·M`: `V_j = Σ_i M_ij P_i`.
pub fn points_times_matrix(points: &[QPoint], m: &[Vec<Q>]) -> Vec<QPoint> {
    let n = points.len() - 1;
    (0..=n)
        .map(|j| {
            let col: Vec<Q> = (0..=n).map(|i| m[i][j].clone()).collect();
            combine(points, &col)
        })
        .collect()
}

/// Largest `|coordinate|` over exact points.
pub fn max_abs(points: &[QPoint]) -> Q {
    points
        .iter()
        .flat_map(|p| p.iter())
        .map(|x| x.abs())
        .max_by(|a, b| a.partial_cmp(b).unwrap_or(Ordering::Equal))
        .unwrap_or_else(Q::zero)
}

/// The exact value of a glam `DVec2` as a point.
pub fn dvec2_q(p: ballcurve::glam::DVec2) -> QPoint {
    vec![f64_to_q(p.x), f64_to_q(p.y)]
}

/// The exact value of a glam `DVec3` as a point.
pub fn dvec3_q(p: ballcurve::glam::DVec3) -> QPoint {
    vec![f64_to_q(p.x), f64_to_q(p.y), f64_to_q(p.z)]
}

/// The exact classic bases of one degree and their exact Bernstein matrices, computed once
/// and blended for every parameter (the conversion is linear, so the matrix of a blend is the
/// blend of the matrices).
pub struct Degree {
    /// The degree.
    pub n: usize,
    /// Bernstein, Said-Ball, Wang-Ball polynomials.
    pub polys: [Vec<Poly>; 3],
    /// Their Bernstein matrices, solved from the power basis (computed on first use).
    matrices: std::cell::OnceCell<[Vec<Vec<Q>>; 3]>,
}

fn kind_index(k: Kind) -> usize {
    match k {
        Kind::Bernstein => 0,
        Kind::Said => 1,
        Kind::Wang => 2,
    }
}

impl Degree {
    /// Builds the reference for degree `n`.
    pub fn new(n: usize) -> Degree {
        let polys = [Kind::Bernstein, Kind::Said, Kind::Wang].map(|k| classic(k, n));
        Degree {
            n,
            polys,
            matrices: std::cell::OnceCell::new(),
        }
    }

    /// The three classic matrices.
    pub fn matrices(&self) -> &[Vec<Vec<Q>>; 3] {
        self.matrices
            .get_or_init(|| [0, 1, 2].map(|k| to_bernstein(&self.polys[k], self.n)))
    }

    /// The family's `n + 1` polynomials.
    pub fn polys(&self, fam: &Fam) -> Vec<Poly> {
        let [(w0, k0), (w1, k1)] = fam.parts();
        let (a, b) = (&self.polys[kind_index(k0)], &self.polys[kind_index(k1)]);
        a.iter()
            .zip(b)
            .map(|(x, y)| &x.scale(&w0) + &y.scale(&w1))
            .collect()
    }

    /// The family's two weights, each with its classic basis's matrix.
    fn weighted_matrices(&self, fam: &Fam) -> [(Q, &Vec<Vec<Q>>); 2] {
        fam.parts()
            .map(|(w, k)| (w, &self.matrices()[kind_index(k)]))
    }

    /// The family's Bernstein matrix.
    pub fn matrix(&self, fam: &Fam) -> Vec<Vec<Q>> {
        let [(w0, a), (w1, b)] = self.weighted_matrices(fam);
        a.iter()
            .zip(b)
            .map(|(x, y)| x.iter().zip(y).map(|(u, v)| u * &w0 + v * &w1).collect())
            .collect()
    }

    /// Error scale of each matrix entry: `|w0| |K0_ij| + |w1| |K1_ij|`.
    pub fn matrix_scale(&self, fam: &Fam) -> Vec<Vec<f64>> {
        let [(w0, a), (w1, b)] = self.weighted_matrices(fam);
        a.iter()
            .zip(b)
            .map(|(x, y)| {
                x.iter()
                    .zip(y)
                    .map(|(u, v)| q_to_f64(&(u.abs() * w0.abs() + v.abs() * w1.abs())))
                    .collect()
            })
            .collect()
    }
}

/// Checks `|computed − exact| ≤ k · ε · scale` for many values and remembers the largest
/// observed `|computed − exact| / (ε · scale)` (printed by [`ErrorTracker::report`], visible
/// with `--nocapture`).
pub struct ErrorTracker {
    name: &'static str,
    k: f64,
    eps: f64,
    worst: f64,
    count: usize,
}

impl ErrorTracker {
    /// A tracker asserting errors of at most `k` units of `eps · scale`.
    pub fn new(name: &'static str, k: f64, eps: f64) -> ErrorTracker {
        ErrorTracker {
            name,
            k,
            eps,
            worst: 0.0,
            count: 0,
        }
    }

    /// One comparison. `scale` must be positive unless the value is exact.
    pub fn check(&mut self, computed: f64, exact: &Q, scale: f64, what: impl Fn() -> String) {
        self.count += 1;
        assert!(
            computed.is_finite(),
            "{}: {} is not finite",
            self.name,
            what()
        );
        let err = (f64_to_q(computed) - exact).abs();
        if err.is_zero() {
            return;
        }
        let unit = scale * self.eps;
        let err = q_to_f64(&err);
        assert!(
            unit > 0.0,
            "{}: {}: nonzero error {err:e} with zero scale",
            self.name,
            what()
        );
        let r = err / unit;
        if r > self.worst {
            self.worst = r;
        }
        assert!(
            r <= self.k,
            "{}: {}: computed {computed:e}, exact {:e}: error {r:.2} units > {} (scale {scale:e})",
            self.name,
            what(),
            q_to_f64(exact),
            self.k
        );
    }

    /// Prints the worst error seen and the number of comparisons.
    pub fn report(&self) {
        eprintln!(
            "{}: {} comparisons, worst error {:.3} units (bound {})",
            self.name, self.count, self.worst, self.k
        );
        assert!(self.count > 0, "{}: nothing compared", self.name);
    }
}

// ---------------------------------------------------------------------------------------------
// Energies (for tests/fit.rs, tests/spline.rs): exact integrals of exact polynomials
// ---------------------------------------------------------------------------------------------

/// `∫₀¹ p(t) dt = Σ c_k / (k + 1)`, monomial by monomial.
pub fn integrate01(p: &Poly) -> Q {
    (0..=p.degree()).fold(Q::zero(), |acc, k| acc + p.coeff(k) / qi(k as i64 + 1))
}

/// The coordinates of `Σ P_i f_i(t)` as exact polynomials (one per coordinate).
pub fn curve_coords(basis: &[Poly], points: &[QPoint]) -> Vec<Poly> {
    let d = points[0].len();
    (0..d)
        .map(|k| {
            basis
                .iter()
                .zip(points)
                .fold(Poly::zero(), |acc, (f, p)| &acc + &f.scale(&p[k]))
        })
        .collect()
}

/// `∫₀¹ u⁽ʳ⁾(t)·v⁽ʳ⁾(t) dt` for exact curves given by coordinate polynomials: the product
/// expanded and integrated monomial by monomial.
pub fn inner_derivative(u: &[Poly], v: &[Poly], r: usize) -> Q {
    u.iter().zip(v).fold(Q::zero(), |acc, (a, b)| {
        let (mut a, mut b) = (a.clone(), b.clone());
        for _ in 0..r {
            a = a.deriv();
            b = b.deriv();
        }
        acc + integrate01(&(&a * &b))
    })
}

/// The exact twin of a crate family: [`Fam::of`].
pub fn fam_of(f: ballcurve::Family) -> Fam {
    Fam::of(f)
}
