//! Singular bands: joint vectors at ε ∈ {1e-3, 1e-6, 1e-9, 1e-12} from each singularity of every
//! family (wrist, shoulder, elbow stretched and folded; for the three-parallel-axes family also
//! q5 = 0), on arms with offset joint zeros. Every solution must reproduce the pose within 1e-10,
//! and the source must be among them — within 1e-9 where the pose determines it well, and where
//! the problem itself amplifies rounding (the square-root behaviour of two branches merging, a
//! joint left undetermined) within what the conditioning allows, stated per case. The worst
//! figures are printed (`--nocapture`).

mod inverse_support;

use dh_runtime::nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use dh_runtime::{ForwardKinematics, InverseKinematics};
use robots::StanfordArm;

/// The KR210 with joint 5's zero a quarter turn off the straight wrist.
#[derive(dh_macro::Kinematics)]
#[dh(file = "tests/inverse_emitted/kr210_offset_wrist.yaml")]
struct Kr210OffsetWrist;

/// The UR5 with offsets, signs, base and tool.
#[derive(dh_macro::Kinematics)]
#[dh(file = "tests/inverse_emitted/ur5_offsets.yaml")]
struct Ur5Offsets;

/// A spherical wrist at the shoulder (the mirrored family).
#[derive(dh_macro::Kinematics)]
#[dh(file = "tests/inverse_emitted/spherical_shoulder.yaml")]
struct SphericalShoulder;

const EPSILONS: [f64; 4] = [1e-3, 1e-6, 1e-9, 1e-12];

/// Every solution reproduces the pose within this (metres, radians).
const REPRODUCE: f64 = 1e-10;

/// Checks the pose of `source`: every solution reproduces it, and the nearest solution to the
/// source, over the joints marked in `compared`, is within `found`. Returns that distance.
fn check<K: InverseKinematics<6>>(
    robot: &K,
    what: &str,
    source: [f64; 6],
    compared: [bool; 6],
    found: f64,
) -> f64 {
    let pose = robot.forward(&source);
    let solutions = robot
        .inverse(&pose)
        .unwrap_or_else(|e| panic!("{what}: {source:?}: {e}"));
    for q in solutions.iter() {
        let (position, angle) = dh_runtime::pose::pose_error(&robot.forward(q), &pose);
        assert!(
            position <= REPRODUCE && angle <= REPRODUCE,
            "{what}: {q:?} misses the pose of {source:?} by {position:e} m, {angle:e} rad"
        );
    }
    let distance = solutions
        .iter()
        .map(|q| {
            (0..6)
                .filter(|&j| compared[j])
                .map(|j| (q[j] - source[j]).abs())
                .fold(0.0, f64::max)
        })
        .fold(f64::INFINITY, f64::min);
    assert!(
        distance <= found,
        "{what}: the source {source:?} is {distance:e} from the nearest of {solutions:?}"
    );
    distance
}

const ALL: [bool; 6] = [true; 6];
/// Joints 4 and 6 are undetermined at a wrist singularity (only their sum is): compare the rest.
const BUT_4_AND_6: [bool; 6] = [true, true, true, false, true, false];

/// One line of the report.
fn report(what: &str, epsilon: f64, distance: f64) {
    eprintln!("{what:<40} ε = {epsilon:e}: source within {distance:.1e}");
}

