//! The generated Jacobians of every built-in robot (revolute and prismatic, 6 and 7 joints, both
//! conventions) and of the feature test arm (negative joint signs, offsets, base and tool
//! transforms, five joints) against the numeric chain's and against central finite differences of
//! the generated forward kinematics; `forward_with_jacobian` against `forward` and `jacobian`, bit
//! for bit; the velocity kinematics at and away from the KR210's singularities.
//!
//! Samples: 100 000 random joint vectors within the limits for every robot (each costs a few
//! microseconds in the test profile's opt-level 2; the whole file runs in seconds).

use dh_runtime::nalgebra::{DMatrix, Isometry3, SMatrix, Vector3, Vector6};
use dh_runtime::rng::SplitMix64;
use dh_runtime::velocity::{Damping, VelocityError};
use dh_runtime::{check, Chain, Description, FixedChain, ForwardKinematics, Jacobian};
use robots::{AbbIrb2400, FanucM20ia, Iiwa14, Jaco2, Kr210, Puma560, StanfordArm, Ur10e, Ur5};

/// The feature test arm of `forward_features.rs`.
#[derive(dh_macro::Kinematics)]
#[dh(file = "tests/forward_features.yaml")]
struct Features;

const SAMPLES: usize = 100_000;

/// Largest difference to the chain's Jacobian, per entry, relative to the entry's scale
/// `1 + |entry|` (metres for linear rows, 1 for angular ones).
const CHAIN_TOLERANCE: f64 = 1e-14;

/// Largest difference to central finite differences of the generated forward kinematics.
const DIFFERENCE_TOLERANCE: f64 = 1e-7;

/// Step of the central differences: truncation ~h² and rounding ~1e-16 / h both far below 1e-7.
const STEP: f64 = 1e-5;

/// The worst of `|a − b| / (1 + |b|)` over the entries.
fn worst_relative<const N: usize>(a: &SMatrix<f64, 6, N>, b: &SMatrix<f64, 6, N>) -> f64 {
    a.iter()
        .zip(b.iter())
        .map(|(x, y)| (x - y).abs() / (1.0 + y.abs()))
        .fold(0.0, f64::max)
}

/// The Jacobian of `robot`'s forward kinematics at `q` by central differences: the position's
/// derivative, and the angular velocity from the rotation's (the axial vector of Ṙ Rᵀ).
fn finite_differences<const N: usize>(
    robot: &impl ForwardKinematics<N>,
    q: &[f64; N],
) -> SMatrix<f64, 6, N> {
    let rotation = robot.forward(q).rotation.to_rotation_matrix().into_inner();
    let mut jacobian = SMatrix::<f64, 6, N>::zeros();
    for i in 0..N {
        let (mut plus, mut minus) = (*q, *q);
        plus[i] += STEP;
        minus[i] -= STEP;
        let (a, b) = (robot.forward(&plus), robot.forward(&minus));
        let velocity = (a.translation.vector - b.translation.vector) / (2.0 * STEP);
        let derivative = (a.rotation.to_rotation_matrix().into_inner()
            - b.rotation.to_rotation_matrix().into_inner())
            / (2.0 * STEP);
        let spin = derivative * rotation.transpose();
        let omega = Vector3::new(
            spin[(2, 1)] - spin[(1, 2)],
            spin[(0, 2)] - spin[(2, 0)],
            spin[(1, 0)] - spin[(0, 1)],
        ) / 2.0;
        jacobian.fixed_view_mut::<3, 1>(0, i).copy_from(&velocity);
        jacobian.fixed_view_mut::<3, 1>(3, i).copy_from(&omega);
    }
    jacobian
}

/// `jacobian` rotated into the tool frame of `pose`.
fn in_tool_frame<const N: usize>(
    pose: &Isometry3<f64>,
    jacobian: &SMatrix<f64, 6, N>,
) -> SMatrix<f64, 6, N> {
    let inverse = pose.rotation.inverse().to_rotation_matrix().into_inner();
    let mut tool = *jacobian;
    for i in 0..N {
        let linear = inverse * jacobian.fixed_view::<3, 1>(0, i);
        let angular = inverse * jacobian.fixed_view::<3, 1>(3, i);
        tool.fixed_view_mut::<3, 1>(0, i).copy_from(&linear);
        tool.fixed_view_mut::<3, 1>(3, i).copy_from(&angular);
    }
    tool
}

