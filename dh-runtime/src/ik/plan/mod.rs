//! The IK plan: the decomposition of a 6-joint arm's inverse kinematics into typed steps
//! (position/orientation decoupling, Paden–Kahan subproblems 1–4, prismatic steps, branch
//! enumeration, verification), every geometric constant folded in, and the interpreter that runs it.
//!
//! A plan is built at compile time from the arm's geometry alone (`build`, behind the `loader`
//! feature): the joint axes as lines and the zero pose at q = 0 of the numeric chain, so it does not
//! depend on the DH convention, the joint signs and offsets, or the base and tool. It is plain data
//! (`const`-able): `dh-macro` emits it as a `const` and calls [`Plan::solve_into`] on it, which is
//! `#[inline(always)]`, so that every step is specialised to the arm's constants by the compiler
//! (constant coefficients, zero terms and compile-time branches folded away, see
//! [`subproblems`](super::subproblems)). The same function, called on a plan built at run time, is
//! the interpreter the macro's compile-time self-check runs and the `dh` tool uses for
//! descriptions loaded at run time ([`Plan::build`], [`Plan::solve`]).
//!
//! Families (each also read from the tool back to the base: the mirrored arm):
//! - **spherical wrist**: axes 4, 5, 6 meet in one point; joints 1–3 place it ([`Position`]):
//!   axes 2 ∥ 3 with axis 1 not parallel (subproblems 4, 3, 1; lateral shoulder offsets included),
//!   or axes 1 and 2 meeting with a revolute joint 3 (subproblems 3, 2) or a prismatic one (the
//!   Stanford arm: a quadratic, then subproblem 2); the wrist by subproblems 2 (or 4 and 1 for an
//!   orthogonal wrist) and 1;
//! - **three parallel axes**: axes 2 ∥ 3 ∥ 4, axis 1 not parallel to them, axes 5 and 6 meeting
//!   (the Universal Robots arms): q1 by subproblem 4, q5 by subproblem 4 on the orientation, q6 by
//!   subproblem 1, q2, q3, q4 in the plane by subproblems 3 and 1 and the remainder.
//!
//! Solution order (stable): the branches in the order the steps enumerate them (first solution of
//! each step first), within one branch the 2π-equivalents inside the limits in ascending
//! lexicographic order.

mod arm_angle;
mod families;
mod family_search;
mod position_only;
mod projection;
mod redundant;
mod refine;
mod sink;
mod steps;

#[cfg(feature = "loader")]
mod build;
#[cfg(feature = "loader")]
mod diagnose;
#[cfg(feature = "loader")]
mod geometry;
#[cfg(feature = "loader")]
mod refusal;
#[cfg(feature = "loader")]
mod runtime;

use alloc::borrow::Cow;

use nalgebra::{Isometry3, Matrix3, Vector3};

pub use arm_angle::{ArmAngle, ARM_ANGLE_REFERENCE};
pub use families::{Branch, BranchSide, Family, Parallel, Spherical};
pub use family_search::FreeParameter;
pub use position_only::most_position_solutions;
pub use projection::{
    nearest_on_family, path_acceleration, OnFamily, CURVATURE_TRUST, LONGEST_SLIDE,
    PROJECTION_CONVERGED, PROJECTION_ITERATIONS, RANK_PIVOT,
};
pub use redundant::{
    Held, Redundant, Verify7, BRANCH_MISSING, CONVERGED_STEP, EXACT_POSE, FOLD_NEIGHBOUR,
    LIMIT_MARGIN, MORE_STARTS, NEAREST_OFFSETS, NEAREST_SCAN, NEAREST_STEPS, NEAR_SINGULAR,
    RUNNER_UP, SNAP_TOLERANCE,
};
pub use sink::{
    Mode, LIMIT_SNAP, SNAPPED_TOLERANCE, VERIFY_ANGLE_TOLERANCE, VERIFY_POSITION_TOLERANCE,
};
pub use steps::{
    half_turn, Angle, ArmBranch, Elbow, ElbowBranch, ParallelWrist, Position, Shoulder, Third,
    Wrist, WristBranch, ELBOW_CLAMP, FAR_AWAY, NEARLY_FREE_WRIST_ELBOW_CLAMP, SHOULDER_NEARLY_FREE,
    SHOULDER_NEARLY_SINGULAR, SHOULDER_SINGULAR_DISTANCE, WRIST_FREE_SINE, WRIST_NEARLY_FREE_SINE,
    WRIST_SINGULAR_SINE,
};

