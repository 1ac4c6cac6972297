//! [`FixedVec`]: a fixed-capacity list that derefs to a slice (no allocation, `no_std`).

use core::ops::Deref;

/// Up to `N` values of `T` in an inline array; derefs to `[T]` (the first [`len`](Self::len)).
///
/// The geometry toolkit returns its bounded results in these (roots, crossings, intersection
/// pairs): `N` is the degree bound of the problem (at most `2n − 1` roots of a nearest-point
/// equation, `n` crossings of a line, `n·m` points of two curves), so a result never exceeds it.
///
/// ```
/// use ballcurve::geometry::FixedVec;
/// let mut v: FixedVec<f64, 4> = FixedVec::new();
/// assert!(v.push(0.5));
/// assert_eq!(&v[..], &[0.5]);
/// ```
#[derive(Clone, Copy)]
pub struct FixedVec<T, const N: usize> {
    len: usize,
    items: [T; N],
}

impl<T: Copy + Default, const N: usize> FixedVec<T, N> {
    /// An empty list.
    #[inline]
    pub fn new() -> Self {
        Self {
            len: 0,
            items: [T::default(); N],
        }
    }
}

impl<T: Copy + Default, const N: usize> Default for FixedVec<T, N> {
    fn default() -> Self {
        Self::new()
    }
}

impl<T: Copy, const N: usize> FixedVec<T, N> {
    /// The capacity `N`.
    pub const CAPACITY: usize = N;

    /// Appends `x`; returns `false` (and drops `x`) when the list is full.
    #[inline]
    pub fn push(&mut self, x: T) -> bool {
        if self.len < N {
            self.items[self.len] = x;
            self.len += 1;
            true
        } else {
            false
        }
    }

    /// Number of values.
    #[inline]
    pub fn len(&self) -> usize {
        self.len
    }

    /// No values.
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Keeps the first `len` values (no effect when `len ≥ self.len()`).
    #[inline]
    pub fn truncate(&mut self, len: usize) {
        self.len = self.len.min(len);
    }

    /// The values as a mutable slice.
    #[inline]
    pub fn as_mut_slice(&mut self) -> &mut [T] {
        &mut self.items[..self.len]
    }

    /// Sorts the values by `less` (stable insertion sort: the lists are short and mostly
    /// ordered already — roots come ascending per piece — and it is a few hundred bytes of
    /// code, where `sort_unstable_by` is some 10 KiB in the `.wasm`).
    pub(crate) fn sort_by(&mut self, mut less: impl FnMut(&T, &T) -> bool) {
        let v = self.as_mut_slice();
        for i in 1..v.len() {
            let x = v[i];
            let mut j = i;
            while j > 0 && less(&x, &v[j - 1]) {
                v[j] = v[j - 1];
                j -= 1;
            }
            v[j] = x;
        }
    }

    /// Keeps the values for which `keep` is true, in order.
    pub fn retain(&mut self, mut keep: impl FnMut(&T) -> bool) {
        let mut j = 0;
        for i in 0..self.len {
            if keep(&self.items[i]) {
                self.items[j] = self.items[i];
                j += 1;
            }
        }
        self.len = j;
    }
}

impl<T, const N: usize> Deref for FixedVec<T, N> {
    type Target = [T];
    #[inline]
    fn deref(&self) -> &[T] {
        &self.items[..self.len]
    }
}

impl<T: core::fmt::Debug, const N: usize> core::fmt::Debug for FixedVec<T, N> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_list().entries(self.iter()).finish()
    }
}

impl<T: PartialEq, const N: usize> PartialEq for FixedVec<T, N> {
    fn eq(&self, other: &Self) -> bool {
        **self == **other
    }
}

impl<'a, T, const N: usize> IntoIterator for &'a FixedVec<T, N> {
    type Item = &'a T;
    type IntoIter = core::slice::Iter<'a, T>;
    fn into_iter(self) -> Self::IntoIter {
        self.iter()
    }
}

/// A bounded list kept in a small [`FixedVec`] when it fits (capacity `S`) and in a large one
/// (capacity `L`, the problem's bound) otherwise; derefs to `[T]` like either.
///
/// Why two: making a `FixedVec` writes its whole array (safe Rust initializes every slot),
/// and the bound of a curve–curve intersection is `n·m ≤ 576` pairs, 9 KiB, while a cubic
/// pair has at most 9. Writing 9 KiB cost about 7 % of a cubic–cubic `intersect`; the small
/// list is tried first and the large one only when the small one overflows.
///
/// ```
/// use ballcurve::{Curve, glam::DVec2};
/// let c = Curve::bezier(&[DVec2::new(0., 0.), DVec2::new(1., 2.), DVec2::new(2., 0.)])?;
/// let l = Curve::bezier(&[DVec2::new(0., 0.5), DVec2::new(2., 0.5)])?;
/// let tu = c.intersect(&l, 1e-12)?; // a `Tiered`: used as a slice
/// assert_eq!(tu.len(), 2);
/// assert!(tu.iter().all(|&(t, _)| (0.0..=1.0).contains(&t)));
/// # Ok::<(), ballcurve::Error>(())
/// ```
#[derive(Clone, Copy)]
pub enum Tiered<T, const S: usize, const L: usize> {
    /// At most `S` values.
    Small(FixedVec<T, S>),
    /// At most `L` values.
    Large(FixedVec<T, L>),
}

impl<T, const S: usize, const L: usize> Deref for Tiered<T, S, L> {
    type Target = [T];
    #[inline]
    fn deref(&self) -> &[T] {
        match self {
            Tiered::Small(v) => v,
            Tiered::Large(v) => v,
        }
    }
}

impl<T: core::fmt::Debug, const S: usize, const L: usize> core::fmt::Debug for Tiered<T, S, L> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_list().entries(self.iter()).finish()
    }
}

impl<T: PartialEq, const S: usize, const L: usize> PartialEq for Tiered<T, S, L> {
    fn eq(&self, other: &Self) -> bool {
        **self == **other
    }
}

impl<'a, T, const S: usize, const L: usize> IntoIterator for &'a Tiered<T, S, L> {
    type Item = &'a T;
    type IntoIter = core::slice::Iter<'a, T>;
    fn into_iter(self) -> Self::IntoIter {
        self.iter()
    }
}