/// Both Jacobians of `robot` against the chain's and against finite differences, and
/// `forward_with_jacobian` against `forward` and `jacobian`, over `SAMPLES` random joint vectors.
fn check_robot<const N: usize>(robot: &impl Jacobian<N>, description: &Description) {
    let fixed = FixedChain::<N>::from_description(description).unwrap();
    let chain = Chain::new(description);
    let mut rng = SplitMix64::new(0x1ac0_b1a5);
    let (mut worst_chain, mut worst_tool, mut worst_differences) = (0.0_f64, 0.0_f64, 0.0_f64);
    for _ in 0..SAMPLES {
        let q: [f64; N] = check::random_joints(&chain, &mut rng).unwrap();
        let generated = robot.jacobian(&q);
        let reference = fixed.jacobian(&q);
        worst_chain = worst_chain.max(worst_relative(&generated, &reference));
        let tool = robot.jacobian_tool(&q);
        worst_tool = worst_tool.max(worst_relative(&tool, &fixed.jacobian_tool(&q)));

        let pose = robot.forward(&q);
        let differences = finite_differences(robot, &q);
        worst_differences = worst_differences
            .max((generated - differences).abs().max())
            .max((tool - in_tool_frame(&pose, &differences)).abs().max());

        let (both_pose, both_jacobian) = robot.forward_with_jacobian(&q);
        let bits = |m: &[f64]| m.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(
            bits(both_pose.to_homogeneous().as_slice()),
            bits(pose.to_homogeneous().as_slice()),
            "{}: forward_with_jacobian's pose at {q:?}",
            description.name
        );
        assert_eq!(
            bits(both_jacobian.as_slice()),
            bits(generated.as_slice()),
            "{}: forward_with_jacobian's Jacobian at {q:?}",
            description.name
        );
    }
    println!(
        "{}: {SAMPLES} samples; worst relative difference to the chain {worst_chain:.1e} (base \
         frame), {worst_tool:.1e} (tool frame); worst difference to central differences \
         {worst_differences:.1e}",
        description.name
    );
    assert!(
        worst_chain <= CHAIN_TOLERANCE,
        "{}: {worst_chain:e}",
        description.name
    );
    assert!(
        worst_tool <= CHAIN_TOLERANCE,
        "{}: {worst_tool:e}",
        description.name
    );
    assert!(
        worst_differences <= DIFFERENCE_TOLERANCE,
        "{}: {worst_differences:e}",
        description.name
    );
}

#[test]
fn kr210() {
    check_robot(&Kr210, &Kr210::DESCRIPTION);
}

#[test]
fn six_joint_arms_in_both_conventions() {
    check_robot(&Puma560, &Puma560::DESCRIPTION);
    check_robot(&AbbIrb2400, &AbbIrb2400::DESCRIPTION);
    check_robot(&FanucM20ia, &FanucM20ia::DESCRIPTION);
    check_robot(&Ur5, &Ur5::DESCRIPTION);
    check_robot(&Ur10e, &Ur10e::DESCRIPTION);
    check_robot(&Jaco2, &Jaco2::DESCRIPTION);
}

#[test]
fn prismatic_stanford_arm() {
    check_robot(&StanfordArm, &StanfordArm::DESCRIPTION);
}

#[test]
fn seven_joint_iiwa() {
    check_robot(&Iiwa14, &Iiwa14::DESCRIPTION);
}

#[test]
fn signs_offsets_base_and_tool() {
    check_robot(&Features, &Features::DESCRIPTION);
}

/// The singular values against nalgebra's SVD of the same matrix.
#[test]
fn singular_values_match_nalgebra() {
    let chain = Chain::new(&Iiwa14::DESCRIPTION);
    let mut rng = SplitMix64::new(5);
    for _ in 0..1000 {
        let q: [f64; 7] = check::random_joints(&chain, &mut rng).unwrap();
        let ours = Iiwa14.singular_values(&q).unwrap();
        let jacobian = Iiwa14.jacobian(&q);
        let dynamic = DMatrix::from_column_slice(6, 7, jacobian.as_slice());
        let mut theirs: Vec<f64> = dynamic.singular_values().iter().copied().collect();
        theirs.sort_by(|a, b| b.total_cmp(a));
        for (a, b) in ours.iter().zip(&theirs) {
            assert!((a - b).abs() < 1e-12, "{ours:?} {theirs:?}");
        }
        let product: f64 = theirs.iter().product();
        assert!((Iiwa14.manipulability(&q).unwrap() - product).abs() < 1e-12);
    }
}

