//! Singular bands: joint vectors at ε ∈ {1e-3, 1e-6, 1e-9, 1e-12} from each singularity of every
//! family (wrist, shoulder, elbow stretched and folded; for the three-parallel-axes family also
//! q5 = 0 exactly, the shoulder singularity and the UR5 upright), on arms with offset joint
//! zeros. Every solution must reproduce the pose within 1e-10, and the source must be among them
//! — within 1e-9 where the pose determines it well, and where the problem itself amplifies
//! rounding (the square-root behaviour of two branches merging, [`elbow_band`]; a joint left
//! undetermined) within what the conditioning allows, stated per case. The worst figures are
//! printed (`--nocapture`).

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
        let d = check(
            &Kr210OffsetWrist,
            "KR210 offset wrist: elbow stretched",
            q,
            ALL,
            elbow_band(epsilon),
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
            (
                "UR5 offsets: elbow stretched",
                2,
                0.0,
                ALL,
                elbow_band(epsilon),
            ),
            (
                "UR5 offsets: elbow folded",
                2,
                std::f64::consts::PI - 2.0 * epsilon,
                ALL,
                elbow_band(epsilon),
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
    }
    // Exactly at q5 = 0 joint 6 is free: joints 1 and 5 are the source's, and whatever q6 is
    // chosen, every solution reproduces the pose (`check`).
    for q6 in [0.6, -2.9] {
        let mut q = base;
        q[4] = 0.0;
        q[5] = q6;
        let compared = [true, false, false, false, true, false];
        let d = check(
            &Ur5Offsets,
            "UR5 offsets: wrist (q5 = 0)",
            q,
            compared,
            1e-9,
        );
        report("UR5 offsets: wrist (q5 = 0)", 0.0, d);
    }
    // The shoulder singularity: W over the lateral offset (the q1 pair of subproblem 4 merges).
    let at = shoulder_singular(
        &Ur5Offsets,
        &Ur5Offsets::IK_PLAN,
        [0.0, -0.9, 1.1, 0.2, 0.8, 0.6],
    );
    for epsilon in EPSILONS {
        for sign in [1.0, -1.0] {
            let mut q = at;
            q[0] = 0.3;
            q[1] += sign * epsilon;
            // Subproblem 4 at its double root: q1 to √(rounding), the rest following it.
            let d = check(
                &Ur5Offsets,
                "UR5 offsets: shoulder",
                q,
                ALL,
                elbow_band(epsilon),
            );
            report("UR5 offsets: shoulder", epsilon, d);
        }
    }
}

/// The shoulder singularity with the wrist and the elbow near theirs (the fuzzer's
/// `ur5_near_stretched_elbow_near_the_wrist_singularity_unreachable_*`): joint 1 carries
/// √(rounding) of error, joints 5 and 6 that error over sin q5 (joint 6 all but free), and the
/// stretched elbow's point comes out beyond the reach by up to some 8e-4 m; the solver must still
/// find the pose (a clamped, polished branch). Near three singularities at once the solutions
/// spread along the directions the pose hardly fixes: only joint 1 is compared with the source.
#[test]
fn ur_shoulder_wrist_and_elbow_at_once() {
    shoulder_wrist_and_elbow(&robots::Ur5, &robots::Ur5::IK_PLAN, "UR5");
    shoulder_wrist_and_elbow(&robots::Ur10e, &robots::Ur10e::IK_PLAN, "UR10e");
}

