//! The generated closed-form solver allocates nothing: every solution set, the nearest solution,
//! the wrist centre and the unreachable and outside-limits errors, and the position-only solver
//! with the wrist held; the 7-joint arms' `inverse_nearest` over the family (with its numeric start
//! near a singularity and its fallbacks). A counting global allocator sees
//! every allocation of this test binary, which therefore holds a single test.

mod counting_allocator;

use counting_allocator::allocations_during;
use dh_runtime::nalgebra::{Isometry3, Point3};
use dh_runtime::{ForwardKinematics, IkError, InverseKinematics, InversePositionKinematics};
use robots::{Iiwa14, Kr210, Panda};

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

    // The 7-joint arms: a seed near the stretched elbow (the numeric solver's answer is a further
    // start there), an ordinary one, and an unreachable pose (every fallback, then the error).
    let arm = [0.3, 0.5, -0.2, -1.2, 0.4, 1.1, 0.2];
    let stretched = [0.3, 0.5, -0.2, 0.004, 0.4, 1.1, 0.2];
    let far = Isometry3::translation(5.0, 0.0, 1.0);
    let mut answers = 0;
    let allocations = allocations_during(|| {
        for q in [arm, stretched] {
            let seed = q.map(|v| v + 0.03);
            let mut near_elbow = seed;
            near_elbow[3] = -0.01;
            for seed in [seed, near_elbow] {
                answers += usize::from(Iiwa14.inverse_nearest(&Iiwa14.forward(&q), &seed).is_ok());
                answers += usize::from(Panda.inverse_nearest(&Panda.forward(&q), &seed).is_ok());
            }
        }
        let _ = std::hint::black_box(Iiwa14.inverse_nearest(&far, &arm));
        let _ = std::hint::black_box(Panda.inverse_nearest(&far, &arm));
    });
    assert_eq!(allocations, 0, "allocations in the 7-joint inverse_nearest");
    assert!(answers >= 6, "{answers} of 8 answered");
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
