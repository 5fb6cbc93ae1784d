//! Numeric inverse kinematics for any [`Chain`]: damped least squares (Levenberg–Marquardt) with
//! adaptive damping, seeded, within the joint limits.
//!
//! Each iteration solves the damped normal equations in their 6 × 6 form,
//! Δq = J̃ᵀ (J̃ J̃ᵀ + λ I)⁻¹ ẽ, where J̃ and ẽ are the geometric Jacobian and the pose error (position
//! difference, then the rotation vector of R_target·R⁻¹, both in the world frame) scaled by the
//! position and orientation weights. The 6 × 6 form serves six or more joints (redundant 7-joint arms
//! get the minimum-norm step); arms with fewer solve the equivalent N × N form (J̃ᵀ J̃ + λ I) Δq = J̃ᵀ ẽ.
//! Either way every matrix is on the stack. A step that lowers the weighted error
//! is taken and λ shrinks; otherwise λ grows and the step is retried. Each candidate is clamped into the
//! joint limits, and a joint held at a limit by a step that would push it further out is frozen for
//! that step, so the others keep moving.
//!
//! Like any Gauss–Newton method it converges to the root whose basin the seed lies in. A seed on the
//! other side of a singular surface than the wanted solution (the elbow's stretched position, q5 = 0
//! of a spherical wrist) may converge to the sibling branch instead, or, when that branch is beyond a
//! joint limit, stop at the limit with [`IkError::NoConvergence`]: 3 of 20 000 KR210 seeds within
//! 0.1 rad of a random source, all close to the elbow singularity (`tests/tests/numeric_ik.rs`).
//!
//! The iteration loop allocates nothing: [`inverse_nearest`] and [`inverse`] (and
//! [`FixedChain`](crate::FixedChain)) keep their work arrays on the stack; [`Chain::inverse_numeric`]
//! allocates its work vectors once per call.

use alloc::format;
use alloc::vec;
use alloc::vec::Vec;

use nalgebra::{Isometry3, Matrix6, Vector6};

use crate::description::{JointKind, Limits};
use crate::ik::angles::wrap;
use crate::pose::validate;
use crate::rng::SplitMix64;
use crate::{Chain, IkError, Solutions};

/// Options of the numeric solver. [`NumericIkOptions::DEFAULT`] suits metre-sized arms.
///
/// ```
/// use dh_runtime::numeric_ik::NumericIkOptions;
/// let coarse = NumericIkOptions { position_tolerance: 1e-6, ..NumericIkOptions::DEFAULT };
/// assert_eq!(coarse.max_iterations, NumericIkOptions::default().max_iterations);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct NumericIkOptions {
    /// Most trial steps per solve, accepted or not (default 200).
    pub max_iterations: usize,
    /// Converged when the position error is at most this, metres (default 1e-10)...
    pub position_tolerance: f64,
    /// ...and the orientation error at most this, radians (default 1e-10).
    pub orientation_tolerance: f64,
    /// Weight of the position error, per metre (default 1).
    pub position_weight: f64,
    /// Weight of the orientation error, per radian (default 1). Raise it on very large arms, where a
    /// metre of position would otherwise dominate.
    pub orientation_weight: f64,
    /// Damping λ of the first step (default 1e-3); it adapts from there.
    pub initial_damping: f64,
    /// How many deterministic seeds [`inverse`] starts from (default 32).
    pub seeds: usize,
    /// Two converged solutions closer than this in every joint (radians or metres) are one solution
    /// in [`inverse`] (default 1e-6).
    pub distinct_tolerance: f64,
}

impl NumericIkOptions {
    /// The defaults listed on each field.
    pub const DEFAULT: NumericIkOptions = NumericIkOptions {
        max_iterations: 200,
        position_tolerance: 1e-10,
        orientation_tolerance: 1e-10,
        position_weight: 1.0,
        orientation_weight: 1.0,
        initial_damping: 1e-3,
        seeds: 32,
        distinct_tolerance: 1e-6,
    };
}

impl Default for NumericIkOptions {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// What the solver evaluates: the tool pose, and the pose with the geometric Jacobian's columns.
///
/// [`Chain`] is one (its product of DH matrices); [`Generated`] is a generated robot's
/// straight-line `forward` and `forward_with_jacobian` over its chain's description.
pub trait Model {
    /// The joints (kinds and limits), base to tip.
    fn joints(&self) -> &[crate::Joint];

