//! Generated `forward` against the numeric DH chain of the same description: 100 000 random joint
//! vectors within the limits per robot, worst position error ≤ 1e-14 m and worst orientation error
//! (the angle of R_genᵀ·R_chain) ≤ 1e-14 rad.

use dh_runtime::{Description, ForwardKinematics};
use dh_tests::assert_forward;
use robots::{AbbIrb2400, FanucM20ia, Iiwa14, Jaco2, Kr210, Puma560, StanfordArm};

const SAMPLES: usize = 100_000;
const TOLERANCE: (f64, f64) = (1e-14, 1e-14);

fn assert_accurate<const N: usize>(robot: &impl ForwardKinematics<N>, description: &Description) {
    assert_forward(robot, description, SAMPLES, 0x0f0e_0d0c, TOLERANCE);
}

#[test]
fn kr210_modified_convention() {
    assert_accurate(&Kr210, &Kr210::DESCRIPTION);
}

#[test]
fn puma560_standard_convention() {
    assert_accurate(&Puma560, &Puma560::DESCRIPTION);
}

#[test]
fn jaco2_non_right_angle_twists() {
    assert_accurate(&Jaco2, &Jaco2::DESCRIPTION);
}

#[test]
fn stanford_arm_prismatic_joint() {
    assert_accurate(&StanfordArm, &StanfordArm::DESCRIPTION);
}

#[test]
fn iiwa14_seven_joints() {
    assert_accurate(&Iiwa14, &Iiwa14::DESCRIPTION);
}

#[test]
fn abb_irb2400() {
    assert_accurate(&AbbIrb2400, &AbbIrb2400::DESCRIPTION);
}

#[test]
fn fanuc_m20ia() {
    assert_accurate(&FanucM20ia, &FanucM20ia::DESCRIPTION);
}
