//! A URDF directly: the derive imports the KR210's chain from `base_link` to `gripper_link` and
//! generates the same kinematics as the write-up's table (`robots/kr210.yaml`), closed-form IK
//! included.

use dh_runtime::{ForwardKinematics, IkMode, InverseKinematics};

#[derive(dh_macro::Kinematics)]
#[dh(urdf = "../urdf/kr210.urdf", base = "base_link", tip = "gripper_link")]
pub struct Kr210FromUrdf;

/// The same robot from the write-up's table, as `robots::Kr210` derives it.
#[derive(dh_macro::Kinematics)]
#[dh(file = "../../robots/kr210.yaml")]
pub struct Kr210FromTable;

fn main() {
    assert_eq!(Kr210FromUrdf::DOF, 6);
    assert_eq!(Kr210FromUrdf::DESCRIPTION.ik, IkMode::Closed);
    let q = [0.4, 0.3, -0.5, 1.2, 0.7, -0.9];
    let pose = Kr210FromUrdf.forward(&q);
    let table = Kr210FromTable.forward(&q);
    assert!((pose.translation.vector - table.translation.vector).norm() < 1e-12);
    assert!(pose.rotation.angle_to(&table.rotation) < 1e-12);
    let solutions = Kr210FromUrdf.inverse(&pose).unwrap();
    assert!(solutions
        .iter()
        .any(|s| s.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-9)));
}