#[cfg(feature = "loader")]
pub use build::{most_solutions, MAX_SOLUTIONS, STRUCTURE_TOLERANCE};
#[cfg(feature = "loader")]
pub use geometry::{Geometry, GeometryJoint};
#[cfg(feature = "loader")]
pub use refusal::{Mismatch, NotClosedForm};
#[cfg(feature = "loader")]
pub use runtime::ClosedForm;

use sink::{Bounds, Sink};

use super::angles::{nearest_outside, JointRange};

use crate::{IkError, Solutions};

/// The most configuration branches a plan enumerates (each family: two ways at each of three
/// steps): the capacity of `inverse_branches`' set.
pub const BRANCHES: usize = 8;

/// The plan of a 6-joint arm's closed-form inverse kinematics (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plan {
    /// The family and its steps.
    pub family: Family,
    /// Whether the steps solve the reversed chain (tool to base: the mirrored family); solutions
    /// are mapped back to the description's joint order.
    pub reversed: bool,
    /// The description's joint limits, in its order; `None` for a free joint. (Generated code
    /// fills it with the robot's own `LIMITS`.)
    pub limits: [Option<crate::Limits>; 6],
    /// Which joints (description order) are prismatic.
    pub prismatic: [bool; 6],
    /// `limits` and `prismatic` digested for the hot path: [`Plan::joint_ranges`] of them.
    pub ranges: [JointRange; 6],
}

/// A forward-kinematics function for verification: the tool pose (rotation matrix, translation)
/// from each joint's `(sin, cos)` and its value, in the description's order.
pub trait Verify: Fn(&[(f64, f64); 6], &[f64; 6]) -> (Matrix3<f64>, Vector3<f64>) {}
impl<F: Fn(&[(f64, f64); 6], &[f64; 6]) -> (Matrix3<f64>, Vector3<f64>)> Verify for F {}

impl Plan {
    /// The joints' ranges from their limits and kinds (a `const fn`: generated code digests its
    /// limits at compile time).
    pub const fn joint_ranges(
        limits: &[Option<crate::Limits>; 6],
        prismatic: &[bool; 6],
    ) -> [JointRange; 6] {
        let mut ranges = [JointRange::new(None, false); 6];
        let mut j = 0;
        while j < 6 {
            let pair = match limits[j] {
                Some(l) => Some((l.lower, l.upper)),
                None => None,
            };
            ranges[j] = JointRange::new(pair, prismatic[j]);
            j += 1;
        }
        ranges
    }

    /// Every solution of `pose` (or one per branch, by `mode`) into `out` (which must be empty),
    /// each verified by `verify`; `seed` supplies the joints kept at singularities and `name` the
    /// joint names of errors (0-based index).
    ///
    /// This is the interpreter of the plan, and what generated code calls on its `const` plan.
    #[inline(always)]
    pub fn solve_into<const C: usize>(
        &self,
        pose: &Isometry3<f64>,
        seed: &[f64; 6],
        mode: Mode,
        out: &mut Solutions<6, C>,
        verify: impl Verify,
        name: impl Fn(usize) -> Cow<'static, str>,
    ) -> Result<(), IkError> {
        let rotation = crate::pose::validated_rotation(pose)?;
        let translation = pose.translation.vector;
        self.solve_matrix_into(
            &rotation,
            &translation,
            (rotation, translation),
            seed,
            mode,
            out,
            verify,
            name,
        )
    }

