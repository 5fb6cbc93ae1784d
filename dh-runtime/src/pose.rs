//! Building, checking and comparing poses (`Isometry3<f64>`: a rigid-body motion, an element of SE(3)).
//!
//! - [`from_position_quaternion`]: position plus a quaternion in ROS order (x, y, z, w);
//! - [`from_position_rpy`]: position plus roll, pitch, yaw with R = Rz(yaw)·Ry(pitch)·Rx(roll), the
//!   write-up's convention (its R_total = R_yaw·R_pitch·R_roll·R_Z·R_Y without the gripper correction);
//! - [`to_rpy`] and [`to_position_quaternion`], their inverses;
//! - [`validate`], which every inverse-kinematics solver calls first, and [`validated_rotation`],
//!   the rotation matrix the closed forms solve for;
//! - [`pose_error`], the distance between two poses used by every check.

use alloc::format;

use nalgebra::{Isometry3, Matrix3, Quaternion, Rotation3, Translation3, UnitQuaternion, Vector3};

use crate::{math, IkError};

/// How far from 1 the norm of a pose's quaternion may be for [`validate`] to accept it.
///
/// Any `UnitQuaternion` built by nalgebra's constructors is unit to about 1e-15; a larger deviation
/// means the pose was built with `new_unchecked` from a quaternion that was never normalised.
pub const ROTATION_TOLERANCE: f64 = 1e-9;

/// How far from 1 the norm of an input quaternion may be for [`from_position_quaternion`] to normalise
/// it instead of rejecting it.
///
/// Generous enough for quaternions that passed through `f32` (ROS messages often do, ~1e-7).
pub const QUATERNION_NORMALISE_TOLERANCE: f64 = 1e-6;

/// The pose at position (x, y, z) with orientation quaternion (qx, qy, qz, qw), in the order ROS
/// messages carry it.
///
/// A quaternion whose norm is within [`QUATERNION_NORMALISE_TOLERANCE`] of 1 is normalised; one
/// further off (a zero quaternion, a typo, swapped fields) is rejected, as are non-finite values.
///
/// ```
/// use dh_runtime::pose::from_position_quaternion;
/// let half = core::f64::consts::FRAC_1_SQRT_2;
/// let pose = from_position_quaternion(1.0, 2.0, 3.0, 0.0, 0.0, half, half).unwrap();
/// let x = pose.rotation * dh_runtime::nalgebra::Vector3::x();
/// assert!((x.y - 1.0).abs() < 1e-15); // a quarter turn about z
/// assert!(from_position_quaternion(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0).is_err());
/// ```
#[allow(clippy::too_many_arguments)] // the seven fields of a ROS pose message, in its order
pub fn from_position_quaternion(
    x: f64,
    y: f64,
    z: f64,
    qx: f64,
    qy: f64,
    qz: f64,
    qw: f64,
) -> Result<Isometry3<f64>, IkError> {
    check_finite(&[x, y, z], "position")?;
    check_finite(&[qx, qy, qz, qw], "quaternion")?;
    let quaternion = Quaternion::new(qw, qx, qy, qz);
    let norm = quaternion.norm();
    if (norm - 1.0).abs() > QUATERNION_NORMALISE_TOLERANCE {
        return Err(IkError::InvalidPose {
            reason: format!(
                "quaternion (x {qx}, y {qy}, z {qz}, w {qw}) has norm {norm}, not 1 within \
                 {QUATERNION_NORMALISE_TOLERANCE:e}; give a unit quaternion in the order x, y, z, w"
            )
            .into(),
        });
    }
    Ok(Isometry3::from_parts(
        Translation3::new(x, y, z),
        UnitQuaternion::new_unchecked(quaternion / norm),
    ))
}

/// The pose at position (x, y, z) with orientation R = Rz(yaw)·Ry(pitch)·Rx(roll) (radians): roll about
/// the fixed x axis first, then pitch about the fixed y axis, then yaw about the fixed z axis.
///
/// ```
/// use dh_runtime::pose::{from_position_rpy, to_rpy};
/// let pose = from_position_rpy(0.5, 0.0, 1.0, 0.1, -0.2, 0.3).unwrap();
/// let (roll, pitch, yaw) = to_rpy(&pose.rotation);
/// assert!((roll - 0.1).abs() < 1e-15 && (pitch + 0.2).abs() < 1e-15 && (yaw - 0.3).abs() < 1e-15);
/// ```
pub fn from_position_rpy(
    x: f64,
    y: f64,
    z: f64,
    roll: f64,
    pitch: f64,
    yaw: f64,
) -> Result<Isometry3<f64>, IkError> {
    check_finite(&[x, y, z], "position")?;
    check_finite(&[roll, pitch, yaw], "roll/pitch/yaw")?;
    let rotation = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), yaw)
        * UnitQuaternion::from_axis_angle(&Vector3::y_axis(), pitch)
        * UnitQuaternion::from_axis_angle(&Vector3::x_axis(), roll);
    Ok(Isometry3::from_parts(Translation3::new(x, y, z), rotation))
}

