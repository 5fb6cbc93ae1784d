//! The start of [`Redundant::nearest`](super::Redundant::nearest): the point of a 7-joint arm's
//! one-parameter family of solutions nearest a configuration, found in joint space with the
//! Jacobian alone (no closed-form solve), to be snapped onto the closed form afterwards.
//!
//! The family of a pose is a curve in joint space. Each iteration takes, at the iterate `q`, the
//! minimum-norm step that cancels the pose error to first order (the component that brings `q`
//! back onto the curve, quadratically convergent) plus a step along the curve's unit tangent `n`
//! (the Jacobian's null direction) that zeroes the distance's slope `n · (q − c)`: Newton on that
//! slope, its second derivative `1 + q″ · (q − c)` exact, from the curve's acceleration `q″`
//! ([`path_acceleration`]: the Jacobian's derivative along `n`, from its own columns), so that the
//! whole step converges quadratically (three to five iterations). That is the numeric solver's first step from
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

/// At most this many iterations; from a seed within ~0.1 rad of the family three to five do.
pub const PROJECTION_ITERATIONS: usize = 16;
/// Converged when the step's two parts are at most this long (joint-space norm, radians): the
/// iteration converges quadratically, so the point after such a step is within about its square
/// of the stationary point (over 20 000 seeds per arm, continuing the iteration afterwards moved
/// it by at most 1.5e-11 rad), and the closed-form snap lands within rounding of it.
pub const PROJECTION_CONVERGED: f64 = 1e-7;
/// The distance's second derivative along the curve is used only within
/// `[1 / CURVATURE_TRUST, CURVATURE_TRUST]` (the Gauss–Newton value is 1), clamped outside: near a
/// point where the family curves around `current` as tightly as its distance, Newton's steps
/// would run off.
pub const CURVATURE_TRUST: f64 = 4.0;
/// A diagonal entry of the Jacobian's R factor below this: the Jacobian has lost rank (the
/// arm's seven joints are singular) and the iteration stops.
pub const RANK_PIVOT: f64 = 1e-9;

type Column7 = SMatrix<f64, 7, 1>;

/// The most a clipped step along the curve may move (radians along the unit tangent): a joint
/// outside its limits that the curve barely moves is not brought back by a long excursion.
pub const LONGEST_SLIDE: f64 = 1.0;

/// What [`nearest_on_family`] found.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OnFamily {
    /// The configuration.
    pub point: [f64; 7],
    /// An estimate (from above, by three steps of inverse iteration) of the Jacobian's smallest
    /// singular value at its last iterate: small near the arm's singularities, where another
    /// part of the family may pass closer to `current`.
    pub conditioning: f64,
}

/// The configuration on the family of `target` near `current` where the squared distance to
/// `current` is stationary along the family (a local minimum unless the family curves around
/// `current` more tightly than its distance), or where the branch meets a joint limit
/// (`limits`, of the seven joints) on the way there; by the iteration of the module docs from
/// `start` (`current` itself, or a point of the family) on `forward_with_jacobian` (the tool pose
/// and the base-frame Jacobian, rows `[v; ω]`), with an estimate of the Jacobian's smallest
/// singular value there. `None` when the Jacobian loses rank, the limits cannot be met along the
/// curve, or the iteration does not converge.
pub fn nearest_on_family(
    current: &[f64; 7],
    start: &[f64; 7],
    target: &Isometry3<f64>,
    limits: &[Option<Limits>; 7],
    forward_with_jacobian: impl Fn(&[f64; 7]) -> (Isometry3<f64>, SMatrix<f64, 6, 7>),
) -> Option<OnFamily> {
    let c = Column7::from_column_slice(current);
    let mut q = Column7::from_column_slice(start);
    // The previous iterate's tangent, to keep the orientation along the curve.
    let mut previous: Option<Column7> = None;
    for _ in 0..PROJECTION_ITERATIONS {
        let (pose, jacobian) = forward_with_jacobian(&q.into());
        let error = pose_error(target, &pose);
        // The minimum-norm solutions of J δ = b and the null direction, by elimination.
        let factors = Elimination::new(&jacobian)?;
        // Onto the curve: the minimum-norm δ with J δ = error.
        let onto = factors.minimum_norm(&error);
        let mut tangent = factors.null_direction();
        if !onto.iter().all(|x| x.is_finite()) {
            return None;
        }
        if previous.is_some_and(|last| tangent.dot(&last) < 0.0) {
            tangent = -tangent;
        }
        // The distance's slope along the tangent and its second derivative 1 + q″ · (q − c),
        // with the curve's acceleration q″ the minimum-norm solution of J q″ = −(dJ/ds) n (it is
        // orthogonal to n, the tangent being of unit length): Newton, quadratically convergent.
        let offset = q - c;
        let slope = tangent.dot(&offset);
        let bend = factors.minimum_norm(&-path_acceleration(&jacobian, &tangent));
        let curvature = (1.0 + bend.dot(&offset)).clamp(1.0 / CURVATURE_TRUST, CURVATURE_TRUST);
        let first = previous.is_none();
        previous = Some(tangent);
        let landed = q + onto;
        // From `current` off the family the slope is 0: onto the family first.
        let slide = if !first {
            within_limits(&landed, &tangent, -slope / curvature, limits)?
        } else {
            0.0
        };
        q = landed + tangent * slide;
        if onto.norm() <= PROJECTION_CONVERGED && slide.abs() <= PROJECTION_CONVERGED {
            return Some(OnFamily {
                point: q.into(),
                conditioning: factors.smallest_singular_value(),
            });
        }
    }
    None
}

