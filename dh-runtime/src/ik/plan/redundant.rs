//! [`Redundant`]: the closed-form inverse kinematics of a 7-joint arm with one joint held at a
//! free parameter.
//!
//! Holding the first or the last joint of a 7-joint arm leaves a 6-joint chain whose geometry does
//! not depend on the held value: only the base (first joint held) or the tool (last joint held)
//! moves with it, and that motion is composed with the pose at run time. For the last joint at
//! value v, forward kinematics is `FK6(q1..q6) · X(v)` with `X(v) = M⁻¹ e^{ξ7 v} M` a rotation about
//! joint 7's axis in tool coordinates, so the chain 1..6 (its plan built once, at compile time)
//! solves `pose · X(−v)`; for the first joint, `e^{−ξ1 v} · pose`. A held middle joint would change
//! the 6-joint geometry with its value, so it is refused when the plan is built.
//!
//! The one-parameter family of solutions of a pose is indexed by the held joint's value:
//! [`Redundant::solve_at_into`] gives every solution at one value, [`Redundant::nearest`] the
//! closest solution to a configuration over the whole family (found in joint space, then snapped
//! onto the closed form; else [`FreeParameter::nearest`], a 1D search over the value).

use alloc::borrow::Cow;

use nalgebra::{Isometry3, Matrix3, Matrix6, SMatrix, Vector3, Vector6};

use super::family_search::{max_difference, squared_distance};
use super::projection::{nearest_on_family, pose_error};
use super::{FreeParameter, Mode, Plan, SNAPPED_TOLERANCE};
use crate::{trig, IkError, Limits, Solutions};

/// Which end of the arm is held.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Held {
    /// Joint 1: the 6-joint chain is joints 2–7 and the held joint moves its base.
    First,
    /// Joint 7: the 6-joint chain is joints 1–6 and the held joint moves its tool.
    Last,
}

/// The plan of a 7-joint arm with one end joint held (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Redundant {
    /// The plan of the six other joints (their limits in their own order).
    pub plan: Plan,
    /// Which joint is held.
    pub held: Held,
    /// The held joint's unit axis: in tool coordinates at q = 0 (`M⁻¹`) for the last joint, in
    /// the base frame for the first.
    pub axis: [f64; 3],
    /// A point on that axis, in the same coordinates.
    pub point: [f64; 3],
    /// The held joint's limits.
    pub limits: Option<Limits>,
    /// The value of the held joint that `inverse` uses: 0 if the limits allow it, else the
    /// middle of the range.
    pub reference: f64,
}

/// A verification function of the whole arm: the tool pose (rotation matrix, translation) from
/// each joint's `(sin, cos)` and its value, in the description's order.
pub trait Verify7: Fn(&[(f64, f64); 7], &[f64; 7]) -> (Matrix3<f64>, Vector3<f64>) {}
impl<F: Fn(&[(f64, f64); 7], &[f64; 7]) -> (Matrix3<f64>, Vector3<f64>)> Verify7 for F {}

