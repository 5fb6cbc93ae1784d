//! The solution set holds what the joint limits allow: robots whose limits give more than 64
//! solutions per pose compile and return every one of them.

use dh_runtime::{ForwardKinematics, InverseKinematics};

#[derive(dh_macro::Kinematics)]
#[dh(file = "ui/pass/irb4600.yaml")]
pub struct Irb4600;

#[derive(dh_macro::Kinematics)]
#[dh(file = "ui/pass/r2000ib.yaml")]
pub struct R2000ib;

#[derive(dh_macro::Kinematics)]
#[dh(file = "../../robots/ur5.yaml")]
pub struct Ur5;

/// Every solution reproduces the pose; the source is among them.
fn check<R: InverseKinematics<6>>(robot: &R, q: [f64; 6]) -> usize {
    let pose = robot.forward(&q);
    let solutions = robot.inverse(&pose).expect("reachable");
    assert!(solutions
        .iter()
        .any(|s| s.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-9)));
    for s in solutions.iter() {
        let error = (robot.forward(s).translation.vector - pose.translation.vector).norm();
        assert!(error < 1e-9, "{s:?}");
    }
    solutions.len()
}

fn main() {
    // J1 ±180° is one turn: the shoulder pair (half a turn apart) has 2 values in all; J4 and J6
    // ±400° have 3 values within 40° of 0 and 2 elsewhere, and J4's pair is half a turn apart:
    // 2 shoulders × 2 elbows × (3 + 2) × 3 = 60.
    assert_eq!(Irb4600::MOST_SOLUTIONS, 60);
    assert!(check(&Irb4600, [0.3, 0.2, -0.3, 2.0, 0.5, 2.5]) > 8);
    assert!(R2000ib::MOST_SOLUTIONS > 64);
    check(&R2000ib, [0.3, 0.2, 1.0, 0.4, 0.5, 0.6]);
    // ±360° on all six joints: 8 branches × 2⁶ turns.
    assert_eq!(Ur5::MOST_SOLUTIONS, 512);
    assert_eq!(check(&Ur5, [0.3, -1.2, 1.4, -0.5, 0.8, 0.6]), 512);
    assert_eq!(Ur5.inverse_branches(&Ur5.forward(&[0.3, -1.2, 1.4, -0.5, 0.8, 0.6])).unwrap().len(), 8);
}
