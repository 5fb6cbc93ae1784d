//! The fixed-size numeric solver, the forward check and the chain's forward kinematics allocate
//! nothing once the chain is built. A counting global allocator sees every allocation of this test
//! binary, which therefore holds a single test.

mod counting_allocator;

use counting_allocator::allocations_during;
use dh_runtime::numeric_ik::{self, NumericIkOptions};
use dh_runtime::{check, Chain, FixedChain, ForwardKinematics, InverseKinematics};
use robots::Kr210;

#[test]
fn solvers_and_checks_do_not_allocate() {
    let chain = Chain::new(&Kr210::DESCRIPTION);
    let fixed = FixedChain::<6>::new(chain.clone()).unwrap();
    let source = [0.4, 0.2, -0.3, 1.0, 0.7, -0.5];
    let seed = [0.35, 0.25, -0.25, 1.05, 0.65, -0.45];
    let pose = fixed.forward(&source);

    let mut answers = Vec::with_capacity(4);
    let count = allocations_during(|| {
        answers.push(fixed.inverse_nearest(&pose, &seed).map(|q| q[0]));
        answers.push(
            numeric_ik::inverse_nearest(&chain, &pose, &seed, &NumericIkOptions::DEFAULT)
                .map(|q| q[0]),
        );
        answers.push(fixed.inverse(&pose).map(|s| s.len() as f64));
        let report = check::forward(&fixed, &chain, 1000, 3).unwrap();
        answers.push(Ok(report.worst_position));
        std::hint::black_box(fixed.jacobian(&source));
        std::hint::black_box(chain.end_pose(&source).unwrap());
    });
    assert_eq!(count, 0, "allocations in the solver or the check");
    assert!(answers.iter().all(|a| a.is_ok()), "{answers:?}");
}
