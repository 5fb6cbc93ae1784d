//! How a downstream crate uses a derived robot: only through the `dh_runtime` traits, generically.

use dh_runtime::nalgebra::Isometry3;
use dh_runtime::{ForwardKinematics, InverseKinematics};

#[derive(dh_macro::Kinematics)]
#[dh(file = "../../robots/kr210.yaml")]
pub struct Kr210;

/// Any 6-joint arm with inverse kinematics: reach `pose` from `current` with the nearest solution.
fn move_to<R: InverseKinematics<6>>(
    robot: &R,
    pose: &Isometry3<f64>,
    current: &[f64; 6],
) -> [f64; 6] {
    robot
        .inverse_nearest(pose, current)
        .expect("the pose was reached by forward kinematics")
}

fn position_error<R: ForwardKinematics<6>>(robot: &R, q: &[f64; 6], pose: &Isometry3<f64>) -> f64 {
    (robot.forward(q).translation.vector - pose.translation.vector).norm()
}

fn main() {
    let q = [0.3, 0.2, -0.4, 0.5, 0.6, -0.7];
    let pose = Kr210.forward(&q);
    let solutions = Kr210
        .inverse(&pose)
        .expect("a pose from forward kinematics is reachable");
    assert!(!solutions.is_empty());
    for solution in solutions.iter() {
        assert!(position_error(&Kr210, solution, &pose) < 1e-9);
    }
    let nearest = move_to(&Kr210, &pose, &q);
    let joint_distance: f64 = nearest.iter().zip(&q).map(|(a, b)| (a - b).abs()).sum();
    assert!(joint_distance < 1e-6, "{nearest:?} vs {q:?}");
}
