//! The closed-form solver for 6R arms whose first two axes are not parallel, whose axes 2 and 3
//! are parallel, and whose last three axes meet in one point (a spherical wrist).
//!
//! The arm is described geometrically — joint axes as lines at q = 0 and the zero pose `M` — so
//! that forward kinematics is the product of exponentials `e^{ξ1 q1} ⋯ e^{ξ6 q6} · M` whatever the
//! DH convention, the joint offsets and the signs of the table. [`structure`](super::structure)
//! derives a [`SphericalWristArm`] from a description. `dh-macro` emits this algorithm as
//! straight-line code specialised to the arm (the geometry folded in, compile-time branches
//! resolved, each branch verified from its sines and cosines); this implementation is the
//! reference the emitted solver is tested against, and [`Failures`] is shared by both. Nothing
//! allocates.
//!
//! Solution order (stable): shoulder branch (first, second), then elbow branch, then wrist branch
//! (unflipped, flipped); within one branch the 2π-equivalents inside the limits in ascending
//! lexicographic order (joint 1's smallest value first, then joint 2's, …).

use std::borrow::Cow;

use nalgebra::{Isometry3, Matrix3, Point3, Vector3};

use super::angles::{equivalent, equivalent_range, nearest_outside, wrap};
use super::subproblems::{harmonic, planar_rotation, rotate, Harmonic};
use crate::{IkError, Solutions};

/// Largest position error (metres) of a solution's forward kinematics against the requested pose.
pub const VERIFY_POSITION_TOLERANCE: f64 = 1e-9;
/// Largest orientation error (radians) of a solution's forward kinematics against the requested pose.
pub const VERIFY_ANGLE_TOLERANCE: f64 = 1e-9;
/// Below this distance (metres) of the wrist centre from axis 1 the shoulder is singular: joint 1
/// keeps its seed value (and its half-turn), which reproduces the pose to well within the tolerance.
pub const SHOULDER_SINGULAR_DISTANCE: f64 = 1e-12;
/// Below this `|sin|` of the angle between axis 4 and the rotated axis 6 the wrist is singular:
/// joint 4 keeps its seed value and joint 6 takes the rest.
pub const WRIST_SINGULAR_SINE: f64 = 1e-13;

/// Wrist centres farther than this (metres) from axis 1's point are rejected as unreachable
/// before any arithmetic that could overflow.
pub const FAR_AWAY: f64 = 1e12;

