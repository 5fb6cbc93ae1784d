//! The position-only inverse kinematics with the wrist held (`InversePositionKinematics`): hold
//! joints 4–6, put the tool point where forward kinematics of a random joint vector has it, solve,
//! and recover joints 1–3; every solution within the limits, on the point, with the wrist as held.
//! Generated code against the numeric chain, and the plan interpreted at run time.

mod inverse_support;

use dh_runtime::nalgebra::Point3;
use dh_runtime::rng::SplitMix64;
use dh_runtime::{Description, ForwardKinematics, IkError, InversePositionKinematics};
use inverse_support::{joint_distance, load, random_joints, runtime, within_limits};
use robots::{Kr210, Puma560, StanfordArm, Ur5};

/// What a round trip found.
#[derive(Debug, Default)]
struct Report {
    /// Worst distance of a solution's tool point from the commanded one (numeric chain), metres.
    worst_position: f64,
    /// Worst distance of the recovered joints 1–3 from the drawn ones, radians or metres.
    worst_recovery: f64,
    /// The most solutions of one point.
    most_solutions: usize,
    /// Samples next to an elbow singularity (two branches within [`NEAR_DOUBLE`] of each other),
    /// where the joints are recovered only to about the square root of rounding.
    near_double: usize,
}

/// Two branches of one point this close (joint distance) meet at a singularity: there a position
/// rounding error ε moves the joints by about √ε, so the drawn joints are recovered to 1e-6 only.
const NEAR_DOUBLE: f64 = 1e-4;

/// `samples` round trips of `arm` on `description` from `seed`; panics on the first failure.
fn round_trip<K: InversePositionKinematics>(
    arm: &K,
    description: &Description,
    samples: usize,
    seed: u64,
) -> Report {
    let chain = dh_runtime::FixedChain::<6>::new(dh_runtime::Chain::new(description)).unwrap();
    let mut rng = SplitMix64::new(seed);
    let mut report = Report::default();
    for _ in 0..samples {
        let q = random_joints(description, &mut rng);
        let wrist = [q[3], q[4], q[5]];
        let position = Point3::from(chain.forward(&q).translation.vector);
        let solutions = arm
            .inverse_position_with_wrist(&position, &wrist)
            .unwrap_or_else(|e| panic!("{}: q = {q:?}: {e}", description.name));
        let mut recovery = f64::INFINITY;
        let mut found = q;
        for s in solutions.iter() {
            assert_eq!(&s[3..], &wrist, "the wrist moved: {s:?}");
            assert!(within_limits(description, s), "outside the limits: {s:?}");
            let miss = (chain.forward(s).translation.vector - position.coords).norm();
            report.worst_position = report.worst_position.max(miss);
            if joint_distance(s, &q) < recovery {
                recovery = joint_distance(s, &q);
                found = *s;
            }
        }
        let near_double = solutions
            .iter()
            .any(|s| s != &found && joint_distance(s, &found) < NEAR_DOUBLE);
        if near_double && recovery > 1e-9 {
            report.near_double += 1;
            assert!(
                recovery <= 1e-6,
                "{}: q = {q:?}: {recovery:e}",
                description.name
            );
        } else {
            assert!(
                recovery <= 1e-9,
                "{}: q = {q:?} not recovered (nearest {recovery:e}): {solutions:?}",
                description.name
            );
            report.worst_recovery = report.worst_recovery.max(recovery);
        }
        report.most_solutions = report.most_solutions.max(solutions.len());
        let nearest = arm
            .inverse_position_nearest(&position, &q)
            .unwrap_or_else(|e| panic!("{e}"));
        // The same set, seeded by q: its nearest member is the recovered one.
        assert!(
            joint_distance(&nearest, &q) <= recovery.max(1e-9),
            "{nearest:?} vs {q:?}"
        );
    }
    assert!(
        report.worst_position <= 1e-12 && report.near_double * 1000 <= samples,
        "{}: {report:?}",
        description.name
    );
    report
}

