//! The generated closed-form solver at singular poses (finite, pose-reproducing answers) and on
//! bad input (typed errors, never NaN or a panic).

mod inverse_support;

use dh_runtime::nalgebra::{Isometry3, Point3, Quaternion, Translation3, UnitQuaternion, Vector3};
use dh_runtime::{ForwardKinematics, IkError, InverseKinematics};
use inverse_support::{load, pose_error, runtime, within_limits};
use robots::Kr210;

/// The KR210's elbow step (joints 2 and 3).
fn kr210_elbow() -> dh_runtime::__private::Elbow {
    let dh_runtime::__private::Family::Spherical(plan) = Kr210::IK_PLAN.family else {
        panic!("the KR210 has a spherical wrist");
    };
    let dh_runtime::__private::Position::Parallel { elbow, .. } = plan.position else {
        panic!("the KR210 has parallel axes 2 and 3");
    };
    elbow
}

/// Every solution is finite, within the limits, and reproduces `pose` within `tolerance`.
fn assert_reproduces(solutions: &[[f64; 6]], pose: &Isometry3<f64>, tolerance: f64) {
    let description = load("kr210.yaml");
    assert!(!solutions.is_empty());
    for q in solutions {
        assert!(q.iter().all(|x| x.is_finite()), "{q:?}");
        assert!(within_limits(&description, q), "{q:?}");
        let (position, angle) = pose_error(&Kr210.forward(q), pose);
        assert!(
            position <= tolerance && angle <= tolerance,
            "{q:?}: {position:e} m, {angle:e} rad"
        );
    }
}

#[test]
fn wrist_singularity_keeps_joint_4_and_lets_joint_6_take_the_rest() {
    for source in [
        [0.3, 0.2, -0.4, 1.0, 0.0, 0.5],
        [-2.0, 0.9, -2.5, -4.0, 0.0, 5.0],
        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
    ] {
        let pose = Kr210.forward(&source);
        let solutions = Kr210.inverse(&pose).unwrap();
        assert_reproduces(&solutions, &pose, 1e-12);
        let current = [source[0], source[1], source[2], 0.7, 0.0, 0.0];
        let nearest = Kr210.inverse_nearest(&pose, &current).unwrap();
        assert!((nearest[3] - 0.7).abs() < 1e-12, "{nearest:?}");
        assert_reproduces(&[nearest], &pose, 1e-12);
    }
}

#[test]
fn wrist_centre_on_axis_1_keeps_joint_1() {
    let rotation = UnitQuaternion::from_euler_angles(0.3, -0.5, 1.2);
    let in_tool = Kr210::wrist_centre(&Isometry3::identity()).coords;
    let wrist = Vector3::new(0.0, 0.0, 2.3);
    let pose = Isometry3::from_parts(Translation3::from(wrist - rotation * in_tool), rotation);
    assert!((Kr210::wrist_centre(&pose).coords - wrist).norm() < 1e-15);
    let solutions = Kr210.inverse(&pose).unwrap();
    assert_reproduces(&solutions, &pose, 1e-12);
    // Joint 1 is free: `inverse` keeps it at 0 (or half a turn), `inverse_nearest` at `current`.
    assert!(solutions
        .iter()
        .all(|q| q[0].abs() < 1e-12 || (q[0].abs() - std::f64::consts::PI).abs() < 1e-12));
    let current = [0.4, 0.0, 0.0, 0.0, 0.5, 0.0];
    let nearest = Kr210.inverse_nearest(&pose, &current).unwrap();
    assert!((nearest[0] - 0.4).abs() < 1e-12, "{nearest:?}");
    assert_reproduces(&[nearest], &pose, 1e-12);
}

#[test]
fn stretched_arm_has_one_elbow_branch() {
    let elbow = kr210_elbow();
    // Forearm and upper arm in line: cos(q3 − φ) = −1 in subproblem 3.
    let phi = elbow.sin_coefficient.atan2(elbow.cos_coefficient);
    let stretched = dh_runtime::ik::angles::wrap(phi + std::f64::consts::PI);
    let source = [0.2, 0.3, stretched, 0.3, 0.5, 0.1];
    let description = load("kr210.yaml");
    assert!(within_limits(&description, &source), "{source:?}");
    let pose = Kr210.forward(&source);
    let solutions = Kr210.inverse(&pose).unwrap();
    assert_reproduces(&solutions, &pose, 1e-9);
    // Distinct (q1, q2, q3) triples: the elbow branches of each shoulder branch coincide.
    let mut arms: Vec<[f64; 3]> = Vec::new();
    for q in &solutions {
        let triple = [q[0], q[1], q[2]];
        let known = arms.iter().any(|a| {
            a.iter().zip(&triple).all(|(x, y)| {
                (x - y).abs() < 1e-6 || ((x - y).abs() - std::f64::consts::TAU).abs() < 1e-6
            })
        });
        if !known {
            arms.push(triple);
        }
    }
    assert!(arms.len() <= 2, "{arms:?}");
    assert!(
        solutions.iter().any(|q| (q[2] - stretched).abs() < 1e-6),
        "{solutions:?}"
    );
}

