//! The Jacobian against finite differences, and the numeric inverse kinematics: convergence from nearby
//! seeds on the KR210, on a 7-joint arm and on an arm with a prismatic joint; limits; typed errors.

use dh_runtime::check::random_joints;
use dh_runtime::nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion};
use dh_runtime::numeric_ik::{self, NumericIkOptions};
use dh_runtime::pose::pose_error;
use dh_runtime::rng::SplitMix64;
use dh_runtime::{Chain, FixedChain, IkError, InverseKinematics};
use dh_tests::parse;
use robots::{Iiwa14, Kr210, Puma560, StanfordArm};

fn kr210() -> Chain {
    Chain::new(&Kr210::DESCRIPTION)
}

/// An arm with a negated joint, a prismatic joint, odd twists and base and tool transforms.
const IRREGULAR: &str = "
name: irregular arm
convention: modified
base: [ { tz: 0.1 }, { rz: 30deg } ]
joints:
  - { alpha: 20deg, a: 0.1,  d: 0.3,  theta: q1 }
  - { alpha: 60deg, a: 0.2,  d: 0.05, theta: -q2 + 10deg }
  - { type: prismatic, alpha: -pi/2, a: 0.15, d: -q3 + 0.2, theta: pi/6, limits: [0.1, 0.6] }
  - { alpha: 45deg, a: 0,    d: 0.25, theta: q4 }
  - { alpha: -pi/2, a: 0.05, d: 0,    theta: q5 }
  - { alpha: pi/2,  a: 0,    d: 0.1,  theta: q6 }
tool: [ { tz: 0.1 }, { rx: 0.3 } ]
";

fn irregular() -> Chain {
    Chain::new(&parse(IRREGULAR, "IRREGULAR"))
}

/// Central differences of the tool pose: linear rows from the position, angular rows from the rotation
/// vector of R(q + h)·R(q − h)⁻¹.
fn finite_difference_jacobian(chain: &Chain, q: &[f64], h: f64) -> Vec<[f64; 6]> {
    (0..q.len())
        .map(|i| {
            let (mut plus, mut minus) = (q.to_vec(), q.to_vec());
            plus[i] += h;
            minus[i] -= h;
            let (a, b) = (
                chain.end_pose(&plus).unwrap(),
                chain.end_pose(&minus).unwrap(),
            );
            let linear = (a.translation.vector - b.translation.vector) / (2.0 * h);
            let angular = (a.rotation * b.rotation.inverse()).scaled_axis() / (2.0 * h);
            [
                linear.x, linear.y, linear.z, angular.x, angular.y, angular.z,
            ]
        })
        .collect()
}

fn assert_jacobian_matches_finite_differences(chain: &Chain, samples: usize) {
    let mut rng = SplitMix64::new(6);
    let n = chain.dof();
    for _ in 0..samples {
        let q: Vec<f64> = chain
            .description()
            .joints
            .iter()
            .map(|j| {
                let (lower, upper) = j.sample_range();
                rng.uniform(lower, upper)
            })
            .collect();
        let jacobian = chain.jacobian(&q).unwrap();
        assert_eq!(jacobian.shape(), (6, n));
        let numeric = finite_difference_jacobian(chain, &q, 1e-6);
        for (col, column) in numeric.iter().enumerate() {
            for (row, &value) in column.iter().enumerate() {
                let difference = (jacobian[(row, col)] - value).abs();
                assert!(
                    difference < 1e-7,
                    "{}: J[{row}, {col}] = {} but finite differences give {value} at q = {q:?}",
                    chain.description().name,
                    jacobian[(row, col)]
                );
            }
        }
    }
}

#[test]
fn jacobian_matches_finite_differences() {
    assert_jacobian_matches_finite_differences(&kr210(), 200);
    assert_jacobian_matches_finite_differences(&Chain::new(&Puma560::DESCRIPTION), 200);
    assert_jacobian_matches_finite_differences(&Chain::new(&Iiwa14::DESCRIPTION), 200);
    assert_jacobian_matches_finite_differences(&Chain::new(&StanfordArm::DESCRIPTION), 200);
    assert_jacobian_matches_finite_differences(&irregular(), 200);
}

#[test]
fn fixed_chain_jacobian_equals_chain_jacobian() {
    let chain = kr210();
    let fixed = FixedChain::<6>::new(chain.clone()).unwrap();
    let q = [0.3, -0.2, 0.5, 1.0, -0.7, 2.0];
    let dynamic = chain.jacobian(&q).unwrap();
    let stacked = fixed.jacobian(&q);
    assert_eq!(dynamic.as_slice(), stacked.as_slice());
}

