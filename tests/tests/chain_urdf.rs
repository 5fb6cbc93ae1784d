//! The KR210 chain (DH table plus tool correction) equals an independent chain composed from the URDF
//! joint origins: for each joint, translate by its origin, then rotate about its axis by q. This proves
//! the DH table and the gripper correction right.

use dh_runtime::check::random_joints;
use dh_runtime::nalgebra::{Isometry3, Translation3, Unit, UnitQuaternion, Vector3};
use dh_runtime::pose::pose_error;
use dh_runtime::rng::SplitMix64;
use dh_runtime::Chain;
use robots::Kr210;

/// (origin xyz, rotation axis) of the KR210 URDF's joints 1 to 6, base_link at the origin.
const URDF_JOINTS: [([f64; 3], [f64; 3]); 6] = [
    ([0.0, 0.0, 0.33], [0.0, 0.0, 1.0]),
    ([0.35, 0.0, 0.42], [0.0, 1.0, 0.0]),
    ([0.0, 0.0, 1.25], [0.0, 1.0, 0.0]),
    ([0.96, 0.0, -0.054], [1.0, 0.0, 0.0]),
    ([0.54, 0.0, 0.0], [0.0, 1.0, 0.0]),
    ([0.193, 0.0, 0.0], [1.0, 0.0, 0.0]),
];

/// The fixed gripper_joint's origin.
const URDF_GRIPPER: [f64; 3] = [0.11, 0.0, 0.0];

fn urdf_pose(q: &[f64; 6]) -> Isometry3<f64> {
    let mut pose = Isometry3::identity();
    for (([x, y, z], axis), &angle) in URDF_JOINTS.iter().zip(q.iter()) {
        let axis = Unit::new_normalize(Vector3::from(*axis));
        pose *= Isometry3::from_parts(
            Translation3::new(*x, *y, *z),
            UnitQuaternion::from_axis_angle(&axis, angle),
        );
    }
    let [x, y, z] = URDF_GRIPPER;
    pose * Translation3::new(x, y, z)
}

#[test]
fn kr210_chain_equals_the_urdf_over_1000_random_joint_vectors() {
    let chain = Chain::new(&Kr210::DESCRIPTION);
    let mut rng = SplitMix64::new(210);
    let (mut worst_position, mut worst_orientation) = (0.0f64, 0.0f64);
    for _ in 0..1000 {
        let q: [f64; 6] = random_joints(&chain, &mut rng).unwrap();
        let (position, orientation) = pose_error(&chain.end_pose(&q).unwrap(), &urdf_pose(&q));
        assert!(
            position <= 1e-12 && orientation <= 1e-12,
            "at q = {q:?}: {position:e} m, {orientation:e} rad"
        );
        worst_position = worst_position.max(position);
        worst_orientation = worst_orientation.max(orientation);
    }
    println!("worst difference to the URDF: {worst_position:e} m, {worst_orientation:e} rad");
}

#[test]
fn zero_pose_is_the_urdf_gripper_position() {
    // Sum of the URDF origins at q = 0: x 0.35 + 0.96 + 0.54 + 0.193 + 0.11, z 0.33 + 0.42 + 1.25 − 0.054.
    let chain = Chain::new(&Kr210::DESCRIPTION);
    let pose = chain.end_pose(&[0.0; 6]).unwrap();
    let expected = Vector3::new(2.153, 0.0, 1.946);
    assert!(
        (pose.translation.vector - expected).norm() < 1e-14,
        "{pose}"
    );
    assert!(
        pose.rotation.angle() < 1e-15,
        "the URDF gripper frame is aligned with the base at q = 0"
    );
}
