//! Shared by the 7-joint tests (`inverse_redundant`, `inverse_arm_angle`): sampling, limits,
//! distances, and the self-motion's direction computed independently of the solvers.

use dh_runtime::nalgebra::{Matrix6, SMatrix};
use dh_runtime::rng::SplitMix64;
use dh_runtime::Description;

/// A random joint vector within the sampling ranges of `description`.
pub fn random_joints(description: &Description, rng: &mut SplitMix64) -> [f64; 7] {
    std::array::from_fn(|j| {
        let (lower, upper) = description.joints[j].sample_range();
        rng.uniform(lower, upper)
    })
}

/// Whether `q` is within the limits of `description` (to 1e-12).
pub fn within_limits(description: &Description, q: &[f64; 7]) -> bool {
    description
        .joints
        .iter()
        .zip(q)
        .all(|(joint, &v)| joint.limits.is_none_or(|l| l.contains(v, 1e-12)))
}

/// How far inside its limits the joint nearest a limit is (negative: outside).
pub fn limit_margin(description: &Description, q: &[f64; 7]) -> f64 {
    description
        .joints
        .iter()
        .zip(q)
        .filter_map(|(joint, &v)| joint.limits.map(|l| (v - l.lower).min(l.upper - v)))
        .fold(f64::INFINITY, f64::min)
}

/// The largest joint difference.
pub fn max_difference(a: &[f64; 7], b: &[f64; 7]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// The squared joint distance, every joint weighted 1.
pub fn squared_distance(a: &[f64; 7], b: &[f64; 7]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum()
}

/// The unit direction of the self-motion (the null space of the 6×7 `jacobian`), by cofactors:
/// nᵢ = (−1)ⁱ det(J without column i). Independent of the solvers' own tangent.
pub fn null_direction(jacobian: &SMatrix<f64, 6, 7>) -> SMatrix<f64, 7, 1> {
    let mut n = SMatrix::<f64, 7, 1>::zeros();
    for i in 0..7 {
        let minor = Matrix6::from_fn(|r, c| jacobian[(r, if c < i { c } else { c + 1 })]);
        let sign = if i % 2 == 0 { 1.0 } else { -1.0 };
        n[i] = sign * minor.determinant();
    }
    n / n.norm()
}

/// Asserts that `inverse_at` solves the pose of `source` at its own free parameter, every
/// solution within the limits and reproducing the pose within the fuzz contract's 1e-10 (the
/// singular-band tests of classes that fuzzing found).
pub fn assert_solved_at_own_parameter<K>(robot: &K, description: &Description, source: &[f64; 7])
where
    K: dh_runtime::RedundantInverseKinematics<7>,
{
    let pose = robot.forward(source);
    let solutions = robot
        .inverse_at(&pose, robot.free_of(source))
        .unwrap_or_else(|e| panic!("{source:?}: {e}"));
    assert!(!solutions.is_empty(), "{source:?}");
    for q in solutions.iter() {
        assert!(within_limits(description, q), "{source:?}: {q:?}");
        let (position, angle) = dh_runtime::pose::pose_error(&robot.forward(q), &pose);
        assert!(
            position <= 1e-10 && angle <= 1e-10,
            "{source:?}: {q:?} misses by {position:e} m, {angle:e} rad"
        );
    }
}