/// `(dJ/ds) n`, the rate of change of the base-frame Jacobian `jacobian` (columns `[v; ω]`, any
/// mix of revolute and prismatic joints) along the joint direction `n`, applied to `n`: the
/// tool's spatial acceleration at unit speed along `n` with no joint acceleration. From the
/// columns alone: for joints `j < i`, `∂(vᵢ, ωᵢ)/∂q_j = (ω_j × vᵢ, ω_j × ωᵢ)` (joint j turns
/// column i rigidly); for `j ≥ i`, `(ωᵢ × v_j, 0)` (joint j moves only the tool point).
pub fn path_acceleration(jacobian: &SMatrix<f64, 6, 7>, n: &Column7) -> Vector6<f64> {
    let column = |i: usize, from: usize| {
        [
            jacobian[(from, i)],
            jacobian[(from + 1, i)],
            jacobian[(from + 2, i)],
        ]
    };
    // Σ_{j<i} n_j ω_j and Σ_{j≥i} n_j v_j, updated as i grows.
    let mut turned = [0.0; 3];
    let mut moved = [0.0; 3];
    for j in 0..7 {
        let linear = column(j, 0);
        for k in 0..3 {
            moved[k] += linear[k] * n[j];
        }
    }
    let (mut v, mut w) = ([0.0; 3], [0.0; 3]);
    for i in 0..7 {
        let (linear, angular) = (column(i, 0), column(i, 3));
        let (a, b, c) = (
            cross(&turned, &linear),
            cross(&angular, &moved),
            cross(&turned, &angular),
        );
        for k in 0..3 {
            v[k] += (a[k] + b[k]) * n[i];
            w[k] += c[k] * n[i];
            turned[k] += angular[k] * n[i];
            moved[k] -= linear[k] * n[i];
        }
    }
    Vector6::new(v[0], v[1], v[2], w[0], w[1], w[2])
}

