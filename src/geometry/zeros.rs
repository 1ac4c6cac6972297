//! Complex zeros of a polynomial with certified inclusion discs: the analyticity region of
//! the arc-length integrand `|p′| = √(p′·p′)` (`arclen.rs`), shared machinery below the
//! operations.
//!
//! **Approximations.** The zeros of `P(x) = Σⱼ aⱼ xʲ` (complex `aⱼ`, degree `D`, `a_D ≠ 0`)
//! come from the closed form for `D ≤ 2` and otherwise from Laguerre's method with deflation
//! ([`laguerre`]: the zeros of least modulus first, the last two in closed form), with the
//! Aberth–Ehrlich iteration (simultaneous updates `zᵢ ← zᵢ − Nᵢ / (1 − Nᵢ Σⱼ≠ᵢ 1/(zᵢ − zⱼ))`,
//! `Nᵢ = P(zᵢ)/P′(zᵢ)`) as the fallback where an iteration does not settle. They need not be
//! accurate: the discs are what is relied on, and a poorer approximation only widens its
//! disc.
//!
//! **Certification (Braess–Hadeler).** For distinct approximations `z₁ … z_D` of the zeros
//! of a polynomial `P` of degree `D` with leading coefficient `c`, Lagrange interpolation at
//! the `zᵢ` gives the identity `P(x) = c·Πⱼ(x − zⱼ)·(1 + Σᵢ Wᵢ/(x − zᵢ))` with the Weierstrass
//! corrections `Wᵢ = P(zᵢ) / (c·Πⱼ≠ᵢ(zᵢ − zⱼ))`. At a zero `ζ` of `P` outside every disc
//! `|x − zᵢ| ≤ D·|Wᵢ|` the sum would have modulus `< D·(1/D) = 1`, so the bracket could not
//! vanish: **every zero of `P` lies in the union of the discs** (Braess & Hadeler, Numer.
//! Math. 21, 1973). The caller evaluates the true `P` at the `zᵢ` with a rounding bound and
//! gives a lower bound of `|c|`; the radii use those bounds, so the discs hold the zeros of
//! the polynomial the caller means, not of its rounded coefficients.

use crate::basis::MAX_POINTS;
use crate::float::Float;

/// The largest degree handled: `2·(MAX_POINTS − 2)`, the squared speed of a degree-24 curve
/// in 3D.
pub(crate) const MAX_ZEROS: usize = 2 * (MAX_POINTS - 2);

/// A complex number.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(crate) struct Cx {
    pub(crate) re: f64,
    pub(crate) im: f64,
}

impl Cx {
    pub(crate) const ZERO: Cx = Cx { re: 0.0, im: 0.0 };

    #[inline(always)]
    pub(crate) fn new(re: f64, im: f64) -> Cx {
        Cx { re, im }
    }
    #[inline(always)]
    pub(crate) fn add(self, o: Cx) -> Cx {
        Cx::new(self.re + o.re, self.im + o.im)
    }
    #[inline(always)]
    pub(crate) fn sub(self, o: Cx) -> Cx {
        Cx::new(self.re - o.re, self.im - o.im)
    }
    #[inline(always)]
    pub(crate) fn mul(self, o: Cx) -> Cx {
        Cx::new(
            self.re * o.re - self.im * o.im,
            self.re * o.im + self.im * o.re,
        )
    }
    #[inline(always)]
    pub(crate) fn scale(self, s: f64) -> Cx {
        Cx::new(self.re * s, self.im * s)
    }
    #[inline(always)]
    pub(crate) fn norm_sq(self) -> f64 {
        self.re * self.re + self.im * self.im
    }
    #[inline(always)]
    pub(crate) fn abs(self) -> f64 {
        Float::sqrt(self.norm_sq())
    }
    /// `self / o` (`o ≠ 0`; scaled by `o`'s larger part, so that moderate quotients of
    /// large or small numbers do not overflow).
    #[inline]
    pub(crate) fn div(self, o: Cx) -> Cx {
        if o.re.abs() >= o.im.abs() {
            let r = o.im / o.re;
            let den = o.re + o.im * r;
            Cx::new((self.re + self.im * r) / den, (self.im - self.re * r) / den)
        } else {
            let r = o.re / o.im;
            let den = o.re * r + o.im;
            Cx::new((self.re * r + self.im) / den, (self.im * r - self.re) / den)
        }
    }
    /// `1/self` by one real division (no scaling: for the root finder's moderate values).
    #[inline(always)]
    fn recip(self) -> Cx {
        let r = 1.0 / self.norm_sq();
        Cx::new(self.re * r, -self.im * r)
    }
    /// The principal square root.
    fn sqrt(self) -> Cx {
        let m = self.abs();
        if m == 0.0 {
            return Cx::ZERO;
        }
        let re = Float::sqrt(0.5 * (m + self.re.abs()));
        let other = self.im / (2.0 * re);
        if self.re >= 0.0 {
            Cx::new(re, other)
        } else if self.im >= 0.0 {
            Cx::new(other, re)
        } else {
            Cx::new(-other, -re)
        }
    }
}

