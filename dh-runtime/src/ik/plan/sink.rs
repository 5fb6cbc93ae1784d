//! Where a plan's branches go: mapped back to the description's joint order (for a plan built on
//! the reversed chain), checked against the limits, verified by forward kinematics, and expanded
//! into their 2π-equivalents (or, for `inverse_branches`, wrapped nearest 0).

use nalgebra::{Matrix3, Vector3};

use super::super::angles::nearest_outside;
use super::super::failures::Failures;
use super::refine::Goal;
use super::steps::Angle;
use crate::Solutions;

/// Largest position error (metres) of a solution's forward kinematics against the requested pose.
pub const VERIFY_POSITION_TOLERANCE: f64 = 1e-9;
/// Largest orientation error (radians) of a solution's forward kinematics against the requested pose.
pub const VERIFY_ANGLE_TOLERANCE: f64 = 1e-9;

/// How far (radians, or metres for a prismatic joint) beyond a limit a solution's joint may come
/// out and be moved onto the limit: near a singularity a joint that is exactly at its limit is
/// computed up to √(rounding) off, and more where a second near-singular step divides that by a
/// small sine (the Stanford arm's q4 at its limit with q2 1e-8 off the shoulder singularity and
/// q5 0.006 off the wrist's came out 1e-6 beyond it; the iiwa 14's q2 and q6 at their limits with
/// q4 1e-6 off the stretched elbow, 1e-7 to 1e-6). Most: just outside the band where joint 3 counts
/// as at its fold (`Position::solve_along_fold`, the
/// 7-joint arms' stretched elbow), the distance fixes the trade of the joints about the arm's line
/// to rounding / the band's |a ⟂ ω2|² / ρ², 1e-16 / 1e-12 (the iiwa 14's q5 at its limit with q4
/// 2e-6 off stretched and q2 3e-5 off the shoulder singularity came out 2.4e-5 beyond it). The
/// joints solved after it then follow it (a few Gauss–Newton steps), and the moved solution is
/// kept only if its forward kinematics reproduces the pose within [`SNAPPED_TOLERANCE`] with
/// every joint within its limits: a wider window costs only where a branch is that near a limit.
pub const LIMIT_SNAP: f64 = 1e-4;
/// Largest position (metres) and orientation (radians) error of a solution with a joint moved onto
/// its limit ([`LIMIT_SNAP`]): tighter than an unmoved solution's, the move being a correction.
pub const SNAPPED_TOLERANCE: f64 = 1e-10;

/// Which solutions of a branch are wanted.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// Every 2π-equivalent within the limits (`inverse`).
    Every,
    /// One per branch, each joint the equivalent nearest 0 within the limits (`inverse_branches`).
    Branches,
}

impl Mode {
    /// [`Every`](Mode::Every) for `true`, [`Branches`](Mode::Branches) for `false`: the generated
    /// `inverse_set` and `inverse_at_set` take the mode as a const `bool` (a mode captured by the
    /// closure that fills the set in place would be tested at run time on every branch).
    #[inline(always)]
    pub const fn every(every: bool) -> Mode {
        if every {
            Mode::Every
        } else {
            Mode::Branches
        }
    }
}

/// What a solve checks its branches against and that does not change while it runs: the plan (its
/// limits and whether it is on the reversed chain; for generated code its `const` plan, so that
/// they fold) and which solutions are wanted. Two words, passed by value down the hot path (in
/// registers) rather than read through the [`Sink`]: a cold call that takes the sink (or a field
/// of it) by `&mut`, or a larger struct by value (by pointer), lets its memory escape, and the
/// limits read through it after one would be loads and comparisons at run time, not constants.
#[derive(Clone, Copy)]
pub struct Bounds<'a> {
    pub(super) plan: &'a super::Plan,
    pub(super) mode: Mode,
}

