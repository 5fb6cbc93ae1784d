//! The generated Jacobians and the velocity kinematics on top of them allocate nothing: jacobian,
//! jacobian_tool, forward_with_jacobian, the decomposition, manipulability, singular values and the
//! damped joint velocity, at a regular and at a singular configuration, for 6 and 7 joints, and the
//! typed errors. A counting global allocator sees every allocation of this test binary, which
//! therefore holds a single test.

mod counting_allocator;

use counting_allocator::allocations_during;
use dh_runtime::nalgebra::Vector6;
use dh_runtime::velocity::Damping;
use dh_runtime::{FixedChain, Jacobian};
use robots::{Iiwa14, Kr210};

#[test]
fn velocity_kinematics_do_not_allocate() {
    let twist = Vector6::new(0.1, -0.2, 0.3, 0.5, -0.4, 0.2);
    let regular = [0.4, 0.2, -0.3, 1.0, 0.7, -0.5];
    let singular = [0.4, 0.2, -0.3, 1.0, 0.0, -0.5];
    let redundant = [0.4, 0.2, -0.3, 1.0, 0.7, -0.5, 0.3];
    let fixed = FixedChain::<6>::from_description(&Kr210::DESCRIPTION).unwrap();
    let mut finite = true;
    let allocations = allocations_during(|| {
        for q in [regular, singular] {
            std::hint::black_box(Kr210.jacobian(&q));
            std::hint::black_box(Kr210.jacobian_tool(&q));
            std::hint::black_box(Kr210.forward_with_jacobian(&q));
            std::hint::black_box(fixed.jacobian_tool(&q));
            std::hint::black_box(Kr210.manipulability(&q).unwrap());
            std::hint::black_box(Kr210.singular_values(&q).unwrap());
            let velocity = Kr210.joint_velocity(&q, &twist, Damping::DEFAULT).unwrap();
            finite &= velocity.iter().all(|v| v.is_finite());
        }
        let velocity = Iiwa14
            .joint_velocity(&redundant, &twist, Damping::DEFAULT)
            .unwrap();
        finite &= velocity.iter().all(|v| v.is_finite());
        let mut bad = regular;
        bad[0] = f64::NAN;
        std::hint::black_box(
            Kr210
                .joint_velocity(&bad, &twist, Damping::DEFAULT)
                .unwrap_err(),
        );
    });
    assert_eq!(allocations, 0, "allocations in the velocity kinematics");
    assert!(finite);
}
