//! The contract the IK fuzz target holds every built-in robot to, as plain functions that panic on
//! a violation: the target calls them, and so does the stable test suite's replay of every input
//! the fuzzer once broke (`tests/tests/fuzz_regressions.rs` includes this file), so a fixed crash
//! stays fixed without nightly.
//!
//! The input is structured ([`Input`], built by `arbitrary` from the fuzzer's bytes): which robot,
//! where the pose comes from ([`PoseSource`]) and the seed of `inverse_nearest` ([`Seed`]). Poses
//! come from joint vectors within the limits, from such vectors driven onto a singular surface
//! of the arm and moved off it by ε = 10⁻ᵏ (k up to 15, or exactly on it), from raw positions and
//! quaternions (non-unit, zero, non-finite), and from reachable orientations at huge but finite
//! positions.
//!
//! The contract: no panic; `inverse` and `inverse_nearest` return either solutions that are finite,
//! within the limits ([`LIMIT_TOLERANCE`]) and reproduce the pose within [`POSE_TOLERANCE`], or a
//! typed error whose numbers are not NaN; a pose reached by forward kinematics of joints within
//! the limits has at least one solution when the robot's IK is closed-form.
//!
//! Cost (for campaigns of 10⁷ inputs, some 6 000 a second without a sanitizer): one robot per
//! input; the singular-surface search scans 48 points of det J on the stack and bisects only the
//! sign change nearest the joint; a numeric robot's 32-descent `inverse` runs only on inputs
//! whose seed is [`Seed::Source`] (its single-descent `inverse_nearest` on all).

use std::sync::OnceLock;

use arbitrary::Arbitrary;
use dh_runtime::nalgebra::{Isometry3, Matrix6, Quaternion, Translation3, UnitQuaternion, Vector6};
use dh_runtime::{IkError, IkMode};
use robots::registry::{self, Robot, RobotError};

/// A solution must reproduce the requested pose within this (metres and radians).
pub const POSE_TOLERANCE: f64 = 1e-10;

/// A solution may lie this far (radians or metres) outside a limit: rounding only.
pub const LIMIT_TOLERANCE: f64 = 1e-12;

/// One fuzz case.
#[derive(Arbitrary, Debug, Clone)]
pub struct Input {
    /// Which built-in robot (modulo their number).
    pub robot: u8,
    /// Where the pose comes from.
    pub pose: PoseSource,
    /// The `current` joints given to `inverse_nearest`.
    pub seed: Seed,
}

/// Where a fuzz case's pose comes from. Joint values are fractions of each joint's sampling range
/// (`u16::MAX` is the upper limit); robots with fewer joints ignore the extra values.
#[derive(Arbitrary, Debug, Clone)]
pub enum PoseSource {
    /// Forward kinematics of joints within the limits.
    Joints([u16; 7]),
    /// The same, with joint `joint` first moved along its range onto the nearest singular value
    /// of the arm (where the Jacobian loses rank), then off it by ±10^−`exponent` (exactly on it
    /// for an exponent above 15).
    NearSingular {
        /// The joint vector, as fractions of the ranges.
        joints: [u16; 7],
        /// The joint moved (modulo the joint count).
        joint: u8,
        /// ε = 10^−(exponent mod 17).
        exponent: u8,
        /// Which side of the singular value.
        negative: bool,
    },
    /// A raw position and quaternion (w, x, y, z), not normalised: anything at all.
    Raw {
        /// x, y, z.
        position: [f64; 3],
        /// w, x, y, z.
        quaternion: [f64; 4],
    },
    /// A reachable orientation at a position scaled by 10^(exponent mod 300).
    Far {
        /// The joint vector whose pose is scaled.
        joints: [u16; 7],
        /// The decimal exponent.
        exponent: u16,
    },
}

