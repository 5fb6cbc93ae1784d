//! Runtime support for `dh-macro`: the robot description model and its YAML loader, the numeric
//! reference [`Chain`], the kinematics traits that generated code implements, and the checks that hold
//! generated code against the chain.

pub use nalgebra;

pub mod chain;
pub mod check;
pub mod description;
mod fixed_chain;
pub mod ik;
mod ik_error;
pub mod loader;
pub mod numeric_ik;
mod op_counts;
pub mod pose;
pub mod rng;
mod solutions;
mod traits;
pub mod trig;

pub use chain::{Chain, JointCountMismatch};
pub use description::{Convention, Description, Elementary, IkMode, Joint, JointKind, Limits};
pub use fixed_chain::FixedChain;
pub use ik_error::IkError;
pub use loader::{Diagnostic, LoadError};
pub use op_counts::OpCounts;
pub use solutions::Solutions;
pub use traits::{ForwardKinematics, InverseKinematics};
