//! The traits that generated code (and the numeric [`Chain`](crate::Chain)) implement.

use nalgebra::Isometry3;

use crate::{IkError, Solutions};

/// Forward kinematics of an `N`-joint arm: joint values to the pose of the tool frame in the base frame.
pub trait ForwardKinematics<const N: usize> {
    /// The tool pose at joint values `q` (radians for revolute joints, metres for prismatic ones).
    fn forward(&self, q: &[f64; N]) -> Isometry3<f64>;
}

/// Inverse kinematics of an `N`-joint arm.
pub trait InverseKinematics<const N: usize>: ForwardKinematics<N> {
    /// Every solution within the joint limits that reproduces `pose`.
    fn inverse(&self, pose: &Isometry3<f64>) -> Result<Solutions<N>, IkError>;

    /// The solution closest to `current` (joint distance, every joint weighted 1).
    fn inverse_nearest(
        &self,
        pose: &Isometry3<f64>,
        current: &[f64; N],
    ) -> Result<[f64; N], IkError>;
}