/// The geometry of one arm of the class, all in the base frame at q = 0 (see the module docs).
///
/// Every field is plain data so that generated code can hold it as a `const`. Build one with
/// [`structure::analyse`](super::structure::analyse).
#[derive(Debug, Clone, PartialEq)]
pub struct SphericalWristArm {
    /// Joint names, for error messages.
    pub names: [Cow<'static, str>; 6],
    /// Joint limits `(lower, upper)`; `None` for a joint that turns freely.
    pub limits: [Option<(f64, f64)>; 6],
    /// Unit direction ω_i of each joint axis (positive joint values turn right-handed about it).
    pub axes: [[f64; 3]; 6],
    /// A point on each of the axes 1, 2 and 3.
    pub points: [[f64; 3]; 3],
    /// The wrist centre at q = 0 (where axes 4, 5 and 6 meet).
    pub wrist_centre_zero: [f64; 3],
    /// The wrist centre in tool coordinates: `M⁻¹ · W0`.
    pub wrist_centre_in_tool: [f64; 3],
    /// ω1 × ω2.
    pub shoulder_cross: [f64; 3],
    /// ω1 · ω2.
    pub shoulder_dot: f64,
    /// ω2 · (W0 − p1): the wrist centre's fixed height along axis 2 seen from axis 1.
    pub shoulder_height: f64,
    /// Whether `shoulder_dot` and `shoulder_height` are exactly 0, so that the two shoulder
    /// solutions are exactly half a turn apart.
    pub shoulder_half_turn: bool,
    /// W0 − p3 perpendicular to axis 3 (the forearm in the plane of motion).
    pub elbow_forearm: [f64; 3],
    /// ω3 × `elbow_forearm`.
    pub elbow_forearm_turned: [f64; 3],
    /// p2 − p3 perpendicular to axis 3 (the upper arm, seen from the elbow).
    pub elbow_upper_arm: [f64; 3],
    /// `elbow_upper_arm · elbow_forearm` (the A of subproblem 3).
    pub elbow_cos_coefficient: f64,
    /// `elbow_upper_arm · elbow_forearm_turned` (the B of subproblem 3).
    pub elbow_sin_coefficient: f64,
    /// atan2(B, A) of subproblem 3: the elbow pair is this ± β.
    pub elbow_phase: f64,
    /// (|forearm|² + |upper arm|²) / 2.
    pub elbow_half_square_sum: f64,
    /// |forearm| · |upper arm|, squared.
    pub elbow_r2: f64,
    /// The in-plane reach of the wrist centre from axis 2: `(| |u| − |v| |, |u| + |v|)`.
    pub elbow_reach: (f64, f64),
    /// ω2 · ω3: +1 or −1.
    pub parallel_sign: f64,
    /// ω4 · ω5.
    pub wrist_dot_45: f64,
    /// ω5 · ω6.
    pub wrist_dot_56: f64,
    /// ω4 × ω5.
    pub wrist_cross_45: [f64; 3],
    /// ω5 × ω6.
    pub wrist_cross_56: [f64; 3],
    /// ω6 − (ω5 · ω6) ω5.
    pub wrist_axis6_perpendicular: [f64; 3],
    /// A unit vector e ⟂ ω6 that measures the rotation of joint 6.
    pub wrist_reference: [f64; 3],
    /// ω6 × e.
    pub wrist_reference_turned: [f64; 3],
    /// Mᵣᵀ ω6: axis 6 in tool coordinates.
    pub tool_axis6: [f64; 3],
    /// Mᵣᵀ e: the reference vector in tool coordinates.
    pub tool_reference: [f64; 3],
    /// Whether (q4 + π, −q5, q6 + π) is the flipped wrist (ω5 ⟂ ω4 and ω6 ∥ ω4 at q = 0).
    pub half_turn_flip: bool,
}

#[inline(always)]
fn v(a: &[f64; 3]) -> Vector3<f64> {
    Vector3::new(a[0], a[1], a[2])
}

/// The flip of a joint by half a turn, kept in (−π, π].
#[inline(always)]
pub fn half_turn(angle: f64) -> f64 {
    if angle > 0.0 {
        angle - std::f64::consts::PI
    } else {
        angle + std::f64::consts::PI
    }
}

/// `pose` as (rotation matrix, translation): adapts an `Isometry3` forward kinematics to
/// [`SphericalWristArm::solve`].
#[inline]
pub fn isometry_parts(pose: &Isometry3<f64>) -> (Matrix3<f64>, Vector3<f64>) {
    (
        pose.rotation.to_rotation_matrix().into_inner(),
        pose.translation.vector,
    )
}

/// The requested pose as forward kinematics produces it: rotation matrix and translation.
struct Target {
    rotation: Matrix3<f64>,
    translation: Vector3<f64>,
}

/// Whether forward kinematics `(rotation, translation)` reproduces `target` within the tolerances.
#[inline(always)]
fn reproduces(target: &Target, (rotation, translation): (Matrix3<f64>, Vector3<f64>)) -> bool {
    // ‖R₁ − R₂‖²_F = 8 sin²(θ/2) ≈ 2θ² for the angle θ between the rotations.
    let angle2 = 0.5 * (rotation - target.rotation).norm_squared();
    let position2 = (translation - target.translation).norm_squared();
    position2 <= VERIFY_POSITION_TOLERANCE * VERIFY_POSITION_TOLERANCE
        && angle2 <= VERIFY_ANGLE_TOLERANCE * VERIFY_ANGLE_TOLERANCE
}

/// One arm branch: joints 1–3 and the tool's axis 6 and reference vector seen from frame 3.
struct ArmBranch {
    q: [f64; 3],
    axis6: Vector3<f64>,
    reference: Vector3<f64>,
}

/// Why the solver produced nothing, gathered while it runs (shared with the solver `dh-macro`
/// emits, so that both explain a failure the same way).
#[derive(Debug, Default)]
pub struct Failures {
    /// Smallest distance (metres) by which a branch missed the reach.
    reach_excess: Option<f64>,
    /// The blocked branch with the smallest total limit violation over all six joints:
    /// (total, worst joint, its value).
    limit: Option<(f64, usize, f64)>,
}

impl Failures {
    /// Records an elbow that cannot reach: the wrist centre lies `distance2.sqrt()` from axis 2 in
    /// the plane of motion, and the arm reaches `(near, far)`.
    #[cold]
    pub fn record_reach(&mut self, distance2: f64, (near, far): (f64, f64)) {
        let distance = distance2.sqrt();
        let excess = (distance - far).max(near - distance).max(0.0);
        self.reach_excess = Some(self.reach_excess.map_or(excess, |e: f64| e.min(excess)));
    }