/// The `current` joints of `inverse_nearest`.
#[derive(Arbitrary, Debug, Clone)]
pub enum Seed {
    /// The source joints of the pose (zero for a raw pose).
    Source,
    /// The source moved by `offset / 64` radians (or metres) per joint.
    Offset([i8; 7]),
    /// Any values at all (non-finite ones must be refused, not solved).
    Raw([f64; 7]),
}

/// The built-in robots, built once.
fn robots() -> &'static [Box<dyn Robot>] {
    static ROBOTS: OnceLock<Vec<Box<dyn Robot>>> = OnceLock::new();
    ROBOTS.get_or_init(registry::builtin)
}

/// The sampling range of a joint: its limits, or ±π (revolute) / [0, 1] m (prismatic) without.
fn range(robot: &dyn Robot, joint: usize) -> (f64, f64) {
    robot.description().joints[joint].sample_range()
}

/// Joint values from fractions of the ranges.
fn joints_from(robot: &dyn Robot, fractions: &[u16; 7]) -> Vec<f64> {
    (0..robot.dof())
        .map(|j| {
            let (lower, upper) = range(robot, j);
            lower + (upper - lower) * f64::from(fractions[j]) / f64::from(u16::MAX)
        })
        .collect()
}

/// A measure of the Jacobian's rank loss at `q` that is zero exactly on a singular surface:
/// det J for a square Jacobian (it changes sign across the surface), det J Jᵀ otherwise. On the
/// stack: the search below takes it some 90 times per input.
fn singularity_measure(robot: &dyn Robot, q: &[f64]) -> f64 {
    let mut columns = [Vector6::zeros(); 7];
    let columns = &mut columns[..q.len()];
    robot
        .chain()
        .jacobian_into(q, columns)
        .expect("one value and one column per joint");
    if columns.len() == 6 {
        Matrix6::from_columns(columns).determinant()
    } else {
        columns
            .iter()
            .fold(Matrix6::zeros(), |sum, c| sum + c * c.transpose())
            .determinant()
    }
}

/// `q` with joint `joint` moved to the singular value nearest its current value along the joint's
/// range, if the scan of the range finds one: the nearest sign change of the measure bisected to
/// the last bit, or (for a measure that only touches zero) the smallest |measure| on the scan,
/// refined by golden section.
fn onto_singular_surface(robot: &dyn Robot, q: &[f64], joint: usize) -> Option<Vec<f64>> {
    const SCAN: usize = 48;
    let (lower, upper) = range(robot, joint);
    let mut moved = q.to_vec();
    let mut at = |value: f64| {
        moved[joint] = value;
        singularity_measure(robot, &moved)
    };
    let values: [f64; SCAN + 1] =
        std::array::from_fn(|k| lower + (upper - lower) * k as f64 / SCAN as f64);
    let measures: [f64; SCAN + 1] = std::array::from_fn(|k| at(values[k]));
    let scale = measures.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    // The bracket of a sign change (or an exact zero) nearest the joint's value.
    let distance = |k: usize| (0.5 * (values[k] + values[k + 1]) - q[joint]).abs();
    let nearest = (0..SCAN)
        .filter(|&k| {
            let (a, b) = (measures[k], measures[k + 1]);
            a == 0.0 || b == 0.0 || a.signum() != b.signum()
        })
        .min_by(|&a, &b| distance(a).total_cmp(&distance(b)));
    let singular = if let Some(k) = nearest {
        let (mut low, mut high, low_sign) = (values[k], values[k + 1], measures[k].signum());
        if measures[k] == 0.0 {
            low
        } else if measures[k + 1] == 0.0 {
            high
        } else {
            loop {
                let middle = 0.5 * (low + high);
                if middle <= low || middle >= high {
                    break 0.5 * (low + high);
                }
                let m = at(middle);
                if m == 0.0 {
                    break middle;
                }
                if m.signum() == low_sign {
                    low = middle;
                } else {
                    high = middle;
                }
            }
        }
    } else {
        // No sign change: a touching zero, if the smallest |measure| is small against the largest.
        let k = (0..=SCAN).min_by(|&a, &b| measures[a].abs().total_cmp(&measures[b].abs()))?;
        let touching = scale > 0.0 && measures[k].abs() < 1e-3 * scale;
        if !touching {
            return None;
        }
        let (mut a, mut b) = (values[k.saturating_sub(1)], values[(k + 1).min(SCAN)]);
        let ratio = 0.5 * (5f64.sqrt() - 1.0);
        // |measure| grows quadratically off a touching zero: rounding hides it within about
        // √ε of the zero, which 60 steps of 0.618 from a scan interval reach.
        let (mut c, mut d) = (b - ratio * (b - a), a + ratio * (b - a));
        let (mut fc, mut fd) = (at(c).abs(), at(d).abs());
        for _ in 0..60 {
            if fc < fd {
                (b, d, fd) = (d, c, fc);
                c = b - ratio * (b - a);
                fc = at(c).abs();
            } else {
                (a, c, fc) = (c, d, fd);
                d = a + ratio * (b - a);
                fd = at(d).abs();
            }
        }
        0.5 * (a + b)
    };
    let mut moved = q.to_vec();
    moved[joint] = singular;
    Some(moved)
}

