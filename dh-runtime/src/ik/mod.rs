//! Runtime support of the closed-form inverse kinematics that `dh-macro` derives at compile time:
//! the structure analysis ([`structure`]), the Paden–Kahan subproblems ([`subproblems`]), angle
//! wrapping and 2π-equivalents ([`angles`]) and the solver for 6R arms with a spherical wrist
//! ([`spherical_wrist`]).
//!
//! `dh-macro` emits the solver of a [`SphericalWristArm`] as straight-line code with every
//! geometric constant folded at compile time; [`SphericalWristArm::solve`] is its reference
//! implementation. Neither allocates.

pub mod angles;
pub mod spherical_wrist;
pub mod structure;
pub mod subproblems;

pub use spherical_wrist::{isometry_parts, SphericalWristArm};
pub use structure::{analyse, NotClosedForm};

#[cfg(test)]
mod tests;
