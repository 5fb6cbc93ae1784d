//! Checks that hold any kinematics implementation against the numeric [`Chain`] of the same description.
//! The integration tests, `dh check ROBOT` and users who want to hold their own implementation
//! against the chain call them; generated code does not.
//!
//! - [`forward`]: forward kinematics at random joint vectors, worst position and orientation error;
//! - [`inverse`]: the round trip q → pose → `inverse(pose)`: is q among the solutions, does every
//!   solution reproduce the pose and respect the limits, does `inverse_nearest` from a seed near q
//!   return q.
//!
//! Joint vectors are drawn uniformly within the limits by [`random_joints`] from a seeded
//! [`SplitMix64`], so a run is reproducible from its seed. The checks allocate nothing per sample.
//!
//! ```
//! use dh_runtime::{check, Chain, Convention, Description, FixedChain, Free, IkMode, Joint, JointKind};
//! let joint = Joint {
//!     name: "j".into(), kind: JointKind::Revolute,
//!     alpha: 0.5, a: 1.0, d: 0.2, theta: 0.0, sign: 1.0, limits: None, velocity: None,
//! };
//! let description = Description {
//!     name: "two links".into(), convention: Convention::Modified, ik: IkMode::None, free: Free::Auto,
//!     joints: vec![joint.clone(), joint].into(), base: (&[][..]).into(), tool: (&[][..]).into(),
//! };
//! let chain = Chain::new(&description);
//! let fixed = FixedChain::<2>::new(chain.clone()).unwrap();
//! let report = check::forward(&fixed, &chain, 100, 7).unwrap();
//! assert!(report.within(1e-15, 1e-15)); // the same arithmetic: rounding in the comparison only
//! println!("{report}");
//! ```

use core::fmt;
use core::ops::Deref;

use crate::chain::JointCountMismatch;
use crate::math;
use crate::pose::pose_error;
use crate::rng::SplitMix64;
use crate::{Chain, ForwardKinematics, IkError, InverseKinematics, RedundantInverseKinematics};

/// A returned solution must equal the source joint vector within this, in every joint (radians or
/// metres), for the round trip of [`inverse`] to count it as found.
pub const ROUND_TRIP_TOLERANCE: f64 = 1e-9;

/// How far beyond a limit (radians or metres) a returned solution may lie before [`inverse`] counts
/// it as outside the limits: rounding only (the solvers' own tolerance, one constant for both).
pub use crate::ik::angles::LIMIT_TOLERANCE;

/// The largest offset per joint of the seed [`inverse`] gives `inverse_nearest`: the seed is the
/// source joint vector moved by up to this much in each joint.
pub const NEAREST_SEED_OFFSET: f64 = 0.01;

/// A joint vector drawn uniformly within each joint's [`Joint::sample_range`](crate::Joint::sample_range).
pub fn random_joints<const N: usize>(
    chain: &Chain,
    rng: &mut SplitMix64,
) -> Result<[f64; N], JointCountMismatch> {
    check_dof::<N>(chain)?;
    Ok(draw(chain, rng))
}

/// The most joints a report's joint vector holds.
pub const MAX_REPORTED_JOINTS: usize = 64;

/// A joint vector of any length up to [`MAX_REPORTED_JOINTS`], held inline (the reports are free of
/// the joint count, for tools that hold robots of several, and allocate nothing).
#[derive(Clone, Copy, PartialEq)]
pub struct JointVector {
    len: usize,
    values: [f64; MAX_REPORTED_JOINTS],
}

impl JointVector {
    /// The first [`MAX_REPORTED_JOINTS`] values of `q`.
    pub fn new(q: &[f64]) -> Self {
        let len = q.len().min(MAX_REPORTED_JOINTS);
        let mut values = [0.0; MAX_REPORTED_JOINTS];
        values[..len].copy_from_slice(&q[..len]);
        JointVector { len, values }
    }
}

impl Deref for JointVector {
    type Target = [f64];
    fn deref(&self) -> &[f64] {
        &self.values[..self.len]
    }
}

impl fmt::Debug for JointVector {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        fmt::Debug::fmt(&**self, f)
    }
}