impl PoseSource {
    /// The pose, and the joints it came from when forward kinematics of joints within the limits
    /// made it (so that it is reachable).
    pub fn build(&self, robot: &dyn Robot) -> (Isometry3<f64>, Option<Vec<f64>>) {
        let forward = |q: &[f64]| robot.forward(q).expect("finite joints of the right count");
        match self {
            PoseSource::Joints(fractions) => {
                let q = joints_from(robot, fractions);
                (forward(&q), Some(q))
            }
            PoseSource::NearSingular {
                joints,
                joint,
                exponent,
                negative,
            } => {
                let q = joints_from(robot, joints);
                let joint = usize::from(*joint) % robot.dof();
                let Some(mut q) = onto_singular_surface(robot, &q, joint) else {
                    return (forward(&q), Some(q));
                };
                let exponent = i32::from(*exponent % 17);
                if exponent <= 15 {
                    let epsilon = 10f64.powi(-exponent);
                    q[joint] += if *negative { -epsilon } else { epsilon };
                }
                let (lower, upper) = range(robot, joint);
                let inside = q[joint] >= lower && q[joint] <= upper;
                (forward(&q), inside.then_some(q))
            }
            PoseSource::Raw {
                position,
                quaternion,
            } => {
                let [w, x, y, z] = *quaternion;
                let pose = Isometry3::from_parts(
                    Translation3::new(position[0], position[1], position[2]),
                    UnitQuaternion::new_unchecked(Quaternion::new(w, x, y, z)),
                );
                (pose, None)
            }
            PoseSource::Far { joints, exponent } => {
                let q = joints_from(robot, joints);
                let mut pose = forward(&q);
                pose.translation.vector *= 10f64.powi(i32::from(*exponent % 300));
                (pose, None)
            }
        }
    }
}

/// Checks the contract for one case.
pub fn inverse(input: &Input) {
    let robots = robots();
    let robot = robots[usize::from(input.robot) % robots.len()].as_ref();
    let (pose, source) = input.pose.build(robot);
    let closed = robot.description().ik == IkMode::Closed;
    // A numeric solver's `inverse` is 32 descents from fixed seeds, ten times a closed form's
    // cost: it runs on the inputs whose `inverse_nearest` seed is the source (a third of them,
    // the fuzzer choosing which), the single descent of `inverse_nearest` on every input.
    if closed || matches!(input.seed, Seed::Source) {
        every_solution(robot, &pose, source.as_deref(), closed);
    }
    let origin = source.clone().unwrap_or_else(|| vec![0.0; robot.dof()]);
    let seed: Vec<f64> = match &input.seed {
        Seed::Source => origin,
        Seed::Offset(offset) => origin
            .iter()
            .zip(offset)
            .map(|(q, o)| q + f64::from(*o) / 64.0)
            .collect(),
        Seed::Raw(values) => values[..robot.dof()].to_vec(),
    };
    let mut out = vec![0.0; robot.dof()];
    match robot.inverse_nearest(&pose, &seed, &mut out) {
        Ok(()) => check_solution(robot, &out, &pose, "inverse_nearest"),
        Err(error) => check_error(&error),
    }
}

