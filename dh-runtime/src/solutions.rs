//! [`Solutions`]: a fixed-capacity, allocation-free set of joint vectors.

use core::mem::MaybeUninit;
use core::ops::Deref;

/// Up to `C` joint vectors of `N` joints, stored inline (no heap allocation).
///
/// Derefs to `[[f64; N]]`, so it can be iterated, indexed and measured like a slice. A generated
/// robot's solution set has the capacity its joint limits need (`Robot::MOST_SOLUTIONS`); its
/// size on the stack is `8 + 8 · N · C` bytes (a 6-joint arm with 48 solutions: 2 312 bytes).
/// Creating one writes nothing but its length: the slots are uninitialised until pushed.
///
/// ```
/// use dh_runtime::Solutions;
/// let mut s = Solutions::<2, 4>::new();
/// assert!(s.push([0.1, 0.2]));
/// assert_eq!(s.len(), 1);
/// assert_eq!(s[0], [0.1, 0.2]);
/// assert_eq!(Solutions::<2, 4>::CAPACITY, 4);
/// ```
#[derive(Clone, Copy)]
pub struct Solutions<const N: usize, const C: usize> {
    len: usize,
    /// `items[..len]` are initialised.
    items: [MaybeUninit<[f64; N]>; C],
}

impl<const N: usize, const C: usize> Solutions<N, C> {
    /// How many solutions fit.
    pub const CAPACITY: usize = C;

    /// An empty set.
    pub const fn new() -> Self {
        Solutions {
            len: 0,
            items: [const { MaybeUninit::uninit() }; C],
        }
    }

    /// Appends `q`; returns `false` (and drops `q`) when the set is full.
    #[inline]
    pub fn push(&mut self, q: [f64; N]) -> bool {
        if self.len == C {
            return false;
        }
        self.items[self.len].write(q);
        self.len += 1;
        true
    }

    /// Removes every solution.
    pub fn clear(&mut self) {
        self.len = 0;
    }

    /// Keeps only the solutions for which `keep` returns true, preserving their order.
    pub fn retain(&mut self, mut keep: impl FnMut(&[f64; N]) -> bool) {
        let mut kept = 0;
        for i in 0..self.len {
            let q = self[i];
            if keep(&q) {
                self.items[kept].write(q);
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

impl<const N: usize, const C: usize> Default for Solutions<N, C> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const N: usize, const C: usize> Deref for Solutions<N, C> {
    type Target = [[f64; N]];
    #[inline]
    fn deref(&self) -> &[[f64; N]] {
        // SAFETY: the first `len` items were written by `push` or `retain` (and `len <= C`);
        // `MaybeUninit<T>` has the layout of `T`.
        unsafe { core::slice::from_raw_parts(self.items.as_ptr().cast::<[f64; N]>(), self.len) }
    }
}

impl<const N: usize, const C: usize> core::fmt::Debug for Solutions<N, C> {
    fn fmt(&self, f: &mut core::fmt::Formatter<'_>) -> core::fmt::Result {
        f.debug_list().entries(self.iter()).finish()
    }
}

impl<const N: usize, const C: usize> PartialEq for Solutions<N, C> {
    fn eq(&self, other: &Self) -> bool {
        **self == **other
    }
}

impl<'a, const N: usize, const C: usize> IntoIterator for &'a Solutions<N, C> {
    type Item = &'a [f64; N];
    type IntoIter = core::slice::Iter<'a, [f64; N]>;
    fn into_iter(self) -> Self::IntoIter {
        self.iter()
    }
}

/// A new set filled by `fill`, built in place inside the result so that it is never copied on
/// return (a set holds up to `C` joint vectors); generated solvers return their sets through it.
#[inline(always)]
pub fn filled_in_place<const N: usize, const C: usize>(
    fill: impl FnOnce(&mut Solutions<N, C>) -> Result<(), crate::IkError>,
) -> Result<Solutions<N, C>, crate::IkError> {
    let mut result = Ok(Solutions::new());
    if let Ok(solutions) = &mut result {
        if let Err(error) = fill(solutions) {
            result = Err(error);
        }
    }
    result
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn push_stops_at_capacity() {
        let mut s = Solutions::<1, 5>::new();
        for i in 0..5 {
            assert!(s.push([i as f64]));
        }
        assert!(!s.push([0.0]));
        assert_eq!(s.len(), 5);
        assert_eq!(&*s, &[[0.0], [1.0], [2.0], [3.0], [4.0]]);
    }

    #[test]
    fn nearest_uses_weights() {
        let mut s = Solutions::<2, 8>::new();
        s.push([1.0, 0.0]);
        s.push([0.0, 0.9]);
        assert_eq!(s.nearest(&[0.0, 0.0], &[1.0, 1.0]), Some([0.0, 0.9]));
        assert_eq!(s.nearest(&[0.0, 0.0], &[1.0, 10.0]), Some([1.0, 0.0]));
    }

    #[test]
    fn retain_keeps_order() {
        let mut s = Solutions::<1, 8>::new();
        for i in 0..5 {
            s.push([i as f64]);
        }
        s.retain(|q| q[0] as i32 % 2 == 0);
        assert_eq!(&*s, &[[0.0], [2.0], [4.0]]);
        s.clear();
        assert!(s.is_empty());
    }
}