/// How far (largest joint difference, radians) the closed-form solution may be from the joint-space
/// point [`Redundant::nearest`] found for it to be that point's solution: the point is on the
/// family to rounding, so only a different branch is farther.
pub const SNAP_TOLERANCE: f64 = 1e-7;
/// Below this estimate of the seven joints' smallest singular value at the joint-space point
/// found ([`OnFamily::conditioning`](super::OnFamily::conditioning)), [`Redundant::nearest`] also
/// follows the family from the numeric solver's answer (about 6 % of random seeds; there all but
/// about 1 in 20 000 of the cases where the numeric solver lands nearer).
pub const NEAR_SINGULAR: f64 = 0.01;
/// How closely (metres, radians) a solution that [`Redundant::nearest`] reaches from a further
/// start (another solution, the numeric solver's answer) must reproduce the pose to be taken: the
/// answer is exact to 1e-12 (half that, for the rounding of the check itself).
pub const EXACT_POSE: f64 = 5e-13;
/// How many times [`FreeParameter::nearest`] steps the parameter at most.
pub const NEAREST_STEPS: usize = 16;
/// A step of the parameter (radians) below which [`FreeParameter::nearest`] stops.
pub const CONVERGED_STEP: f64 = 1e-11;
/// When the solution nearest the seed at the seed's own parameter value is farther than this from
/// it (largest joint difference, radians), [`FreeParameter::nearest`] also tries the values
/// [`NEAREST_OFFSETS`] away.
pub const BRANCH_MISSING: f64 = 0.2;
/// The offsets of the parameter tried when the seed's branch is missing at its own value.
pub const NEAREST_OFFSETS: [f64; 24] = [
    0.0005, 0.001, 0.002, 0.0035, 0.005, 0.01, 0.015, 0.02, 0.025, 0.03, 0.035, 0.04, 0.045, 0.05,
    0.055, 0.06, 0.08, 0.1, 0.15, 0.2, 0.3, 0.45, 0.65, 0.9,
];
/// How near the seed (largest joint difference, radians) another solution at the start value
/// must be for [`FreeParameter::nearest`] to search from it too (up to [`MORE_STARTS`] of them).
pub const RUNNER_UP: f64 = 0.5;
/// How many other solutions at the start value [`FreeParameter::nearest`] searches from at most.
pub const MORE_STARTS: usize = 3;
/// How far apart (largest joint difference, radians) two solutions at one parameter value may be
/// for [`FreeParameter::nearest`] to try the other's branch too (two branches meeting at a fold).
pub const FOLD_NEIGHBOUR: f64 = 0.1;
/// How close (radians) [`FreeParameter::nearest`] aims at a joint limit the family runs into: its
/// first-order steps stop this far inside, so that the exact solution lands within the limits.
pub const LIMIT_MARGIN: f64 = 1e-12;
/// The parameter values [`FreeParameter::nearest`] tries over the held joint's range when neither the
/// seed's own value nor the values [`NEAREST_OFFSETS`] away have a solution.
pub const NEAREST_SCAN: usize = 64;

impl Redundant {
    /// The held joint's index (0-based, of the seven).
    #[inline(always)]
    pub const fn held_index(&self) -> usize {
        match self.held {
            Held::First => 0,
            Held::Last => 6,
        }
    }

    /// The index (of the seven) of the 6-joint chain's joint `j`.
    #[inline(always)]
    const fn joint(&self, j: usize) -> usize {
        match self.held {
            Held::First => j + 1,
            Held::Last => j,
        }
    }

    /// The range of the free parameter: the held joint's limits, or (−π, π] for a joint without.
    pub fn range(&self) -> (f64, f64) {
        self.limits
            .map_or((-core::f64::consts::PI, core::f64::consts::PI), |l| {
                (l.lower, l.upper)
            })
    }

    /// The free parameter of the configuration `q`: the held joint's value.
    #[inline(always)]
    pub fn free_of(&self, q: &[f64; 7]) -> f64 {
        q[self.held_index()]
    }

    /// Every solution of `pose` (or one per branch, by `mode`) with the held joint at `free` into
    /// `out` (which must be empty), each verified by `verify` on the whole arm; `seed` supplies the
    /// joints kept at singularities and `name` the joint names of errors (0-based, of the seven).
    ///
    /// Errors: as [`Plan::solve_into`], with the joints numbered as in the 7-joint description,
    /// and [`IkError::OutsideLimits`] naming the held joint when `free` lies outside its limits.
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub fn solve_at_into<const C: usize>(
        &self,
        pose: &Isometry3<f64>,
        free: f64,
        seed: &[f64; 7],
        mode: Mode,
        out: &mut Solutions<7, C>,
        verify: impl Verify7,
        name: impl Fn(usize) -> Cow<'static, str>,
    ) -> Result<(), IkError> {
        let rotation = crate::pose::validated_rotation(pose)?;
        let held = self.held_index();
        if !free.is_finite() {
            return Err(IkError::InvalidJoints {
                reason: Cow::Borrowed("the free parameter is not finite"),
            });
        }
        if let Some(limits) = self.limits {
            if !limits.contains(free, 0.0) {
                return Err(IkError::OutsideLimits {
                    joint: held + 1,
                    name: name(held),
                    value: free,
                    lower: limits.lower,
                    upper: limits.upper,
                });
            }
        }
        let translation = pose.translation.vector;
        let held_sin_cos = trig::sin_cos(free);
        // X(−v): the held joint's motion undone.
        let (undo_rotation, undo_translation) = self.motion(held_sin_cos.0, held_sin_cos.1, -1.0);
        let (chain_rotation, chain_translation) = match self.held {
            Held::Last => (
                rotation * undo_rotation,
                rotation * undo_translation + translation,
            ),
            Held::First => (
                undo_rotation * rotation,
                undo_rotation * translation + undo_translation,
            ),
        };
        let chain_seed: [f64; 6] = core::array::from_fn(|j| seed[self.joint(j)]);
        let insert = |six: &[f64; 6], value: f64| -> [f64; 7] {
            match self.held {
                Held::First => [value, six[0], six[1], six[2], six[3], six[4], six[5]],
                Held::Last => [six[0], six[1], six[2], six[3], six[4], six[5], value],
            }
        };
        let insert_sin_cos = |six: &[(f64, f64); 6]| -> [(f64, f64); 7] {
            match self.held {
                Held::First => [held_sin_cos, six[0], six[1], six[2], six[3], six[4], six[5]],
                Held::Last => [six[0], six[1], six[2], six[3], six[4], six[5], held_sin_cos],
            }
        };
        let mut six = Solutions::<6, C>::new();
        let solved = self.plan.solve_matrix_into(
            &chain_rotation,
            &chain_translation,
            (rotation, translation),
            &chain_seed,
            mode,
            &mut six,
            |sin_cos: &[(f64, f64); 6], q: &[f64; 6]| {
                verify(&insert_sin_cos(sin_cos), &insert(q, free))
            },
            |j| name(self.joint(j)),
        );
        if let Err(mut error) = solved {
            if let IkError::OutsideLimits { joint, .. } = &mut error {
                *joint = self.joint(*joint - 1) + 1;
            }
            return Err(error);
        }
        for q in six.iter() {
            out.push(insert(q, free));
        }
        Ok(())
    }