/// `inverse` of `pose`: every solution checked; a closed form must solve a pose reached from
/// `source`, joints within the limits. A redundant arm's `inverse` holds its free joint at the
/// reference value, where a reachable pose may have no solution: it must solve the pose with the
/// free parameter at the source's own value (`free_of`, `inverse_at`).
fn every_solution(robot: &dyn Robot, pose: &Isometry3<f64>, source: Option<&[f64]>, closed: bool) {
    let redundancy = robot.redundancy();
    let must_solve = closed && source.is_some() && redundancy.is_none();
    solved_or_refused(
        robot,
        "inverse",
        robot.inverse(pose),
        pose,
        source,
        must_solve,
    );
    if let (Some(free), Some(source)) = (source.and_then(|q| robot.free_of(q)), source) {
        let at = robot.inverse_at(pose, free);
        solved_or_refused(robot, "inverse_at", at, pose, Some(source), true);
    }
}

/// Checks every solution of `result`; with `must_solve`, that there is one.
fn solved_or_refused(
    robot: &dyn Robot,
    what: &str,
    result: Result<Vec<Vec<f64>>, RobotError>,
    pose: &Isometry3<f64>,
    source: Option<&[f64]>,
    must_solve: bool,
) {
    match result {
        Ok(solutions) => {
            for q in &solutions {
                check_solution(robot, q, pose, what);
            }
            assert!(
                !(must_solve && solutions.is_empty()),
                "{} {what}: no solution of a reachable pose",
                robot.name()
            );
        }
        Err(error) => {
            check_error(&error);
            assert!(
                !must_solve,
                "{} {what}: a pose reached from joints within the limits ({source:?}) has no \
                 solution: {error}",
                robot.name()
            );
        }
    }
}

/// A returned solution: finite, within the limits, reproducing the pose.
fn check_solution(robot: &dyn Robot, q: &[f64], pose: &Isometry3<f64>, what: &str) {
    let name = robot.name();
    assert!(
        q.iter().all(|v| v.is_finite()),
        "{name} {what}: non-finite solution {q:?}"
    );
    for (j, joint) in robot.description().joints.iter().enumerate() {
        if let Some(limits) = joint.limits {
            assert!(
                limits.contains(q[j], LIMIT_TOLERANCE),
                "{name} {what}: joint {} = {} outside {limits:?}",
                j + 1,
                q[j]
            );
        }
    }
    let reached = robot
        .forward(q)
        .expect("a finite solution of the right length");
    let (position, orientation) = dh_runtime::pose::pose_error(&reached, pose);
    assert!(
        position <= POSE_TOLERANCE && orientation <= POSE_TOLERANCE,
        "{name} {what}: {q:?} misses the pose by {position:e} m, {orientation:e} rad"
    );
}

/// A returned error: typed, its numbers not NaN.
fn check_error(error: &RobotError) {
    let RobotError::Ik(error) = error else {
        // Wrong lengths and non-finite seeds are refused before solving: typed, nothing to check.
        return;
    };
    let numbers: Vec<f64> = match error {
        IkError::Unreachable { distance } => vec![*distance],
        IkError::OutsideLimits {
            value,
            lower,
            upper,
            ..
        } => vec![*value, *lower, *upper],
        IkError::NoConvergence { residual, .. } => vec![*residual],
        _ => Vec::new(),
    };
    assert!(
        numbers.iter().all(|v| !v.is_nan()),
        "an error with NaN in it: {error:?}"
    );
    let _ = error.to_string();
}
