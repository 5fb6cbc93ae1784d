//! Closed-form inverse kinematics: the [`plan`] (an arm's decomposition into typed steps, built
//! at compile time from its geometry, and the interpreter that runs it, which generated code calls
//! on its `const` plan), the Paden–Kahan [`subproblems`], angle wrapping and 2π-equivalents
//! ([`angles`]) and the failure bookkeeping behind the errors ([`failures`]). Nothing here
//! allocates on the solving path.

pub mod angles;
pub mod failures;
pub mod plan;
pub mod subproblems;

pub use plan::Plan;
#[cfg(feature = "loader")]
pub use plan::{ClosedForm, NotClosedForm};
