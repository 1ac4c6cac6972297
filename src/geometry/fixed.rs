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
