//! The other generated items: `frames`, `link_transforms`, `forward_parts`, the constants, and the
//! accuracy of the rotation-matrix-to-quaternion step inside `forward`.

use dh_runtime::nalgebra::{Isometry3, Matrix3};
use dh_runtime::pose::pose_error;
use dh_runtime::rng::SplitMix64;
use dh_runtime::{check, Chain, Description, ForwardKinematics};
use dh_tests::{assert_frames_and_links, robot_file};
use robots::{Iiwa14, Jaco2, Kr210, Puma560, StanfordArm};

const SAMPLES: usize = 10_000;
const TOLERANCE: f64 = 1e-14;

/// `frames` and `link_transforms` agree with the chain's frames and link transforms.
fn frames_and_links_match<const N: usize, const F: usize>(
    description: &Description,
    frames: fn(&[f64; N]) -> [Isometry3<f64>; F],
    links: fn(&[f64; N]) -> [Isometry3<f64>; N],
) {
    assert_frames_and_links(description, frames, links, SAMPLES, 42, TOLERANCE);
}

#[test]
fn frames_and_link_transforms_match_the_chain() {
    frames_and_links_match(&Kr210::DESCRIPTION, Kr210::frames, Kr210::link_transforms);
    frames_and_links_match(
        &Puma560::DESCRIPTION,
        Puma560::frames,
        Puma560::link_transforms,
    );
    frames_and_links_match(&Jaco2::DESCRIPTION, Jaco2::frames, Jaco2::link_transforms);
    frames_and_links_match(
        &StanfordArm::DESCRIPTION,
        StanfordArm::frames,
        StanfordArm::link_transforms,
    );
    frames_and_links_match(
        &Iiwa14::DESCRIPTION,
        Iiwa14::frames,
        Iiwa14::link_transforms,
    );
}

#[test]
fn last_frame_is_the_tool_pose() {
    let q = [0.1, -0.2, 0.3, -0.4, 0.5, -0.6];
    let frames = Kr210::frames(&q);
    let (position, orientation) = pose_error(&frames[7], &Kr210.forward(&q));
    assert!(position <= TOLERANCE && orientation <= TOLERANCE);
    assert_eq!(frames[0], Isometry3::identity());
}

/// The angle of `a`ᵀ·`b` from its skew part, accurate for tiny angles (unlike acos of the trace).
fn angle_between(a: &Matrix3<f64>, b: &Matrix3<f64>) -> f64 {
    let m = a.transpose() * b;
    let skew = dh_runtime::nalgebra::Vector3::new(
        m[(2, 1)] - m[(1, 2)],
        m[(0, 2)] - m[(2, 0)],
        m[(1, 0)] - m[(0, 1)],
    );
    (skew.norm() / 2.0).asin()
}

/// The quaternion `forward` builds from the generated matrix loses nothing measurable, and the matrix
/// is orthonormal to rounding.
#[test]
fn quaternion_conversion_keeps_the_rotation() {
    let chain = Chain::new(&Kr210::DESCRIPTION);
    let mut rng = SplitMix64::new(7);
    let (mut conversion, mut orthonormality) = (0.0_f64, 0.0_f64);
    for _ in 0..SAMPLES {
        let q: [f64; 6] = check::random_joints(&chain, &mut rng).unwrap();
        let (rotation, translation) = Kr210::forward_parts(&q);
        let pose = Kr210.forward(&q);
        let converted = pose.rotation.to_rotation_matrix().into_inner();
        conversion = conversion.max(angle_between(&rotation, &converted));
        orthonormality = orthonormality.max(
            (rotation.transpose() * rotation - Matrix3::identity())
                .abs()
                .max(),
        );
        assert_eq!(pose.translation.vector, translation);
    }
    println!("KR210: matrix vs quaternion worst {conversion:.3e} rad; |RᵀR − I| worst {orthonormality:.3e}");
    assert!(conversion <= 1e-15, "{conversion:e}");
    assert!(orthonormality <= 1e-15, "{orthonormality:e}");
}

#[test]
fn constants_describe_the_robot() {
    assert_eq!(Kr210::DOF, 6);
    assert_eq!(Iiwa14::DOF, 7);
    assert_eq!(
        Kr210::JOINT_NAMES,
        ["joint_1", "joint_2", "joint_3", "joint_4", "joint_5", "joint_6"]
    );
    let limits = Kr210::LIMITS[1].expect("joint 2 has limits");
    assert!((limits.lower + 45f64.to_radians()).abs() < 1e-15);
    assert!((limits.upper - 85f64.to_radians()).abs() < 1e-15);
    assert!(StanfordArm::LIMITS.iter().all(Option::is_some));
}

#[test]
fn description_constant_equals_the_yaml_file() {
    for (file, constant) in [
        ("kr210.yaml", &Kr210::DESCRIPTION),
        ("puma560.yaml", &Puma560::DESCRIPTION),
        ("jaco2.yaml", &Jaco2::DESCRIPTION),
        ("stanford.yaml", &StanfordArm::DESCRIPTION),
        ("iiwa14.yaml", &Iiwa14::DESCRIPTION),
    ] {
        assert_eq!(&robot_file(file), constant, "{file}");
    }
}

#[test]
fn generated_source_is_readable_rust() {
    let source = Kr210::GENERATED_SOURCE;
    assert!(
        source.contains("let (s23, c23) = ::dh_runtime::__private::sin_cos(q[1] + q[2]);"),
        "{source}"
    );
    assert!(source.contains("impl ::dh_runtime::ForwardKinematics<6> for Kr210"));
    assert!(source
        .contains("pub fn frames(q: &[f64; 6]) -> [::dh_runtime::nalgebra::Isometry3<f64>; 8]"));
    assert!(!source.contains("///"), "doc comments are left out");
}