    /// The tool pose at `q` (of the model's length).
    fn pose(&self, q: &[f64]) -> Isometry3<f64>;

    /// The tool pose at `q`, writing the Jacobian's columns (`[v; ω]`, base frame) into `columns`.
    fn pose_and_columns(&self, q: &[f64], columns: &mut [Vector6<f64>]) -> Isometry3<f64>;
}

impl Model for Chain {
    fn joints(&self) -> &[crate::Joint] {
        &self.description().joints
    }

    fn pose(&self, q: &[f64]) -> Isometry3<f64> {
        self.end_pose_unchecked(q)
    }

    fn pose_and_columns(&self, q: &[f64], columns: &mut [Vector6<f64>]) -> Isometry3<f64> {
        self.jacobian_columns_unchecked(q, columns)
    }
}

/// A generated robot (any [`Jacobian`](crate::Jacobian)) as the solver's [`Model`], with the
/// joints of its description: the solver then runs on the straight-line pose and Jacobian.
#[derive(Debug, Clone, Copy)]
pub struct Generated<'a, R, const N: usize> {
    /// The robot.
    pub robot: &'a R,
    /// Its joints, base to tip (`Robot::DESCRIPTION.joints`).
    pub joints: &'a [crate::Joint],
}

impl<R: crate::Jacobian<N>, const N: usize> Generated<'_, R, N> {
    fn array(q: &[f64]) -> [f64; N] {
        let mut array = [0.0; N];
        array.copy_from_slice(q);
        array
    }
}

impl<R: crate::Jacobian<N>, const N: usize> Model for Generated<'_, R, N> {
    fn joints(&self) -> &[crate::Joint] {
        self.joints
    }

    fn pose(&self, q: &[f64]) -> Isometry3<f64> {
        self.robot.forward(&Self::array(q))
    }

    fn pose_and_columns(&self, q: &[f64], columns: &mut [Vector6<f64>]) -> Isometry3<f64> {
        let (pose, jacobian) = self.robot.forward_with_jacobian(&Self::array(q));
        for (column, source) in columns.iter_mut().zip(jacobian.column_iter()) {
            *column = source.into_owned();
        }
        pose
    }
}

/// [`inverse_nearest`] on a generated robot's own pose and Jacobian ([`Generated`]): the same
/// iteration, with the straight-line code in place of the chain's products. `joints` must be the
/// robot's (`Robot::DESCRIPTION.joints`; of length `N`, or [`IkError::InvalidJoints`]).
pub fn inverse_nearest_generated<R: crate::Jacobian<N>, const N: usize>(
    robot: &R,
    joints: &[crate::Joint],
    pose: &Isometry3<f64>,
    current: &[f64; N],
    options: &NumericIkOptions,
) -> Result<[f64; N], IkError> {
    check_model_len::<N>(joints.len())?;
    nearest(&Generated { robot, joints }, pose, current, options)
}

/// [`inverse`] on a generated robot's own pose and Jacobian (see [`inverse_nearest_generated`]).
pub fn inverse_generated<R: crate::Jacobian<N>, const N: usize>(
    robot: &R,
    joints: &[crate::Joint],
    pose: &Isometry3<f64>,
    options: &NumericIkOptions,
) -> Result<Solutions<N, NUMERIC_CAPACITY>, IkError> {
    check_model_len::<N>(joints.len())?;
    all(&Generated { robot, joints }, pose, options)
}

fn check_model_len<const N: usize>(dof: usize) -> Result<(), IkError> {
    if dof != N {
        return Err(crate::chain::JointCountMismatch {
            expected: dof,
            found: N,
        }
        .into());
    }
    Ok(())
}

/// The fixed seed of the generator behind [`inverse`]'s starting points: the same pose always gives
/// the same solutions in the same order.
const SEED_STREAM: u64 = 0x5EED_0FD4_1C5E_ED00;

/// Extra steps taken after convergence (see `polish`).
const POLISH_STEPS: usize = 3;

/// Damping beyond which the solver gives up: steps have become too short to make progress.
const MAX_DAMPING: f64 = 1e9;

