//! [`Solutions`]: a fixed-capacity, allocation-free set of joint vectors.

use std::ops::Deref;

/// Up to [`Solutions::CAPACITY`] joint vectors, stored inline (no heap allocation).
///
/// Derefs to `[[f64; N]]`, so it can be iterated, indexed and measured like a slice.
///
/// ```
/// use dh_runtime::Solutions;
/// let mut s = Solutions::<2>::new();
/// assert!(s.push([0.1, 0.2]));
/// assert_eq!(s.len(), 1);
/// assert_eq!(s[0], [0.1, 0.2]);
/// ```
#[derive(Clone, Copy)]
pub struct Solutions<const N: usize> {
    len: usize,
    items: [[f64; N]; Solutions::<0>::CAPACITY],
}

impl<const N: usize> Solutions<N> {
    /// How many solutions fit: 8 arm/wrist branches times the 2π-equivalents of multi-turn joints.
    pub const CAPACITY: usize = 64;

    /// An empty set.
    pub const fn new() -> Self {
        Solutions {
            len: 0,
            items: [[0.0; N]; Solutions::<0>::CAPACITY],
        }
    }

    /// Appends `q`; returns `false` (and drops `q`) when the set is full.
    pub fn push(&mut self, q: [f64; N]) -> bool {
        if self.len == Self::CAPACITY {
            return false;
        }
        self.items[self.len] = q;
        self.len += 1;
        true
    }

    /// Keeps only the solutions for which `keep` returns true, preserving their order.
    pub fn retain(&mut self, mut keep: impl FnMut(&[f64; N]) -> bool) {
        let mut kept = 0;
        for i in 0..self.len {
            if keep(&self.items[i]) {
                self.items[kept] = self.items[i];
                kept += 1;
            }
        }
        self.len = kept;
    }

    /// The solution nearest to `current` by weighted squared joint distance, if any; of equally near
    /// solutions the first.
    pub fn nearest(&self, current: &[f64; N], weights: &[f64; N]) -> Option<[f64; N]> {
        let distance = |q: &[f64; N]| -> f64 {
            (0..N)
                .map(|j| weights[j] * (q[j] - current[j]) * (q[j] - current[j]))
                .sum()
        };
        // One distance per solution; the first of equal minima wins (a stable, documented choice).
        let mut best: Option<(f64, &[f64; N])> = None;
        for q in self.iter() {
            let d = distance(q);
            if best.is_none_or(|(b, _)| d < b) {
                best = Some((d, q));
            }
        }
        best.map(|(_, q)| *q)
    }
}

impl<const N: usize> Default for Solutions<N> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const N: usize> Deref for Solutions<N> {
    type Target = [[f64; N]];
    fn deref(&self) -> &[[f64; N]] {
        &self.items[..self.len]
    }
}

impl<const N: usize> std::fmt::Debug for Solutions<N> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_list().entries(self.iter()).finish()
    }
}

impl<'a, const N: usize> IntoIterator for &'a Solutions<N> {
    type Item = &'a [f64; N];
    type IntoIter = std::slice::Iter<'a, [f64; N]>;
    fn into_iter(self) -> Self::IntoIter {
        self.iter()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn push_stops_at_capacity() {
        let mut s = Solutions::<1>::new();
        for i in 0..Solutions::<1>::CAPACITY {
            assert!(s.push([i as f64]));
        }
        assert!(!s.push([0.0]));
        assert_eq!(s.len(), Solutions::<1>::CAPACITY);
    }

    #[test]
    fn nearest_uses_weights() {
        let mut s = Solutions::<2>::new();
        s.push([1.0, 0.0]);
        s.push([0.0, 0.9]);
        assert_eq!(s.nearest(&[0.0, 0.0], &[1.0, 1.0]), Some([0.0, 0.9]));
        assert_eq!(s.nearest(&[0.0, 0.0], &[1.0, 10.0]), Some([1.0, 0.0]));
    }

    #[test]
    fn retain_keeps_order() {
        let mut s = Solutions::<1>::new();
        for i in 0..5 {
            s.push([i as f64]);
        }
        s.retain(|q| q[0] as i32 % 2 == 0);
        assert_eq!(&*s, &[[0.0], [2.0], [4.0]]);
    }
}