    /// Whether every joint of `q` has a 2π-equivalent within `limits`; if not, records the branch
    /// (scored by its total violation, with its worst joint) and returns false.
    #[inline]
    pub fn record_blocked(&mut self, q: &[f64; 6], limits: &[Option<(f64, f64)>; 6]) -> bool {
        let mut total_gap = 0.0;
        let mut worst: Option<(f64, usize, f64)> = None;
        for (j, &value) in q.iter().enumerate() {
            let Some((lower, upper)) = limits[j] else {
                continue;
            };
            if equivalent_range(value, limits[j]).1 == 0 {
                let (gap, nearest) = nearest_outside(value, lower, upper);
                total_gap += gap;
                if worst.is_none_or(|(largest, _, _)| gap > largest) {
                    worst = Some((gap, j, nearest));
                }
            }
        }
        match worst {
            None => true,
            Some((_, joint, value)) => {
                if self.limit.is_none_or(|(best, _, _)| total_gap < best) {
                    self.limit = Some((total_gap, joint, value));
                }
                false
            }
        }
    }

    /// The error for a pose that produced no solution: the joint of the least-blocked branch,
    /// else how far the pose is out of reach.
    #[cold]
    pub fn error(
        &self,
        names: &[Cow<'static, str>; 6],
        limits: &[Option<(f64, f64)>; 6],
    ) -> IkError {
        if let Some((_, joint, value)) = self.limit {
            let (lower, upper) =
                limits[joint].unwrap_or((-std::f64::consts::PI, std::f64::consts::PI));
            return IkError::OutsideLimits {
                joint: joint + 1,
                name: names[joint].clone(),
                value,
                lower,
                upper,
            };
        }
        IkError::Unreachable {
            distance: self.reach_excess.unwrap_or(0.0),
        }
    }
}

impl SphericalWristArm {
    /// The wrist centre of `pose`: where axes 4, 5, 6 meet when the tool is at `pose`
    /// (the write-up's equation (1), generalised to any tool).
    #[inline]
    pub fn wrist_centre(&self, pose: &Isometry3<f64>) -> Point3<f64> {
        pose * Point3::from(v(&self.wrist_centre_in_tool))
    }

    /// Every solution within the joint limits, each checked with `forward` (see the module docs
    /// for the order). `seed` supplies the joint values kept at singularities.
    ///
    /// `forward` is the arm's forward kinematics as (rotation matrix, translation) of the tool;
    /// a branch is returned only if it reproduces `pose` within [`VERIFY_POSITION_TOLERANCE`] and
    /// [`VERIFY_ANGLE_TOLERANCE`] (its 2π-equivalents are the same pose).
    #[inline(always)]
    pub fn solve<F>(
        &self,
        pose: &Isometry3<f64>,
        seed: &[f64; 6],
        forward: F,
    ) -> Result<Solutions<6>, IkError>
    where
        F: Fn(&[f64; 6]) -> (Matrix3<f64>, Vector3<f64>),
    {
        // Built in place inside the result, so the 3 KB set is never copied on return.
        let mut result = Ok(Solutions::new());
        if let Ok(solutions) = &mut result {
            if let Err(error) = self.solve_into(pose, seed, forward, solutions) {
                result = Err(error);
            }
        }
        result
    }