/// Damping never shrinks below this, keeping J̃ J̃ᵀ + λ I safely positive definite.
const MIN_DAMPING: f64 = 1e-12;

/// The joint vector nearest `current` that reaches `pose`, found by iterating from `current`.
///
/// `current` is clamped into the joint limits first. Errors: [`IkError::InvalidPose`] (see
/// [`validate`]), [`IkError::InvalidJoints`] (a non-finite `current`, or `N` differing from the
/// chain's joint count), [`IkError::NoConvergence`] (the error did not fall below the tolerances:
/// the pose is out of reach, blocked by limits, or the seed is too far).
///
/// ```
/// use dh_runtime::numeric_ik::{inverse_nearest, NumericIkOptions};
/// use dh_runtime::{Chain, Convention, Description, Free, IkMode, Joint, JointKind};
/// let joint = |a| Joint {
///     name: "j".into(), kind: JointKind::Revolute,
///     alpha: 0.0, a, d: 0.0, theta: 0.0, sign: 1.0, limits: None, velocity: None,
/// };
/// let planar = Description {
///     name: "planar".into(), convention: Convention::Standard, ik: IkMode::Numeric, free: Free::Auto,
///     joints: vec![joint(1.0), joint(1.0)].into(), base: (&[][..]).into(), tool: (&[][..]).into(),
/// };
/// let chain = Chain::new(&planar);
/// let target = chain.end_pose(&[0.3, 0.5]).unwrap();
/// let q = inverse_nearest(&chain, &target, &[0.2, 0.6], &NumericIkOptions::DEFAULT).unwrap();
/// assert!((q[0] - 0.3).abs() < 1e-9 && (q[1] - 0.5).abs() < 1e-9);
/// ```
pub fn inverse_nearest<const N: usize>(
    chain: &Chain,
    pose: &Isometry3<f64>,
    current: &[f64; N],
    options: &NumericIkOptions,
) -> Result<[f64; N], IkError> {
    chain.check_len(current)?;
    nearest(chain, pose, current, options)
}

fn nearest<const N: usize>(
    model: &impl Model,
    pose: &Isometry3<f64>,
    current: &[f64; N],
    options: &NumericIkOptions,
) -> Result<[f64; N], IkError> {
    validate(pose)?;
    check_joints(current)?;
    let mut q = *current;
    let mut work = StackWork::<N>::new();
    solve(
        model,
        pose,
        &mut q,
        &mut work.as_work(),
        options,
        Patience::Full,
    )?;
    Ok(q)
}

/// The most distinct solutions [`inverse`] returns.
pub const NUMERIC_CAPACITY: usize = 64;

/// Every distinct solution reached from [`NumericIkOptions::seeds`] deterministic seeds within the
/// joint limits (independent of any current position), in the order the seeds found them (at most
/// [`NUMERIC_CAPACITY`]).
///
/// Revolute joints without limits are reported in [−π, π]. This finds the solutions whose basin the
/// seeds fall in — usually all of a 6-joint arm's branches, but it is no proof that none is missing.
/// Errors as for [`inverse_nearest`]; [`IkError::NoConvergence`] when no seed converged.
pub fn inverse<const N: usize>(
    chain: &Chain,
    pose: &Isometry3<f64>,
    options: &NumericIkOptions,
) -> Result<Solutions<N, NUMERIC_CAPACITY>, IkError> {
    check_model_len::<N>(chain.dof())?;
    all(chain, pose, options)
}