    /// [`solve_into`](Self::solve_into) for a pose given as a rotation matrix and a translation
    /// (already validated), every solution verified by `verify` against `checked` instead: a
    /// redundant arm solves its 6-joint chain for a pose moved by the held joint and verifies
    /// the whole arm against the requested pose.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub fn solve_matrix_into<const C: usize>(
        &self,
        rotation: &Matrix3<f64>,
        translation: &Vector3<f64>,
        checked: (Matrix3<f64>, Vector3<f64>),
        seed: &[f64; 6],
        mode: Mode,
        out: &mut Solutions<6, C>,
        verify: impl Verify,
        name: impl Fn(usize) -> Cow<'static, str>,
    ) -> Result<(), IkError> {
        let (rotation, translation) = (*rotation, *translation);
        // A joint left free by a singularity keeps its seed value: one within its limits.
        let seed = self.within_limits(seed);
        // The steps solve the chain they were built on: for a reversed plan the inverse pose.
        let (solve_rotation, solve_translation, solve_seed) = if self.reversed {
            let inverse = rotation.transpose();
            let mut reversed_seed = seed;
            reversed_seed.reverse();
            (inverse, -(inverse * translation), reversed_seed)
        } else {
            (rotation, translation, seed)
        };
        let bounds = Bounds { plan: self, mode };
        let mut sink = Sink {
            bounds,
            rotation: checked.0,
            translation: checked.1,
            out,
            verify,
            failures: Default::default(),
        };
        let (rotation, translation, seed) = (&solve_rotation, &solve_translation, &solve_seed);
        match &self.family {
            Family::Spherical(plan) => {
                plan.solve(rotation, translation, seed, bounds, &mut sink)?
            }
            Family::Parallel(plan) => plan.solve(rotation, translation, seed, bounds, &mut sink)?,
        }
        if sink.out.is_empty() {
            return Err(sink.failures.error(&self.limit_pairs(), name));
        }
        Ok(())
    }

    /// [`solve_into`](Self::solve_into) with a fresh solution set of capacity `C`.
    #[inline(always)]
    pub fn solve<const C: usize>(
        &self,
        pose: &Isometry3<f64>,
        seed: &[f64; 6],
        mode: Mode,
        verify: impl Verify,
        name: impl Fn(usize) -> Cow<'static, str>,
    ) -> Result<Solutions<6, C>, IkError> {
        // Built in place inside the result, so the set is never copied on return.
        let mut result = Ok(Solutions::new());
        if let Ok(solutions) = &mut result {
            if let Err(error) = self.solve_into(pose, seed, mode, solutions, verify, name) {
                result = Err(error);
            }
        }
        result
    }

    /// `seed` with each joint that has no value within its limits (a revolute joint: no
    /// 2π-equivalent) moved onto the nearest limit.
    #[inline(always)]
    fn within_limits(&self, seed: &[f64; 6]) -> [f64; 6] {
        // Inlined (a closure need not be): for generated code the limits are constants.
        #[inline(always)]
        fn moved(plan: &Plan, seed: &[f64; 6], j: usize) -> f64 {
            let value = seed[j];
            let Some(limits) = plan.limits[j] else {
                return value;
            };
            let (lower, upper) = (limits.lower, limits.upper);
            if (value >= lower && value <= upper) || !value.is_finite() {
                // Inside, or not a number to move (the pose check has refused the request).
                value
            } else if plan.prismatic[j] {
                value.clamp(lower, upper)
            } else if plan.ranges[j].contains(value) {
                value
            } else if nearest_outside(value, lower, upper).1 < lower {
                lower
            } else {
                upper
            }
        }
        // By hand, not `array::map` (not always inlined).
        [
            moved(self, seed, 0),
            moved(self, seed, 1),
            moved(self, seed, 2),
            moved(self, seed, 3),
            moved(self, seed, 4),
            moved(self, seed, 5),
        ]
    }

    /// The limits as `(lower, upper)` pairs.
    #[inline(always)]
    pub fn limit_pairs(&self) -> [Option<(f64, f64)>; 6] {
        // Indexed by hand: `array::map` is not always inlined, which would hide the constant
        // limits of a generated robot from the compiler.
        let pair = |i: usize| self.limits[i].map(|l| (l.lower, l.upper));
        [pair(0), pair(1), pair(2), pair(3), pair(4), pair(5)]
    }

    /// The point of the tool pose `pose` that the position steps place (for a spherical wrist at
    /// the end: the wrist centre, where axes 4, 5, 6 meet), in the base frame; `None` for other
    /// plans.
    pub fn wrist_centre(&self, pose: &Isometry3<f64>) -> Option<nalgebra::Point3<f64>> {
        match (&self.family, self.reversed) {
            (Family::Spherical(plan), false) => {
                let w = plan.wrist_in_tool;
                Some(pose * nalgebra::Point3::new(w[0], w[1], w[2]))
            }
            _ => None,
        }
    }

    /// The name of the plan's family, for messages (`spherical wrist`, `three parallel axes`,
    /// with `(mirrored)` for a plan on the reversed chain).
    pub fn family_name(&self) -> &'static str {
        match (&self.family, self.reversed) {
            (Family::Spherical(_), false) => "spherical wrist",
            (Family::Spherical(_), true) => "spherical wrist at the shoulder (mirrored)",
            (Family::Parallel(_), false) => "three parallel axes",
            (Family::Parallel(_), true) => "three parallel axes (mirrored)",
        }
    }
}

#[cfg(all(test, feature = "loader"))]
mod tests;