    /// [`solve`](Self::solve) into `solutions` (which must be empty).
    #[inline(always)]
    pub fn solve_into<F>(
        &self,
        pose: &Isometry3<f64>,
        seed: &[f64; 6],
        forward: F,
        solutions: &mut Solutions<6>,
    ) -> Result<(), IkError>
    where
        F: Fn(&[f64; 6]) -> (Matrix3<f64>, Vector3<f64>),
    {
        crate::pose::validate(pose)?;
        let mut failures = Failures::default();
        let target = Target {
            rotation: pose.rotation.to_rotation_matrix().into_inner(),
            translation: pose.translation.vector,
        };
        let mut arms = [const { None::<ArmBranch> }; 4];
        self.arm_branches(pose, seed, &mut arms, &mut failures)?;
        let mut arm_blocked = false;
        for arm in arms.iter().flatten() {
            // An arm branch outside the limits of joints 1–3 needs no wrist.
            if !self.within_limits(&arm.q) {
                arm_blocked = true;
                continue;
            }
            let mut wrists = [[0.0; 3]; 2];
            let count = self.wrist_branches(arm, seed[3], &mut wrists);
            for wrist in &wrists[..count] {
                let q = [arm.q[0], arm.q[1], arm.q[2], wrist[0], wrist[1], wrist[2]];
                self.push_within_limits(&target, &q, &forward, solutions, &mut failures);
            }
        }
        if solutions.is_empty() {
            if arm_blocked {
                // Only on failure: score every branch over all six joints to name the joint.
                for arm in arms.iter().flatten() {
                    let mut wrists = [[0.0; 3]; 2];
                    let count = self.wrist_branches(arm, seed[3], &mut wrists);
                    for wrist in &wrists[..count] {
                        let q = [arm.q[0], arm.q[1], arm.q[2], wrist[0], wrist[1], wrist[2]];
                        self.record_blocked(&q, &mut failures);
                    }
                }
            }
            return Err(self.explain(&failures));
        }
        Ok(())
    }

    /// The solution nearest to `current` by weighted squared joint distance (every 2π-equivalent
    /// considered); `current` is also the seed at singularities.
    #[inline(always)]
    pub fn solve_nearest<F>(
        &self,
        pose: &Isometry3<f64>,
        current: &[f64; 6],
        weights: &[f64; 6],
        forward: F,
    ) -> Result<[f64; 6], IkError>
    where
        F: Fn(&[f64; 6]) -> (Matrix3<f64>, Vector3<f64>),
    {
        if !current.iter().all(|x| x.is_finite()) {
            return Err(IkError::InvalidJoints {
                reason: "`current` has a non-finite value".into(),
            });
        }
        if !weights.iter().all(|w| w.is_finite() && *w >= 0.0) {
            return Err(IkError::InvalidJoints {
                reason: "the weights must be finite and non-negative".into(),
            });
        }
        let mut solutions = Solutions::new();
        self.solve_into(pose, current, forward, &mut solutions)?;
        solutions
            .nearest(current, weights)
            .ok_or_else(|| self.explain(&Failures::default()))
    }

