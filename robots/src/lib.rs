//! The robots of this repository, each a unit struct whose kinematics `dh-macro` generates from the
//! YAML file beside this crate's `Cargo.toml`.

pub mod registry;
