//! Gauss–Newton steps on the free joints of a solution after some joints were moved onto their
//! limits ([`LIMIT_SNAP`](super::LIMIT_SNAP)): near a singularity a joint that is exactly at its
//! limit comes out of the closed form up to √(rounding) beyond it, and the joints after it in the
//! plan were solved for that value, so moving it alone onto the limit misses the pose by its lever
//! arm times the move. The other joints follow it here; nothing allocates (cold path).

use nalgebra::{Matrix3, SMatrix, SVector, Vector3, Vector6};

use crate::trig;

/// Most Gauss–Newton steps: the start is within √(rounding) of a root, and each step squares the
/// error (up to the difference quotients' relative error, ≈ [`STEP`]²), or at a singularity,
/// where the error is quadratic in a joint, quarters it.
const STEPS: usize = 8;

/// The central-difference step of the Jacobian (radians or metres).
const STEP: f64 = 1e-6;

/// Damping of the normal equations, relative to their largest diagonal entry: keeps them
/// solvable at the singularity (where the free joints' Jacobian loses rank) without biasing a
/// well-conditioned step.
const DAMPING: f64 = 1e-14;

/// The weight of a held free parameter's error (radians) beside the pose's (metres and
/// radians): near the stretched elbow with the shoulder near its singularity the arm angle turns
/// by 1 / sin q2 per radian of the joints, and at weight 1 its row swamped the normal equations
/// (the steps stalled 1e-10 off the pose); a hundredth leaves the pose's rows in charge while the
/// steps still converge onto the asked value, which the acceptance measures unweighted.
const FREE_WEIGHT: f64 = 1e-2;

/// How far joints are off a held free parameter (see [`Goal::free`]).
pub type OffFree<'a, const N: usize> = dyn Fn(&[f64; N]) -> f64 + 'a;

/// What the steps aim at: the pose `(rotation, translation)` of the forward kinematics `verify`
/// (of each joint's `(sin, cos)` and value), a free parameter to hold where one is asked for, and
/// which joints are prismatic (no `(sin, cos)` to move with their value).
pub struct Goal<'a, F, const N: usize> {
    /// Forward kinematics: rotation and translation of the joints' `(sin, cos)` and values.
    pub verify: &'a F,
    /// The rotation aimed at.
    pub rotation: &'a Matrix3<f64>,
    /// The translation aimed at.
    pub translation: &'a Vector3<f64>,
    /// Which joints are prismatic.
    pub prismatic: &'a [bool; N],
    /// How far the joints' free parameter is off the one asked for (radians), where the steps
    /// must hold it: the arm angle of a 7-joint arm, whose seven joints the six errors of the
    /// pose alone let move along the self-motion (the least move, which turns the arm angle).
    pub free: Option<&'a OffFree<'a, N>>,
}

impl<F, const N: usize> Clone for Goal<'_, F, N> {
    fn clone(&self) -> Self {
        *self
    }
}

impl<F, const N: usize> Copy for Goal<'_, F, N> {}

/// Joint values, their `(sin, cos)`, and the errors there (the pose's, a held free parameter's).
type Candidate<const N: usize> = ([f64; N], [(f64, f64); N], SVector<f64, 7>);

/// The pose error `[t* − t; ω]` of `(rotation, translation)` against the target, ω the small
/// rotation vector of R*·Rᵀ (both in the base frame).
#[inline]
fn error(
    (rotation, translation): (Matrix3<f64>, Vector3<f64>),
    target_rotation: &Matrix3<f64>,
    target_translation: &Vector3<f64>,
) -> Vector6<f64> {
    let position = target_translation - translation;
    let relative = target_rotation * rotation.transpose();
    let angle = 0.5
        * Vector3::new(
            relative[(2, 1)] - relative[(1, 2)],
            relative[(0, 2)] - relative[(2, 0)],
            relative[(1, 0)] - relative[(0, 1)],
        );
    Vector6::new(
        position.x, position.y, position.z, angle.x, angle.y, angle.z,
    )
}