    /// Joints 1–3 for every shoulder and elbow branch (subproblems 4, 3 and 1).
    #[inline(always)]
    fn arm_branches(
        &self,
        pose: &Isometry3<f64>,
        seed: &[f64; 6],
        out: &mut [Option<ArmBranch>; 4],
        failures: &mut Failures,
    ) -> Result<(), IkError> {
        let (w1, w2) = (v(&self.axes[0]), v(&self.axes[1]));
        let (p1, p2) = (v(&self.points[0]), v(&self.points[1]));
        let wrist = self.wrist_centre(pose).coords;
        let rotation = pose.rotation.to_rotation_matrix();
        let axis6 = rotation * v(&self.tool_axis6);
        let reference = rotation * v(&self.tool_reference);

        // Joint 1: turn the wrist centre back about axis 1 into the plane ω2·(x − p1) = h.
        let u = wrist - p1;
        if u.norm_squared() > FAR_AWAY * FAR_AWAY {
            // Beyond any arm (and safe from overflow in the squares below).
            return Err(IkError::Unreachable {
                distance: u.norm() - self.elbow_reach.1,
            });
        }
        let along1 = w1.dot(&u);
        let a = w2.dot(&u) - self.shoulder_dot * along1;
        let b = u.dot(&v(&self.shoulder_cross));
        let d = self.shoulder_height - self.shoulder_dot * along1;
        let mut shoulders = [(0.0, 0.0); 2];
        let mut shoulder_singular = false;
        let shoulder_count =
            match harmonic(a, b, d, a * a + b * b, SHOULDER_SINGULAR_DISTANCE.powi(2)) {
                Harmonic::Two(pair) => {
                    shoulders = pair;
                    2
                }
                Harmonic::One(single) => {
                    shoulders[0] = single;
                    1
                }
                Harmonic::Degenerate if d.abs() <= SHOULDER_SINGULAR_DISTANCE => {
                    // Wrist centre on axis 1: any q1 works; keep the seed and its half-turn.
                    let (s, c) = wrap(seed[0]).sin_cos();
                    shoulders = [(c, s), (-c, -s)];
                    shoulder_singular = true;
                    2
                }
                Harmonic::Degenerate => return Err(IkError::Unreachable { distance: d.abs() }),
                Harmonic::None { excess } => return Err(IkError::Unreachable { distance: excess }),
            };

        let forearm = v(&self.elbow_forearm);
        let forearm_turned = v(&self.elbow_forearm_turned);
        let upper_arm = v(&self.elbow_upper_arm);
        let mut slot = 0;
        let mut first_q1 = 0.0;
        for (shoulder, &(c1, s1)) in shoulders[..shoulder_count].iter().enumerate() {
            let q1 = if shoulder_singular {
                // Keep the seed's value (wrapped) rather than atan2 of its sine and cosine.
                if shoulder == 0 {
                    wrap(seed[0])
                } else {
                    half_turn(wrap(seed[0]))
                }
            } else if shoulder == 1 && self.shoulder_half_turn {
                // φ ± π/2: the second shoulder is the first turned by half a turn.
                half_turn(first_q1)
            } else {
                s1.atan2(c1)
            };
            first_q1 = q1;
            // The wrist centre and the tool's directions with joint 1 undone.
            let x = p1 + rotate(&w1, c1, -s1, &u) - p2;
            let axis6_1 = rotate(&w1, c1, -s1, &axis6);
            let reference_1 = rotate(&w1, c1, -s1, &reference);

            // Joint 3: the elbow angle that gives the in-plane distance from axis 2.
            let across = x - w2 * w2.dot(&x);
            let distance2 = across.norm_squared();
            let elbows = harmonic(
                self.elbow_cos_coefficient,
                self.elbow_sin_coefficient,
                self.elbow_half_square_sum - 0.5 * distance2,
                self.elbow_r2,
                0.0,
            );
            let mut pair = [(0.0, 0.0); 2];
            let elbow_count = match elbows {
                Harmonic::Two(two) => {
                    pair = two;
                    2
                }
                Harmonic::One(one) => {
                    pair[0] = one;
                    1
                }
                Harmonic::Degenerate | Harmonic::None { .. } => {
                    failures.record_reach(distance2, self.elbow_reach);
                    0
                }
            };
            let mut first_q3 = 0.0;
            for (elbow, &(c3, s3)) in pair[..elbow_count].iter().enumerate() {
                // The elbow pair is φ3 ± β: the second is 2φ3 − the first.
                let q3 = if elbow == 0 {
                    s3.atan2(c3)
                } else {
                    wrap(2.0 * self.elbow_phase - first_q3)
                };
                first_q3 = q3;
                // Joint 2: turn the elbow's wrist centre onto the target about axis 2.
                let reached = forearm * c3 + forearm_turned * s3 - upper_arm;
                let (rc, rs) = planar_rotation(&w2, &reached, &x);
                let norm = (rc * rc + rs * rs).sqrt();
                let (q2, c2, s2) = if norm > 0.0 {
                    (rs.atan2(rc), rc / norm, rs / norm)
                } else {
                    // Wrist centre on axis 2: q2 does not move it; keep the seed.
                    let kept = wrap(seed[1]);
                    let (s, c) = kept.sin_cos();
                    (kept, c, s)
                };
                // Axes 2 and 3 are parallel: undo both with one rotation by q2 ± q3.
                let cos_sum = c2 * c3 - self.parallel_sign * s2 * s3;
                let sin_sum = s2 * c3 + self.parallel_sign * c2 * s3;
                out[slot] = Some(ArmBranch {
                    q: [q1, q2, q3],
                    axis6: rotate(&w2, cos_sum, -sin_sum, &axis6_1),
                    reference: rotate(&w2, cos_sum, -sin_sum, &reference_1),
                });
                slot += 1;
            }
        }
        Ok(())
    }

