//! Shared by the `inverse_*` tests: loading robots, sampling joints, measuring poses, and the
//! closed-form plan interpreted at run time (`dh_runtime::ik::ClosedForm`: the plan the macro
//! emits, built at run time, verified by the numeric chain).

#![allow(dead_code)]

pub mod seven;

use std::f64::consts::TAU;

use dh_runtime::nalgebra::{Isometry3, Quaternion, UnitQuaternion};
use dh_runtime::rng::SplitMix64;
use dh_runtime::{Description, InverseKinematics};

/// The closed-form plan of a description, interpreted at run time.
pub type RuntimeArm = dh_runtime::ik::ClosedForm;

/// The description of `robots/<file>`.
pub fn load(file: &str) -> Description {
    let path = format!("{}/../robots/{file}", env!("CARGO_MANIFEST_DIR"));
    Description::from_file(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The run-time plan of `description`; panics if it has no closed form.
pub fn runtime(description: &Description) -> RuntimeArm {
    RuntimeArm::new(description).unwrap_or_else(|e| panic!("{}: {e}", description.name))
}

/// Uniform joint values within the limits (every robot used here has limits on every joint).
pub fn random_joints(description: &Description, rng: &mut SplitMix64) -> [f64; 6] {
    std::array::from_fn(|i| {
        let limits = description.joints[i].limits.expect("joint limits");
        rng.uniform(limits.lower, limits.upper)
    })
}

/// Position error (m) and orientation error (rad) between two poses.
pub fn pose_error(a: &Isometry3<f64>, b: &Isometry3<f64>) -> (f64, f64) {
    dh_runtime::pose::pose_error(a, b)
}

/// Whether every joint of `q` lies within the description's limits (no tolerance).
pub fn within_limits(description: &Description, q: &[f64; 6]) -> bool {
    q.iter()
        .zip(description.joints.iter())
        .all(|(value, joint)| {
            joint
                .limits
                .is_none_or(|l| l.lower <= *value && *value <= l.upper)
        })
}

/// Euclidean joint distance.
pub fn euclidean(a: &[f64; 6], b: &[f64; 6]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y) * (x - y))
        .sum::<f64>()
        .sqrt()
}

/// Largest joint difference.
pub fn joint_distance(a: &[f64; 6], b: &[f64; 6]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// The checks of the round trip, over `samples` random joint vectors within the limits (skipping
/// |sin q5| < 1e-6): `inverse` contains the source within 1e-9 rad, every solution reproduces the
/// pose within 1e-12 m and 1e-12 rad and lies within the limits, and `inverse_nearest` from a seed
/// within ±0.05 rad of the source returns the source. Returns the largest errors seen.
pub fn round_trip<K: InverseKinematics<6>>(
    robot: &K,
    description: &Description,
    samples: usize,
    seed: u64,
) -> RoundTripReport {
    let mut rng = SplitMix64::new(seed);
    let mut report = RoundTripReport::default();
    while report.samples < samples {
        let source = random_joints(description, &mut rng);
        if source[4].sin().abs() < 1e-6 {
            continue;
        }
        report.samples += 1;
        let pose = robot.forward(&source);
        let solutions = robot.inverse(&pose).unwrap_or_else(|e| {
            panic!(
                "{}: inverse of the pose at {source:?} failed: {e}",
                description.name
            )
        });
        let closest = solutions
            .iter()
            .map(|q| joint_distance(q, &source))
            .fold(f64::INFINITY, f64::min);
        assert!(
            closest <= 1e-9,
            "{}: the source {source:?} is not among the {} solutions (closest {closest:e}): {solutions:?}",
            description.name,
            solutions.len()
        );
        report.worst_source = report.worst_source.max(closest);
        report.most_solutions = report.most_solutions.max(solutions.len());
        for q in solutions.iter() {
            let (position, angle) = pose_error(&robot.forward(q), &pose);
            assert!(
                position <= 1e-12 && angle <= 1e-12,
                "{}: solution {q:?} of source {source:?} misses the pose by {position:e} m, {angle:e} rad",
                description.name
            );
            assert!(
                within_limits(description, q),
                "{}: {q:?} outside the limits",
                description.name
            );
            report.worst_position = report.worst_position.max(position);
            report.worst_angle = report.worst_angle.max(angle);
        }
        // "Near": closer to the source than to any other solution (elbow or wrist branches come
        // arbitrarily close near the singularities), and within 0.05 rad per joint.
        let other = solutions
            .iter()
            .filter(|q| joint_distance(q, &source) > 1e-9)
            .map(|q| euclidean(q, &source))
            .fold(f64::INFINITY, f64::min);
        let reach = (other / (3.0 * 6f64.sqrt())).min(0.05);
        let near: [f64; 6] = std::array::from_fn(|i| source[i] + rng.uniform(-reach, reach));
        let nearest = robot
            .inverse_nearest(&pose, &near)
            .expect("inverse_nearest");
        assert!(
            joint_distance(&nearest, &source) <= 1e-9,
            "{}: inverse_nearest from {near:?} gave {nearest:?}, not the source {source:?}",
            description.name
        );
    }
    report
}

/// The largest errors a round trip saw.
#[derive(Debug, Default)]
pub struct RoundTripReport {
    /// Joint vectors checked.
    pub samples: usize,
    /// Largest distance of the source from its nearest solution (rad).
    pub worst_source: f64,
    /// Largest position error of any solution (m).
    pub worst_position: f64,
    /// Largest orientation error of any solution (rad).
    pub worst_angle: f64,
    /// Most solutions for one pose.
    pub most_solutions: usize,
}

/// A uniformly random rotation (rejection-sampled quaternion).
pub fn random_rotation(rng: &mut SplitMix64) -> UnitQuaternion<f64> {
    loop {
        let q = Quaternion::new(
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
        );
        let norm = q.norm();
        if norm > 0.1 && norm <= 1.0 {
            return UnitQuaternion::new_normalize(q);
        }
    }
}

/// Solutions that are distinct modulo 2π (each joint compared on the circle within 1e-6 rad).
pub fn distinct_modulo_turns(solutions: &[[f64; 6]]) -> usize {
    let same = |a: &[f64; 6], b: &[f64; 6]| {
        a.iter().zip(b).all(|(x, y)| {
            let d = (x - y).rem_euclid(TAU);
            d.min(TAU - d) < 1e-6
        })
    };
    let mut kept: Vec<[f64; 6]> = Vec::new();
    for q in solutions {
        if !kept.iter().any(|k| same(k, q)) {
            kept.push(*q);
        }
    }
    kept.len()
}
