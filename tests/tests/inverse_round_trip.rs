//! Closed-form inverse kinematics round trips of the generated code: joint vectors → pose → every
//! solution, for the KR210 and three more ortho-parallel arms with other conventions, twist signs
//! and offsets. Forward kinematics is the generated `forward` too.

mod inverse_support;

use inverse_support::{load, round_trip, RuntimeArm};
use robots::{AbbIrb2400, FanucM20ia, Kr210, Puma560};

#[test]
fn kr210_round_trip_200_000() {
    let description = load("kr210.yaml");
    let report = round_trip(&Kr210, &description, 200_000, 1);
    eprintln!("KR210: {report:?}");
    // Joints 1, 4 and 6 turn more than a full turn: some poses must have 2π-equivalents.
    assert!(report.most_solutions > 8, "{report:?}");
}

#[test]
fn puma560_round_trip() {
    let description = load("puma560.yaml");
    let report = round_trip(&Puma560, &description, 20_000, 2);
    eprintln!("PUMA 560: {report:?}");
}

#[test]
fn irb2400_round_trip() {
    let description = load("irb2400.yaml");
    let report = round_trip(&AbbIrb2400, &description, 20_000, 3);
    eprintln!("IRB 2400: {report:?}");
}

#[test]
fn m20ia_round_trip() {
    let description = load("m20ia.yaml");
    let report = round_trip(&FanucM20ia, &description, 20_000, 4);
    eprintln!("M-20iA: {report:?}");
}

/// The solver the macro emits and the one the runtime builds from the same description agree.
#[test]
fn generated_equals_runtime_solver() {
    let description = load("kr210.yaml");
    let runtime = RuntimeArm::new(&description);
    let report = round_trip(&runtime, &description, 2_000, 5);
    assert_eq!(report.samples, 2_000);
    assert_eq!(Kr210::INVERSE_GEOMETRY, runtime.arm);
}