    /// Joints 4–6 for one arm branch (subproblem 2 on axis 6, then subproblem 1 for joint 6);
    /// returns how many wrist branches were written.
    #[inline(always)]
    fn wrist_branches(&self, arm: &ArmBranch, seed4: f64, out: &mut [[f64; 3]; 2]) -> usize {
        let (w4, w5) = (v(&self.axes[3]), v(&self.axes[4]));
        let (k45, c56) = (self.wrist_dot_45, self.wrist_dot_56);
        let target = arm.axis6;
        let tau = w4.dot(&target);
        let den = 1.0 - k45 * k45;
        let a = (tau - k45 * c56) / den;
        let b = (c56 - k45 * tau) / den;
        // |t⊥| from components keeps full precision near the singularity, where 1 − τ² would not.
        let off_axis4 = (target - w4 * tau).norm();
        let singular = off_axis4 < WRIST_SINGULAR_SINE;
        let g = if self.half_turn_flip {
            // ω4 ⟂ ω5 and ω6 ∥ ω4: a = τ, b = 0 and g = |t⊥| exactly.
            off_axis4
        } else {
            let g2 = (1.0 - a * a - b * b - 2.0 * a * b * k45) / den;
            if g2 < -super::subproblems::CLAMP_TOLERANCE {
                // Only a non-orthogonal wrist can miss an orientation.
                return 0;
            }
            g2.max(0.0).sqrt()
        };
        let one_branch = singular || g == 0.0;
        let flips = if one_branch { 1 } else { 2 };
        let mut written = 0;
        for flip in 0..flips {
            if flip == 1 && self.half_turn_flip {
                let [q4, q5, q6] = out[0];
                out[1] = [half_turn(q4), -q5, half_turn(q6)];
                written += 1;
                break;
            }
            let sign = if flip == 0 { 1.0 } else { -1.0 };
            let z = w4 * a + w5 * b + v(&self.wrist_cross_45) * (sign * g);
            let norm5 = 1.0 - c56 * c56;
            let c5 = v(&self.wrist_axis6_perpendicular).dot(&z) / norm5;
            let s5 = z.dot(&v(&self.wrist_cross_56)) / norm5;
            let (q4, c4, s4) = if singular {
                // Wrapped first, so that the angle and its sine and cosine agree for any seed.
                let kept = wrap(seed4);
                let (s, c) = kept.sin_cos();
                (kept, c, s)
            } else {
                let (rc, rs) = planar_rotation(&w4, &z, &target);
                let norm = (rc * rc + rs * rs).sqrt();
                (rs.atan2(rc), rc / norm, rs / norm)
            };
            let rest = rotate(&w5, c5, -s5, &rotate(&w4, c4, -s4, &arm.reference));
            let c6 = rest.dot(&v(&self.wrist_reference));
            let s6 = rest.dot(&v(&self.wrist_reference_turned));
            out[flip] = [q4, s5.atan2(c5), s6.atan2(c6)];
            written += 1;
        }
        written
    }

    /// Verifies branch `q` and appends every 2π-equivalent of it within the limits.
    #[inline(always)]
    fn push_within_limits<F>(
        &self,
        target: &Target,
        q: &[f64; 6],
        forward: &F,
        solutions: &mut Solutions<6>,
        failures: &mut Failures,
    ) where
        F: Fn(&[f64; 6]) -> (Matrix3<f64>, Vector3<f64>),
    {
        if !self.record_blocked(q, failures) {
            return;
        }
        let mut firsts = [0.0; 6];
        let mut counts = [0usize; 6];
        for j in 0..6 {
            (firsts[j], counts[j]) = equivalent_range(q[j], self.limits[j]);
        }
        let value = |j: usize, k: usize| equivalent(firsts[j], k, self.limits[j]);
        let first = std::array::from_fn(|j| value(j, 0));
        if !reproduces(target, forward(&first)) {
            return;
        }
        // Odometer over the equivalents, last joint fastest: ascending lexicographic order.
        let mut index = [0usize; 6];
        let mut candidate = first;
        loop {
            if !solutions.push(candidate) {
                return;
            }
            let mut j = 5;
            loop {
                index[j] += 1;
                if index[j] < counts[j] {
                    candidate[j] = value(j, index[j]);
                    break;
                }
                index[j] = 0;
                candidate[j] = first[j];
                if j == 0 {
                    return;
                }
                j -= 1;
            }
        }
    }

    /// Whether joints `1..=values.len()` at `values` each have a 2π-equivalent within their limits.
    #[inline(always)]
    fn within_limits(&self, values: &[f64]) -> bool {
        values
            .iter()
            .zip(&self.limits)
            .all(|(&value, &limits)| equivalent_range(value, limits).1 > 0)
    }

    /// Whether every joint of branch `q` has a 2π-equivalent within its limits; if not, records
    /// the branch in `failures` and returns false.
    #[inline(always)]
    fn record_blocked(&self, q: &[f64; 6], failures: &mut Failures) -> bool {
        failures.record_blocked(q, &self.limits)
    }

    /// The error for a pose that produced no solution.
    fn explain(&self, failures: &Failures) -> IkError {
        failures.error(&self.names, &self.limits)
    }
}