#[inline(always)]
fn cross(a: &[f64; 3], b: &[f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// Gaussian elimination with row pivoting of a 6 × 7 Jacobian's transpose: `P Jᵀ = L U`, L
/// 7 × 6 unit lower trapezoidal, the joint left last by the pivoting the one the rows of J leave
/// most free. Its null direction and the minimum-norm solutions of `J δ = b` follow by
/// substitution, at a fraction of the cost of an orthogonal factorisation and with J's condition
/// number, not its square (the normal equations' J Jᵀ leave ~1e-9 rad of rounding in the tangent
/// of these arms).
struct Elimination {
    /// Row `i` (pivot order): L's multipliers left of the diagonal, U from it on (the last row:
    /// L's multipliers only).
    m: [[f64; 6]; 7],
    /// The joint that row `i` (pivot order) is.
    joints: [usize; 7],
    /// The unit null direction, in the joints' order.
    null: [f64; 7],
}

impl Elimination {
    /// The elimination of `jacobian`; `None` when a pivot is below [`RANK_PIVOT`] (the Jacobian
    /// has lost rank).
    fn new(jacobian: &SMatrix<f64, 6, 7>) -> Option<Elimination> {
        let mut m: [[f64; 6]; 7] =
            core::array::from_fn(|joint| core::array::from_fn(|row| jacobian[(row, joint)]));
        let mut joints = [0, 1, 2, 3, 4, 5, 6];
        // Constant loop bounds (the tests inside) let the loops unroll without bounds checks.
        for k in 0..6 {
            let mut pivot = k;
            for i in 0..7 {
                if i > k && m[i][k].abs() > m[pivot][k].abs() {
                    pivot = i;
                }
            }
            let largest = m[pivot][k].abs();
            if largest.is_nan() || largest < RANK_PIVOT {
                return None;
            }
            m.swap(k, pivot);
            joints.swap(k, pivot);
            let top = m[k];
            let inverse = 1.0 / top[k];
            for row in m.iter_mut().skip(k + 1) {
                let factor = row[k] * inverse;
                row[k] = factor;
                for j in 0..6 {
                    if j > k {
                        row[j] -= factor * top[j];
                    }
                }
            }
        }
        // J n = 0 ⇔ Lᵀ P n = 0: the last joint at 1, L₁ᵀ z = −l₇ by back substitution.
        let mut z = [0.0; 7];
        z[6] = 1.0;
        for i in (0..6).rev() {
            let known: f64 = (i + 1..7).map(|j| m[j][i] * z[j]).sum();
            z[i] = -known;
        }
        let length = crate::math::sqrt(z.iter().map(|v| v * v).sum::<f64>());
        let mut null = [0.0; 7];
        for i in 0..7 {
            null[joints[i]] = z[i] / length;
        }
        Some(Elimination { m, joints, null })
    }

    /// The minimum-norm δ with J δ = b: Uᵀ y = b, L₁ᵀ z = y with the last joint at 0, less the
    /// component along the null direction.
    fn minimum_norm(&self, b: &Vector6<f64>) -> Column7 {
        let m = &self.m;
        let mut y = [0.0; 6];
        for i in 0..6 {
            let known: f64 = (0..i).map(|k| m[k][i] * y[k]).sum();
            y[i] = (b[i] - known) / m[i][i];
        }
        let mut z = [0.0; 6];
        for i in (0..6).rev() {
            let known: f64 = (i + 1..6).map(|j| m[j][i] * z[j]).sum();
            z[i] = y[i] - known;
        }
        let mut delta = [0.0; 7];
        for i in 0..6 {
            delta[self.joints[i]] = z[i];
        }
        let along: f64 = (0..7).map(|j| delta[j] * self.null[j]).sum();
        Column7::from_fn(|j, _| delta[j] - along * self.null[j])
    }

    /// The y with Jᵀ y = x for an x in the row space of J: L₁ w = (P x)₁…₆, U y = w.
    fn transposed_solve(&self, x: &Column7) -> [f64; 6] {
        let m = &self.m;
        let mut w = [0.0; 6];
        for i in 0..6 {
            let known: f64 = (0..i).map(|k| m[i][k] * w[k]).sum();
            w[i] = x[self.joints[i]] - known;
        }
        let mut y = [0.0; 6];
        for i in (0..6).rev() {
            let known: f64 = (i + 1..6).map(|j| m[i][j] * y[j]).sum();
            y[i] = (w[i] - known) / m[i][i];
        }
        y
    }

    /// An estimate of J's smallest singular value: `1 / |J⁺ b|` after three steps of inverse
    /// iteration `b ← (J Jᵀ)⁻¹ b = J⁺ᵀ J⁺ b` (normalised) from a fixed start; from above, and
    /// converging fastest where it matters, near a singularity.
    fn smallest_singular_value(&self) -> f64 {
        let mut b = Vector6::new(0.5, -0.4, 0.3, 0.6, -0.2, 0.7).normalize();
        let mut inverse_norm = 0.0;
        for round in 0..3 {
            let v = self.minimum_norm(&b);
            inverse_norm = v.norm();
            if round < 2 {
                b = Vector6::from(self.transposed_solve(&v));
                let length = b.norm();
                if length.is_nan() || length <= 0.0 {
                    break;
                }
                b /= length;
            }
        }
        1.0 / inverse_norm
    }

    /// The unit null direction of J.
    fn null_direction(&self) -> Column7 {
        Column7::from_column_slice(&self.null)
    }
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
pub(super) fn pose_error(target: &Isometry3<f64>, pose: &Isometry3<f64>) -> Vector6<f64> {
    let position = target.translation.vector - pose.translation.vector;
    let rotation = (target.rotation * pose.rotation.inverse()).scaled_axis();
    Vector6::new(
        position.x, position.y, position.z, rotation.x, rotation.y, rotation.z,
    )
}