fn all<const N: usize>(
    model: &impl Model,
    pose: &Isometry3<f64>,
    options: &NumericIkOptions,
) -> Result<Solutions<N, NUMERIC_CAPACITY>, IkError> {
    validate(pose)?;
    let joints = model.joints();
    let mut rng = SplitMix64::new(SEED_STREAM);
    let mut work = StackWork::<N>::new();
    let mut solutions = Solutions::new();
    let mut closest = f64::INFINITY;
    let mut iterations = 0;
    for _ in 0..options.seeds {
        let mut q = [0.0; N];
        for (value, joint) in q.iter_mut().zip(joints.iter()) {
            let (lower, upper) = joint.sample_range();
            *value = rng.uniform(lower, upper);
        }
        match solve(
            model,
            pose,
            &mut q,
            &mut work.as_work(),
            options,
            Patience::GiveUpOnStall,
        ) {
            Ok(_) => {
                for (value, joint) in q.iter_mut().zip(joints.iter()) {
                    if is_unlimited_revolute(joint.kind, joint.limits) {
                        *value = wrap(*value);
                    }
                }
                let known = solutions
                    .iter()
                    .any(|s| same_solution(joints, s, &q, options.distinct_tolerance));
                if !known && !solutions.push(q) {
                    break;
                }
            }
            Err(IkError::NoConvergence {
                iterations: spent,
                residual,
            }) => {
                closest = closest.min(residual);
                iterations += spent;
            }
            Err(other) => return Err(other),
        }
    }
    if solutions.is_empty() {
        Err(IkError::NoConvergence {
            iterations,
            residual: closest,
        })
    } else {
        Ok(solutions)
    }
}

impl Chain {
    /// [`inverse_nearest`] for a joint vector whose length is known only at run time.
    ///
    /// Allocates its work vectors once per call (the iteration loop itself does not allocate).
    pub fn inverse_numeric(
        &self,
        pose: &Isometry3<f64>,
        seed: &[f64],
        options: &NumericIkOptions,
    ) -> Result<Vec<f64>, IkError> {
        self.check_len(seed)?;
        validate(pose)?;
        check_joints(seed)?;
        let n = seed.len();
        let mut q = seed.to_vec();
        let mut candidate = vec![0.0; n];
        let mut step = vec![0.0; n];
        let mut columns = vec![Vector6::zeros(); n];
        let mut free = vec![true; n];
        let mut work = Work {
            candidate: &mut candidate,
            step: &mut step,
            columns: &mut columns,
            free: &mut free,
        };
        solve(self, pose, &mut q, &mut work, options, Patience::Full)?;
        Ok(q)
    }
}

/// Scratch space of one solve, borrowed so that fixed and dynamic callers share the algorithm.
struct Work<'a> {
    candidate: &'a mut [f64],
    step: &'a mut [f64],
    columns: &'a mut [Vector6<f64>],
    free: &'a mut [bool],
}

/// Stack storage for a [`Work`] of `N` joints.
struct StackWork<const N: usize> {
    candidate: [f64; N],
    step: [f64; N],
    columns: [Vector6<f64>; N],
    free: [bool; N],
}

impl<const N: usize> StackWork<N> {
    fn new() -> Self {
        StackWork {
            candidate: [0.0; N],
            step: [0.0; N],
            columns: [Vector6::zeros(); N],
            free: [true; N],
        }
    }

    fn as_work(&mut self) -> Work<'_> {
        Work {
            candidate: &mut self.candidate,
            step: &mut self.step,
            columns: &mut self.columns,
            free: &mut self.free,
        }
    }
}

/// The weighted pose error and its unweighted position and orientation norms.
struct PoseError {
    weighted: Vector6<f64>,
    position: f64,
    orientation: f64,
}

impl PoseError {
    fn new(target: &Isometry3<f64>, pose: &Isometry3<f64>, options: &NumericIkOptions) -> Self {
        let position = target.translation.vector - pose.translation.vector;
        let orientation = (target.rotation * pose.rotation.inverse()).scaled_axis();
        let mut weighted = Vector6::zeros();
        weighted
            .fixed_rows_mut::<3>(0)
            .copy_from(&(position * options.position_weight));
        weighted
            .fixed_rows_mut::<3>(3)
            .copy_from(&(orientation * options.orientation_weight));
        PoseError {
            weighted,
            position: position.norm(),
            orientation: orientation.norm(),
        }
    }

    fn cost(&self) -> f64 {
        self.weighted.norm_squared()
    }

    fn converged(&self, options: &NumericIkOptions) -> bool {
        self.position <= options.position_tolerance
            && self.orientation <= options.orientation_tolerance
    }
}

/// Whether a descent runs to `max_iterations`, or stops early once it stalls.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Patience {
    /// For a seed the caller chose (`inverse_nearest`): slow progress is still progress.
    Full,
    /// For one of many generated seeds (`inverse`): a descent that no longer halves its error every
    /// [`STALL_WINDOW`] iterations is stuck (typically at a limit) and the time is better spent on
    /// the next seed.
    GiveUpOnStall,
}

