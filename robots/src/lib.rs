//! The robots of this repository, each a unit struct whose kinematics `dh-macro` generates from the
//! YAML file beside this crate's `Cargo.toml`.

pub mod registry;

/// The KUKA KR210 of the pick-and-place write-up (`kr210.yaml`, modified DH convention).
#[derive(dh_macro::Kinematics)]
#[dh(file = "kr210.yaml", generated_source)]
pub struct Kr210;

/// The PUMA 560 (`puma560.yaml`, standard DH convention, with its lateral shoulder offset).
#[derive(dh_macro::Kinematics)]
#[dh(file = "puma560.yaml", generated_source)]
pub struct Puma560;

/// The ABB IRB 2400/10 (`irb2400.yaml`, modified DH convention).
#[derive(dh_macro::Kinematics)]
#[dh(file = "irb2400.yaml", generated_source)]
pub struct AbbIrb2400;

/// The FANUC M-20iA (`m20ia.yaml`, modified DH convention).
#[derive(dh_macro::Kinematics)]
#[dh(file = "m20ia.yaml", generated_source)]
pub struct FanucM20ia;

/// The KUKA LBR iiwa 14 R820 (`iiwa14.yaml`, standard DH convention, 7 joints): closed-form IK
/// with joint 7 held at the free parameter (`RedundantInverseKinematics<7>`).
#[derive(dh_macro::Kinematics)]
#[dh(file = "iiwa14.yaml", generated_source)]
pub struct Iiwa14;

/// The KUKA LBR iiwa 14 R820 with the arm angle free (`iiwa14_arm_angle.yaml`, the same DH table
/// as [`Iiwa14`]): closed-form IK of the S-R-S arm at a value of its arm angle, the elbow's turn
/// about the shoulder-wrist line from the plane of the solution with joint 3 at 0
/// (`RedundantInverseKinematics<7>`).
#[derive(dh_macro::Kinematics)]
#[dh(file = "iiwa14_arm_angle.yaml", generated_source)]
pub struct Iiwa14ArmAngle;

/// The Franka Emika Panda (`panda.yaml`, modified DH convention, 7 joints): closed-form IK with
/// joint 7 held at the free parameter (`RedundantInverseKinematics<7>`).
#[derive(dh_macro::Kinematics)]
#[dh(file = "panda.yaml", generated_source)]
pub struct Panda;

/// The Stanford arm (`stanford.yaml`, standard DH convention, prismatic joint 3, closed-form IK:
/// axes 1 and 2 meet, so the boom's length is a quadratic and joints 1 and 2 subproblem 2).
#[derive(dh_macro::Kinematics)]
#[dh(file = "stanford.yaml", generated_source)]
pub struct StanfordArm;

/// The Universal Robots UR5 (`ur5.yaml`, standard DH convention, axes 2, 3, 4 parallel: the
/// three-parallel-axes closed form, up to 8 branches and ±360° on every joint).
#[derive(dh_macro::Kinematics)]
#[dh(file = "ur5.yaml", generated_source)]
pub struct Ur5;

/// The Universal Robots UR10e (`ur10e.yaml`, standard DH convention, as the UR5).
#[derive(dh_macro::Kinematics)]
#[dh(file = "ur10e.yaml", generated_source)]
pub struct Ur10e;

/// The Kinova Jaco2 with its curved wrist (`jaco2.yaml`, standard DH convention, 60° twists,
/// numeric IK).
#[derive(dh_macro::Kinematics)]
#[dh(file = "jaco2.yaml", generated_source)]
pub struct Jaco2;
