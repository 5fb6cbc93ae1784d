//! The start of [`Redundant::nearest`](super::Redundant::nearest): the point of a 7-joint arm's
//! one-parameter family of solutions nearest a configuration, found in joint space with the
//! Jacobian alone (no closed-form solve), to be snapped onto the closed form afterwards.
//!
//! The family of a pose is a curve in joint space. Each iteration takes, at the iterate `q`, the
//! minimum-norm step that cancels the pose error to first order (the component that brings `q`
//! back onto the curve, quadratically convergent) plus a step along the curve's unit tangent `n`
//! (the Jacobian's null direction) that zeroes the distance's slope `n · (q − c)`: Newton on that
//! slope, its second derivative `1 + n′ · (q − c)` estimated by the secant over the last two
//! iterates (1, Gauss–Newton, until there are two). That is the numeric solver's first step from
//! `c` (the projection of `c` onto the linearised curve), followed by a search along the curve,
//! and converges to the stationary point of the distance on the branch the seed projects onto.
//!
//! Joint limits: the step along the curve is clipped (to first order) so that every joint stays,
//! or returns, [`LIMIT_MARGIN`] inside its limits; where the stationary point lies beyond a
//! limit, the iteration ends where the branch meets it (the constrained nearest point of that
//! branch), as the numeric solver clamps its joints into the limits.

use nalgebra::{Isometry3, SMatrix, Vector6};

use super::LIMIT_MARGIN;
use crate::Limits;

/// At most this many iterations; from a seed within ~0.1 rad of the family five to eight do.
pub const PROJECTION_ITERATIONS: usize = 16;
/// Converged when the step's two parts are at most this long (joint-space norm, radians): the
/// closed-form snap then lands within rounding of the stationary point.
pub const PROJECTION_CONVERGED: f64 = 1e-12;
/// The secant's estimate of the distance's second derivative along the curve is used only within
/// `[1 / CURVATURE_TRUST, CURVATURE_TRUST]` (the Gauss–Newton value is 1); outside, 1.
pub const CURVATURE_TRUST: f64 = 4.0;
/// A diagonal entry of the Jacobian's R factor below this: the Jacobian has lost rank (the
/// arm's seven joints are singular) and the iteration stops.
pub const RANK_PIVOT: f64 = 1e-9;

type Column7 = SMatrix<f64, 7, 1>;

/// The most a clipped step along the curve may move (radians along the unit tangent): a joint
/// outside its limits that the curve barely moves is not brought back by a long excursion.
pub const LONGEST_SLIDE: f64 = 1.0;

/// The configuration on the family of `target` near `current` where the squared distance to
/// `current` is stationary along the family (a local minimum unless the family curves around
/// `current` more tightly than its distance), or where the branch meets a joint limit
/// (`limits`, of the seven joints) on the way there; by the iteration of the module docs from
/// `start` (`current` itself, or a point of the family) on `forward_with_jacobian` (the tool pose
/// and the base-frame Jacobian, rows `[v; ω]`). `None` when the Jacobian loses rank, the limits
/// cannot be met along the curve, or the iteration does not converge.
pub fn nearest_on_family(
    current: &[f64; 7],
    start: &[f64; 7],
    target: &Isometry3<f64>,
    limits: &[Option<Limits>; 7],
    forward_with_jacobian: impl Fn(&[f64; 7]) -> (Isometry3<f64>, SMatrix<f64, 6, 7>),
) -> Option<[f64; 7]> {
    let c = Column7::from_column_slice(current);
    let mut q = Column7::from_column_slice(start);
    // The previous iterate's slope along its (oriented) tangent, and the tangent itself.
    let mut previous: Option<(f64, Column7, Column7)> = None;
    for _ in 0..PROJECTION_ITERATIONS {
        let (pose, jacobian) = forward_with_jacobian(&q.into());
        let error = pose_error(target, &pose);
        // J = L Bᵀ (B: 7 × 6 orthonormal columns spanning the rows of J, L lower triangular),
        // so that neither step squares J's condition number (the normal equations' J Jᵀ leave
        // ~1e-9 of rounding in the tangent of these arms).
        let (basis, lower) = row_basis(&jacobian)?;
        // Onto the curve: the minimum-norm δ with J δ = error, δ = B L⁻¹ error.
        let mut y = [0.0; 6];
        for i in 0..6 {
            let known: f64 = (0..i).map(|j| lower[i][j] * y[j]).sum();
            y[i] = (error[i] - known) / lower[i][i];
        }
        let onto: Column7 = (0..6).map(|i| basis[i] * y[i]).sum();
        // The curve's unit tangent: the null direction (I − B Bᵀ) e_k of the joint k that the
        // rows of J leave most free, projected twice for orthogonality to rounding.
        let free = (0..7)
            .map(|k| 1.0 - basis.iter().map(|b| b[k] * b[k]).sum::<f64>())
            .enumerate()
            .fold((0, f64::NEG_INFINITY), |best, (k, p)| {
                if p > best.1 {
                    (k, p)
                } else {
                    best
                }
            });
        let mut tangent = Column7::zeros();
        tangent[free.0] = 1.0;
        for _ in 0..2 {
            for b in &basis {
                tangent -= b * b.dot(&tangent);
            }
        }
        let length = tangent.norm();
        if !(onto.iter().all(|x| x.is_finite()) && length > 0.0) {
            return None;
        }
        tangent /= length;
        if let Some((_, _, last)) = &previous {
            if tangent.dot(last) < 0.0 {
                tangent = -tangent;
            }
        }
        // The distance's slope along the tangent, and its derivative by the secant.
        let offset = q - c;
        let slope = tangent.dot(&offset);
        let mut curvature = 1.0;
        if let Some((last_slope, last_q, _)) = &previous {
            let moved = tangent.dot(&(q - last_q));
            if moved != 0.0 {
                let secant = (slope - last_slope) / moved;
                if (1.0 / CURVATURE_TRUST..=CURVATURE_TRUST).contains(&secant) {
                    curvature = secant;
                }
            }
        }
        let first = previous.is_none();
        previous = Some((slope, q, tangent));
        let landed = q + onto;
        // From `current` off the family the slope is 0: onto the family first.
        let slide = if !first {
            within_limits(&landed, &tangent, -slope / curvature, limits)?
        } else {
            0.0
        };
        q = landed + tangent * slide;
        if onto.norm() <= PROJECTION_CONVERGED && slide.abs() <= PROJECTION_CONVERGED {
            return Some(q.into());
        }
    }
    None
}

