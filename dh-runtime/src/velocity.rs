//! Velocity kinematics on top of a [`Jacobian`](crate::Jacobian), allocation-free: the singular
//! values of the Jacobian, Yoshikawa's manipulability, the condition number, and a damped
//! least-squares joint velocity for a desired twist.
//!
//! Everything comes from one singular value decomposition J = U Σ Vᵀ by one-sided Jacobi rotations
//! (Hestenes) on the six rows of J, held on the stack: rotating pairs of rows until they are
//! orthogonal leaves W = Uᵀ J, whose row norms are the singular values. Jacobi keeps the small
//! singular values accurate to rounding of the large ones, so at a singularity the smallest is
//! ~1e-16 of the largest, not the ~1e-8 a decomposition of J Jᵀ would give.

use nalgebra::{Matrix6, SMatrix, SVector, Vector6};

use crate::math::sqrt;

/// Sweeps of the Jacobi rotations at most; a 6 × 7 Jacobian converges in well under ten.
const MAX_SWEEPS: usize = 40;

/// The damping of [`joint_velocity`]: none where the arm is well away from a singularity, growing
/// smoothly towards `max` as the smallest singular value falls below `threshold`.
///
/// The rule (Nakamura and Hanafusa's, as Chiaverini and others use it): with σ the smallest of the
/// min(6, N) singular values of J,
///
/// - λ² = 0 when σ ≥ `threshold`: the exact (minimum-norm) solution, which reproduces the twist;
/// - λ² = (1 − (σ / `threshold`)²) · `max`² below it, reaching `max`² at σ = 0.
///
/// The joint velocity is then q̇ = Jᵀ (J Jᵀ + λ² I)⁻¹ ξ, computed as Σₖ σₖ / (σₖ² + λ²) vₖ uₖᵀ ξ over
/// the singular triplets, so it stays finite at the singularity itself. σ has the units of the
/// Jacobian's entries (metres for the linear rows of a revolute column): choose `threshold` and
/// `max` for the arm's size.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Damping {
    /// Below this smallest singular value damping sets in (≥ 0).
    pub threshold: f64,
    /// The damping λ at the singularity itself (≥ 0).
    pub max: f64,
}

impl Damping {
    /// Damping below σ = 0.05 up to λ = 0.05: suits metre-sized arms.
    pub const DEFAULT: Damping = Damping {
        threshold: 0.05,
        max: 0.05,
    };

    /// λ² for a smallest singular value `sigma` (see the rule above).
    pub fn lambda_squared(&self, sigma: f64) -> f64 {
        if sigma >= self.threshold {
            0.0
        } else {
            let ratio = sigma / self.threshold;
            (1.0 - ratio * ratio) * self.max * self.max
        }
    }
}