/// The stretched elbow of the KR210: the wrist centre sits at (−0.054, 1.5, 0) in frame 3, which
/// lines up with axes 2 and 3 (along x₂) when −0.054 sin q3 + 1.5 cos q3 = 0, on the far side of
/// axis 3: q3 = atan2(1.5, 0.054) − π ≈ −92°, within the limits.
fn stretched_elbow(q: [f64; 6]) -> [f64; 6] {
    let q3 = 1.5_f64.atan2(0.054) - std::f64::consts::PI;
    [q[0], q[1], q3, q[3], q[4], q[5]]
}

#[test]
fn manipulability_vanishes_at_the_kr210_singularities_and_the_velocity_stays_finite() {
    let chain = Chain::new(&Kr210::DESCRIPTION);
    let mut rng = SplitMix64::new(11);
    let damping = Damping::DEFAULT;
    let twist = Vector6::new(0.1, -0.2, 0.3, 0.5, -0.4, 0.2);
    for _ in 0..1000 {
        let q: [f64; 6] = check::random_joints(&chain, &mut rng).unwrap();
        let wrist = [q[0], q[1], q[2], q[3], 0.0, q[5]];
        for singular in [wrist, stretched_elbow(q), stretched_elbow(wrist)] {
            let manipulability = Kr210.manipulability(&singular).unwrap();
            assert!(
                manipulability.abs() <= 1e-12,
                "{singular:?}: {manipulability:e}"
            );
            let velocity = Kr210.joint_velocity(&singular, &twist, damping).unwrap();
            // σ / (σ² + λ²) ≤ 1 / (2λ): the damped solution is bounded by |ξ| / (2 λ_max)
            assert!(
                velocity.iter().all(|v| v.is_finite())
                    && velocity.norm() <= twist.norm() / (2.0 * damping.max) * (1.0 + 1e-9),
                "{singular:?}: {velocity:?}"
            );
        }
    }
}

#[test]
fn joint_velocity_reproduces_the_twist_away_from_singularities() {
    fn check<const N: usize>(robot: &impl Jacobian<N>, description: &Description) {
        let chain = Chain::new(description);
        let mut rng = SplitMix64::new(17);
        let mut checked = 0;
        while checked < 2000 {
            let q: [f64; N] = check::random_joints(&chain, &mut rng).unwrap();
            let decomposition = robot.jacobian_decomposition(&q).unwrap();
            if decomposition.smallest() < 2.0 * Damping::DEFAULT.threshold {
                continue;
            }
            checked += 1;
            let twist = Vector6::from_fn(|_, _| rng.uniform(-1.0, 1.0));
            let velocity = robot.joint_velocity(&q, &twist, Damping::DEFAULT).unwrap();
            let reproduced = robot.jacobian(&q) * velocity;
            let error = (reproduced - twist).abs().max();
            assert!(error <= 1e-12, "{}: {error:e} at {q:?}", description.name);
        }
    }
    check(&Kr210, &Kr210::DESCRIPTION);
    check(&Iiwa14, &Iiwa14::DESCRIPTION);
}

#[test]
fn bad_input_is_a_typed_error() {
    let q = [0.1, 0.2, -0.3, 0.4, 0.5, 0.6];
    let twist = Vector6::new(0.1, 0.0, 0.0, 0.0, 0.0, 0.0);
    let mut bad_q = q;
    bad_q[2] = f64::NAN;
    assert_eq!(
        Kr210.joint_velocity(&bad_q, &twist, Damping::DEFAULT),
        Err(VelocityError::InvalidJoints)
    );
    assert_eq!(
        Kr210.manipulability(&[f64::INFINITY; 6]),
        Err(VelocityError::InvalidJoints)
    );
    let bad_twist = Vector6::new(0.0, f64::NAN, 0.0, 0.0, 0.0, 0.0);
    assert_eq!(
        Kr210.joint_velocity(&q, &bad_twist, Damping::DEFAULT),
        Err(VelocityError::InvalidTwist)
    );
    for damping in [
        Damping {
            threshold: -1.0,
            max: 0.1,
        },
        Damping {
            threshold: 0.1,
            max: f64::NAN,
        },
    ] {
        assert_eq!(
            Kr210.joint_velocity(&q, &twist, damping),
            Err(VelocityError::InvalidDamping)
        );
    }
}