#[test]
fn kr210_recovers_the_arm_joints_100_000() {
    let report = round_trip(&Kr210, &load("kr210.yaml"), 100_000, 11);
    eprintln!("KR210, generated: {report:?}");
    // Joint 1 turns more than a full turn: some points have 2π-equivalents.
    assert!(report.most_solutions > 4, "{report:?}");
}

#[test]
fn kr210_at_run_time_recovers_the_arm_joints() {
    let description = load("kr210.yaml");
    let report = round_trip(&runtime(&description), &description, 20_000, 12);
    eprintln!("KR210, plan at run time: {report:?}");
}

#[test]
fn puma560_recovers_the_arm_joints() {
    let report = round_trip(&Puma560, &load("puma560.yaml"), 50_000, 13);
    eprintln!("PUMA 560: {report:?}");
}

#[test]
fn stanford_arm_with_its_prismatic_third_joint_recovers_the_arm_joints() {
    let report = round_trip(&StanfordArm, &load("stanford.yaml"), 50_000, 14);
    eprintln!("Stanford arm: {report:?}");
}

#[test]
fn an_unreachable_point_says_by_how_much() {
    // The KR210 reaches about 3.2 m from its shoulder: 10 m out is some 6.5 m too far.
    let error = Kr210
        .inverse_position_with_wrist(&Point3::new(10.0, 0.0, 1.0), &[0.0, 0.3, 0.0])
        .unwrap_err();
    match error {
        IkError::Unreachable { distance } => {
            assert!(distance > 5.0 && distance < 8.0, "{distance}")
        }
        other => panic!("expected Unreachable, got {other:?}"),
    }
    let far = Kr210
        .inverse_position_with_wrist(&Point3::new(1e300, 0.0, 0.0), &[0.0; 3])
        .unwrap_err();
    assert!(matches!(far, IkError::Unreachable { .. }), "{far:?}");
}

#[test]
fn bad_input_is_a_typed_error() {
    let nan = Kr210.inverse_position_with_wrist(&Point3::new(f64::NAN, 0.0, 1.0), &[0.0; 3]);
    assert!(matches!(nan, Err(IkError::InvalidPose { .. })), "{nan:?}");
    let wrist =
        Kr210.inverse_position_with_wrist(&Point3::new(2.0, 0.0, 1.9), &[0.0, f64::INFINITY, 0.0]);
    assert!(
        matches!(wrist, Err(IkError::InvalidJoints { .. })),
        "{wrist:?}"
    );
    // Joint 5 is limited to ±125°: a held wrist beyond it is refused, with the joint named.
    let outside = Kr210.inverse_position_with_wrist(&Point3::new(2.0, 0.0, 1.9), &[0.0, 2.5, 0.0]);
    assert!(
        matches!(outside, Err(IkError::OutsideLimits { joint: 5, .. })),
        "{outside:?}"
    );
    let current = [0.0, 0.0, f64::NAN, 0.0, 0.0, 0.0];
    let seed = Kr210.inverse_position_nearest(&Point3::new(2.0, 0.0, 1.9), &current);
    assert!(
        matches!(seed, Err(IkError::InvalidJoints { .. })),
        "{seed:?}"
    );
}

#[test]
fn an_arm_of_another_family_is_not_supported() {
    // The UR5's closed form is the three-parallel-axes family: its joints 1–3 alone do not place
    // the wrist, so the call says so instead of answering.
    let q = [0.1, -0.5, 0.7, 0.2, 0.3, 0.4];
    let position = Point3::from(Ur5.forward(&q).translation.vector);
    let error = Ur5
        .inverse_position_with_wrist(&position, &[q[3], q[4], q[5]])
        .unwrap_err();
    assert!(matches!(error, IkError::NotSupported { .. }), "{error:?}");
}
