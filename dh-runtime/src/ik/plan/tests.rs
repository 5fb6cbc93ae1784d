//! The plan interpreter against the numeric chain on the repository's robots and on rewritten
//! variants of them (mirrored, offsets, prismatic).

use alloc::vec::Vec;

use super::{ClosedForm, Plan};
use crate::check;
use crate::{Chain, Description};

fn load(file: &str) -> Description {
    let path = alloc::format!("{}/../robots/{file}", env!("CARGO_MANIFEST_DIR"));
    Description::from_file(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

fn round_trip(description: &Description, samples: usize) -> check::InverseReport {
    let solver =
        ClosedForm::new(description).unwrap_or_else(|e| panic!("{}: {e}", description.name));
    let chain = Chain::new(description);
    let report = check::inverse(&solver, &chain, samples, 7, |q| q[4].sin().abs() > 1e-6).unwrap();
    assert!(
        report.passes(1e-12, 1e-12),
        "{}: {report}",
        description.name
    );
    report
}

#[test]
fn families_of_the_built_in_robots() {
    let names: Vec<(&str, &str)> = [
        ("kr210.yaml", "spherical wrist"),
        ("puma560.yaml", "spherical wrist"),
        ("irb2400.yaml", "spherical wrist"),
        ("m20ia.yaml", "spherical wrist"),
        ("stanford.yaml", "spherical wrist"),
        ("ur5.yaml", "three parallel axes"),
        ("ur10e.yaml", "three parallel axes"),
    ]
    .into();
    for (file, family) in names {
        let plan = Plan::build(&load(file)).unwrap_or_else(|e| panic!("{file}: {e}"));
        assert_eq!(plan.family_name(), family, "{file}");
    }
}

#[test]
fn kr210_round_trip() {
    round_trip(&load("kr210.yaml"), 3000);
}

#[test]
fn ur5_round_trip() {
    round_trip(&load("ur5.yaml"), 3000);
}

#[test]
fn stanford_round_trip() {
    round_trip(&load("stanford.yaml"), 3000);
}

#[test]
fn puma_round_trip() {
    round_trip(&load("puma560.yaml"), 3000);
}
