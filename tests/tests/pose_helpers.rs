//! The pose helpers: ROS quaternion order, roll/pitch/yaw with R = Rz(yaw)·Ry(pitch)·Rx(roll) as in the
//! write-up (and its R_total), round trips, validation and the pose distance.

use std::f64::consts::{FRAC_1_SQRT_2, FRAC_PI_2, PI};

use dh_runtime::check::random_joints;
use dh_runtime::nalgebra::{Isometry3, Matrix3, Quaternion, Translation3, UnitQuaternion, Vector3};
use dh_runtime::pose::{
    from_position_quaternion, from_position_rpy, pose_error, to_position_quaternion, to_rpy,
    validate,
};
use dh_runtime::rng::SplitMix64;
use dh_runtime::{Chain, IkError};
use robots::Kr210;

/// The write-up's Figure 3 matrices (3 × 3 parts), with its typos fixed.
fn r_yaw(psi: f64) -> Matrix3<f64> {
    let (s, c) = psi.sin_cos();
    Matrix3::new(c, -s, 0.0, s, c, 0.0, 0.0, 0.0, 1.0)
}

fn r_pitch(theta: f64) -> Matrix3<f64> {
    let (s, c) = theta.sin_cos();
    Matrix3::new(c, 0.0, s, 0.0, 1.0, 0.0, -s, 0.0, c)
}

fn r_roll(phi: f64) -> Matrix3<f64> {
    let (s, c) = phi.sin_cos();
    Matrix3::new(1.0, 0.0, 0.0, 0.0, c, -s, 0.0, s, c)
}

fn rotation_matrix(pose: &Isometry3<f64>) -> Matrix3<f64> {
    *pose.rotation.to_rotation_matrix().matrix()
}

#[test]
fn rpy_is_yaw_times_pitch_times_roll() {
    let mut rng = SplitMix64::new(1);
    for _ in 0..1000 {
        let (roll, pitch, yaw) = (
            rng.uniform(-PI, PI),
            rng.uniform(-PI, PI),
            rng.uniform(-PI, PI),
        );
        let pose = from_position_rpy(0.1, 0.2, 0.3, roll, pitch, yaw).unwrap();
        let expected = r_yaw(yaw) * r_pitch(pitch) * r_roll(roll);
        assert!((rotation_matrix(&pose) - expected).abs().max() < 1e-15);
        assert_eq!(pose.translation.vector, Vector3::new(0.1, 0.2, 0.3));
    }
}

#[test]
fn rpy_round_trips_including_gimbal_lock() {
    let mut rng = SplitMix64::new(2);
    for i in 0..3000 {
        let roll = rng.uniform(-PI, PI);
        let yaw = rng.uniform(-PI, PI);
        let pitch = match i % 3 {
            0 => rng.uniform(-FRAC_PI_2, FRAC_PI_2),
            1 => FRAC_PI_2 * if i % 2 == 0 { 1.0 } else { -1.0 },
            _ => (FRAC_PI_2 - 1e-9 * rng.next_f64()) * if i % 2 == 0 { 1.0 } else { -1.0 },
        };
        let pose = from_position_rpy(0.0, 0.0, 0.0, roll, pitch, yaw).unwrap();
        let (r, p, y) = to_rpy(&pose.rotation);
        let again = from_position_rpy(0.0, 0.0, 0.0, r, p, y).unwrap();
        let (_, angle) = pose_error(&pose, &again);
        assert!(
            angle < 1e-15,
            "rpy ({roll}, {pitch}, {yaw}) -> ({r}, {p}, {y}): {angle:e} rad"
        );
        // Away from gimbal lock the angles themselves come back (their conditioning is 1/cos pitch).
        if i % 3 == 0 && pitch.abs() < 1.5 {
            let worst = (r - roll).abs().max((p - pitch).abs()).max((y - yaw).abs());
            assert!(
                worst < 1e-14,
                "rpy ({roll}, {pitch}, {yaw}) -> ({r}, {p}, {y})"
            );
        }
    }
}

#[test]
fn write_up_r_total_is_the_dh_gripper_orientation() {
    // The write-up takes the gripper's roll, pitch, yaw (URDF gripper frame) and forms
    // R_total = R_yaw·R_pitch·R_roll·R_Z(π)·R_Y(−π/2): the orientation of the DH gripper frame, i.e.
    // of frame 6 (T₆G is a pure translation).
    let chain = Chain::new(&Kr210::DESCRIPTION);
    let correction = r_yaw(PI) * r_pitch(-FRAC_PI_2);
    let mut rng = SplitMix64::new(3);
    for _ in 0..1000 {
        let q: [f64; 6] = random_joints(&chain, &mut rng).unwrap();
        let frames = chain.frames(&q).unwrap();
        let gripper = frames[7];
        let (roll, pitch, yaw) = to_rpy(&gripper.rotation);
        let r_total = r_yaw(yaw) * r_pitch(pitch) * r_roll(roll) * correction;
        let dh_gripper = rotation_matrix(&frames[6]);
        assert!((r_total - dh_gripper).abs().max() < 1e-14, "at q = {q:?}");
    }
}

