//! The generated closed-form solver allocates nothing: every solution set, the nearest solution,
//! the wrist centre and the unreachable and outside-limits errors, and the position-only solver
//! with the wrist held. A counting global allocator sees
//! every allocation of this test binary, which therefore holds a single test.

mod counting_allocator;

use counting_allocator::allocations_during;
use dh_runtime::nalgebra::{Isometry3, Point3};
use dh_runtime::{ForwardKinematics, IkError, InverseKinematics, InversePositionKinematics};
use robots::Kr210;

#[test]
fn closed_form_solver_does_not_allocate() {
    let poses = [
        Kr210.forward(&[0.4, 0.2, -0.3, 1.0, 0.7, -0.5]),
        Kr210.forward(&[0.3, 0.2, -0.4, 1.0, 0.0, 0.5]),
        Isometry3::translation(10.0, 0.0, 1.0),
        Kr210.forward(&[0.0, 100f64.to_radians(), 0.0, 0.0, 0.3, 0.0]),
    ];
    let seed = [0.35, 0.25, -0.25, 1.05, 0.65, -0.45];
    let mut counts = [0usize; 4];
    let mut errors = [None, None, None, None];
    let allocations = allocations_during(|| {
        for (i, pose) in poses.iter().enumerate() {
            match Kr210.inverse(pose) {
                Ok(solutions) => counts[i] = solutions.len(),
                Err(error) => errors[i] = Some(error),
            }
            let _ = std::hint::black_box(Kr210.inverse_nearest(pose, &seed));
            let _ = std::hint::black_box(Kr210.inverse_nearest_weighted(pose, &seed, &[2.0; 6]));
            std::hint::black_box(Kr210::wrist_centre(pose));
            let position = Point3::from(pose.translation.vector);
            let held = Kr210.inverse_position_with_wrist(&position, &[1.0, 0.7, -0.5]);
            let _ = std::hint::black_box(held);
            let _ = std::hint::black_box(Kr210.inverse_position_nearest(&position, &seed));
        }
    });
    assert_eq!(allocations, 0, "allocations in the closed-form solver");
    assert!(counts[0] > 0 && counts[1] > 0, "{counts:?}");
    assert!(
        matches!(errors[2], Some(IkError::Unreachable { .. })),
        "{errors:?}"
    );
    assert!(
        matches!(errors[3], Some(IkError::OutsideLimits { .. })),
        "{errors:?}"
    );
}