    /// The held joint's motion by the angle whose (sin, cos) are `(s, c)` times `sign` (±1):
    /// rotation `R` about the held axis and translation `p − R p`.
    #[inline(always)]
    fn motion(&self, s: f64, c: f64, sign: f64) -> (Matrix3<f64>, Vector3<f64>) {
        let [x, y, z] = self.axis;
        let s = sign * s;
        let t = 1.0 - c;
        let rotation = Matrix3::new(
            c + t * x * x,
            t * x * y - s * z,
            t * x * z + s * y,
            t * x * y + s * z,
            c + t * y * y,
            t * y * z - s * x,
            t * x * z - s * y,
            t * y * z + s * x,
            c + t * z * z,
        );
        let point = Vector3::new(self.point[0], self.point[1], self.point[2]);
        (rotation, point - rotation * point)
    }
}

/// The search of the family nearest a configuration.
impl Redundant {
    /// A solution of `pose` close to `current` over the whole one-parameter family (squared joint
    /// distance, every joint weighted 1), every candidate an exact closed-form solution from
    /// `solve` (every solution at a value of the held joint, verified) and within the limits.
    ///
    /// First the point of the family where the distance to `current` is stationary is found in
    /// joint space from `forward_with_jacobian` (the tool pose and the base-frame Jacobian; see
    /// [`nearest_on_family`]): the numeric solver's projection of `current` onto the family,
    /// continued along it by Newton on the distance's slope. The closed form at that point's
    /// held-joint value then gives the answer: its solution nearest that point, when within
    /// [`SNAP_TOLERANCE`] of it (one `solve`). The other solutions there within [`RUNNER_UP`]
    /// of `current` (up to [`MORE_STARTS`]; only near singularities of the six joints, where
    /// branches come close) are followed along their own branches the same way, and the nearest
    /// of all is returned. Where the seven joints are near a singularity (the estimate of their
    /// Jacobian's smallest singular value at the point below [`NEAR_SINGULAR`]) two parts of
    /// the family pass close to the seed: `numeric` (the numeric solver from `current`) is run
    /// and, when its answer is nearer, its branch is followed the same way. Where a branch's
    /// stationary point lies beyond a joint limit, its point is where it meets the limit. When
    /// the first point fails (the Jacobian loses rank, the iteration does not converge, no
    /// closed-form solution is there) the branch of the numeric solver's answer is followed the
    /// same way, and when that fails too, a search over the held joint's value, seeded at
    /// `free_of(current)`: see [`FreeParameter::nearest`].
    ///
    /// Errors: a non-finite `current` is [`IkError::InvalidJoints`]; when no value tried has a
    /// solution, the error `solve` gave at the seed's value (which names the blocking joint).
    pub fn nearest<const C: usize>(
        &self,
        pose: &Isometry3<f64>,
        current: &[f64; 7],
        mut solve: impl FnMut(f64, &mut Solutions<7, C>) -> Result<(), IkError>,
        forward_with_jacobian: impl Fn(&[f64; 7]) -> (Isometry3<f64>, SMatrix<f64, 6, 7>),
        numeric: impl FnOnce() -> Option<[f64; 7]>,
    ) -> Result<[f64; 7], IkError> {
        if !current.iter().all(|x| x.is_finite()) {
            return Err(IkError::InvalidJoints {
                reason: Cow::Borrowed("`current` has a non-finite value"),
            });
        }
        let limits = self.joint_limits();
        // A solution the closed form verified only to its looser tolerance (1e-9; near the
        // stretched elbow with a joint at its limit, 9.4e-10 m) is not an answer: the searches
        // below take only those within SNAPPED_TOLERANCE (checked on the one picked, so that
        // the common path runs no forward kinematics of the others).
        let reproduces = |q: &[f64; 7]| exact(pose, &forward_with_jacobian(q).0, SNAPPED_TOLERANCE);
        let mut set = Solutions::<7, C>::new();
        let start = nearest_on_family(current, current, pose, &limits, &forward_with_jacobian);
        let Some((mut best, conditioning)) = start.and_then(|found| {
            self.snap(&found.point, &mut solve, &reproduces, &mut set)
                .map(|q| (q, found.conditioning))
        }) else {
            // Where the joint-space start fails (the Jacobian loses rank on the way, the
            // iteration does not converge, no closed-form solution there) the numeric solver's
            // answer is a start on the family: its branch's nearest point; only when that fails
            // too the search over the parameter (which also names the joint that blocks).
            if let Some(answer) = numeric() {
                let found = self.follow(
                    pose,
                    current,
                    &answer,
                    &limits,
                    &forward_with_jacobian,
                    &mut solve,
                    &mut set,
                );
                if let Some(found) = found {
                    return Ok(found);
                }
            }
            // The search picks among every solution it is given: only the exact ones (a cold
            // path: 0.25 % of seeds).
            let exact_solve = |free: f64, set: &mut Solutions<7, C>| {
                solve(free, set)?;
                let mut dropped = None;
                set.retain(|q| {
                    let keep = reproduces(q);
                    if !keep {
                        dropped = Some(*q);
                    }
                    keep
                });
                match dropped {
                    Some(q) if set.is_empty() => {
                        let error = pose_error(pose, &forward_with_jacobian(&q).0);
                        Err(IkError::Inaccurate {
                            position: norm3(error[0], error[1], error[2]),
                            orientation: norm3(error[3], error[4], error[5]),
                        })
                    }
                    _ => Ok(()),
                }
            };
            return FreeParameter::nearest(self, current, exact_solve, |q: &[f64; 7]| {
                forward_with_jacobian(q).1
            });
        };
        // Near the six joints' singularities branches come close: the other solutions near
        // the seed at the found value lead to their own branches' nearest points.
        let mut others = [[0.0; 7]; MORE_STARTS];
        let mut count = 0;
        for q in set.iter() {
            if count < MORE_STARTS
                && max_difference(q, &best) > 1e-9
                && max_difference(q, current) <= RUNNER_UP
            {
                others[count] = *q;
                count += 1;
            }
        }
        let mut distance = squared_distance(&best, current);
        let mut keep = |found: Option<[f64; 7]>, best: &mut [f64; 7]| {
            if let Some(found) = found {
                let d = squared_distance(&found, current);
                if d < distance {
                    (distance, *best) = (d, found);
                }
            }
        };
        for other in &others[..count] {
            let found = self.follow(
                pose,
                current,
                other,
                &limits,
                &forward_with_jacobian,
                &mut solve,
                &mut set,
            );
            keep(found, &mut best);
        }
        // Near a singularity of the seven joints two parts of the family pass close to each
        // other and to the seed, and the seed's projection can pick the farther: the numeric
        // solver's answer from the seed, where nearer, leads to the other's nearest point.
        if conditioning < NEAR_SINGULAR {
            if let Some(answer) = numeric() {
                if squared_distance(&answer, current) < squared_distance(&best, current) {
                    let found = self.follow(
                        pose,
                        current,
                        &answer,
                        &limits,
                        &forward_with_jacobian,
                        &mut solve,
                        &mut set,
                    );
                    keep(found, &mut best);
                }
            }
        }
        Ok(best)
    }

