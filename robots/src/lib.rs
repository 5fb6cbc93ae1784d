//! The robots of this repository, each a unit struct whose kinematics `dh-macro` generates from the
//! YAML file beside this crate's `Cargo.toml`.

pub mod registry;

/// The KUKA KR210 of the pick-and-place write-up (`kr210.yaml`, modified DH convention).
#[derive(dh_macro::Kinematics)]
#[dh(file = "kr210.yaml")]
pub struct Kr210;

/// The PUMA 560 (`puma560.yaml`, standard DH convention, with its lateral shoulder offset).
#[derive(dh_macro::Kinematics)]
#[dh(file = "puma560.yaml")]
pub struct Puma560;

/// The ABB IRB 2400/10 (`irb2400.yaml`, modified DH convention).
#[derive(dh_macro::Kinematics)]
#[dh(file = "irb2400.yaml")]
pub struct AbbIrb2400;

/// The FANUC M-20iA (`m20ia.yaml`, modified DH convention).
#[derive(dh_macro::Kinematics)]
#[dh(file = "m20ia.yaml")]
pub struct FanucM20ia;

/// The KUKA LBR iiwa 14 R820 (`iiwa14.yaml`, standard DH convention, 7 joints, numeric IK).
#[derive(dh_macro::Kinematics)]
#[dh(file = "iiwa14.yaml")]
pub struct Iiwa14;

/// The Stanford arm (`stanford.yaml`, standard DH convention, prismatic joint 3, numeric IK).
#[derive(dh_macro::Kinematics)]
#[dh(file = "stanford.yaml")]
pub struct StanfordArm;

/// The Kinova Jaco2 with its curved wrist (`jaco2.yaml`, standard DH convention, 60° twists,
/// numeric IK).
#[derive(dh_macro::Kinematics)]
#[dh(file = "jaco2.yaml")]
pub struct Jaco2;
