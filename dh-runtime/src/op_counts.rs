//! [`OpCounts`]: what one evaluation of generated forward kinematics costs.

use core::fmt;

/// Operation counts of a generated function, as `dh-macro` emitted it (before the optimiser).
///
/// For a robot's `OP_COUNTS` the function is `forward_parts`: the tool pose as a rotation matrix and
/// a translation. The conversion of the matrix to a unit quaternion that `forward` adds (one square
/// root, one division and a handful of multiplications, in nalgebra) is not counted.
///
/// ```
/// use dh_runtime::OpCounts;
/// let counts = OpCounts { sin_cos: 6, multiplications: 49, additions: 25 };
/// assert_eq!(counts.to_string(), "6 sin_cos, 49 multiplications, 25 additions");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct OpCounts {
    /// Distinct angles whose sine and/or cosine is evaluated (one `sin_cos`, `sin` or `cos` call each).
    pub sin_cos: usize,
    /// Floating-point multiplications (constant factors folded at compile time).
    pub multiplications: usize,
    /// Floating-point additions and subtractions, those in `sin_cos` arguments (`q2 + q3`) included
    /// (sign changes are free and not counted).
    pub additions: usize,
}

impl fmt::Display for OpCounts {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{} sin_cos, {} multiplications, {} additions",
            self.sin_cos, self.multiplications, self.additions
        )
    }
}