/// Roll, pitch and yaw of `rotation` in the convention of [`from_position_rpy`].
///
/// Pitch lies in [−π/2, π/2], roll and yaw in [−π, π]. Near pitch = ±π/2 (gimbal lock) only yaw ∓ roll
/// is determined; the split is arbitrary but the angles still reproduce the rotation to rounding.
pub fn to_rpy(rotation: &UnitQuaternion<f64>) -> (f64, f64, f64) {
    let r = rotation.to_rotation_matrix();
    let m = r.matrix();
    let yaw = math::atan2(m[(1, 0)], m[(0, 0)]);
    let pitch = math::atan2(-m[(2, 0)], math::hypot(m[(0, 0)], m[(1, 0)]));
    // Roll from what is left once yaw and pitch are undone: well conditioned even at gimbal lock,
    // where it absorbs whatever yaw was chosen.
    let rest = Rotation3::from_axis_angle(&Vector3::y_axis(), -pitch)
        * Rotation3::from_axis_angle(&Vector3::z_axis(), -yaw)
        * r;
    let roll = math::atan2(rest.matrix()[(2, 1)], rest.matrix()[(2, 2)]);
    (roll, pitch, yaw)
}

/// The position and quaternion of `pose` in ROS order: `[x, y, z, qx, qy, qz, qw]`.
pub fn to_position_quaternion(pose: &Isometry3<f64>) -> [f64; 7] {
    let t = pose.translation.vector;
    let q = pose.rotation.quaternion();
    [t.x, t.y, t.z, q.i, q.j, q.k, q.w]
}

/// Checks that `pose` is usable: all values finite and the rotation a unit quaternion within
/// [`ROTATION_TOLERANCE`]. Inverse-kinematics solvers call this first and return its error.
///
/// ```
/// use dh_runtime::nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion};
/// use dh_runtime::pose::validate;
/// assert!(validate(&Isometry3::identity()).is_ok());
/// let stretched = UnitQuaternion::new_unchecked(Quaternion::new(2.0, 0.0, 0.0, 0.0));
/// assert!(validate(&Isometry3::from_parts(Translation3::identity(), stretched)).is_err());
/// ```
pub fn validate(pose: &Isometry3<f64>) -> Result<(), IkError> {
    let t = pose.translation.vector;
    check_finite(&[t.x, t.y, t.z], "position")?;
    let q = pose.rotation.quaternion();
    check_finite(&[q.i, q.j, q.k, q.w], "rotation quaternion")?;
    let norm = q.norm();
    if (norm - 1.0).abs() > ROTATION_TOLERANCE {
        return Err(IkError::InvalidPose {
            reason: format!(
                "rotation is not orthonormal: its quaternion has norm {norm}, not 1 within \
                 {ROTATION_TOLERANCE:e}; build it with UnitQuaternion::new_normalize or a pose helper"
            )
            .into(),
        });
    }
    Ok(())
}

/// [`validate`], then the rotation matrix of `pose` with its quaternion normalised: what the
/// closed-form solvers solve for. A quaternion [`validate`] accepts may be off unit by up to
/// [`ROTATION_TOLERANCE`]; read as unit, its matrix is off orthonormal by twice that, which the
/// tool's length turns into a miss of the position (a Panda pose 6.5e-10 off unit was solved
/// 4.2e-10 m off); normalised, a solution reproduces the position and the rotation to rounding.
///
/// ```
/// use dh_runtime::nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion, Vector3};
/// use dh_runtime::pose::validated_rotation;
/// let off_unit = UnitQuaternion::new_unchecked(Quaternion::new(1.0 + 5e-10, 0.0, 0.0, 0.0));
/// let rotation = validated_rotation(&Isometry3::from_parts(Translation3::identity(), off_unit));
/// let x = rotation.unwrap() * Vector3::x();
/// assert!((x.norm() - 1.0).abs() < 1e-15);
/// ```
pub fn validated_rotation(pose: &Isometry3<f64>) -> Result<Matrix3<f64>, IkError> {
    validate(pose)?;
    let q = pose.rotation.quaternion();
    // One division, then the unit formula: R = I + 2 w [v]x + 2 [v]x², with 2/|q|² for 2.
    let two = 2.0 / q.norm_squared();
    let (w, x, y, z) = (q.w, q.i, q.j, q.k);
    let (xx, yy, zz) = (x * x * two, y * y * two, z * z * two);
    let (xy, xz, yz) = (x * y * two, x * z * two, y * z * two);
    let (wx, wy, wz) = (w * x * two, w * y * two, w * z * two);
    Ok(Matrix3::new(
        1.0 - yy - zz,
        xy - wz,
        xz + wy,
        xy + wz,
        1.0 - xx - zz,
        yz - wx,
        xz - wy,
        yz + wx,
        1.0 - xx - yy,
    ))
}

/// The distance between two poses: (position difference in metres, rotation angle in radians of the
/// relative rotation a⁻¹·b, in [0, π]).
///
/// ```
/// use dh_runtime::pose::{from_position_rpy, pose_error};
/// let a = from_position_rpy(0.0, 0.0, 0.0, 0.0, 0.0, 0.0).unwrap();
/// let b = from_position_rpy(0.0, 0.3, 0.4, 0.0, 0.0, 1e-13).unwrap();
/// let (position, angle) = pose_error(&a, &b);
/// assert!((position - 0.5).abs() < 1e-15 && (angle - 1e-13).abs() < 1e-25);
/// ```
pub fn pose_error(a: &Isometry3<f64>, b: &Isometry3<f64>) -> (f64, f64) {
    let position = (a.translation.vector - b.translation.vector).norm();
    let relative = a.rotation.quaternion().conjugate() * b.rotation.quaternion();
    // atan2 keeps full precision for tiny angles, where acos(w) would lose half the digits.
    let angle = 2.0 * math::atan2(relative.imag().norm(), relative.w.abs());
    (position, angle)
}

fn check_finite(values: &[f64], what: &'static str) -> Result<(), IkError> {
    if values.iter().all(|v| v.is_finite()) {
        Ok(())
    } else {
        Err(IkError::InvalidPose {
            reason: format!("{what} has a non-finite value: {values:?}").into(),
        })
    }
}
