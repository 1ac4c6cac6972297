//! Exact helpers for the geometry tests (independent of the code under test): Sturm sequences
//! of rational polynomials, root isolation to a width of `2⁻¹⁰⁰`, and the exact power-basis
//! coordinates of a curve from its family's exact basis polynomials.
#![allow(dead_code)]

use num_traits::{One, Signed, Zero};

use crate::common::{f64_to_q, q_to_f64, Fam, Poly, Q};

/// `a mod b` (polynomial remainder, `b ≠ 0`).
pub fn rem(a: &Poly, b: &Poly) -> Poly {
    let db = b.degree();
    let lead = b.coeff(db);
    let mut r = a.clone();
    while !r.is_zero() && r.degree() >= db {
        let dr = r.degree();
        let f = r.coeff(dr) / &lead;
        let mut c = vec![Q::zero(); dr - db + 1];
        c[dr - db] = f;
        r = &r - &(&Poly::from_coeffs(c) * b);
    }
    r
}

/// The Sturm sequence `p, p′, −rem(p, p′), …` (valid for non-squarefree `p`: it counts
/// distinct real roots).
pub fn sturm(p: &Poly) -> Vec<Poly> {
    let mut s = vec![p.clone(), p.deriv()];
    while !s[s.len() - 1].is_zero() {
        let n = s.len();
        let r = rem(&s[n - 2], &s[n - 1]);
        if r.is_zero() {
            break;
        }
        s.push(-&r);
    }
    s
}

fn variations(s: &[Poly], t: &Q) -> usize {
    let mut last = 0i8;
    let mut v = 0;
    for p in s {
        let x = p.eval(t);
        let sg = if x.is_positive() {
            1
        } else if x.is_negative() {
            -1
        } else {
            0
        };
        if sg != 0 {
            if last != 0 && sg != last {
                v += 1;
            }
            last = sg;
        }
    }
    v
}

/// Distinct roots of `p` in `(a, b]`.
pub fn count(s: &[Poly], a: &Q, b: &Q) -> usize {
    variations(s, a) - variations(s, b)
}

/// An exact root: an interval `(lo, hi]` of width `≤ 2⁻¹⁰⁰` holding exactly one distinct root,
/// and whether the root has odd multiplicity (`p` changes sign across it).
#[derive(Clone, Debug)]
pub struct Root {
    pub lo: Q,
    pub hi: Q,
    pub odd: bool,
}

impl Root {
    /// The midpoint as `f64` (the root to ~1e−30, then rounded).
    pub fn f64(&self) -> f64 {
        q_to_f64(&((&self.lo + &self.hi) / Q::from_integer(2.into())))
    }
    pub fn mid(&self) -> Q {
        (&self.lo + &self.hi) / Q::from_integer(2.into())
    }
}

/// Every distinct real root of `p ≠ 0` in `(a, b]`, ascending.
pub fn isolate(p: &Poly, a: &Q, b: &Q) -> Vec<Root> {
    assert!(!p.is_zero());
    let s = sturm(p);
    let mut out = Vec::new();
    let width = Q::new(1.into(), num_bigint::BigInt::one() << 100usize);
    let mut stack = vec![(a.clone(), b.clone())];
    while let Some((lo, hi)) = stack.pop() {
        let k = count(&s, &lo, &hi);
        if k == 0 {
            continue;
        }
        if k == 1 {
            let (plo, phi) = (p.eval(&lo), p.eval(&hi));
            if phi.is_zero() {
                out.push(Root {
                    lo: hi.clone(),
                    hi,
                    odd: true,
                });
                continue;
            }
            if (&plo * &phi).is_negative() {
                // One simple sign change: bisection on the sign of p alone.
                let (mut a, mut b) = (lo, hi);
                let neg = plo.is_negative();
                while &b - &a > width {
                    let m = (&a + &b) / Q::from_integer(2.into());
                    let v = p.eval(&m);
                    if v.is_zero() {
                        a = m.clone();
                        b = m;
                        break;
                    }
                    if v.is_negative() == neg {
                        a = m;
                    } else {
                        b = m;
                    }
                }
                out.push(Root {
                    lo: a,
                    hi: b,
                    odd: true,
                });
                continue;
            }
            if &hi - &lo <= width {
                out.push(Root { lo, hi, odd: false });
                continue;
            }
        }
        let mid = (&lo + &hi) / Q::from_integer(2.into());
        // Right first so that the left half is processed first (ascending output).
        stack.push((mid.clone(), hi));
        stack.push((lo, mid));
    }
    out
}

/// `t ∈ [0, 1]` roots of `p ≠ 0` (the root at 0 included), ascending.
pub fn roots01(p: &Poly) -> Vec<Root> {
    let mut r = Vec::new();
    if p.eval(&Q::zero()).is_zero() {
        r.push(Root {
            lo: Q::zero(),
            hi: Q::zero(),
            odd: true,
        });
    }
    r.extend(isolate(p, &Q::zero(), &Q::one()));
    r
}

/// Open-interval roots `t ∈ (0, 1)`.
pub fn roots_open(p: &Poly) -> Vec<Root> {
    let one = Q::one();
    isolate(p, &Q::zero(), &one)
        .into_iter()
        .filter(|r| r.hi != one || !p.eval(&one).is_zero())
        .collect()
}

/// The exact coordinate polynomials `Σ Pᵢ,ₖ fᵢ(t)` of a curve of `fam` with exact points.
pub fn coords(fam: &Fam, pts: &[Vec<Q>]) -> Vec<Poly> {
    let n = pts.len() - 1;
    let basis = fam.polys(n);
    (0..pts[0].len())
        .map(|k| {
            basis
                .iter()
                .zip(pts)
                .fold(Poly::zero(), |acc, (f, p)| &acc + &f.scale(&p[k]))
        })
        .collect()
}

/// `|computed − exact| ≤ tol` for a root.
pub fn close(computed: f64, exact: &Root, tol: f64) -> bool {
    (f64_to_q(computed) - exact.mid()).abs() <= f64_to_q(tol)
}