/// Inclusion discs `|x − cᵢ| ≤ rᵢ` whose union holds every zero of a polynomial.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Discs<const Z: usize = MAX_ZEROS> {
    c: [Cx; Z],
    r: [f64; Z],
    len: usize,
}

impl<const Z: usize> Discs<Z> {
    /// No disc: a polynomial without zeros (a non-zero constant).
    pub(crate) const NONE: Discs<Z> = Discs {
        c: [Cx::ZERO; Z],
        r: [0.0; Z],
        len: 0,
    };

    /// The discs' centres and radii.
    #[inline]
    pub(crate) fn iter(&self) -> impl Iterator<Item = (Cx, f64)> + '_ {
        self.c[..self.len]
            .iter()
            .copied()
            .zip(self.r[..self.len].iter().copied())
    }

    /// Maps the discs by `x ↦ a + b·x` (`b > 0`).
    pub(crate) fn map(&mut self, a: f64, b: f64) {
        for (c, r) in self.c[..self.len].iter_mut().zip(&mut self.r[..self.len]) {
            // `a + b·re` rounds by at most ε relative to |a| + |b·re|.
            *r = b * *r * (1.0 + 4.0 * f64::EPSILON)
                + 2.0 * f64::EPSILON * (a.abs() + (b * c.re).abs());
            *c = Cx::new(a + b * c.re, b * c.im);
        }
    }
}

/// `(P(x), P′(x))` for `P = Σ aⱼ xʲ` (Horner).
#[inline]
fn horner2(a: &[Cx], x: Cx) -> (Cx, Cx) {
    let d = a.len() - 1;
    let (mut p, mut dp) = (a[d], Cx::ZERO);
    for aj in a[..d].iter().rev() {
        dp = dp.mul(x).add(p);
        p = p.mul(x).add(*aj);
    }
    (p, dp)
}

/// `2^(log₂(v)/d)` to within a factor of about 1.1 (`v > 0` finite): the exponent and a linear
/// reading of the mantissa, enough for a starting radius.
fn root_guess(v: f64, d: usize) -> f64 {
    let bits = v.to_bits();
    let e = ((bits >> 52) & 0x7ff) as f64 - 1023.0;
    let m = f64::from_bits((bits & ((1u64 << 52) - 1)) | (1023u64 << 52)); // in [1, 2)
    let l = (e + (m - 1.0)) / d as f64; // ≈ log₂(v)/d
    let (i, f) = (l.floor_(), l - l.floor_());
    let base = f64::from_bits(((i as i64 + 1023).clamp(1, 2046) as u64) << 52);
    base * (1.0 + f)
}

