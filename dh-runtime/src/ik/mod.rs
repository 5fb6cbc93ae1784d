//! Runtime support of the closed-form inverse kinematics that `dh-macro` derives at compile time:
//! the structure analysis ([`structure`]), the Paden–Kahan subproblems ([`subproblems`]), angle
//! wrapping and 2π-equivalents ([`angles`]) and the solver for 6R arms with a spherical wrist
//! ([`spherical_wrist`]).
//!
//! Generated code holds a [`SphericalWristArm`] as a `const` of literals and calls its solver, so
//! every geometric constant is folded at compile time; the solver allocates nothing.

pub mod angles;
pub mod spherical_wrist;
pub mod structure;
pub mod subproblems;

pub use spherical_wrist::{isometry_parts, SphericalWristArm};
pub use structure::{analyse, NotClosedForm};

#[cfg(test)]
mod tests;