#[test]
fn out_of_reach_says_how_far() {
    let pose = Isometry3::translation(10.0, 0.0, 1.946);
    match Kr210.inverse(&pose) {
        Err(IkError::Unreachable { distance }) => {
            // Wrist centre 0.303 m back along the tool's x axis (here the base x axis).
            let wrist = Kr210::wrist_centre(&pose);
            let from_shoulder = (wrist - Point3::new(0.35, 0.0, 0.75)).norm();
            let reach = kr210_elbow().reach.1;
            assert!(
                (distance - (from_shoulder - reach)).abs() < 1e-9,
                "{distance}"
            );
        }
        other => panic!("expected Unreachable, got {other:?}"),
    }
    assert!(matches!(
        Kr210.inverse_nearest(&pose, &[0.0; 6]),
        Err(IkError::Unreachable { .. })
    ));
}

#[test]
fn reachable_only_outside_the_limits_names_the_joint() {
    // Joint 2 at 100° (limit 85°) with the arm stretched upwards.
    let pose = Kr210.forward(&[0.0, 100f64.to_radians(), 0.0, 0.0, 0.3, 0.0]);
    match Kr210.inverse(&pose) {
        Err(IkError::OutsideLimits {
            joint,
            value,
            lower,
            upper,
            ..
        }) => {
            assert!(
                !(lower..=upper).contains(&value),
                "joint {joint}: {value} in [{lower}, {upper}]"
            );
        }
        other => panic!("expected OutsideLimits, got {other:?}"),
    }
}

#[test]
fn invalid_poses_and_joints_are_typed_errors() {
    let nan = Isometry3::translation(f64::NAN, 0.0, 1.0);
    assert!(matches!(
        Kr210.inverse(&nan),
        Err(IkError::InvalidPose { .. })
    ));
    let infinite = Isometry3::translation(f64::INFINITY, 0.0, 1.0);
    assert!(matches!(
        Kr210.inverse(&infinite),
        Err(IkError::InvalidPose { .. })
    ));
    let stretched = UnitQuaternion::new_unchecked(Quaternion::new(1.1, 0.0, 0.0, 0.0));
    let skewed = Isometry3::from_parts(Translation3::new(2.0, 0.0, 1.5), stretched);
    assert!(matches!(
        Kr210.inverse(&skewed),
        Err(IkError::InvalidPose { .. })
    ));
    let nan_rotation = UnitQuaternion::new_unchecked(Quaternion::new(f64::NAN, 0.0, 0.0, 0.0));
    let pose = Isometry3::from_parts(Translation3::new(2.0, 0.0, 1.5), nan_rotation);
    assert!(matches!(
        Kr210.inverse_nearest(&pose, &[0.0; 6]),
        Err(IkError::InvalidPose { .. })
    ));
    let good = Kr210.forward(&[0.1; 6]);
    let current = [0.0, f64::NAN, 0.0, 0.0, 0.0, 0.0];
    assert!(matches!(
        Kr210.inverse_nearest(&good, &current),
        Err(IkError::InvalidJoints { .. })
    ));
    let weights = [1.0, -1.0, 1.0, 1.0, 1.0, 1.0];
    assert!(matches!(
        Kr210.inverse_nearest_weighted(&good, &[0.1; 6], &weights),
        Err(IkError::InvalidJoints { .. })
    ));
}

#[test]
fn weights_choose_among_the_solutions() {
    let source = [0.5, 0.2, -0.3, 1.0, 0.8, -0.5];
    let pose = Kr210.forward(&source);
    let solutions = Kr210.inverse(&pose).unwrap();
    let current = [0.5, 0.2, -0.3, 1.0 + 3.0, 0.8, -0.5];
    let distance = |q: &[f64; 6], w: &[f64; 6]| -> f64 {
        (0..6).map(|j| w[j] * (q[j] - current[j]).powi(2)).sum()
    };
    for weights in [
        [1.0; 6],
        [1.0, 1.0, 1.0, 0.0, 1.0, 1.0],
        [0.0, 0.0, 0.0, 1.0, 0.0, 0.0],
    ] {
        let chosen = Kr210
            .inverse_nearest_weighted(&pose, &current, &weights)
            .unwrap();
        let best = solutions
            .iter()
            .map(|q| distance(q, &weights))
            .fold(f64::INFINITY, f64::min);
        assert_eq!(distance(&chosen, &weights), best, "{weights:?}: {chosen:?}");
    }
    // Ignoring joint 4, the source is the nearest (joint 4 free to be any 2π-equivalent of it).
    let chosen = Kr210
        .inverse_nearest_weighted(&pose, &current, &[1.0, 1.0, 1.0, 0.0, 1.0, 1.0])
        .unwrap();
    let turns = (chosen[3] - source[3]) / std::f64::consts::TAU;
    assert!((turns - turns.round()).abs() < 1e-12, "{chosen:?}");
    let others = |q: &[f64; 6]| [q[0], q[1], q[2], q[4], q[5]];
    let differences = others(&chosen)
        .iter()
        .zip(others(&source))
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max);
    assert!(differences < 1e-9, "{chosen:?}");
}

