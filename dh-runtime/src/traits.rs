//! The traits that generated code implements, and so does [`FixedChain`](crate::FixedChain), the
//! numeric chain of a joint count known at compile time (the dynamically sized
//! [`Chain`](crate::Chain) has inherent methods instead, which check the joint count).

use core::ops::Deref;

use nalgebra::{Isometry3, Point3, SMatrix, SVector, Vector6};

use crate::velocity::{self, Damping, Decomposition, VelocityError};

use crate::IkError;

/// Forward kinematics of an `N`-joint arm: joint values to the pose of the tool frame in the base frame.
pub trait ForwardKinematics<const N: usize> {
    /// The tool pose at joint values `q` (radians for revolute joints, metres for prismatic ones).
    fn forward(&self, q: &[f64; N]) -> Isometry3<f64>;
}

/// Inverse kinematics of an `N`-joint arm.
pub trait InverseKinematics<const N: usize>: ForwardKinematics<N> {
    /// The solution set: a [`Solutions<N, C>`](crate::Solutions) whose capacity `C` is the
    /// implementor's bound on the solutions of one pose (for a generated closed-form robot, the
    /// bound its joint limits allow: `Robot::MOST_SOLUTIONS`), held inline, no heap.
    type Solutions: Deref<Target = [[f64; N]]> + core::fmt::Debug;

    /// The set [`inverse_branches`](Self::inverse_branches) returns: one solution per
    /// configuration branch (for a generated closed-form robot `Solutions<N, 8>`, 392 bytes).
    type Branches: Deref<Target = [[f64; N]]> + core::fmt::Debug;

    /// Every solution within the joint limits that reproduces `pose` (for a closed form: every
    /// configuration branch, each with every 2π-equivalent within the limits).
    fn inverse(&self, pose: &Isometry3<f64>) -> Result<Self::Solutions, IkError>;

    /// One solution per configuration branch, each joint wrapped into its limits as near 0 as
    /// they allow (what rs-opw-kinematics returns): for callers who do not want every turn.
    fn inverse_branches(&self, pose: &Isometry3<f64>) -> Result<Self::Branches, IkError>;

    /// The solution closest to `current` (joint distance, every joint weighted 1).
    fn inverse_nearest(
        &self,
        pose: &Isometry3<f64>,
        current: &[f64; N],
    ) -> Result<[f64; N], IkError>;
}

/// Inverse kinematics of a redundant arm (7 joints for 6 pose coordinates): the solutions of a
/// pose form a one-parameter family, indexed by the free parameter (for a generated closed-form
/// robot, the angle of the joint its YAML's `free:` names, or the compiler chose).
///
/// Its [`InverseKinematics`] is [`inverse_at`](Self::inverse_at) at
/// [`reference`](Self::reference) for `inverse` and `inverse_branches`, and for `inverse_nearest`
/// the closest solution over the whole family (a 1D search over the parameter seeded at
/// [`free_of`](Self::free_of)`(current)`).
pub trait RedundantInverseKinematics<const N: usize>: InverseKinematics<N> {
    /// Every solution within the joint limits with the free parameter at `free` (every
    /// configuration branch, each 2π-equivalent within the limits, each verified by forward
    /// kinematics); an [`IkError::OutsideLimits`] naming the free joint when `free` lies outside
    /// its limits.
    fn inverse_at(&self, pose: &Isometry3<f64>, free: f64) -> Result<Self::Solutions, IkError>;

    /// The free parameter of the configuration `q`: `inverse_at(forward(q), free_of(q))` contains
    /// `q`.
    fn free_of(&self, q: &[f64; N]) -> f64;

    /// The parameter value `inverse` and `inverse_branches` use.
    fn reference(&self) -> f64;

    /// The range the parameter may take: `(lower, upper)`.
    fn free_range(&self) -> (f64, f64);
}

/// Position-only inverse kinematics of a 6-joint arm with its wrist held: joints 4–6 keep given
/// values and joints 1–3 alone put the tool point (the origin of the tool frame) at a commanded
/// position; the orientation is whatever that leaves. What a transport move needs when only the
/// gripper's position matters. For a closed-form robot with a spherical wrist at the tool end this
/// is closed form, from the plan's own position step; for other arms it is
/// [`IkError::NotSupported`].
pub trait InversePositionKinematics: ForwardKinematics<6> {
    /// The solution set, held inline, no heap.
    type PositionSolutions: Deref<Target = [[f64; 6]]> + core::fmt::Debug;