trait Floor {
    fn floor_(self) -> f64;
}
impl Floor for f64 {
    #[inline]
    fn floor_(self) -> f64 {
        let t = self as i64 as f64;
        if t > self {
            t - 1.0
        } else {
            t
        }
    }
}

/// Approximations of the `D` zeros of `P = Σ aⱼ xʲ` (`a.len() = D + 1 ≥ 2`, `a_D ≠ 0`,
/// `D ≤ MAX_ZEROS`, `z.len() ≥ D`) into `z[..D]`; `false` when the iteration produced non-finite values.
pub(crate) fn approximate(a: &[Cx], z: &mut [Cx]) -> bool {
    let d = a.len() - 1;
    match d {
        1 => z[0] = a[0].div(a[1]).scale(-1.0),
        2 => quadratic(a, z),
        _ => {
            if !laguerre(a, z) && !aberth(a, z) {
                return false;
            }
        }
    }
    z[..d].iter().all(|x| x.re.is_finite() && x.im.is_finite())
}

/// The two zeros of `a₂x² + a₁x + a₀` into `z[..2]`: the one of larger modulus without
/// cancellation, `q/a₂` with `q = −(a₁ ± √(a₁² − 4a₀a₂))/2`, the other from the product,
/// `a₀/q`. The two reciprocals are independent of each other's chains. (Coefficients whose
/// squares overflow give non-finite approximations.)
fn quadratic(a: &[Cx], z: &mut [Cx]) {
    let inv_lead = a[2].recip();
    let s = a[1].mul(a[1]).sub(a[0].mul(a[2]).scale(4.0)).sqrt();
    let sign = if a[1].re * s.re + a[1].im * s.im >= 0.0 {
        1.0
    } else {
        -1.0
    };
    let q = a[1].add(s.scale(sign)).scale(-0.5);
    if q == Cx::ZERO {
        z[0] = Cx::ZERO;
        z[1] = Cx::ZERO;
    } else {
        z[0] = q.mul(inv_lead);
        z[1] = a[0].mul(q.recip());
    }
}

/// Whether an iteration that has just stepped by `step` to `x` has settled: `|step|` below
/// `10⁻⁴·max(1, |x|)` (both [`laguerre`] and [`aberth`] converge cubically, so that step
/// already took `x` to about `10⁻¹²` of a simple zero).
#[inline(always)]
fn settled(step: Cx, x: Cx) -> bool {
    step.norm_sq() <= 1e-8 * x.norm_sq().max(1.0)
}

/// `(P(x), P′(x), P″(x)/2)` for `P = Σ aⱼ xʲ` (Horner).
#[inline(always)]
fn horner3(a: &[Cx], x: Cx) -> (Cx, Cx, Cx) {
    let d = a.len() - 1;
    let (mut p, mut dp, mut d2) = (a[d], Cx::ZERO, Cx::ZERO);
    for aj in a[..d].iter().rev() {
        d2 = d2.mul(x).add(dp);
        dp = dp.mul(x).add(p);
        p = p.mul(x).add(*aj);
    }
    (p, dp, d2)
}

/// One Laguerre step for the zero of `P = Σ qⱼ xʲ` (degree `n`) near `x`:
/// `n / (G ± √((n − 1)(nH − G²)))`, `G = P′/P`, `H = G² − P″/P`, the sign giving the larger
/// denominator; zero at a zero of `P`, `None` when the denominator vanishes or the step is not
/// finite.
#[inline(always)]
fn laguerre_step(q: &[Cx], x: Cx) -> Option<Cx> {
    let n = (q.len() - 1) as f64;
    let (p, dp, d2) = horner3(q, x);
    if p == Cx::ZERO {
        return Some(Cx::ZERO);
    }
    let ip = p.recip();
    let g = dp.mul(ip);
    let g2 = g.mul(g);
    let h = g2.sub(d2.mul(ip).scale(2.0));
    let s = h.scale(n).sub(g2).scale(n - 1.0).sqrt();
    let (gp, gm) = (g.add(s), g.sub(s));
    let den = if gp.norm_sq() >= gm.norm_sq() { gp } else { gm };
    let step = den.recip().scale(n);
    (den != Cx::ZERO && step.re.is_finite() && step.im.is_finite()).then_some(step)
}