fn shoulder_wrist_and_elbow<K: InverseKinematics<6>>(
    robot: &K,
    plan: &dh_runtime::__private::Plan,
    name: &str,
) {
    let what = format!("{name}: shoulder, wrist and elbow");
    let mut worst: f64 = 0.0;
    for (elbow, wrist) in [
        (1e-4, 1.9e-4),
        (1e-4, 1e-5),
        (1e-5, 1e-3),
        (1e-6, 1e-6),
        (1e-8, 1e-7),
        (1e-3, 1e-8),
        (3e-4, 1e-4),
    ] {
        for sign in [1.0, -1.0] {
            let source = [0.0, -1.69, sign * elbow, -0.02, sign * wrist, 0.0];
            let at = shoulder_singular(robot, plan, source);
            for epsilon in [1e-8, -1e-8, 1e-12, 0.0] {
                let mut q = at;
                q[0] = -0.02;
                q[1] += epsilon;
                let compared = [true, false, false, false, false, false];
                worst = worst.max(check(robot, &what, q, compared, 1e-6));
            }
        }
    }
    report(&what, 0.0, worst);
}

/// Where two branches merge (elbow stretched or folded, subproblem 4 at its double root), the
/// pose determines the merging joint to about rounding / ε, and no better than √(rounding)
/// times the arm's lever (about 1e-7 rad for the UR5 at ε = 1e-12): the bound on how far the
/// nearest solution may lie from the source, from 1e-9 (well off the singularity) to 1e-6.
fn elbow_band(epsilon: f64) -> f64 {
    (1e-14 / epsilon).clamp(1e-9, 1e-6)
}

/// `q` with joint 2 moved (joint 1 at 0) until W, where axes 5 and 6 meet, lies over the
/// shoulder's lateral offset: `(ω1 × n) · (W − p1) = 0` (the q1 pair merges), by bisection.
fn shoulder_singular<K: ForwardKinematics<6>>(
    robot: &K,
    plan: &dh_runtime::__private::Plan,
    mut q: [f64; 6],
) -> [f64; 6] {
    let dh_runtime::__private::Family::Parallel(plan) = &plan.family else {
        panic!("three parallel axes");
    };
    let in_tool = Vector3::from(plan.intersection_in_tool);
    let (cross, point) = (
        Vector3::from(plan.shoulder.cross),
        Vector3::from(plan.shoulder.point),
    );
    let across = |q2: f64| {
        let mut moved = q;
        moved[1] = q2;
        let w = robot.forward(&moved) * dh_runtime::nalgebra::Point3::from(in_tool);
        cross.dot(&(w.coords - point))
    };
    // The sign change nearest joint 2's value on a scan of its turn, then bisection.
    let step = std::f64::consts::TAU / 64.0;
    let low = (0..64)
        .map(|k| -std::f64::consts::PI + step * k as f64)
        .filter(|&v| across(v).signum() != across(v + step).signum())
        .min_by(|a, b| (a - q[1]).abs().total_cmp(&(b - q[1]).abs()))
        .expect("W crosses the plane of the shoulder's offset");
    let (mut low, mut high) = (low, low + step);
    for _ in 0..200 {
        let middle = 0.5 * (low + high);
        if across(middle).signum() == across(low).signum() {
            low = middle;
        } else {
            high = middle;
        }
    }
    q[1] = 0.5 * (low + high);
    q
}

#[test]
fn ur5_upright() {
    // Axes 2, 3, 4 straight up and q5 = 0 (axes 4 and 6 in line): the elbow is stretched, so
    // only the source's q6 puts the point on axis 4 in reach; a solver that keeps q6 at its seed
    // finds the pose unreachable.
    use std::f64::consts::{FRAC_PI_2, PI};
    for q6 in [0.0, 1.0, -2.5] {
        let q = [0.0, -FRAC_PI_2, 0.0, -FRAC_PI_2, 0.0, q6];
        let d = check(&robots::Ur5, "UR5: upright", q, ALL, 1e-6);
        report("UR5: upright", 0.0, d);
        // The same pose on the arm with offsets, a base turn and a tilted tool.
        let q = [0.0, 0.0, 0.0, -PI, 0.0, q6];
        let d = check(&Ur5Offsets, "UR5 offsets: upright", q, ALL, 1e-6);
        report("UR5 offsets: upright", 0.0, d);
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
            let d = check(&SphericalShoulder, what, q, ALL, elbow_band(epsilon));
            report(what, epsilon, d);
        }
    }
}