impl Bounds<'_> {
    /// The description's index of the plan's joint `j` (0-based).
    #[inline(always)]
    fn joint(&self, j: usize) -> usize {
        if self.plan.reversed {
            5 - j
        } else {
            j
        }
    }

    /// Whether the description's joint `joint` can take `value` (a revolute joint: some
    /// 2π-equivalent of it) within its limits. Called with a literal `joint`, so that the limits
    /// are constants once inlined (a loop over the joints would index them at run time).
    #[inline(always)]
    fn inside(&self, joint: usize, value: f64) -> bool {
        self.plan.ranges[joint].contains(value)
    }

    /// Joint `joint`'s limits as `(lower, upper)`.
    #[inline(always)]
    fn pair(&self, joint: usize) -> Option<(f64, f64)> {
        self.plan.limits[joint].map(|l| (l.lower, l.upper))
    }

    /// All limits as pairs (for the cold failure paths).
    #[cold]
    fn pairs(&self) -> [Option<(f64, f64)>; 6] {
        core::array::from_fn(|j| self.pair(j))
    }

    /// Whether the plan's joint `j` (0-based) can take `value` within its limits.
    #[inline(always)]
    pub fn allows(&self, j: usize, value: f64) -> bool {
        self.inside(self.joint(j), value)
    }

    /// The limits of the plan's joint `j` (0-based) as `(lower, upper)`.
    #[inline(always)]
    pub fn plan_limits(&self, j: usize) -> Option<(f64, f64)> {
        self.pair(self.joint(j))
    }

    /// Whether the plan's joints 1–3 of `values` each have a value within their limits, or
    /// within [`LIMIT_SNAP`] of one (which [`Sink::push`] may move onto it).
    #[inline(always)]
    pub fn within(&self, values: &[Angle]) -> bool {
        self.near(0, values[0].value)
            && self.near(1, values[1].value)
            && self.near(2, values[2].value)
    }

    /// Whether the plan's joint `j` can take `value` within its limits, or within
    /// [`LIMIT_SNAP`] of one.
    #[inline(always)]
    fn near(&self, j: usize, value: f64) -> bool {
        let joint = self.joint(j);
        self.inside(joint, value) || self.near_limit(joint, value)
    }

    /// Whether the description's joint `joint` at `value` (outside its limits) lies within
    /// [`LIMIT_SNAP`] of them.
    #[cold]
    fn near_limit(&self, joint: usize, value: f64) -> bool {
        let Some((lower, upper)) = self.pair(joint) else {
            return true;
        };
        let gap = if self.plan.prismatic[joint] {
            (lower - value).max(value - upper)
        } else {
            nearest_outside(value, lower, upper).0
        };
        gap <= LIMIT_SNAP
    }

    /// The first value within the limits of the description's joint `joint` equivalent to
    /// `value`, and how many there are (step 2π; a prismatic joint: the value, clamped, or none).
    #[inline(always)]
    fn range(&self, joint: usize, value: f64) -> (f64, usize) {
        self.plan.ranges[joint].equivalents(value)
    }

    /// `values` (in the plan's order) and their `(sin, cos)` in the description's joint order.
    #[inline(always)]
    fn description_order(&self, values: &[Angle; 6]) -> ([f64; 6], [(f64, f64); 6]) {
        let mut q = [0.0; 6];
        let mut sin_cos = [(0.0, 1.0); 6];
        for (j, angle) in values.iter().enumerate() {
            let joint = self.joint(j);
            q[joint] = angle.value;
            sin_cos[joint] = angle.sin_cos;
        }
        (q, sin_cos)
    }
}

/// Collects verified solutions into `out`.
pub struct Sink<'a, const C: usize, F> {
    /// What the cold paths check against (the hot path is handed the same by value).
    pub(super) bounds: Bounds<'a>,
    pub(super) rotation: Matrix3<f64>,
    pub(super) translation: Vector3<f64>,
    pub(super) out: &'a mut Solutions<6, C>,
    pub(super) verify: F,
    pub(super) failures: Failures,
}