/// Laguerre's method with deflation (degree `D ≥ 3`): each zero of the deflated polynomial
/// from `0`, so that the zeros of least modulus come first and forward deflation is stable;
/// the last two from the quadratic quotient in closed form. An iteration stops once its step
/// is below `10⁻⁴·max(1, |x|)`, as the Aberth sweeps did: Laguerre's method converges
/// cubically to a simple zero (and from almost every start), so that step already took `x`
/// to about `10⁻¹²` of it. (At `10⁻²` or `10⁻³`, zeros of modulus `10⁻²` got discs as wide
/// as themselves: the unit test below.) The approximations need not be more accurate:
/// [`certify`] draws its discs around them on the true polynomial. `false` when an
/// iteration does not stop in 40 steps or leaves the finite numbers (then [`aberth`] is
/// used).
///
/// Against the Aberth sweeps it replaced (the fallback now), on the sextic α- and β-curves
/// of the geometry bench (degree-5 `w`): 11.3–11.8 Laguerre steps per curve instead of 5.8
/// sweeps of 5 updates each; `arc_length` about 30 % fewer instructions. The steps form one
/// dependency chain (the sweeps' updates were independent), so the time fell less.
fn laguerre(a: &[Cx], z: &mut [Cx]) -> bool {
    let d = a.len() - 1;
    let mut b = [Cx::ZERO; MAX_ZEROS + 1];
    b[..=d].copy_from_slice(a);
    for m in (3..=d).rev() {
        let mut x = Cx::ZERO;
        let mut done = false;
        for _ in 0..40 {
            let Some(step) = laguerre_step(&b[..=m], x) else {
                return false;
            };
            x = x.sub(step);
            if settled(step, x) {
                done = true;
                break;
            }
        }
        if !done {
            return false;
        }
        z[d - m] = x;
        // b ← b / (· − x): the quotient's coefficients from the top.
        let mut carry = b[m];
        for j in (0..m).rev() {
            let next = b[j].add(carry.mul(x));
            b[j] = carry;
            carry = next;
        }
    }
    quadratic(&b[..3], &mut z[d - 2..]);
    true
}

/// The Aberth–Ehrlich iteration (degree `D ≥ 3`, the fallback of [`laguerre`]), from starting
/// points on a circle of the zeros' geometric-mean modulus, rotated off the axes (the
/// classical choice); `false` when a step is not finite.
fn aberth(a: &[Cx], z: &mut [Cx]) -> bool {
    let d = a.len() - 1;
    let lead = a[d];
    let a0 = a[0].abs();
    let r0 = if a0 > 0.0 {
        root_guess(a0 / lead.abs(), d)
    } else {
        1.0
    };
    let r0 = if r0.is_finite() && r0 > 0.0 { r0 } else { 1.0 };
    // The rotation by 2π/d from its Taylor series (d ≥ 3: the angle is ≤ 2.1).
    let th = 2.0 * core::f64::consts::PI / d as f64;
    let (mut c, mut s, mut term) = (0.0, 0.0, 1.0);
    for k in 0..24 {
        if k % 2 == 0 {
            c += if k % 4 == 0 { term } else { -term };
        } else {
            s += if k % 4 == 1 { term } else { -term };
        }
        term *= th / (k + 1) as f64;
    }
    let rot = Cx::new(c, s);
    let mut w = Cx::new(r0 * 0.6, r0 * 0.8);
    for zi in z[..d].iter_mut() {
        *zi = w;
        w = w.mul(rot);
    }
    // Simultaneous (Jacobi) sweeps: the sums Σⱼ 1/(zᵢ − zⱼ) of a sweep from the same
    // approximations (each pair's reciprocal serving both of its sums), so that the
    // roots' Horner and division chains are independent of each other (they overlap
    // in the pipeline); a step then only moves its own zᵢ.
    let mut done = [false; MAX_ZEROS];
    let mut sums = [Cx::ZERO; MAX_ZEROS];
    for _ in 0..80 {
        for i in 0..d {
            sums[i] = Cx::ZERO;
            for j in 0..i {
                let r = z[i].sub(z[j]).recip();
                sums[i] = sums[i].add(r);
                sums[j] = sums[j].sub(r);
            }
        }
        let mut all = true;
        for i in 0..d {
            if done[i] {
                continue;
            }
            let (p, dp) = horner2(a, z[i]);
            if p == Cx::ZERO {
                done[i] = true;
                continue;
            }
            // N = p/p′, then the Aberth step N/(1 − N·Σ 1/(zᵢ − zⱼ)), each
            // reciprocal with one real division (the approximations' accuracy does
            // not matter, only the discs').
            let newton = p.mul(dp.recip());
            let step = newton.mul(Cx::new(1.0, 0.0).sub(newton.mul(sums[i])).recip());
            if !(step.re.is_finite() && step.im.is_finite()) {
                return false;
            }
            z[i] = z[i].sub(step);
            if settled(step, z[i]) {
                done[i] = true;
            } else {
                all = false;
            }
        }
        if all {
            break;
        }
    }
    true
}

