//! [`Angle`]: an integer combination of joint variables plus a constant, the argument of every sin/cos.
//!
//! Offsets that are multiples of π/2 never stay inside an angle: [`shift`] splits them off so that
//! `cos(q2 - pi/2)` becomes exactly `sin(q2)`, with no `6e-17` residue.

use std::cmp::Ordering;
use std::f64::consts::FRAC_PI_2;

/// How close (radians) a constant must be to a multiple of π/2 to be treated as exactly that multiple.
pub const SNAP_TOLERANCE: f64 = 1e-12;

/// `Σ coefficient·q_joint + offset`, with joints sorted, no zero coefficient, and (when any joint is
/// present) a positive first coefficient, so that equal angles compare equal.
#[derive(Debug, Clone)]
pub struct Angle {
    /// `(joint index, coefficient)`, sorted by joint index.
    pub terms: Vec<(usize, i32)>,
    /// The constant part, radians, never within [`SNAP_TOLERANCE`] of a non-zero multiple of π/2
    /// (those are split off by [`shift`]).
    pub offset: f64,
}

impl Angle {
    /// The angle `q_joint`.
    #[cfg(test)]
    pub fn joint(joint: usize) -> Self {
        Angle {
            terms: vec![(joint, 1)],
            offset: 0.0,
        }
    }

    /// Whether the angle has no joint term (a pure constant).
    pub fn is_constant(&self) -> bool {
        self.terms.is_empty()
    }

    /// `self + sign·other` (`sign` is ±1), not yet normalised.
    pub fn combine(&self, other: &Angle, sign: i32) -> Angle {
        let mut terms = self.terms.clone();
        for &(joint, coefficient) in &other.terms {
            match terms.iter_mut().find(|(j, _)| *j == joint) {
                Some((_, c)) => *c += sign * coefficient,
                None => terms.push((joint, sign * coefficient)),
            }
        }
        terms.retain(|&(_, c)| c != 0);
        terms.sort_unstable();
        Angle {
            terms,
            offset: positive_zero(self.offset + f64::from(sign) * other.offset),
        }
    }

    /// `-self`.
    pub fn negated(&self) -> Angle {
        Angle {
            terms: self.terms.iter().map(|&(j, c)| (j, -c)).collect(),
            offset: positive_zero(-self.offset),
        }
    }

    /// Whether the first coefficient is negative (then `-self` is the canonical form).
    pub fn leads_negative(&self) -> bool {
        self.terms.first().is_some_and(|&(_, c)| c < 0)
    }

    /// The value at joint values `q`.
    pub fn eval(&self, q: &[f64]) -> f64 {
        self.terms
            .iter()
            .fold(self.offset, |acc, &(j, c)| acc + f64::from(c) * q[j])
    }
}

/// `value` with `-0.0` replaced by `0.0`, so that equal angles have equal bits.
fn positive_zero(value: f64) -> f64 {
    value + 0.0
}

/// Splits a constant into `(k, rest)` with `value = k·π/2 + rest`, `k` in `0..4`. `rest` is exactly 0
/// when `value` lies within [`SNAP_TOLERANCE`] of a multiple of π/2; otherwise `k = 0, rest = value`,
/// so other constants stay as written.
pub fn shift(value: f64) -> (u8, f64) {
    let quarter_turns = (value / FRAC_PI_2).round();
    if (value - quarter_turns * FRAC_PI_2).abs() <= SNAP_TOLERANCE {
        (quarter_turns.rem_euclid(4.0) as u8, 0.0)
    } else {
        (0, value)
    }
}

/// `(sin, cos)` of a constant, exactly 0 or ±1 at multiples of π/2.
pub fn exact_sin_cos(value: f64) -> (f64, f64) {
    match shift(value) {
        (0, rest) if rest != 0.0 => rest.sin_cos(),
        (0, _) => (0.0, 1.0),
        (1, _) => (1.0, 0.0),
        (2, _) => (0.0, -1.0),
        _ => (-1.0, 0.0),
    }
}

impl PartialEq for Angle {
    fn eq(&self, other: &Self) -> bool {
        self.cmp(other) == Ordering::Equal
    }
}

impl Eq for Angle {}

impl PartialOrd for Angle {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Angle {
    fn cmp(&self, other: &Self) -> Ordering {
        self.terms
            .cmp(&other.terms)
            .then(self.offset.total_cmp(&other.offset))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn multiples_of_a_right_angle_snap() {
        assert_eq!(shift(-FRAC_PI_2), (3, 0.0));
        assert_eq!(shift(std::f64::consts::PI + 1e-13), (2, 0.0));
        assert_eq!(shift(0.3), (0, 0.3));
        assert_eq!(exact_sin_cos(-FRAC_PI_2), (-1.0, 0.0));
        assert_eq!(exact_sin_cos(std::f64::consts::PI), (0.0, -1.0));
    }

    #[test]
    fn combination_cancels_and_sorts() {
        let a = Angle::joint(2).combine(&Angle::joint(1), 1);
        assert_eq!(a.terms, vec![(1, 1), (2, 1)]);
        let b = a.combine(&Angle::joint(2), -1);
        assert_eq!(b.terms, vec![(1, 1)]);
        assert!(Angle::joint(0).negated().leads_negative());
    }
}