    /// The closed-form solution at the nearest point to `current` of the branch through `from`
    /// ([`nearest_on_family`] from `from`, else `from` itself; then [`snap`](Self::snap)).
    #[allow(clippy::too_many_arguments)]
    fn follow<const C: usize>(
        &self,
        pose: &Isometry3<f64>,
        current: &[f64; 7],
        from: &[f64; 7],
        limits: &[Option<Limits>; 7],
        forward_with_jacobian: &impl Fn(&[f64; 7]) -> (Isometry3<f64>, SMatrix<f64, 6, 7>),
        solve: &mut impl FnMut(f64, &mut Solutions<7, C>) -> Result<(), IkError>,
        set: &mut Solutions<7, C>,
    ) -> Option<[f64; 7]> {
        let point = nearest_on_family(current, from, pose, limits, forward_with_jacobian)
            .map_or(*from, |found| found.point);
        let reproduces = |q: &[f64; 7]| exact(pose, &forward_with_jacobian(q).0, SNAPPED_TOLERANCE);
        let found = self.snap(&point, solve, &reproduces, set)?;
        // Near the singularities these starts lead to, a closed-form solution can reproduce the
        // pose only to its verification's looser tolerance: such a one is not taken.
        exact(pose, &forward_with_jacobian(&found).0, EXACT_POSE).then_some(found)
    }

