//! The robots of this repository, each a unit struct whose kinematics `dh-macro` generates from the
//! YAML file beside this crate's `Cargo.toml`.

pub mod registry;

/// The KUKA KR210 of the pick-and-place write-up (`kr210.yaml`, modified DH convention).
#[derive(dh_macro::Kinematics)]
#[dh(file = "kr210.yaml")]
pub struct Kr210;