impl Default for Damping {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// Why a velocity-kinematics request has no answer.
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[non_exhaustive]
pub enum VelocityError {
    /// A joint value is NaN or infinite.
    #[error("invalid joints: a joint value is not finite")]
    InvalidJoints,
    /// A component of the twist is NaN or infinite.
    #[error("invalid twist: a component is not finite")]
    InvalidTwist,
    /// The damping's threshold or maximum is negative, NaN or infinite.
    #[error("invalid damping: threshold and max must be finite and non-negative")]
    InvalidDamping,
}

/// The singular value decomposition of a 6 × N Jacobian: J = U W, with U orthogonal and the rows
/// of W orthogonal (row k is σₖ vₖᵀ).
#[derive(Debug, Clone, Copy)]
pub struct Decomposition<const N: usize> {
    u: Matrix6<f64>,
    w: SMatrix<f64, 6, N>,
    sigma: [f64; 6],
}

impl<const N: usize> Decomposition<N> {
    /// Decomposes `jacobian` (finite entries; a non-finite one gives non-finite values).
    pub fn new(jacobian: &SMatrix<f64, 6, N>) -> Self {
        let mut w = *jacobian;
        let mut u = Matrix6::identity();
        for _ in 0..MAX_SWEEPS {
            let mut rotated = false;
            for a in 0..6 {
                for b in a + 1..6 {
                    let (alpha, beta, gamma) = (
                        w.row(a).norm_squared(),
                        w.row(b).norm_squared(),
                        w.row(a).dot(&w.row(b)),
                    );
                    // rows already orthogonal to rounding (or zero) need no rotation
                    if gamma == 0.0 || gamma.abs() <= f64::EPSILON * sqrt(alpha * beta) {
                        continue;
                    }
                    rotated = true;
                    let zeta = (beta - alpha) / (2.0 * gamma);
                    let t = if zeta.abs() > 1e150 {
                        0.5 / zeta
                    } else {
                        zeta.signum() / (zeta.abs() + sqrt(1.0 + zeta * zeta))
                    };
                    let c = 1.0 / sqrt(1.0 + t * t);
                    let s = c * t;
                    for k in 0..N {
                        let (x, y) = (w[(a, k)], w[(b, k)]);
                        w[(a, k)] = c * x - s * y;
                        w[(b, k)] = s * x + c * y;
                    }
                    for k in 0..6 {
                        let (x, y) = (u[(k, a)], u[(k, b)]);
                        u[(k, a)] = c * x - s * y;
                        u[(k, b)] = s * x + c * y;
                    }
                }
            }
            if !rotated {
                break;
            }
        }
        let sigma = core::array::from_fn(|k| w.row(k).norm());
        Decomposition { u, w, sigma }
    }

    /// The singular values, largest first. Only the first min(6, N) are meaningful: with fewer than
    /// six joints the rest are zero to rounding.
    pub fn singular_values(&self) -> [f64; 6] {
        let mut sorted = self.sigma;
        sorted.sort_unstable_by(|a, b| b.total_cmp(a));
        sorted
    }

    /// The smallest of the min(6, N) meaningful singular values.
    pub fn smallest(&self) -> f64 {
        self.singular_values()[N.clamp(1, 6) - 1]
    }

    /// Yoshikawa's manipulability √det(J Jᵀ): the product of the singular values (for N < 6,
    /// √det(Jᵀ J), the product of the N meaningful ones).
    pub fn manipulability(&self) -> f64 {
        self.singular_values()[..N.min(6)].iter().product()
    }

    /// σ_max / σ_min over the min(6, N) meaningful singular values: infinite at a singularity.
    pub fn condition_number(&self) -> f64 {
        let largest = self.singular_values()[0];
        let smallest = self.smallest();
        if smallest == 0.0 {
            f64::INFINITY
        } else {
            largest / smallest
        }
    }

    /// The damped least-squares joint velocity for `twist` (see [`Damping`]). Without damping a
    /// direction whose singular value is below 1e-14 of the largest is dropped (the pseudo-inverse's
    /// rank cut-off), so the result is finite either way.
    pub fn joint_velocity(&self, twist: &Vector6<f64>, damping: &Damping) -> SVector<f64, N> {
        let lambda_squared = damping.lambda_squared(self.smallest());
        let cutoff = 1e-14 * self.singular_values()[0];
        let mut velocity = SVector::<f64, N>::zeros();
        for k in 0..6 {
            let sigma = self.sigma[k];
            if lambda_squared == 0.0 && sigma <= cutoff {
                continue;
            }
            // row k of W is σₖ vₖᵀ: σₖ / (σₖ² + λ²) vₖ (uₖᵀ ξ) = (uₖᵀ ξ) / (σₖ² + λ²) · row k
            let weight = self.u.column(k).dot(twist) / (sigma * sigma + lambda_squared);
            velocity += self.w.row(k).transpose() * weight;
        }
        velocity
    }
}

/// Whether every entry of `values` is finite.
pub(crate) fn all_finite(values: &[f64]) -> bool {
    values.iter().all(|v| v.is_finite())
}

/// `damping` if both its parameters are finite and non-negative.
pub(crate) fn check_damping(damping: &Damping) -> Result<(), VelocityError> {
    let valid = |x: f64| x.is_finite() && x >= 0.0;
    if valid(damping.threshold) && valid(damping.max) {
        Ok(())
    } else {
        Err(VelocityError::InvalidDamping)
    }
}
