//! A broken YAML file gives one error, on the path, not a cascade from every use of the robot.

use dh_runtime::nalgebra::Isometry3;
use dh_runtime::{ForwardKinematics, InverseKinematics};

#[derive(dh_macro::Kinematics)]
#[dh(file = "ui/fail/broken_yaml_then_use.yaml")]
pub struct Robot;

fn move_to<R: InverseKinematics<6>>(
    robot: &R,
    pose: &Isometry3<f64>,
    current: &[f64; 6],
) -> [f64; 6] {
    robot.inverse_nearest(pose, current).unwrap()
}

fn main() {
    let q = [0.0; Robot::DOF];
    let pose = Robot.forward(&q);
    let solutions = Robot.inverse(&pose).unwrap();
    for solution in solutions.iter() {
        assert!(
            (Robot.forward(solution).translation.vector - pose.translation.vector).norm() < 1e-9
        );
    }
    let nearest: [f64; 6] = move_to(&Robot, &pose, &[0.0; 6]);
    let frames = Robot::frames(&q);
    let links = Robot::link_transforms(&q);
    println!(
        "{} joints {:?} {:?}, {} solutions, nearest {nearest:?}, {} frames, {} links, {}",
        Robot::DOF,
        Robot::JOINT_NAMES,
        Robot::LIMITS,
        solutions.len(),
        frames.len(),
        links.len(),
        Robot::OP_COUNTS,
    );
    let chain = dh_runtime::Chain::new(&Robot::DESCRIPTION);
    let _ = (chain, Robot::SYMBOLIC_TEXT, Robot::GENERATED_SOURCE);
}