    /// The limits of the seven joints, in the description's order.
    fn joint_limits(&self) -> [Option<Limits>; 7] {
        core::array::from_fn(|j| match (self.held, j) {
            (Held::First, 0) | (Held::Last, 6) => self.limits,
            (Held::First, j) => self.plan.limits[j - 1],
            (Held::Last, j) => self.plan.limits[j],
        })
    }

    /// The closed-form solution nearest `point` (a configuration on the family, up to rounding)
    /// at its held-joint value among those that `reproduces` the pose, if one is within
    /// [`SNAP_TOLERANCE`] of it; `set` holds the solutions at that value afterwards (those that
    /// reproduce it, where the nearest did not).
    fn snap<const C: usize>(
        &self,
        point: &[f64; 7],
        solve: &mut impl FnMut(f64, &mut Solutions<7, C>) -> Result<(), IkError>,
        reproduces: &impl Fn(&[f64; 7]) -> bool,
        set: &mut Solutions<7, C>,
    ) -> Option<[f64; 7]> {
        let free = self.free_of(point);
        let (lower, upper) = self.range();
        if !(lower..=upper).contains(&free) {
            return None;
        }
        set.clear();
        solve(free, set).ok()?;
        let mut found = set.nearest(point, &[1.0; 7])?;
        if !reproduces(&found) {
            // Rare: the nearest is one the closed form verified only to its looser tolerance.
            set.retain(|q| reproduces(q));
            found = set.nearest(point, &[1.0; 7])?;
        }
        (max_difference(&found, point) <= SNAP_TOLERANCE).then_some(found)
    }
}

/// Whether `reached` reproduces `pose` within `tolerance` (metres and radians).
fn exact(pose: &Isometry3<f64>, reached: &Isometry3<f64>, tolerance: f64) -> bool {
    let error = pose_error(pose, reached);
    norm3(error[0], error[1], error[2]) <= tolerance
        && norm3(error[3], error[4], error[5]) <= tolerance
}

/// The length of (x, y, z).
fn norm3(x: f64, y: f64, z: f64) -> f64 {
    crate::math::sqrt(x * x + y * y + z * z)
}

impl FreeParameter for Redundant {
    fn range(&self) -> (f64, f64) {
        Redundant::range(self)
    }

    fn periodic(&self) -> bool {
        false
    }

    fn free_of(&self, q: &[f64; 7]) -> f64 {
        Redundant::free_of(self, q)
    }

    fn joint_limits(&self, joint: usize) -> Option<Limits> {
        match (self.held, joint) {
            (Held::First, 0) | (Held::Last, 6) => self.limits,
            (Held::First, j) => self.plan.limits[j - 1],
            (Held::Last, j) => self.plan.limits[j],
        }
    }

    fn is_parameter(&self, joint: usize) -> bool {
        joint == self.held_index()
    }