/// Joint `j` of `q` moved to `value`, with its `(sin, cos)` (a prismatic joint has none to move).
#[inline]
fn set<const N: usize>(
    prismatic: &[bool; N],
    j: usize,
    value: f64,
    q: &mut [f64; N],
    sin_cos: &mut [(f64, f64); N],
) {
    q[j] = value;
    if !prismatic[j] {
        sin_cos[j] = trig::sin_cos(value);
    }
}

impl<F, const N: usize> Goal<'_, F, N>
where
    F: Fn(&[(f64, f64); N], &[f64; N]) -> (Matrix3<f64>, Vector3<f64>),
{
    /// Moves the joints of `q` that `held` does not hold (with their `sin_cos`) by Gauss–Newton steps
    /// on the goal's forward kinematics towards its pose,
    /// stopping once the squared position and angle errors are both at most `tolerance2`; whether
    /// they are. The held joints keep their values; the caller checks the limits of the others and
    /// the error by its own measure. For the six joints of a plan or the seven of an arm whose arm
    /// angle is free (then seven unknowns for six errors: the least-squares step is the least move).
    #[cold]
    fn follow_held_joints(
        &self,
        held: &[bool; N],
        tolerance2: f64,
        q: &mut [f64; N],
        sin_cos: &mut [(f64, f64); N],
    ) -> bool {
        let prismatic = self.prismatic;
        let within = |e: &SVector<f64, 7>| {
            e.fixed_rows::<3>(0).norm_squared() <= tolerance2
                && e.fixed_rows::<3>(3).norm_squared() <= tolerance2
                && e[6] * e[6] <= FREE_WEIGHT * FREE_WEIGHT * tolerance2
        };
        let mut e = self.errors(q, sin_cos);
        for _ in 0..STEPS {
            if within(&e) {
                return true;
            }
            if !e.iter().all(|v| v.is_finite()) {
                return false;
            }
            // The Jacobian of the errors in the free joints (held columns stay zero), by central
            // differences: exact for an error quadratic in a joint, as it is across a singularity.
            let mut jacobian = SMatrix::<f64, 7, N>::zeros();
            for j in (0..N).filter(|&j| !held[j]) {
                let at = |value: f64| {
                    let (mut moved, mut moved_sin_cos) = (*q, *sin_cos);
                    set(prismatic, j, value, &mut moved, &mut moved_sin_cos);
                    self.errors(&moved, &moved_sin_cos)
                };
                jacobian.set_column(j, &((at(q[j] + STEP) - at(q[j] - STEP)) / (2.0 * STEP)));
            }
            // e + J Δ = 0 in the least-squares sense: (JᵀJ + μI) Δ = −Jᵀe.
            let mut normal = jacobian.transpose() * jacobian;
            let scale = normal.diagonal().max();
            // NaN-failing: a NaN scale stops the steps too.
            let solvable = scale > 0.0;
            if !solvable {
                return false;
            }
            for j in 0..N {
                normal[(j, j)] += DAMPING * scale + if held[j] { scale } else { 0.0 };
            }
            let Some(cholesky) = normal.cholesky() else {
                return false;
            };
            let step = cholesky.solve(&(-(jacobian.transpose() * e)));
            // The full step, or a fraction of it if that lowers the error more (a step along a
            // direction the Jacobian nearly loses overshoots).
            let mut best: Option<Candidate<N>> = None;
            for fraction in [1.0, 0.5, 0.25, 0.125] {
                let (mut moved, mut moved_sin_cos) = (*q, *sin_cos);
                for j in (0..N).filter(|&j| !held[j]) {
                    set(
                        prismatic,
                        j,
                        q[j] + fraction * step[j],
                        &mut moved,
                        &mut moved_sin_cos,
                    );
                }
                let moved_error = self.errors(&moved, &moved_sin_cos);
                let lower = best
                    .as_ref()
                    .map_or(e.norm_squared(), |(_, _, b)| b.norm_squared());
                if moved_error.norm_squared() < lower {
                    best = Some((moved, moved_sin_cos, moved_error));
                } else if best.is_some() {
                    break;
                }
            }
            let Some((moved, moved_sin_cos, moved_error)) = best else {
                return within(&e);
            };
            (*q, *sin_cos, e) = (moved, moved_sin_cos, moved_error);
        }
        within(&e)
    }

    /// The pose's errors at `q` (see [`error`]) and, seventh, the free parameter's weighted by
    /// [`FREE_WEIGHT`] (0 where none is held).
    fn errors(&self, q: &[f64; N], sin_cos: &[(f64, f64); N]) -> SVector<f64, 7> {
        let pose = error((self.verify)(sin_cos, q), self.rotation, self.translation);
        let free = self.free.map_or(0.0, |off| FREE_WEIGHT * off(q));
        SVector::<f64, 7>::from_fn(|r, _| if r < 6 { pose[r] } else { free })
    }

    /// Moves each joint of `q` that lies beyond its limits (`beyond(j, value)`: how far, and the
    /// limit; `None` within them) by at most `window` onto the limit and holds it there, the
    /// other joints following ([`follow_held_joints`](Self::follow_held_joints)) where the move
    /// alone misses the pose; a joint the followers push beyond its own limit, by at most
    /// `window` too, is held on it in turn and the rest follow again (at the 7-joint arms'
    /// stretched elbow with joints 2 and 6 both at their limits, moving joint 2 onto its limit
    /// moves joint 6 off its own, by up to 5e-6: their move over the held joint's lever arm).
    /// With no joint beyond its limits this polishes `q`. True when every joint ends within its
    /// limits and `miss` (the squared position and angle errors) is within `tolerance2`, the
    /// free parameter too where the goal holds one, the followers aiming at a hundredth of it
    /// (so that a kept solution is not within it only by this measure of the error); false with
    /// `q` partly moved where a joint lies beyond its window or the followers do not reproduce
    /// the pose.
    #[cold]
    pub fn hold_on_limits(
        &self,
        window: f64,
        beyond: impl Fn(usize, f64) -> Option<(f64, f64)>,
        miss: impl Fn(&[f64; N], &[(f64, f64); N]) -> (f64, f64),
        tolerance2: f64,
        q: &mut [f64; N],
        sin_cos: &mut [(f64, f64); N],
    ) -> bool {
        let aim2 = 0.01 * tolerance2;
        // The pose by the caller's measure and the free parameter (where one is held) within a
        // squared tolerance.
        let on_goal = |q: &[f64; N], sin_cos: &[(f64, f64); N], tolerance2: f64| {
            let (position2, angle2) = miss(q, sin_cos);
            let off = self.free.map_or(0.0, |off| off(q));
            position2 <= tolerance2 && angle2 <= tolerance2 && off * off <= tolerance2
        };
        let mut held = [false; N];
        // Each round but the first holds at least one more joint: N + 1 rounds hold them all.
        for _ in 0..=N {
            for j in 0..N {
                let Some((gap, limit)) = beyond(j, q[j]) else {
                    continue;
                };
                // A held joint sits on its limit: beyond it again means the limit test disagrees.
                if held[j] || gap > window {
                    return false;
                }
                held[j] = true;
                set(self.prismatic, j, limit, q, sin_cos);
            }
            if on_goal(q, sin_cos, aim2) {
                return true;
            }
            let (mut followed, mut followed_sin_cos) = (*q, *sin_cos);
            self.follow_held_joints(&held, aim2, &mut followed, &mut followed_sin_cos);
            if !on_goal(&followed, &followed_sin_cos, tolerance2) {
                // Kept unfollowed where that alone reproduces the pose.
                return on_goal(q, sin_cos, tolerance2);
            }
            (*q, *sin_cos) = (followed, followed_sin_cos);
            if (0..N).all(|j| beyond(j, q[j]).is_none()) {
                return true;
            }
        }
        false
    }
}
