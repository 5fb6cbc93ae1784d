//! Closed-form inverse kinematics round trips of the generated code: joint vectors → pose → every
//! solution, for the KR210 and three more ortho-parallel arms with other conventions, twist signs
//! and offsets. Forward kinematics is the generated `forward` too.

mod inverse_support;

use inverse_support::{load, round_trip, runtime};
use robots::{AbbIrb2400, FanucM20ia, Kr210, Puma560, StanfordArm, Ur10e, Ur5};

#[test]
fn kr210_round_trip_100_000() {
    let description = load("kr210.yaml");
    let report = round_trip(&Kr210, &description, 100_000, 1);
    eprintln!("KR210: {report:?}");
    // Joints 1, 4 and 6 turn more than a full turn: some poses must have 2π-equivalents.
    assert!(report.most_solutions > 8, "{report:?}");
}

#[test]
fn puma560_round_trip() {
    let description = load("puma560.yaml");
    let report = round_trip(&Puma560, &description, 100_000, 2);
    eprintln!("PUMA 560: {report:?}");
}

#[test]
fn irb2400_round_trip() {
    let description = load("irb2400.yaml");
    let report = round_trip(&AbbIrb2400, &description, 100_000, 3);
    eprintln!("IRB 2400: {report:?}");
}

#[test]
fn m20ia_round_trip() {
    let description = load("m20ia.yaml");
    let report = round_trip(&FanucM20ia, &description, 100_000, 4);
    eprintln!("M-20iA: {report:?}");
}

#[test]
fn ur5_round_trip_100_000() {
    let description = load("ur5.yaml");
    let report = round_trip(&Ur5, &description, 100_000, 8);
    eprintln!("UR5: {report:?}");
    // ±360° on every joint: 2 equivalents each.
    assert!(report.most_solutions > 64, "{report:?}");
}

#[test]
fn ur10e_round_trip() {
    let description = load("ur10e.yaml");
    let report = round_trip(&Ur10e, &description, 20_000, 9);
    eprintln!("UR10e: {report:?}");
}

#[test]
fn stanford_round_trip_100_000() {
    let description = load("stanford.yaml");
    let report = round_trip(&StanfordArm, &description, 100_000, 10);
    eprintln!("Stanford: {report:?}");
}

/// The plan the macro emitted is the plan the runtime builds from the same description, and the
/// interpreter run at run time round-trips like the emitted code.
#[test]
fn emitted_plan_equals_the_runtime_plan() {
    let description = load("kr210.yaml");
    let runtime = runtime(&description);
    assert_eq!(&Kr210::IK_PLAN, runtime.plan());
    assert_eq!(
        &Ur5::IK_PLAN,
        inverse_support::runtime(&load("ur5.yaml")).plan()
    );
    let report = round_trip(&runtime, &description, 2_000, 5);
    assert_eq!(report.samples, 2_000);
}

/// The closed form does not care how the table is written: a base transform, a tool offset off
/// the last axis with a tilt, joints counted the other way (sign −1) and shifted offsets.
#[test]
fn base_tool_signs_and_offsets_are_absorbed() {
    use dh_runtime::Elementary::{Rx, Ry, Rz, Tx, Ty, Tz};
    let mut description = load("kr210.yaml");
    description.base = vec![Tz(0.5), Rz(0.7), Rx(0.2)].into();
    description.tool = vec![Tx(0.1), Ty(-0.05), Tz(0.2), Ry(0.3)].into();
    for (i, joint) in description.joints.to_mut().iter_mut().enumerate() {
        if i % 2 == 1 {
            joint.sign = -1.0;
            joint.theta += 0.3;
            if let Some(limits) = joint.limits.as_mut() {
                (limits.lower, limits.upper) = (-limits.upper, -limits.lower);
            }
        }
    }
    let report = round_trip(&runtime(&description), &description, 5_000, 6);
    eprintln!("KR210 rewritten: {report:?}");
}

/// Twists of the opposite sign (the mirror-image arm) are solved just the same.
#[test]
fn twist_signs_flipped_arm_round_trip() {
    let mut description = load("m20ia.yaml");
    // Flip every twist's sign: a different (mirror-image) arm of the same class.
    for joint in description.joints.to_mut().iter_mut() {
        joint.alpha = -joint.alpha;
    }
    let report = round_trip(&runtime(&description), &description, 5_000, 7);
    eprintln!("M-20iA mirrored: {report:?}");
}

/// A rotation whose quaternion is off unit by up to what `validate` accepts (1e-9): the closed
/// forms solve for its normalised rotation, so every solution reproduces the pose to rounding
/// (read as unit, the rotation matrix is off orthonormal by twice the deviation, and the tool's
/// length turned that into misses of 4e-10 m: a Panda fuzz input), and the source is as near
/// as from the unit quaternion; for every built-in closed-form robot, a 7-joint arm at the
/// source's own free parameter.
#[test]
fn every_closed_form_solves_a_quaternion_off_unit_within_the_accepted_tolerance() {
    use dh_runtime::nalgebra::{Isometry3, UnitQuaternion};
    use dh_runtime::pose::ROTATION_TOLERANCE;
    use dh_runtime::IkMode;
    let mut rng = dh_runtime::rng::SplitMix64::new(4_210);
    for robot in robots::registry::builtin() {
        let description = robot.description();
        if description.ik != IkMode::Closed {
            continue;
        }
        for i in 0..2_000 {
            let q: Vec<f64> = description
                .joints
                .iter()
                .map(|joint| {
                    let limits = joint.limits.expect("built-in closed forms have limits");
                    rng.uniform(limits.lower, limits.upper)
                })
                .collect();
            let exact = robot.forward(&q).unwrap();
            let off = [-0.99, 0.99, rng.uniform(-0.99, 0.99)][i % 3] * ROTATION_TOLERANCE;
            let pose = Isometry3::from_parts(
                exact.translation,
                UnitQuaternion::new_unchecked(exact.rotation.into_inner() * (1.0 + off)),
            );
            // The source's distance to the nearest solution of `pose` (near a singularity the
            // pose fixes some joints only to rounding over its conditioning, either way).
            let nearest = |pose: &Isometry3<f64>| {
                let solutions = match robot.free_of(&q) {
                    Some(free) => robot.inverse_at(pose, free),
                    None => robot.inverse(pose),
                }
                .unwrap_or_else(|e| panic!("{} {q:?}: {e}", robot.name()));
                let mut nearest = f64::INFINITY;
                for solution in &solutions {
                    let reached = robot.forward(solution).unwrap();
                    let (position, angle) = dh_runtime::pose::pose_error(&reached, pose);
                    assert!(
                        position < 1e-12 && angle < 1e-12,
                        "{} {q:?} off unit by {off:e} -> {solution:?}: {position:e} m, {angle:e} rad",
                        robot.name()
                    );
                    let distance = q
                        .iter()
                        .zip(solution)
                        .map(|(a, b)| (a - b).abs())
                        .fold(0.0, f64::max);
                    nearest = nearest.min(distance);
                }
                nearest
            };
            let (off_unit, unit) = (nearest(&pose), nearest(&exact));
            assert!(
                off_unit <= unit.max(1e-10) * 10.0,
                "{} {q:?} off unit by {off:e}: the source {off_unit:e} away ({unit:e} from unit)",
                robot.name()
            );
        }
    }
}