/// Iterations between two stall checks.
const STALL_WINDOW: usize = 10;

/// A descent whose cost over a window fell to no less than this fraction has stalled.
const STALL_RATIO: f64 = 0.5;

/// Iterates `q` (already of the chain's length) towards `target`; on success `q` holds the solution.
fn solve(
    model: &impl Model,
    target: &Isometry3<f64>,
    q: &mut [f64],
    work: &mut Work<'_>,
    options: &NumericIkOptions,
    patience: Patience,
) -> Result<usize, IkError> {
    let joints = model.joints();
    for (value, joint) in q.iter_mut().zip(joints.iter()) {
        *value = clamp_to(joint.limits, *value);
    }
    let weights = row_weights(options);
    let mut pose = model.pose_and_columns(q, work.columns);
    let mut error = PoseError::new(target, &pose, options);
    let mut damping = options.initial_damping.max(MIN_DAMPING);
    let mut iterations = 0;
    let mut window_start_cost = error.cost();
    loop {
        if error.converged(options) {
            polish(model, target, q, work, options, error);
            return Ok(iterations);
        }
        let stalled = patience == Patience::GiveUpOnStall
            && iterations > 0
            && iterations % STALL_WINDOW == 0
            && error.cost()
                > STALL_RATIO * core::mem::replace(&mut window_start_cost, error.cost());
        if stalled || iterations >= options.max_iterations || damping > MAX_DAMPING {
            return Err(IkError::NoConvergence {
                iterations,
                residual: error.position + error.orientation,
            });
        }
        iterations += 1;
        work.free.fill(true);
        if !damped_step(work, &weights, &error.weighted, damping) {
            damping *= 8.0;
            continue;
        }
        // Freeze joints that sit at a limit and are pushed outwards, then re-solve without them.
        let mut frozen_any = false;
        for (i, joint) in joints.iter().enumerate() {
            if let Some(limits) = joint.limits {
                let pushed_out = (q[i] <= limits.lower && work.step[i] < 0.0)
                    || (q[i] >= limits.upper && work.step[i] > 0.0);
                if pushed_out {
                    work.free[i] = false;
                    frozen_any = true;
                }
            }
        }
        if frozen_any && !damped_step(work, &weights, &error.weighted, damping) {
            damping *= 8.0;
            continue;
        }
        for (i, joint) in joints.iter().enumerate() {
            work.candidate[i] = clamp_to(joint.limits, q[i] + work.step[i]);
        }
        let candidate_pose = model.pose(work.candidate);
        let candidate_error = PoseError::new(target, &candidate_pose, options);
        if candidate_error.cost() < error.cost() {
            q.copy_from_slice(work.candidate);
            pose = model.pose_and_columns(q, work.columns);
            error = PoseError::new(target, &pose, options);
            damping = (damping * 0.2).max(MIN_DAMPING);
        } else {
            damping *= 8.0;
        }
    }
}

/// A converged `q` is only as accurate in joint space as the tolerances divided by the Jacobian's
/// smallest singular value; a few nearly undamped steps (quadratic convergence) take it to rounding
/// level, for a negligible cost. Steps that would not lower the error are not taken.
fn polish(
    model: &impl Model,
    target: &Isometry3<f64>,
    q: &mut [f64],
    work: &mut Work<'_>,
    options: &NumericIkOptions,
    mut error: PoseError,
) {
    let joints = model.joints();
    let weights = row_weights(options);
    for _ in 0..POLISH_STEPS {
        work.free.fill(true);
        if !damped_step(work, &weights, &error.weighted, MIN_DAMPING) {
            return;
        }
        for (i, joint) in joints.iter().enumerate() {
            work.candidate[i] = clamp_to(joint.limits, q[i] + work.step[i]);
        }
        let candidate_pose = model.pose(work.candidate);
        let candidate_error = PoseError::new(target, &candidate_pose, options);
        if !(candidate_error.cost() < error.cost() && candidate_error.converged(options)) {
            return;
        }
        q.copy_from_slice(work.candidate);
        model.pose_and_columns(q, work.columns);
        error = candidate_error;
    }
}