/// Over `samples` random reachable poses (FK of random joints within limits), `inverse_nearest` from
/// a seed within `offset` per joint of the source converges within the limits, and the answer
/// reproduces the pose to the default tolerances.
///
/// `same_region(source, seed)` says whether the seed lies in the source's singularity-free region.
/// Across a singular surface (e.g. the elbow's stretched position) the sibling branch is the nearer
/// root for Gauss–Newton, and when that branch is beyond a joint limit the solver may stop with
/// `NoConvergence`; such samples must still end in a typed error or a valid solution, and must be rare.
fn assert_converges_from_nearby_seeds<const N: usize>(
    chain: &Chain,
    samples: usize,
    offset: f64,
    same_region: impl Fn(&[f64; N], &[f64; N]) -> bool,
) {
    let fixed = FixedChain::<N>::new(chain.clone()).unwrap();
    let joints = &chain.description().joints;
    let name = &chain.description().name;
    let mut rng = SplitMix64::new(42);
    let mut worst = (0.0f64, 0.0f64);
    let (mut across, mut across_failed) = (0, 0);
    for _ in 0..samples {
        let source: [f64; N] = random_joints(chain, &mut rng).unwrap();
        let mut seed = source;
        for s in seed.iter_mut() {
            *s += rng.uniform(-offset, offset);
        }
        let pose = chain.end_pose(&source).unwrap();
        let crosses = !same_region(&source, &seed);
        across += usize::from(crosses);
        let q = match fixed.inverse_nearest(&pose, &seed) {
            Ok(q) => q,
            Err(IkError::NoConvergence { residual, .. }) if crosses && residual.is_finite() => {
                across_failed += 1;
                continue;
            }
            Err(e) => panic!("{name}: from {seed:?} to {source:?}: {e}"),
        };
        let (position, orientation) = pose_error(&chain.end_pose(&q).unwrap(), &pose);
        assert!(
            position <= 1e-10 && orientation <= 1e-10,
            "{position:e} m, {orientation:e} rad"
        );
        for (value, joint) in q.iter().zip(joints.iter()) {
            assert!(
                joint.limits.is_none_or(|l| l.contains(*value, 0.0)),
                "{q:?} outside limits"
            );
        }
        worst = (worst.0.max(position), worst.1.max(orientation));
    }
    assert!(
        across_failed * 1000 <= samples,
        "{across_failed} of {samples} failed across a singularity"
    );
    println!(
        "{name}: {samples} samples, worst reproduction {:e} m, {:e} rad; {across} seeds across a \
         singular surface, {across_failed} of them without convergence",
        worst.0, worst.1
    );
}

/// Whether the 6 × 6 Jacobian's determinant has the same sign at both joint vectors.
fn same_side_of_singularities(chain: &Chain) -> impl Fn(&[f64; 6], &[f64; 6]) -> bool + '_ {
    move |a, b| {
        let det = |q: &[f64; 6]| chain.jacobian(q).unwrap().determinant();
        det(a).signum() == det(b).signum()
    }
}

#[test]
fn kr210_converges_from_seeds_within_a_tenth_of_a_radian() {
    let chain = kr210();
    assert_converges_from_nearby_seeds::<6>(
        &chain,
        20_000,
        0.1,
        same_side_of_singularities(&chain),
    );
}

#[test]
fn seven_joint_arm_converges() {
    assert_converges_from_nearby_seeds::<7>(
        &Chain::new(&Iiwa14::DESCRIPTION),
        2000,
        0.1,
        |_, _| true,
    );
}

#[test]
fn arms_with_a_prismatic_joint_converge() {
    let stanford = Chain::new(&StanfordArm::DESCRIPTION);
    assert_converges_from_nearby_seeds::<6>(
        &stanford,
        2000,
        0.1,
        same_side_of_singularities(&stanford),
    );
    let irregular = irregular();
    assert_converges_from_nearby_seeds::<6>(
        &irregular,
        2000,
        0.1,
        same_side_of_singularities(&irregular),
    );
}

#[test]
fn five_joint_arm_reaches_its_own_poses() {
    // Fewer than six joints: the 6 × 6 damped system still gives the least-squares step, and poses
    // the arm can reach are reached exactly.
    let five = IRREGULAR.replace("  - { alpha: pi/2,  a: 0,    d: 0.1,  theta: q6 }\n", "");
    let chain = Chain::new(&parse(&five, "five joints"));
    assert_eq!(chain.dof(), 5);
    // No determinant to compare sides of a singular surface by: treat every source near one
    // (smallest singular value below 0.05) as possibly across.
    let regular =
        |q: &[f64; 5], _: &[f64; 5]| chain.jacobian(q).unwrap().singular_values().min() > 0.05;
    assert_converges_from_nearby_seeds::<5>(&chain, 2000, 0.1, regular);
}

#[test]
fn dynamic_and_fixed_solvers_agree() {
    let chain = kr210();
    let fixed = FixedChain::<6>::new(chain.clone()).unwrap();
    let source = [0.5, 0.2, -0.4, 1.2, 0.8, -2.0];
    let seed = [0.45, 0.25, -0.35, 1.1, 0.85, -1.9];
    let pose = chain.end_pose(&source).unwrap();
    let dynamic = chain
        .inverse_numeric(&pose, &seed, &NumericIkOptions::DEFAULT)
        .unwrap();
    let stacked = fixed.inverse_nearest(&pose, &seed).unwrap();
    assert_eq!(&dynamic[..], &stacked[..]);
}

