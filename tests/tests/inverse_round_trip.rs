//! Closed-form inverse kinematics round trips: joint vectors → pose → every solution, for the KR210
//! and three more ortho-parallel arms with other conventions, twist signs and offsets.

mod inverse_support;

use inverse_support::{load, round_trip, RuntimeArm};

#[test]
fn kr210_round_trip_200_000() {
    let description = load("kr210.yaml");
    let robot = RuntimeArm::new(&description);
    let report = round_trip(&robot, &description, 200_000, 1);
    eprintln!("KR210: {report:?}");
    // Joints 1, 4 and 6 turn more than a full turn: some poses must have 2π-equivalents.
    assert!(report.most_solutions > 8, "{report:?}");
}

#[test]
fn puma560_round_trip() {
    let description = load("puma560.yaml");
    let report = round_trip(&RuntimeArm::new(&description), &description, 20_000, 2);
    eprintln!("PUMA 560: {report:?}");
}

#[test]
fn irb2400_round_trip() {
    let description = load("irb2400.yaml");
    let report = round_trip(&RuntimeArm::new(&description), &description, 20_000, 3);
    eprintln!("IRB 2400: {report:?}");
}

#[test]
fn m20ia_round_trip() {
    let description = load("m20ia.yaml");
    let report = round_trip(&RuntimeArm::new(&description), &description, 20_000, 4);
    eprintln!("M-20iA: {report:?}");
}
