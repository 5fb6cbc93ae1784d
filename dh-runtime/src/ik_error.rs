//! [`IkError`]: why an inverse-kinematics request has no answer.

use alloc::borrow::Cow;

/// Why inverse kinematics returned no solution.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum IkError {
    /// The pose is out of the arm's reach.
    #[error("pose unreachable: {distance:.6} m out of the arm's reach")]
    Unreachable {
        /// How far (metres) the point the arm places first (the wrist centre of a spherical wrist,
        /// the point on axis 4 of three parallel axes) lies beyond what the arm can reach.
        distance: f64,
    },
    /// The pose is reachable, but every solution violates a joint limit.
    #[error(
        "pose reachable, but no solution within the joint limits: joint {joint} (`{name}`) \
         would need {value:.6}, outside [{lower:.6}, {upper:.6}]"
    )]
    OutsideLimits {
        /// 1-based index of the joint that blocked the closest solution.
        joint: usize,
        /// The joint's name.
        name: Cow<'static, str>,
        /// The value that joint would need.
        value: f64,
        /// Its lower limit.
        lower: f64,
        /// Its upper limit.
        upper: f64,
    },
    /// The position is within reach, but no orientation of the wrist gives the pose's (a wrist
    /// whose axes are not orthogonal cannot point its last axis everywhere).
    #[error("orientation unreachable: the wrist misses it by {angle:.6} rad")]
    OrientationUnreachable {
        /// How far (radians) the nearest reachable orientation of the last axis is from the pose's.
        angle: f64,
    },
    /// A branch within the limits was computed but its forward kinematics missed the pose by more
    /// than the solver's tolerance (1e-9): a numerical failure, not a property of the pose.
    #[error(
        "numerical failure: the closest branch within the limits misses the pose by {position:.3e} m, \
         {orientation:.3e} rad; please report the pose"
    )]
    Inaccurate {
        /// Position error of the closest branch, metres.
        position: f64,
        /// Orientation error of the closest branch, radians.
        orientation: f64,
    },
    /// The pose itself is malformed.
    #[error("invalid pose: {reason}")]
    InvalidPose {
        /// What is wrong with it (non-finite values, a rotation that is not orthonormal, ...).
        reason: Cow<'static, str>,
    },
    /// The numeric solver did not converge from the given seed.
    #[error(
        "numeric IK did not converge after {iterations} iterations (residual {residual:.3e}); \
         try a seed closer to the target"
    )]
    NoConvergence {
        /// Iterations spent.
        iterations: usize,
        /// Remaining pose error (position metres plus orientation radians).
        residual: f64,
    },
    /// The request does not apply to this arm (e.g. the position-only inverse kinematics with the
    /// wrist held, for an arm whose first three joints do not place a point of link 3).
    #[error("not supported for this arm: {reason}")]
    NotSupported {
        /// What the request needs and the arm does not have.
        reason: Cow<'static, str>,
    },
    /// The joint vector given as `current` (or a seed) has the wrong values.
    #[error("invalid joint vector: {reason}")]
    InvalidJoints {
        /// What is wrong with it.
        reason: Cow<'static, str>,
    },
}