/// Writes the damped least-squares step over the free joints into `work.step` (zero for frozen
/// ones); `false` if the system could not be factored.
///
/// With six or more joints it solves the 6 × 6 form Δq = J̃ᵀ (J̃ J̃ᵀ + λ I)⁻¹ ẽ. With fewer, J̃ J̃ᵀ is
/// rank-deficient and, at small λ, the part of ẽ outside J̃'s range would be divided by λ and leak
/// back through rounding; there the equivalent N × N form (J̃ᵀ J̃ + λ I) Δq = J̃ᵀ ẽ is solved instead,
/// embedded in a 6 × 6 matrix with unit padding so that it stays on the stack.
fn damped_step(
    work: &mut Work<'_>,
    weights: &Vector6<f64>,
    error: &Vector6<f64>,
    damping: f64,
) -> bool {
    if work.columns.len() < 6 {
        return damped_step_few_joints(work, weights, error, damping);
    }
    let mut normal = Matrix6::identity() * damping;
    for (column, &free) in work.columns.iter().zip(work.free.iter()) {
        if free {
            let weighted = column.component_mul(weights);
            normal += weighted * weighted.transpose();
        }
    }
    let Some(cholesky) = normal.cholesky() else {
        return false;
    };
    let y = cholesky.solve(error);
    for ((step, column), &free) in work
        .step
        .iter_mut()
        .zip(work.columns.iter())
        .zip(work.free.iter())
    {
        *step = if free {
            column.component_mul(weights).dot(&y)
        } else {
            0.0
        };
    }
    work.step.iter().all(|s| s.is_finite())
}

/// The N × N form of [`damped_step`] for N < 6 joints.
fn damped_step_few_joints(
    work: &mut Work<'_>,
    weights: &Vector6<f64>,
    error: &Vector6<f64>,
    damping: f64,
) -> bool {
    let n = work.columns.len();
    // Unused rows and frozen joints keep a unit diagonal and a zero right-hand side: their step is 0.
    let mut normal = Matrix6::identity();
    let mut gradient = Vector6::zeros();
    for i in 0..n {
        if !work.free[i] {
            continue;
        }
        let wi = work.columns[i].component_mul(weights);
        // `error` is already weighted: this is (J̃ᵀ ẽ)ᵢ.
        gradient[i] = wi.dot(error);
        for j in 0..n {
            if work.free[j] {
                normal[(i, j)] = wi.dot(&work.columns[j].component_mul(weights));
            }
        }
        normal[(i, i)] += damping;
    }
    let Some(cholesky) = normal.cholesky() else {
        return false;
    };
    let step = cholesky.solve(&gradient);
    for (i, s) in work.step.iter_mut().enumerate() {
        *s = step[i];
    }
    work.step.iter().all(|s| s.is_finite())
}

fn row_weights(options: &NumericIkOptions) -> Vector6<f64> {
    let (p, o) = (options.position_weight, options.orientation_weight);
    Vector6::new(p, p, p, o, o, o)
}

fn clamp_to(limits: Option<Limits>, value: f64) -> f64 {
    match limits {
        Some(l) => value.clamp(l.lower, l.upper),
        None => value,
    }
}

fn check_joints(q: &[f64]) -> Result<(), IkError> {
    match q.iter().position(|v| !v.is_finite()) {
        None => Ok(()),
        Some(i) => Err(IkError::InvalidJoints {
            reason: format!("joint {} has the non-finite value {}", i + 1, q[i]).into(),
        }),
    }
}

fn is_unlimited_revolute(kind: JointKind, limits: Option<Limits>) -> bool {
    kind == JointKind::Revolute && limits.is_none()
}

/// Whether two solutions agree in every joint within `tolerance` (unlimited revolute joints modulo 2π).
fn same_solution(joints: &[crate::Joint], a: &[f64], b: &[f64], tolerance: f64) -> bool {
    joints
        .iter()
        .zip(a.iter().zip(b.iter()))
        .all(|(joint, (x, y))| {
            let difference = if is_unlimited_revolute(joint.kind, joint.limits) {
                wrap(x - y)
            } else {
                x - y
            };
            difference.abs() <= tolerance
        })
}