/// The outcome of [`forward`].
#[derive(Debug, Clone, PartialEq)]
pub struct ForwardReport {
    /// Joint vectors compared.
    pub samples: usize,
    /// Largest distance between the two tool positions, metres (infinite if a pose was not finite).
    pub worst_position: f64,
    /// Largest angle between the two tool orientations, radians (infinite if a pose was not finite).
    pub worst_orientation: f64,
    /// The joint vector with the largest sum of both errors.
    pub worst_q: JointVector,
}

impl ForwardReport {
    /// Whether both worst errors are within the given bounds.
    pub fn within(&self, position: f64, orientation: f64) -> bool {
        self.worst_position <= position && self.worst_orientation <= orientation
    }

    /// The report of two batches together.
    pub fn merge(self, other: ForwardReport) -> ForwardReport {
        let keep_other = other.worst_position + other.worst_orientation
            > self.worst_position + self.worst_orientation;
        ForwardReport {
            samples: self.samples + other.samples,
            worst_position: self.worst_position.max(other.worst_position),
            worst_orientation: self.worst_orientation.max(other.worst_orientation),
            worst_q: if keep_other {
                other.worst_q
            } else {
                self.worst_q
            },
        }
    }
}

impl fmt::Display for ForwardReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "forward kinematics vs chain over {} samples: worst position error {:.3e} m, \
             worst orientation error {:.3e} rad, at q = {:?}",
            self.samples, self.worst_position, self.worst_orientation, self.worst_q
        )
    }
}

/// Compares `fk` with `chain` (the [`Chain`] of the same description) at `samples` random joint
/// vectors within limits drawn from `seed`.
pub fn forward<const N: usize, F: ForwardKinematics<N> + ?Sized>(
    fk: &F,
    chain: &Chain,
    samples: usize,
    seed: u64,
) -> Result<ForwardReport, JointCountMismatch> {
    check_dof::<N>(chain)?;
    let mut rng = SplitMix64::new(seed);
    let mut worst_q = [0.0; N];
    let mut report = ForwardReport {
        samples,
        worst_position: 0.0,
        worst_orientation: 0.0,
        worst_q: JointVector::new(&[]),
    };
    let mut worst_sum = -1.0;
    for _ in 0..samples {
        let q = draw::<N>(chain, &mut rng);
        let (position, orientation) =
            finite_or_infinite(pose_error(&fk.forward(&q), &chain.end_pose_unchecked(&q)));
        report.worst_position = report.worst_position.max(position);
        report.worst_orientation = report.worst_orientation.max(orientation);
        if position + orientation > worst_sum {
            worst_sum = position + orientation;
            worst_q = q;
        }
    }
    report.worst_q = JointVector::new(&worst_q);
    Ok(report)
}

/// The outcome of [`inverse`].
#[derive(Debug, Clone, PartialEq)]
pub struct InverseReport {
    /// Joint vectors drawn.
    pub samples: usize,
    /// Of those, rejected by the caller's filter (e.g. near a wrist singularity) and not checked.
    pub skipped: usize,
    /// Checked samples whose source vector was not among the solutions within
    /// [`ROUND_TRIP_TOLERANCE`] (also counted when `inverse` returned an error).
    pub misses: usize,
    /// The first such source vector.
    pub first_miss: Option<JointVector>,
    /// Checked samples for which `inverse` returned an error.
    pub errors: usize,
    /// The first error returned.
    pub first_error: Option<IkError>,
    /// Solutions returned in all.
    pub solutions: usize,
    /// Solutions lying outside a joint's limits by more than [`LIMIT_TOLERANCE`].
    pub outside_limits: usize,
    /// Largest distance between the pose and the chain's pose of any returned solution, metres
    /// (infinite if one was not finite).
    pub worst_position: f64,
    /// Largest such angle, radians.
    pub worst_orientation: f64,
    /// Checked samples for which `inverse_nearest`, seeded within [`NEAREST_SEED_OFFSET`] of the
    /// source, did not return (within [`ROUND_TRIP_TOLERANCE`]) the source or, if one of the returned
    /// solutions lies closer to the seed (unweighted joint distance), that solution; errors count too.
    pub nearest_misses: usize,
}

impl InverseReport {
    /// Samples actually checked.
    pub fn checked(&self) -> usize {
        self.samples - self.skipped
    }