    /// The tangent of the self-motion at a configuration whose Jacobian is `jacobian`: the joint
    /// velocity with the held joint at 1 that keeps the tool still; `None` where the other six
    /// joints are singular.
    fn tangent(&self, _q: &[f64; 7], jacobian: &SMatrix<f64, 6, 7>) -> Option<SMatrix<f64, 7, 1>> {
        let held = self.held_index();
        let six = Matrix6::from_fn(|r, c| jacobian[(r, self.joint(c))]);
        let column: Vector6<f64> = jacobian.column(held).into_owned();
        let rest = six.lu().solve(&(-column))?;
        if !rest.iter().all(|x| x.is_finite()) {
            return None;
        }
        let mut tangent = SMatrix::<f64, 7, 1>::zeros();
        tangent[held] = 1.0;
        for j in 0..6 {
            tangent[self.joint(j)] = rest[j];
        }
        Some(tangent)
    }
}

#[cfg(feature = "loader")]
mod build {
    use alloc::boxed::Box;
    use alloc::vec::Vec;

    use super::{Held, Redundant};
    use crate::ik::plan::{Geometry, NotClosedForm, Plan};
    use crate::{Description, Free, JointKind, Limits};

    impl Redundant {
        /// The plan of `description`, a 7-joint arm, with the joint its `free:` names held (without
        /// `free:`, the last joint if that leaves a closed form, else the first), or why there is
        /// none.
        ///
        /// ```
        /// use dh_runtime::ik::plan::{Held, Redundant};
        /// use dh_runtime::Description;
        /// let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/iiwa14.yaml");
        /// let plan = Redundant::build(&Description::from_file(path)?)?;
        /// assert_eq!(plan.held, Held::Last);
        /// # Ok::<(), Box<dyn std::error::Error>>(())
        /// ```
        pub fn build(description: &Description) -> Result<Redundant, NotClosedForm> {
            Self::from_geometry(&Geometry::from_description(description), description.free)
        }

        /// The plan of a 7-joint arm's geometry with `free` held.
        pub fn from_geometry(geometry: &Geometry, free: Free) -> Result<Redundant, NotClosedForm> {
            if geometry.dof() != 7 {
                return Err(NotClosedForm::NotSixJoints {
                    found: geometry.dof(),
                });
            }
            match free {
                Free::Joint(0) => Self::held(geometry, Held::First),
                Free::Joint(6) => Self::held(geometry, Held::Last),
                Free::Joint(index) => Err(NotClosedForm::FreeJointInMiddle {
                    joint: index + 1,
                    works: Self::working(geometry),
                }),
                // The arm angle is `ArmAngle`'s; a held-joint plan of such an arm holds the joint
                // the compiler would pick.
                Free::Auto | Free::ArmAngle => Self::held(geometry, Held::Last).or_else(|last| {
                    Self::held(geometry, Held::First).map_err(|first| NotClosedForm::NoFreeJoint {
                        last: Box::new(last),
                        first: Box::new(first),
                    })
                }),
            }
        }

        /// The end joints (1-based) whose holding leaves a closed form.
        fn working(geometry: &Geometry) -> Vec<usize> {
            [(Held::First, 1), (Held::Last, 7)]
                .into_iter()
                .filter(|&(held, _)| Self::held(geometry, held).is_ok())
                .map(|(_, joint)| joint)
                .collect()
        }

        fn held(geometry: &Geometry, held: Held) -> Result<Redundant, NotClosedForm> {
            let index = match held {
                Held::First => 0,
                Held::Last => 6,
            };
            let joint = &geometry.joints[index];
            if joint.kind == JointKind::Prismatic {
                return Err(NotClosedForm::FreeJointPrismatic { joint: joint.row });
            }
            // Held at 0: the chain's zero pose is the arm's, and its geometry that of any value.
            let chain = geometry.lock(index, 0.0);
            let plan = Plan::from_geometry(&chain).map_err(|reason| NotClosedForm::HeldChain {
                joint: joint.row,
                reason: Box::new(reason),
            })?;
            let (axis, point) = match held {
                Held::First => (joint.direction, joint.point),
                Held::Last => {
                    let tool = geometry.zero.inverse();
                    (
                        tool.rotation * joint.direction,
                        tool.transform_point(&joint.point.into()).coords,
                    )
                }
            };
            let limits = joint.limits.map(|(lower, upper)| Limits { lower, upper });
            let reference = match limits {
                Some(l) if !l.contains(0.0, 0.0) => 0.5 * (l.lower + l.upper),
                _ => 0.0,
            };
            Ok(Redundant {
                plan,
                held,
                axis: super::super::geometry::snap(axis).into(),
                point: super::super::geometry::snap(point).into(),
                limits,
                reference,
            })
        }
    }
}