/// The Braess–Hadeler discs of the approximations `z[..d]` (module docs) into `out`:
/// `eval(zᵢ)` returns `P(zᵢ)` computed and a bound of its rounding error, `lead_low` is a
/// lower bound of the true leading coefficient's modulus. `false` (and `out` unusable) when
/// two approximations coincide or a bound is not finite.
pub(crate) fn certify<const Z: usize>(
    z: &[Cx],
    lead_low: f64,
    mut eval: impl FnMut(Cx) -> (Cx, f64),
    out: &mut Discs<Z>,
) -> bool {
    let d = z.len();
    if lead_low.is_nan() || lead_low <= 0.0 || d > Z {
        return false;
    }
    for (i, &zi) in z.iter().enumerate() {
        let (p, err) = eval(zi);
        let mut prod = 1.0f64;
        for (j, &zj) in z.iter().enumerate() {
            if j != i {
                prod *= zi.sub(zj).abs();
            }
        }
        // Rounding of the product, the moduli and the quotient: below 4dε relative each.
        let r =
            d as f64 * (p.abs() + err) / (lead_low * prod) * (1.0 + 16.0 * d as f64 * f64::EPSILON);
        if !(r.is_finite() && prod > 0.0) {
            return false;
        }
        out.c[i] = zi;
        out.r[i] = r;
    }
    out.len = d;
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    fn poly_from_roots(roots: &[Cx], lead: Cx) -> ([Cx; MAX_ZEROS + 1], usize) {
        let mut a = [Cx::ZERO; MAX_ZEROS + 1];
        a[0] = lead;
        let mut d = 0;
        for &r in roots {
            // multiply by (x − r)
            d += 1;
            for j in (1..=d).rev() {
                a[j] = a[j - 1].sub(a[j].mul(r));
            }
            a[0] = Cx::ZERO.sub(a[0].mul(r));
        }
        (a, d)
    }

    /// `P(x)` (Horner) and a generous bound of its rounding error, `8dε Σ|aⱼ||x|ʲ`.
    fn value_with_bound(a: &[Cx], x: Cx) -> (Cx, f64) {
        let d = a.len() - 1;
        let mut m = 0.0;
        for aj in a.iter().rev() {
            m = m * x.abs() + aj.abs();
        }
        (horner2(a, x).0, 8.0 * d as f64 * f64::EPSILON * m)
    }

    /// Every true root lies in some disc, and the discs are small for separated roots.
    #[test]
    fn discs_contain_the_roots() {
        let cases: [&[Cx]; 5] = [
            &[Cx::new(0.5, 0.3), Cx::new(-2.0, 1.0)],
            &[Cx::new(0.5, 0.3), Cx::new(0.5, -0.3), Cx::new(3.0, 0.0)],
            &[
                Cx::new(1.0, 1.0),
                Cx::new(-1.0, 1.0),
                Cx::new(0.25, -0.5),
                Cx::new(0.0, 2.0),
                Cx::new(7.0, -3.0),
            ],
            // a double root and a near-double pair
            &[
                Cx::new(0.2, 0.1),
                Cx::new(0.2, 0.1),
                Cx::new(0.6, 0.0),
                Cx::new(0.6, 1e-7),
            ],
            &[
                Cx::new(1e-3, 0.0),
                Cx::new(-50.0, 20.0),
                Cx::new(0.1, 0.9),
                Cx::new(0.3, -0.2),
                Cx::new(-0.7, 0.4),
                Cx::new(2.0, 2.0),
            ],
        ];
        for roots in cases {
            let lead = Cx::new(2.0, -1.0);
            let (a, d) = poly_from_roots(roots, lead);
            let a = &a[..=d];
            let mut z = [Cx::ZERO; MAX_ZEROS];
            assert!(approximate(a, &mut z));
            let mut discs = Discs::<MAX_ZEROS>::NONE;
            if !certify(
                &z[..d],
                lead.abs() * (1.0 - 1e-15),
                |x| value_with_bound(a, x),
                &mut discs,
            ) {
                // coincident approximations of the double root are allowed to fail
                assert!(roots[0] == roots[1]);
                continue;
            }
            for r in roots {
                assert!(
                    discs.iter().any(|(c, rad)| c.sub(*r).abs() <= rad),
                    "{r:?} not in {discs:?}"
                );
            }
            if roots.len() == 2 {
                for (_, rad) in discs.iter() {
                    assert!(rad < 1e-12);
                }
            }
        }
    }

    /// Random zero sets of degrees 3–12 (moduli over four decades, some pairs 10⁻⁶ apart):
    /// Laguerre's method itself settles on every one, and the discs certified around its
    /// approximations hold every true zero.
    #[test]
    fn laguerre_discs_contain_random_zeros() {
        let mut next = crate::geometry::test_uniform(0x2026_1225);
        for case in 0..400 {
            let d = 3 + case % 10;
            let mut roots = [Cx::ZERO; 12];
            for i in 0..d {
                let m = 10f64.powf(4.0 * next() - 2.0);
                let (u, v) = (2.0 * next() - 1.0, 2.0 * next() - 1.0);
                roots[i] = if case % 7 == 0 && i == 1 {
                    roots[0].add(Cx::new(1e-6, 0.0))
                } else {
                    Cx::new(m * u, m * v)
                };
            }
            let roots = &roots[..d];
            let lead = Cx::new(1.0 + next(), next() - 0.5);
            let (a, _) = poly_from_roots(roots, lead);
            let a = &a[..=d];
            let mut z = [Cx::ZERO; MAX_ZEROS];
            assert!(laguerre(a, &mut z), "case {case}: {roots:?}");
            let mut discs = Discs::<MAX_ZEROS>::NONE;
            assert!(certify(
                &z[..d],
                lead.abs() * (1.0 - 1e-15),
                |x| value_with_bound(a, x),
                &mut discs
            ));
            for r in roots {
                assert!(
                    discs.iter().any(|(c, rad)| c.sub(*r).abs() <= rad),
                    "case {case}: {r:?} not in {discs:?}"
                );
            }
            // The approximations are close: discs small against their centres' moduli
            // (separated zeros; the clustered pair shares a wider disc).
            if case % 7 != 0 {
                for (c, rad) in discs.iter() {
                    assert!(rad <= 1e-4 * c.abs().max(1.0), "case {case}: {discs:?}");
                }
            }
        }
    }
}
