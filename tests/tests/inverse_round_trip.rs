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