#[test]
fn solutions_respect_limits_when_the_seed_lies_outside() {
    let chain = kr210();
    let fixed = FixedChain::<6>::new(chain.clone()).unwrap();
    let upper_q2 = 85f64.to_radians();
    let source = [0.2, upper_q2 - 0.05, -0.5, 0.3, 0.6, 0.1];
    let pose = chain.end_pose(&source).unwrap();
    let seed = [0.25, upper_q2 + 0.3, -0.45, 0.35, 0.5, 0.15];
    let q = fixed.inverse_nearest(&pose, &seed).unwrap();
    assert!(q[1] <= upper_q2);
    assert!(pose_error(&chain.end_pose(&q).unwrap(), &pose).0 <= 1e-10);
}

#[test]
fn inverse_finds_distinct_solutions_deterministically() {
    let chain = kr210();
    let fixed = FixedChain::<6>::new(chain.clone()).unwrap();
    let source = [0.3, 0.1, -0.2, 0.4, 0.9, -0.5];
    let pose = chain.end_pose(&source).unwrap();
    let solutions = fixed.inverse(&pose).unwrap();
    assert!(solutions.len() >= 2, "{solutions:?}");
    for (i, a) in solutions.iter().enumerate() {
        let (position, orientation) = pose_error(&chain.end_pose(a).unwrap(), &pose);
        assert!(position <= 1e-10 && orientation <= 1e-10);
        for b in &solutions[..i] {
            let gap = a
                .iter()
                .zip(b.iter())
                .map(|(x, y)| (x - y).abs())
                .fold(0.0, f64::max);
            assert!(gap > 1e-6, "duplicate solutions {a:?} and {b:?}");
        }
    }
    let again = fixed.inverse(&pose).unwrap();
    assert_eq!(
        &*solutions, &*again,
        "same pose, same solutions, same order"
    );
}

#[test]
fn bad_inputs_give_typed_errors_never_nan() {
    let chain = kr210();
    let fixed = FixedChain::<6>::new(chain.clone()).unwrap();
    let good = chain.end_pose(&[0.0; 6]).unwrap();

    let not_finite = Isometry3::from_parts(Translation3::new(f64::NAN, 0.0, 1.0), good.rotation);
    assert!(matches!(
        fixed.inverse_nearest(&not_finite, &[0.0; 6]),
        Err(IkError::InvalidPose { .. })
    ));
    assert!(matches!(
        fixed.inverse(&not_finite),
        Err(IkError::InvalidPose { .. })
    ));

    let stretched = UnitQuaternion::new_unchecked(Quaternion::new(1.5, 0.0, 0.0, 0.0));
    let skewed = Isometry3::from_parts(good.translation, stretched);
    assert!(matches!(
        fixed.inverse_nearest(&skewed, &[0.0; 6]),
        Err(IkError::InvalidPose { .. })
    ));

    let seed = [0.0, f64::INFINITY, 0.0, 0.0, 0.0, 0.0];
    assert!(matches!(
        fixed.inverse_nearest(&good, &seed),
        Err(IkError::InvalidJoints { .. })
    ));

    let far = Isometry3::from_parts(Translation3::new(10.0, 0.0, 1.0), good.rotation);
    match fixed.inverse_nearest(&far, &[0.0; 6]) {
        Err(IkError::NoConvergence { residual, .. }) => {
            assert!(residual.is_finite() && residual > 5.0)
        }
        other => panic!("expected NoConvergence, got {other:?}"),
    }
    assert!(matches!(
        fixed.inverse(&far),
        Err(IkError::NoConvergence { .. })
    ));

    let wrong_n = numeric_ik::inverse_nearest(&chain, &good, &[0.0; 5], &NumericIkOptions::DEFAULT);
    assert!(matches!(wrong_n, Err(IkError::InvalidJoints { .. })));
    assert!(matches!(
        numeric_ik::inverse::<7>(&chain, &good, &NumericIkOptions::DEFAULT),
        Err(IkError::InvalidJoints { .. })
    ));
}

#[test]
fn orientation_weight_trades_accuracy_when_tolerances_are_loose() {
    // With a coarse orientation tolerance the solver stops earlier but still meets both tolerances.
    let chain = kr210();
    let options = NumericIkOptions {
        position_tolerance: 1e-4,
        orientation_tolerance: 1e-3,
        orientation_weight: 0.5,
        ..NumericIkOptions::DEFAULT
    };
    let fixed = FixedChain::<6>::new(chain.clone())
        .unwrap()
        .with_options(options);
    let source = [1.0, 0.3, -0.6, -1.0, 0.4, 0.7];
    let pose = chain.end_pose(&source).unwrap();
    let q = fixed
        .inverse_nearest(&pose, &[0.9, 0.4, -0.5, -0.9, 0.5, 0.6])
        .unwrap();
    let (position, orientation) = pose_error(&chain.end_pose(&q).unwrap(), &pose);
    assert!(position <= 1e-4 && orientation <= 1e-3);
}