/// An orthonormal basis `B` of the row space of `jacobian` and the lower-triangular `L` with
/// `J = L Bᵀ` (Gram–Schmidt on the rows, each orthogonalised twice); `None` when a row is
/// within [`RANK_PIVOT`] of the span of those before it (the Jacobian has lost rank).
fn row_basis(jacobian: &SMatrix<f64, 6, 7>) -> Option<([Column7; 6], [[f64; 6]; 6])> {
    let mut basis = [Column7::zeros(); 6];
    let mut lower = [[0.0; 6]; 6];
    for i in 0..6 {
        let mut row: Column7 = jacobian.row(i).transpose();
        for _ in 0..2 {
            for j in 0..i {
                let coefficient = basis[j].dot(&row);
                row -= basis[j] * coefficient;
                lower[i][j] += coefficient;
            }
        }
        let norm = row.norm();
        if norm.is_nan() || norm < RANK_PIVOT {
            return None;
        }
        lower[i][i] = norm;
        basis[i] = row / norm;
    }
    Some((basis, lower))
}

/// The step `slide` along the unit `tangent` from `q` clipped to the interval of steps that keep
/// (or bring) every joint [`LIMIT_MARGIN`] inside its `limits`, to first order; `None` when that
/// interval is empty or farther than [`LONGEST_SLIDE`].
fn within_limits(
    q: &Column7,
    tangent: &Column7,
    slide: f64,
    limits: &[Option<Limits>; 7],
) -> Option<f64> {
    let (mut lowest, mut highest) = (f64::NEG_INFINITY, f64::INFINITY);
    for (j, limits) in limits.iter().enumerate() {
        let Some(limits) = limits else {
            continue;
        };
        let (low, high) = (
            limits.lower + LIMIT_MARGIN - q[j],
            limits.upper - LIMIT_MARGIN - q[j],
        );
        let rate = tangent[j];
        if rate > 0.0 {
            lowest = lowest.max(low / rate);
            highest = highest.min(high / rate);
        } else if rate < 0.0 {
            lowest = lowest.max(high / rate);
            highest = highest.min(low / rate);
        } else if low > 0.0 || high < 0.0 {
            return None;
        }
    }
    if lowest > highest || lowest > LONGEST_SLIDE || highest < -LONGEST_SLIDE {
        return None;
    }
    Some(slide.clamp(lowest, highest))
}

/// The pose error that the Jacobian's rows `[v; ω]` move: the position difference, then the
/// rotation vector of `R_target · R⁻¹`, both in the base frame.
fn pose_error(target: &Isometry3<f64>, pose: &Isometry3<f64>) -> Vector6<f64> {
    let position = target.translation.vector - pose.translation.vector;
    let rotation = (target.rotation * pose.rotation.inverse()).scaled_axis();
    Vector6::new(
        position.x, position.y, position.z, rotation.x, rotation.y, rotation.z,
    )
}