#[test]
fn wrist_centre_ignores_the_wrist_joints() {
    let at_zero = Kr210::wrist_centre(&Kr210.forward(&[0.0; 6]));
    assert!((at_zero.coords - Vector3::new(1.85, 0.0, 1.946)).norm() < 1e-12);
    let a = Kr210::wrist_centre(&Kr210.forward(&[0.3, 0.2, -0.4, 1.0, 0.7, 0.5]));
    let b = Kr210::wrist_centre(&Kr210.forward(&[0.3, 0.2, -0.4, -2.0, -0.1, 3.0]));
    assert!((a - b).norm() < 1e-12);
}

/// The same solver from a runtime analysis: limits that rule out every branch name a joint.
#[test]
fn narrowed_limits_report_outside_limits() {
    let mut description = load("kr210.yaml");
    let pose = Kr210.forward(&[0.1, 0.2, -0.3, 0.4, 0.5, 0.6]);
    description.joints.to_mut()[4].limits = Some(dh_runtime::Limits {
        lower: 1.0,
        upper: 1.2,
    });
    let runtime = runtime(&description);
    match runtime.inverse(&pose) {
        Err(IkError::OutsideLimits {
            joint,
            name,
            lower,
            upper,
            ..
        }) => {
            assert_eq!(
                (joint, name.as_ref(), lower, upper),
                (5, "joint_5", 1.0, 1.2)
            );
        }
        other => panic!("expected OutsideLimits, got {other:?}"),
    }
}

/// Random poses near and far, with rotations normalised or off by rounding: every answer is a
/// finite, pose-reproducing solution set or a typed error.
#[test]
fn random_poses_never_give_nan() {
    let mut rng = dh_runtime::rng::SplitMix64::new(99);
    let (mut solved, mut refused) = (0, 0);
    for i in 0..50_000 {
        let scale = [0.5, 3.0, 1e3, 1e9][i % 4];
        let t = Translation3::new(
            rng.uniform(-scale, scale),
            rng.uniform(-scale, scale),
            rng.uniform(-scale, scale),
        );
        let q = Quaternion::new(
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
        );
        if q.norm() < 1e-3 {
            continue;
        }
        let rotation =
            UnitQuaternion::new_unchecked(q / q.norm() * (1.0 + rng.uniform(-1e-12, 1e-12)));
        let pose = Isometry3::from_parts(t, rotation);
        match Kr210.inverse(&pose) {
            Ok(solutions) => {
                assert_reproduces(&solutions, &pose, 1e-9);
                solved += 1;
            }
            Err(IkError::Unreachable { distance }) => {
                assert!(distance.is_finite() && distance >= 0.0, "{distance}");
                refused += 1;
            }
            Err(IkError::OutsideLimits { value, .. }) => {
                assert!(value.is_finite());
                refused += 1;
            }
            Err(other) => panic!("unexpected {other:?} for {pose:?}"),
        }
    }
    assert!(
        solved > 100 && refused > 100,
        "{solved} solved, {refused} refused"
    );
}

/// Joint 1 exactly at its lower limit, 1e-10 rad of joint 3 off the shoulder singularity (the
/// wrist centre where the two joint-1 solutions meet): joint 1 comes out about 1e-8 beyond the
/// limit (√(rounding)), and moving it alone onto the limit missed the pose; the joints after it
/// now follow the move. (Found by the `inverse` fuzz target.)
#[test]
fn puma_joint_1_at_its_limit_near_the_shoulder_singularity_is_solved() {
    use robots::Puma560;
    let description = load("puma560.yaml");
    let q = [
        -2.792526803190927,
        1.8371737583632965,
        -2.05627224829429,
        -0.9770035432698189,
        -1.6189869620506185,
        3.5363201628841248,
    ];
    let pose = Puma560.forward(&q);
    let solutions = Puma560.inverse(&pose).unwrap();
    assert!(!solutions.is_empty());
    for s in &solutions {
        assert!(within_limits(&description, s), "{s:?}");
        let (position, angle) = pose_error(&Puma560.forward(s), &pose);
        assert!(
            position <= 1e-10 && angle <= 1e-10,
            "{s:?}: {position:e} m, {angle:e} rad"
        );
    }
}