impl<const C: usize, F> Sink<'_, C, F>
where
    F: Fn(&[(f64, f64); 6], &[f64; 6]) -> (Matrix3<f64>, Vector3<f64>),
{
    /// The squared position and angle errors of the forward kinematics of `q` against the pose.
    #[inline(always)]
    fn miss(&self, q: &[f64; 6], sin_cos: &[(f64, f64); 6]) -> (f64, f64) {
        // ‖R₁ − R₂‖²_F = 8 sin²(θ/2) ≈ 2θ² for the angle θ between the rotations.
        let (rotation, translation) = (self.verify)(sin_cos, q);
        let angle2 = 0.5 * (rotation - self.rotation).norm_squared();
        let position2 = (translation - self.translation).norm_squared();
        (position2, angle2)
    }

    /// Moves each joint of `q` (description order) that lies outside its limits by at most
    /// [`LIMIT_SNAP`] onto the limit, the other joints following the move where it alone misses
    /// the pose, and those the followers push beyond theirs in turn ([`Goal::hold_on_limits`]); true
    /// (with `sin_cos` and `ranges` updated) when that leaves every joint within its limits and
    /// the moved solution reproduces the pose ([`SNAPPED_TOLERANCE`]); else `q` is left as the
    /// solver found it, to be reported as the limit it is.
    #[cold]
    fn snap(
        &self,
        q: &mut [f64; 6],
        sin_cos: &mut [(f64, f64); 6],
        ranges: &mut [(f64, usize); 6],
    ) -> bool {
        let (mut moved, mut moved_sin_cos) = (*q, *sin_cos);
        if !self.hold(&mut moved, &mut moved_sin_cos) {
            return false;
        }
        (*q, *sin_cos) = (moved, moved_sin_cos);
        *ranges = core::array::from_fn(|j| self.bounds.range(j, q[j]));
        true
    }

    /// [`Goal::hold_on_limits`] with this sink's limits, window ([`LIMIT_SNAP`]), error measure and
    /// tolerance ([`SNAPPED_TOLERANCE`]).
    #[cold]
    fn hold(&self, q: &mut [f64; 6], sin_cos: &mut [(f64, f64); 6]) -> bool {
        let bounds = self.bounds;
        let beyond = |j: usize, value: f64| {
            if bounds.range(j, value).1 > 0 {
                return None;
            }
            let Some((lower, upper)) = bounds.pair(j) else {
                return Some((f64::INFINITY, value));
            };
            Some(if bounds.plan.prismatic[j] {
                (
                    (lower - value).max(value - upper),
                    value.clamp(lower, upper),
                )
            } else {
                let (gap, nearest) = nearest_outside(value, lower, upper);
                (gap, if nearest < lower { lower } else { upper })
            })
        };
        let goal = Goal {
            verify: &self.verify,
            rotation: &self.rotation,
            translation: &self.translation,
            prismatic: &bounds.plan.prismatic,
            free: None,
        };
        goal.hold_on_limits(
            LIMIT_SNAP,
            beyond,
            |q, sin_cos| self.miss(q, sin_cos),
            SNAPPED_TOLERANCE * SNAPPED_TOLERANCE,
            q,
            sin_cos,
        )
    }

    /// How far in all (radians, or metres for a prismatic joint) the joints `values` (in the
    /// plan's order) lie outside their limits: 0 for a branch within them.
    #[cold]
    pub fn limit_gap(&self, values: &[Angle; 6]) -> f64 {
        let bounds = self.bounds;
        let (q, _) = bounds.description_order(values);
        let gap = |j: usize| match bounds.pair(j) {
            Some(_) if bounds.inside(j, q[j]) => 0.0,
            None => 0.0,
            Some((lower, upper)) if bounds.plan.prismatic[j] => (lower - q[j]).max(q[j] - upper),
            Some((lower, upper)) => nearest_outside(q[j], lower, upper).0,
        };
        gap(0) + gap(1) + gap(2) + gap(3) + gap(4) + gap(5)
    }

    /// Records a branch whose joints `values` (in the plan's order) are blocked by the limits.
    #[cold]
    pub fn record_blocked(&mut self, values: &[Angle; 6]) {
        let bounds = self.bounds;
        let (q, _) = bounds.description_order(values);
        self.failures
            .record_blocked(&q, &bounds.pairs(), &bounds.plan.prismatic);
    }

    /// Verifies the branch `values` (in the plan's order) against `bounds` (the sink's own,
    /// handed down the hot path by value, see [`Bounds`]) and adds its solutions.
    #[inline(always)]
    pub fn push(&mut self, bounds: Bounds<'_>, values: &[Angle; 6]) {
        self.push_with(bounds, values, false);
    }

    /// [`push`](Self::push) for a branch solved with the point pulled onto the edge of the
    /// elbow's reach ([`ELBOW_CLAMP`](super::ELBOW_CLAMP)), or with nearly free wrist joints
    /// traded into their limits by more than rounding: one that misses the pose by little is
    /// polished by Gauss–Newton steps on all joints (within [`SNAPPED_TOLERANCE`]); one that
    /// the steps do not bring within [`SNAPPED_TOLERANCE`] records nothing (the elbow recorded
    /// the reach it missed): its point lies beyond the reach, by what it misses, even where that
    /// is within the verification's tolerance.
    #[cold]
    pub fn push_clamped(&mut self, values: &[Angle; 6]) {
        self.push_with(self.bounds, values, true);
    }

    /// Where a branch misses the pose by `(position2, angle2)` (at most
    /// [`NEARLY_FREE_WRIST_ELBOW_CLAMP`](super::NEARLY_FREE_WRIST_ELBOW_CLAMP) each, say a
    /// clamped one, see [`push_clamped`](Self::push_clamped), or one within the verification's
    /// tolerance but not [`SNAPPED_TOLERANCE`]): whether Gauss–Newton steps on all joints make it
    /// reproduce the pose within [`SNAPPED_TOLERANCE`] with every joint within its limits (then
    /// `q`, `sin_cos` and `ranges` are the polished ones; else they are left alone).
    #[cold]
    fn polish(
        &self,
        (position2, angle2): (f64, f64),
        q: &mut [f64; 6],
        sin_cos: &mut [(f64, f64); 6],
        ranges: &mut [(f64, usize); 6],
    ) -> bool {
        let reach = super::NEARLY_FREE_WRIST_ELBOW_CLAMP * super::NEARLY_FREE_WRIST_ELBOW_CLAMP;
        if !(position2 <= reach && angle2 <= reach) {
            return false;
        }
        // No joint is beyond its limits: the snap only polishes (or holds one the steps push out).
        self.snap(q, sin_cos, ranges)
    }

    #[inline(always)]
    fn push_with(&mut self, bounds: Bounds<'_>, values: &[Angle; 6], clamped: bool) {
        let (mut q, mut sin_cos) = bounds.description_order(values);
        // One per branch, each joint already its value nearest 0 (the common case: the steps
        // return values in (−π, π]): no equivalents to enumerate.
        let nearest = |j: usize, value: f64| bounds.plan.ranges[j].is_nearest_zero(value);
        let mut direct = bounds.mode == Mode::Branches
            && nearest(0, q[0])
            && nearest(1, q[1])
            && nearest(2, q[2])
            && nearest(3, q[3])
            && nearest(4, q[4])
            && nearest(5, q[5]);
        // Joint by joint with literal indices (see `inside`).
        let mut ranges = if direct {
            [(0.0, 1); 6]
        } else {
            [
                bounds.range(0, q[0]),
                bounds.range(1, q[1]),
                bounds.range(2, q[2]),
                bounds.range(3, q[3]),
                bounds.range(4, q[4]),
                bounds.range(5, q[5]),
            ]
        };
        if ranges[0].1 == 0
            || ranges[1].1 == 0
            || ranges[2].1 == 0
            || ranges[3].1 == 0
            || ranges[4].1 == 0
            || ranges[5].1 == 0
        {
            if !self.snap(&mut q, &mut sin_cos, &mut ranges) {
                self.failures
                    .record_blocked(&q, &bounds.pairs(), &bounds.plan.prismatic);
                return;
            }
        } else {
            let (position2, angle2) = self.miss(&q, &sin_cos);
            let within = position2 <= VERIFY_POSITION_TOLERANCE * VERIFY_POSITION_TOLERANCE
                && angle2 <= VERIFY_ANGLE_TOLERANCE * VERIFY_ANGLE_TOLERANCE;
            if !within && !clamped {
                self.failures.record_inaccurate(position2, angle2);
                return;
            }
            let snapped = position2 <= SNAPPED_TOLERANCE * SNAPPED_TOLERANCE
                && angle2 <= SNAPPED_TOLERANCE * SNAPPED_TOLERANCE;
            if !snapped {
                // Near a singularity (√(rounding) in a joint): polished to the tighter tolerance
                // where the steps get there, else kept as it is, unless the branch was clamped:
                // then what the steps do not close is the point's excess beyond the reach, along
                // the direction in which the Jacobian has lost rank (the other shoulder branch of
                // a UR arm whose elbow is within 1e-8 of stretched or folded: 5e-10 to 9.6e-10 m
                // beyond), and the branch does not exist (the elbow recorded the reach).
                let polished = self.polish((position2, angle2), &mut q, &mut sin_cos, &mut ranges);
                if clamped && !polished {
                    return;
                }
                // The polish moved the joints and worked their ranges out.
                direct &= !polished;
            }
        }
        if direct {
            self.out.push(q);
            return;
        }
        let joint_ranges = &bounds.plan.ranges;
        let v = |joint: usize, k: usize| joint_ranges[joint].equivalent(ranges[joint].0, k);
        if bounds.mode == Mode::Branches {
            // The equivalent nearest 0 of each joint.
            let nearest = |joint: usize| {
                let mut best = v(joint, 0);
                for k in 1..ranges[joint].1 {
                    let candidate = v(joint, k);
                    if candidate.abs() < best.abs() {
                        best = candidate;
                    }
                }
                best
            };
            let q = [
                nearest(0),
                nearest(1),
                nearest(2),
                nearest(3),
                nearest(4),
                nearest(5),
            ];
            self.out.push(q);
            return;
        }
        // Nested loops, last joint innermost: ascending lexicographic order of the equivalents.
        for k0 in 0..ranges[0].1 {
            let a = v(0, k0);
            for k1 in 0..ranges[1].1 {
                let b = v(1, k1);
                for k2 in 0..ranges[2].1 {
                    let c = v(2, k2);
                    for k3 in 0..ranges[3].1 {
                        let d = v(3, k3);
                        for k4 in 0..ranges[4].1 {
                            let e = v(4, k4);
                            for k5 in 0..ranges[5].1 {
                                if !self.out.push([a, b, c, d, e, v(5, k5)]) {
                                    return;
                                }
                            }
                        }
                    }
                }
            }
        }
    }
}