    /// Whether nothing was missed, nothing failed, no solution broke a limit, and every solution
    /// reproduced the pose within the given bounds.
    pub fn passes(&self, position: f64, orientation: f64) -> bool {
        self.misses == 0
            && self.errors == 0
            && self.outside_limits == 0
            && self.nearest_misses == 0
            && self.worst_position <= position
            && self.worst_orientation <= orientation
    }

    /// The report of two batches together.
    pub fn merge(self, other: InverseReport) -> InverseReport {
        InverseReport {
            samples: self.samples + other.samples,
            skipped: self.skipped + other.skipped,
            misses: self.misses + other.misses,
            first_miss: self.first_miss.or(other.first_miss),
            errors: self.errors + other.errors,
            first_error: self.first_error.or(other.first_error),
            solutions: self.solutions + other.solutions,
            outside_limits: self.outside_limits + other.outside_limits,
            worst_position: self.worst_position.max(other.worst_position),
            worst_orientation: self.worst_orientation.max(other.worst_orientation),
            nearest_misses: self.nearest_misses + other.nearest_misses,
        }
    }
}

impl fmt::Display for InverseReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "inverse kinematics round trip over {} samples ({} skipped by the filter): \
             {} misses, {} errors, {} nearest misses, {} solutions ({} outside limits), \
             worst reproduction error {:.3e} m / {:.3e} rad",
            self.samples,
            self.skipped,
            self.misses,
            self.errors,
            self.nearest_misses,
            self.solutions,
            self.outside_limits,
            self.worst_position,
            self.worst_orientation
        )?;
        if let Some(q) = &self.first_miss {
            write!(f, "; first miss at q = {q:?}")?;
        }
        if let Some(e) = &self.first_error {
            write!(f, "; first error: {e}")?;
        }
        Ok(())
    }
}

/// The round trip at `samples` random joint vectors within limits drawn from `seed`: each vector q
/// that `keep` accepts is mapped to its pose by `chain`, then `ik.inverse` must contain q within
/// [`ROUND_TRIP_TOLERANCE`] (exactly q, not a 2π-equivalent), every solution must reproduce the pose
/// (measured with `chain`) and lie within limits, and `ik.inverse_nearest` seeded near q must return q
/// (or a returned solution nearer the seed, see [`InverseReport::nearest_misses`]).
pub fn inverse<const N: usize, K: InverseKinematics<N> + ?Sized>(
    ik: &K,
    chain: &Chain,
    samples: usize,
    seed: u64,
    keep: impl FnMut(&[f64; N]) -> bool,
) -> Result<InverseReport, JointCountMismatch> {
    round_trip(
        ik,
        chain,
        samples,
        seed,
        keep,
        |pose, _| ik.inverse(pose),
        false,
    )
}

/// [`inverse`] for a redundant arm: `ik.inverse_at` at each vector's own free parameter must
/// contain it, and `ik.inverse_nearest` seeded near q, which searches the whole family, must
/// return a solution that reproduces the pose and is no farther from the seed than q (within
/// [`ROUND_TRIP_TOLERANCE`]).
pub fn inverse_redundant<const N: usize, K: RedundantInverseKinematics<N> + ?Sized>(
    ik: &K,
    chain: &Chain,
    samples: usize,
    seed: u64,
    keep: impl FnMut(&[f64; N]) -> bool,
) -> Result<InverseReport, JointCountMismatch> {
    round_trip(
        ik,
        chain,
        samples,
        seed,
        keep,
        |pose, q| ik.inverse_at(pose, ik.free_of(q)),
        true,
    )
}