    /// Every solution of joints 1–3 within their limits that puts the tool point at `position`
    /// with joints 4–6 at `wrist`, as full joint vectors (`wrist` in the last three entries).
    /// Joints that a singular position leaves free are 0.
    fn inverse_position_with_wrist(
        &self,
        position: &Point3<f64>,
        wrist: &[f64; 3],
    ) -> Result<Self::PositionSolutions, IkError>;

    /// The solution with joints 4–6 held at `current`'s that is closest to `current` (joint
    /// distance, every joint weighted 1); `current` also supplies the joints a singular position
    /// leaves free.
    fn inverse_position_nearest(
        &self,
        position: &Point3<f64>,
        current: &[f64; 6],
    ) -> Result<[f64; 6], IkError>;
}

/// Velocity kinematics of an `N`-joint arm: the geometric Jacobian of the tool point.
///
/// Rows are `[v; ω]`, linear velocity first (as Robotics Toolbox's `jacob0`): `J q̇` is the tool
/// frame origin's velocity and the tool's angular velocity. Column i is `[zᵢ × (p − oᵢ); zᵢ]` for a
/// revolute joint and `[zᵢ; 0]` for a prismatic one (zᵢ the joint's axis, oᵢ a point on it, p the
/// tool point), negated for a joint whose variable enters with a minus sign (`theta: -q1`).
pub trait Jacobian<const N: usize>: ForwardKinematics<N> {
    /// The Jacobian at `q` in the base frame.
    fn jacobian(&self, q: &[f64; N]) -> SMatrix<f64, 6, N>;

    /// The Jacobian at `q` in the tool frame (Robotics Toolbox's `jacobe`): both halves of every
    /// column rotated by Rᵀ, R the tool pose's rotation.
    fn jacobian_tool(&self, q: &[f64; N]) -> SMatrix<f64, 6, N>;

    /// The tool pose and the base-frame Jacobian at `q`, from one set of sines and cosines; each
    /// equals what [`forward`](ForwardKinematics::forward) and [`jacobian`](Self::jacobian) return.
    fn forward_with_jacobian(&self, q: &[f64; N]) -> (Isometry3<f64>, SMatrix<f64, 6, N>);

    /// The singular value decomposition of the base-frame Jacobian at `q` (see
    /// [`Decomposition`]); a non-finite joint value is [`VelocityError::InvalidJoints`].
    fn jacobian_decomposition(&self, q: &[f64; N]) -> Result<Decomposition<N>, VelocityError> {
        if !velocity::all_finite(q) {
            return Err(VelocityError::InvalidJoints);
        }
        Ok(Decomposition::new(&self.jacobian(q)))
    }

    /// Yoshikawa's manipulability √det(J Jᵀ) at `q`: 0 at a singularity.
    fn manipulability(&self, q: &[f64; N]) -> Result<f64, VelocityError> {
        Ok(self.jacobian_decomposition(q)?.manipulability())
    }

    /// The Jacobian's singular values at `q`, largest first (see
    /// [`Decomposition::singular_values`]).
    fn singular_values(&self, q: &[f64; N]) -> Result<[f64; 6], VelocityError> {
        Ok(self.jacobian_decomposition(q)?.singular_values())
    }

    /// The joint velocity that produces `twist` (`[v; ω]` of the tool in the base frame) at `q`,
    /// by damped least squares with the rule of [`Damping`]: exact away from singularities,
    /// finite at them.
    fn joint_velocity(
        &self,
        q: &[f64; N],
        twist: &Vector6<f64>,
        damping: Damping,
    ) -> Result<SVector<f64, N>, VelocityError> {
        if !velocity::all_finite(twist.as_slice()) {
            return Err(VelocityError::InvalidTwist);
        }
        velocity::check_damping(&damping)?;
        Ok(self
            .jacobian_decomposition(q)?
            .joint_velocity(twist, &damping))
    }
}