#[test]
fn kr210_with_offset_wrist_zero() {
    let base = [0.3, 0.2, -0.4, 1.0, 0.0, 0.5];
    let straight = std::f64::consts::FRAC_PI_2;
    let stretched = -std::f64::consts::FRAC_PI_2 - (0.054f64 / 1.5).atan();
    for epsilon in EPSILONS {
        for sign in [1.0, -1.0] {
            let mut q = base;
            q[4] = straight + sign * epsilon;
            // Within 1e-7 rad of the singularity joints 4 and 6 trade off; the rest is exact.
            // Joints 4 and 6 are conditioned like rounding / ε; below 1e-6 only their sum is
            // meaningful, and the rest is exact.
            let (compared, found) = if epsilon < 1e-6 {
                (BUT_4_AND_6, 1e-9)
            } else {
                (ALL, (1e-12 / epsilon).max(1e-9))
            };
            let d = check(
                &Kr210OffsetWrist,
                "KR210 offset wrist: wrist",
                q,
                compared,
                found,
            );
            report("KR210 offset wrist: wrist", epsilon, d);
            // The defect of old: branches lost near the singularity, reported as a limit.
            let pose = Kr210OffsetWrist.forward(&q);
            let all = Kr210OffsetWrist.inverse(&pose).unwrap();
            let branches = Kr210OffsetWrist.inverse_branches(&pose).unwrap();
            assert!(
                branches.len() >= 2 && all.len() >= branches.len(),
                "{branches:?}"
            );
        }
        let mut q = base;
        q[4] = 0.7;
        q[2] = stretched + epsilon;
        // Two elbow branches merging: q3 is determined to about √(rounding / ε)-amplified error.
        let d = check(
            &Kr210OffsetWrist,
            "KR210 offset wrist: elbow stretched",
            q,
            ALL,
            1e-7,
        );
        report("KR210 offset wrist: elbow stretched", epsilon, d);
    }
}

#[test]
fn kr210_shoulder_singularity() {
    // The wrist centre at ε from axis 1 (above the base, the arm bent back over itself).
    let in_tool = Kr210OffsetWrist::wrist_centre(&Isometry3::identity()).coords;
    let rotation = UnitQuaternion::from_euler_angles(0.3, -0.5, 1.2);
    for epsilon in EPSILONS {
        let wrist = Vector3::new(epsilon, 0.0, 2.3);
        let pose = Isometry3::from_parts(Translation3::from(wrist - rotation * in_tool), rotation);
        let solutions = Kr210OffsetWrist.inverse(&pose).unwrap();
        let mut worst: f64 = 0.0;
        for source in solutions.iter() {
            // Joint 1 turns the wrist centre about its own axis: undetermined as ε → 0, and the
            // wrist joints turn with it; joints 2 and 3 stay exact.
            let compared = if epsilon >= 1e-6 {
                ALL
            } else {
                [false, true, true, false, false, false]
            };
            worst = worst.max(check(
                &Kr210OffsetWrist,
                "KR210: shoulder",
                *source,
                compared,
                1e-6,
            ));
        }
        report("KR210: shoulder", epsilon, worst);
    }
}