fn round_trip<const N: usize, K: InverseKinematics<N> + ?Sized>(
    ik: &K,
    chain: &Chain,
    samples: usize,
    seed: u64,
    mut keep: impl FnMut(&[f64; N]) -> bool,
    solve: impl Fn(&nalgebra::Isometry3<f64>, &[f64; N]) -> Result<K::Solutions, IkError>,
    family: bool,
) -> Result<InverseReport, JointCountMismatch> {
    check_dof::<N>(chain)?;
    let joints = &chain.description().joints;
    let mut rng = SplitMix64::new(seed);
    let mut report = InverseReport {
        samples,
        skipped: 0,
        misses: 0,
        first_miss: None,
        errors: 0,
        first_error: None,
        solutions: 0,
        outside_limits: 0,
        worst_position: 0.0,
        worst_orientation: 0.0,
        nearest_misses: 0,
    };
    for _ in 0..samples {
        let q = draw::<N>(chain, &mut rng);
        let mut near = q;
        for value in near.iter_mut() {
            *value += rng.uniform(-NEAREST_SEED_OFFSET, NEAREST_SEED_OFFSET);
        }
        if !keep(&q) {
            report.skipped += 1;
            continue;
        }
        let pose = chain.end_pose_unchecked(&q);
        let mut found = false;
        // What `inverse_nearest(pose, near)` must return: the source, unless a returned solution
        // lies closer to the seed (near a singularity two branches can be that close).
        let mut expected_nearest = q;
        let mut expected_distance = squared_distance(&q, &near);
        match solve(&pose, &q) {
            Ok(solutions) => {
                report.solutions += solutions.len();
                for solution in solutions.iter() {
                    found |= max_difference(solution, &q) <= ROUND_TRIP_TOLERANCE;
                    let distance = squared_distance(solution, &near);
                    if distance < expected_distance {
                        expected_distance = distance;
                        expected_nearest = *solution;
                    }
                    let within = solution
                        .iter()
                        .zip(joints.iter())
                        .all(|(v, j)| j.limits.is_none_or(|l| l.contains(*v, LIMIT_TOLERANCE)));
                    if !within {
                        report.outside_limits += 1;
                    }
                    let (position, orientation) =
                        finite_or_infinite(pose_error(&chain.end_pose_unchecked(solution), &pose));
                    report.worst_position = report.worst_position.max(position);
                    report.worst_orientation = report.worst_orientation.max(orientation);
                }
            }
            Err(e) => {
                report.errors += 1;
                if report.first_error.is_none() {
                    report.first_error = Some(e);
                }
            }
        }
        if !found {
            report.misses += 1;
            report
                .first_miss
                .get_or_insert_with(|| JointVector::new(&q));
        }
        let nearest_ok = ik.inverse_nearest(&pose, &near).is_ok_and(|n| {
            if family {
                let (position, orientation) = pose_error(&chain.end_pose_unchecked(&n), &pose);
                position <= ROUND_TRIP_TOLERANCE
                    && orientation <= ROUND_TRIP_TOLERANCE
                    && math::sqrt(squared_distance(&n, &near))
                        <= math::sqrt(squared_distance(&q, &near)) + ROUND_TRIP_TOLERANCE
            } else {
                max_difference(&n, &expected_nearest) <= ROUND_TRIP_TOLERANCE
            }
        });
        if !nearest_ok {
            report.nearest_misses += 1;
        }
    }
    Ok(report)
}

fn check_dof<const N: usize>(chain: &Chain) -> Result<(), JointCountMismatch> {
    if chain.dof() == N {
        Ok(())
    } else {
        Err(JointCountMismatch {
            expected: chain.dof(),
            found: N,
        })
    }
}

/// A random joint vector; `N` is already known to be the chain's joint count.
fn draw<const N: usize>(chain: &Chain, rng: &mut SplitMix64) -> [f64; N] {
    let mut q = [0.0; N];
    for (value, joint) in q.iter_mut().zip(chain.description().joints.iter()) {
        let (lower, upper) = joint.sample_range();
        *value = rng.uniform(lower, upper);
    }
    q
}

fn squared_distance<const N: usize>(a: &[f64; N], b: &[f64; N]) -> f64 {
    a.iter().zip(b.iter()).map(|(x, y)| (x - y) * (x - y)).sum()
}

fn max_difference<const N: usize>(a: &[f64; N], b: &[f64; N]) -> f64 {
    a.iter()
        .zip(b.iter())
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, |worst, d| {
            if d.is_nan() {
                f64::INFINITY
            } else {
                worst.max(d)
            }
        })
}

/// NaN errors (from a non-finite pose) become infinite so that `max` cannot drop them.
fn finite_or_infinite((position, orientation): (f64, f64)) -> (f64, f64) {
    let fix = |v: f64| if v.is_nan() { f64::INFINITY } else { v };
    (fix(position), fix(orientation))
}
