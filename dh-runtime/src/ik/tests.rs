//! Unit tests of the structure analysis and the solver on a KR210 table built in code.

use std::borrow::Cow;
use std::f64::consts::FRAC_PI_2 as H;

use nalgebra::Isometry3;

use super::analyse;
use crate::pose::pose_error;
use crate::rng::SplitMix64;
use crate::{check, Chain, Convention, Description, Elementary, IkError, IkMode, Joint};

fn row(alpha: f64, a: f64, d: f64, theta: f64, limits_deg: (f64, f64)) -> Joint {
    Joint::revolute("joint", alpha, a, d, theta)
        .with_limits(limits_deg.0.to_radians(), limits_deg.1.to_radians())
}

fn kr210() -> Description {
    Description {
        name: Cow::Borrowed("KR210"),
        convention: Convention::Modified,
        ik: IkMode::Closed,
        joints: Cow::Owned(vec![
            row(0.0, 0.0, 0.75, 0.0, (-185.0, 185.0)),
            row(-H, 0.35, 0.0, -H, (-45.0, 85.0)),
            row(0.0, 1.25, 0.0, 0.0, (-210.0, 65.0)),
            row(-H, -0.054, 1.5, 0.0, (-350.0, 350.0)),
            row(H, 0.0, 0.0, 0.0, (-125.0, 125.0)),
            row(-H, 0.0, 0.0, 0.0, (-350.0, 350.0)),
        ]),
        base: Cow::Borrowed(&[]),
        tool: Cow::Owned(vec![
            Elementary::Tz(0.303),
            Elementary::Rz(std::f64::consts::PI),
            Elementary::Ry(-H),
        ]),
    }
}

#[test]
fn kr210_is_ortho_parallel_with_a_spherical_wrist() {
    let arm = analyse(&kr210()).unwrap();
    assert!(arm.half_turn_flip);
    let expected = [1.85, 0.0, 1.946];
    assert!(arm
        .wrist_centre_zero
        .iter()
        .zip(expected)
        .all(|(a, b)| (a - b).abs() < 1e-15));
    // Wrist centre 0.303 m behind the flange, along the tool's x axis (URDF gripper frame).
    assert!((arm.wrist_centre_in_tool[0] + 0.303).abs() < 1e-15);
}

#[test]
fn kr210_round_trip_against_the_chain() {
    let description = kr210();
    let arm = analyse(&description).unwrap();
    let chain = Chain::new(&description);
    let forward = |q: &[f64; 6]| chain.end_pose(q).unwrap();
    let mut rng = SplitMix64::new(7);
    for _ in 0..2000 {
        let source = check::random_joints::<6>(&chain, &mut rng).unwrap();
        if source[4].sin().abs() < 1e-6 {
            continue;
        }
        let pose = forward(&source);
        let solutions = arm
            .solve(&pose, &[0.0; 6], |q| super::isometry_parts(&forward(q)))
            .unwrap();
        assert!(solutions.len() >= 2 && solutions.len() <= 64);
        let found = solutions
            .iter()
            .any(|q| q.iter().zip(&source).all(|(a, b)| (a - b).abs() < 1e-9));
        assert!(found, "{source:?} not among {solutions:?}");
        for q in &solutions {
            let (position, angle) = pose_error(&forward(q), &pose);
            assert!(
                position < 1e-12 && angle < 1e-12,
                "{q:?}: {position:e} m, {angle:e} rad"
            );
        }
    }
}

#[test]
fn kr210_wrist_singularity_keeps_the_seed() {
    let description = kr210();
    let arm = analyse(&description).unwrap();
    let chain = Chain::new(&description);
    let forward = |q: &[f64; 6]| chain.end_pose(q).unwrap();
    let source = [0.3, 0.2, -0.4, 1.0, 0.0, 0.5];
    let pose = forward(&source);
    let seed = [0.3, 0.2, -0.4, 0.7, 0.0, 0.0];
    let nearest = arm
        .solve_nearest(&pose, &seed, &[1.0; 6], |q| {
            super::isometry_parts(&forward(q))
        })
        .unwrap();
    assert!((nearest[3] - 0.7).abs() < 1e-12, "{nearest:?}");
    assert!((nearest[3] + nearest[5] - 1.5).abs() < 1e-9, "{nearest:?}");
    let (position, angle) = pose_error(&forward(&nearest), &pose);
    assert!(position < 1e-12 && angle < 1e-12);
}

#[test]
fn kr210_out_of_reach_says_how_far() {
    let description = kr210();
    let arm = analyse(&description).unwrap();
    let chain = Chain::new(&description);
    let forward = |q: &[f64; 6]| chain.end_pose(q).unwrap();
    let pose = Isometry3::translation(10.0, 0.0, 1.0);
    match arm.solve(&pose, &[0.0; 6], |q| super::isometry_parts(&forward(q))) {
        Err(IkError::Unreachable { distance }) => {
            assert!(distance > 5.0 && distance < 10.0, "{distance}")
        }
        other => panic!("expected Unreachable, got {other:?}"),
    }
}

#[test]
fn offset_wrist_is_refused_with_the_common_normal() {
    let mut description = kr210();
    description.joints.to_mut()[5].a = 0.1;
    let error = analyse(&description).unwrap_err();
    assert!(
        error.reason.contains("joint axes 4, 5, 6 do not meet"),
        "{error}"
    );
    assert!(error.reason.contains("ik: numeric"), "{error}");
}

#[test]
fn refusal_names_the_distance_in_plain_metres() {
    let mut description = kr210();
    // Move axis 6 off the wrist centre by 0.09465 m (a UR-style wrist).
    description.joints.to_mut()[5].a = 0.09465;
    let error = analyse(&description).unwrap_err();
    assert!(
        error
            .reason
            .contains("the common normal of 5 and 6 is 0.09465 m"),
        "{error}"
    );
}

#[test]
fn huge_poses_and_seeds_give_typed_errors_not_nan() {
    let description = kr210();
    let arm = analyse(&description).unwrap();
    let chain = Chain::new(&description);
    let forward = |q: &[f64; 6]| super::isometry_parts(&chain.end_pose(q).unwrap());
    let far = Isometry3::translation(1e200, -1e200, 1e200);
    match arm.solve(&far, &[0.0; 6], forward) {
        Err(IkError::Unreachable { distance }) => assert!(distance > 1e199, "{distance}"),
        other => panic!("expected Unreachable, got {other:?}"),
    }
    let pose = chain.end_pose(&[0.3, 0.2, -0.4, 1.0, 0.0, 0.5]).unwrap();
    let seed = [1e300, -1e300, 1e300, 1e300, 1e300, 1e300];
    let q = arm.solve_nearest(&pose, &seed, &[1.0; 6], forward).unwrap();
    assert!(q.iter().all(|x| x.is_finite()), "{q:?}");
}
