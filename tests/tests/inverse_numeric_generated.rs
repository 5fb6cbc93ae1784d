//! `ik: numeric`: the generated `InverseKinematics` of arms outside the closed-form class runs the
//! runtime's numeric solver, seeded by `current` (for a 7-joint arm, which is closed form now,
//! the same solver on its generated kinematics: `inverse_nearest_generated`).

use dh_runtime::rng::SplitMix64;
use dh_runtime::{ForwardKinematics, IkError, InverseKinematics};
use robots::{Iiwa14, Jaco2};

fn random_within<const N: usize>(
    limits: &[Option<dh_runtime::Limits>; N],
    rng: &mut SplitMix64,
) -> [f64; N] {
    std::array::from_fn(|i| match limits[i] {
        Some(l) => rng.uniform(l.lower.max(-3.0), l.upper.min(3.0)),
        None => rng.uniform(-3.0, 3.0),
    })
}

#[test]
fn seven_joint_arm_reaches_poses_from_a_nearby_seed() {
    let mut rng = SplitMix64::new(21);
    for _ in 0..50 {
        let source = random_within(&Iiwa14::LIMITS, &mut rng);
        let pose = Iiwa14.forward(&source);
        let seed = source.map(|q| q + rng.uniform(-0.05, 0.05));
        let q = dh_runtime::numeric_ik::inverse_nearest_generated(
            &Iiwa14,
            &Iiwa14::DESCRIPTION.joints,
            &pose,
            &seed,
            &dh_runtime::numeric_ik::NumericIkOptions::DEFAULT,
        )
        .unwrap();
        let (position, angle) = dh_runtime::pose::pose_error(&Iiwa14.forward(&q), &pose);
        assert!(
            position < 1e-9 && angle < 1e-9,
            "{position:e} m, {angle:e} rad"
        );
    }
}

#[test]
fn curved_wrist_arm_finds_solutions_from_its_seeds() {
    let mut rng = SplitMix64::new(22);
    let source = random_within(&Jaco2::LIMITS, &mut rng);
    let pose = Jaco2.forward(&source);
    let solutions = Jaco2.inverse(&pose).unwrap();
    assert!(!solutions.is_empty());
    for q in &solutions {
        let (position, angle) = dh_runtime::pose::pose_error(&Jaco2.forward(q), &pose);
        assert!(
            position < 1e-9 && angle < 1e-9,
            "{q:?}: {position:e} m, {angle:e} rad"
        );
    }
}

#[test]
fn numeric_inverse_rejects_bad_input() {
    let nan = dh_runtime::nalgebra::Isometry3::translation(f64::NAN, 0.0, 0.0);
    assert!(matches!(
        Jaco2.inverse_nearest(&nan, &[0.0; 6]),
        Err(IkError::InvalidPose { .. })
    ));
}