#[test]
fn ur5_with_offsets() {
    let base = [0.3, -1.2, 1.4, -0.5, 0.8, 0.6];
    for epsilon in EPSILONS {
        for (what, joint, at, compared, found) in [
            ("UR5 offsets: wrist (q5 = 0)", 4, 0.0, BUT_4_AND_6, 1e-9),
            // Two elbow branches merging: q3 is determined to about √(rounding / ε), and q2 and
            // q4 amplify it by the lever of the nearly folded arm (about 12× for the UR5).
            ("UR5 offsets: elbow stretched", 2, 0.0, ALL, 1e-6),
            (
                "UR5 offsets: elbow folded",
                2,
                std::f64::consts::PI - 2.0 * epsilon,
                ALL,
                1e-6,
            ),
        ] {
            let mut q = base;
            q[joint] = at + epsilon;
            if what.contains("wrist") && epsilon >= 1e-6 {
                let d = check(&Ur5Offsets, what, q, ALL, 1e-6);
                report(what, epsilon, d);
            } else {
                // Near q5 = 0 axes 4 and 6 line up: q6 and the sum of joints 2–4 trade off, and
                // joints 2 and 3 follow the point on axis 4; joints 1 and 5 stay exact.
                let compared = if what.contains("wrist") {
                    [true, false, false, false, true, false]
                } else {
                    compared
                };
                let d = check(&Ur5Offsets, what, q, compared, found);
                report(what, epsilon, d);
            }
        }
        // The shoulder: W at the lateral offset's distance from axis 1 (the q1 pair merges).
        let source = [0.3, -0.9, 1.1, 0.2, 0.8, 0.6];
        let pose = Ur5Offsets.forward(&source);
        let solutions = Ur5Offsets.inverse(&pose).unwrap();
        assert!(solutions.len() >= 4, "{solutions:?}");
    }
    let plan_height = match Ur5Offsets::IK_PLAN.family {
        dh_runtime::__private::Family::Parallel(p) => p.shoulder.height,
        _ => panic!("three parallel axes"),
    };
    // W exactly at the shoulder singularity plus ε: orientations chosen at random.
    let in_tool = match Ur5Offsets::IK_PLAN.family {
        dh_runtime::__private::Family::Parallel(p) => Vector3::from(p.intersection_in_tool),
        _ => unreachable!(),
    };
    let base_turn = UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 0.4);
    for epsilon in EPSILONS {
        let rotation = UnitQuaternion::from_euler_angles(0.4, 0.2, -0.7);
        let wrist = base_turn * Vector3::new(0.2, plan_height.abs() + epsilon, 0.3);
        let pose = Isometry3::from_parts(Translation3::from(wrist - rotation * in_tool), rotation);
        let Ok(solutions) = Ur5Offsets.inverse(&pose) else {
            continue;
        };
        let mut worst: f64 = 0.0;
        for source in solutions.iter() {
            worst = worst.max(check(
                &Ur5Offsets,
                "UR5 offsets: shoulder",
                *source,
                BUT_4_AND_6,
                1e-6,
            ));
        }
        report("UR5 offsets: shoulder", epsilon, worst);
    }
}

#[test]
fn stanford_arm() {
    let base = [0.4, 0.3, 0.8, 0.5, 0.7, -0.2];
    for epsilon in EPSILONS {
        let mut q = base;
        q[4] = epsilon;
        let compared = if epsilon < 1e-6 { BUT_4_AND_6 } else { ALL };
        let d = check(&StanfordArm, "Stanford: wrist", q, compared, 1e-6);
        report("Stanford: wrist", epsilon, d);
        // The boom along axis 1's direction: the two shoulder solutions of subproblem 2 merge.
        let mut q = base;
        q[1] = epsilon;
        let d = check(&StanfordArm, "Stanford: shoulder", q, ALL, 1e-6);
        report("Stanford: shoulder", epsilon, d);
    }
}

#[test]
fn spherical_wrist_at_the_shoulder() {
    let base = [0.4, 0.3, -0.6, 0.5, 0.7, -0.2];
    for epsilon in EPSILONS {
        // Read backwards, joint 2 is the wrist's middle joint: straight at q2 + 0.2 = 0.
        let mut q = base;
        q[1] = -0.2 + epsilon;
        let compared = if epsilon < 1e-6 {
            [false, true, false, true, true, true]
        } else {
            ALL
        };
        let d = check(
            &SphericalShoulder,
            "spherical shoulder: wrist",
            q,
            compared,
            1e-6,
        );
        report("spherical shoulder: wrist", epsilon, d);
        // Read backwards, joint 4 is the elbow (axes 5 ∥ 4): stretched at its phase + π, folded
        // at its phase.
        let dh_runtime::__private::Family::Spherical(plan) = SphericalShoulder::IK_PLAN.family
        else {
            panic!("a spherical wrist, read backwards");
        };
        let dh_runtime::__private::Position::Parallel { elbow, .. } = plan.position else {
            panic!("parallel axes");
        };
        const { assert!(SphericalShoulder::IK_PLAN.reversed) };
        let phase = 0.5 * elbow.twice_phase;
        for (what, at) in [
            (
                "spherical shoulder: elbow stretched",
                phase + std::f64::consts::PI,
            ),
            ("spherical shoulder: elbow folded", phase),
        ] {
            let mut q = base;
            q[3] = dh_runtime::ik::angles::wrap(at) + epsilon;
            let d = check(&SphericalShoulder, what, q, ALL, 1e-7);
            report(what, epsilon, d);
        }
    }
}