#[test]
fn quaternions_are_read_in_ros_order() {
    // A quarter turn about z: (x, y, z, w) = (0, 0, sin 45°, cos 45°).
    let pose =
        from_position_quaternion(1.0, 2.0, 3.0, 0.0, 0.0, FRAC_1_SQRT_2, FRAC_1_SQRT_2).unwrap();
    let expected = r_yaw(FRAC_PI_2);
    assert!((rotation_matrix(&pose) - expected).abs().max() < 1e-15);
    assert_eq!(
        to_position_quaternion(&pose),
        [1.0, 2.0, 3.0, 0.0, 0.0, FRAC_1_SQRT_2, FRAC_1_SQRT_2]
    );
    let mut rng = SplitMix64::new(4);
    for _ in 0..1000 {
        let original = from_position_rpy(
            rng.uniform(-2.0, 2.0),
            rng.uniform(-2.0, 2.0),
            rng.uniform(-2.0, 2.0),
            rng.uniform(-PI, PI),
            rng.uniform(-PI, PI),
            rng.uniform(-PI, PI),
        )
        .unwrap();
        let [x, y, z, qx, qy, qz, qw] = to_position_quaternion(&original);
        let again = from_position_quaternion(x, y, z, qx, qy, qz, qw).unwrap();
        let (position, angle) = pose_error(&original, &again);
        assert!(position == 0.0 && angle < 1e-15);
    }
}

#[test]
fn nearly_unit_quaternions_are_normalised_and_others_rejected() {
    let scale = 1.0 + 5e-7; // an f32-rounded message
    let pose = from_position_quaternion(0.0, 0.0, 0.0, 0.0, 0.0, 0.6 * scale, 0.8 * scale).unwrap();
    assert!((pose.rotation.quaternion().norm() - 1.0).abs() < 1e-15);
    assert!(validate(&pose).is_ok());
    for (qx, qy, qz, qw) in [
        (0.0, 0.0, 0.0, 0.0),
        (0.0, 0.0, 0.6, 0.81),
        (1.0, 1.0, 0.0, 0.0),
    ] {
        let error = from_position_quaternion(0.0, 0.0, 0.0, qx, qy, qz, qw).unwrap_err();
        assert!(matches!(error, IkError::InvalidPose { .. }), "{error}");
        assert!(error.to_string().contains("norm"), "{error}");
    }
    assert!(from_position_quaternion(f64::NAN, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0).is_err());
    assert!(from_position_quaternion(0.0, 0.0, 0.0, 0.0, 0.0, f64::INFINITY, 1.0).is_err());
    assert!(from_position_rpy(0.0, 0.0, 0.0, f64::NAN, 0.0, 0.0).is_err());
}

#[test]
fn validate_rejects_non_finite_and_non_unit_rotations() {
    let unchecked = |w: f64| {
        Isometry3::from_parts(
            Translation3::identity(),
            UnitQuaternion::new_unchecked(Quaternion::new(w, 0.0, 0.0, 0.0)),
        )
    };
    assert!(validate(&unchecked(1.0 + 1e-12)).is_ok());
    let error = validate(&unchecked(1.0 + 1e-8)).unwrap_err();
    assert!(error.to_string().contains("not orthonormal"), "{error}");
    assert!(validate(&unchecked(f64::NAN)).is_err());
    let moved = Isometry3::translation(0.0, f64::INFINITY, 0.0);
    assert!(matches!(validate(&moved), Err(IkError::InvalidPose { .. })));
}

#[test]
fn pose_error_measures_distance_and_small_angles_precisely() {
    let a = from_position_rpy(1.0, 0.0, 0.0, 0.3, 0.2, 0.1).unwrap();
    for angle in [1e-15, 1e-12, 1e-6, 0.5, 3.0] {
        let b = a * Isometry3::from_parts(
            Translation3::new(0.0, 3.0, 4.0),
            UnitQuaternion::from_axis_angle(&Vector3::y_axis(), angle),
        );
        let (position, measured) = pose_error(&a, &b);
        assert!((position - 5.0).abs() < 1e-14);
        assert!(
            (measured - angle).abs() <= angle * 1e-9 + 1e-16,
            "{measured:e} vs {angle:e}"
        );
    }
    // q and −q are the same rotation.
    let flipped = Isometry3::from_parts(
        a.translation,
        UnitQuaternion::new_unchecked(-a.rotation.into_inner()),
    );
    let (position, angle) = pose_error(&a, &flipped);
    assert!(position == 0.0 && angle < 1e-15);
}
