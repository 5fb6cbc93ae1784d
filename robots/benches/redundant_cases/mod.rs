//! The 64 cases of the 7-joint benches, shared by `benches/redundant.rs` and
//! `examples/redundant_cost.rs` (its instruction counts are of the same cases): random sources
//! within the limits, seeds up to [`SEED_OFFSET`] off them, the poses they reach.

// Each includer uses a part of it.
#![allow(dead_code)]

use dh_runtime::nalgebra::Isometry3;
use dh_runtime::rng::SplitMix64;
use dh_runtime::{Description, ForwardKinematics};

/// How many poses each iteration cycles through.
pub const POSES: usize = 64;

/// Largest seed perturbation per joint for the seeded solvers, radians.
pub const SEED_OFFSET: f64 = 0.05;

/// One case: the source joints, a seed near them and the pose they reach.
pub struct Case {
    pub source: [f64; 7],
    pub seed: [f64; 7],
    pub pose: Isometry3<f64>,
}

/// The [`POSES`] cases of `robot` (the same generator and seed for every arm).
pub fn cases<K: ForwardKinematics<7>>(robot: &K, description: &Description) -> Vec<Case> {
    let mut rng = SplitMix64::new(0x7_45E5);
    (0..POSES)
        .map(|_| {
            let source: [f64; 7] = std::array::from_fn(|j| {
                let (lower, upper) = description.joints[j].sample_range();
                rng.uniform(lower, upper)
            });
            let seed = source.map(|v| v + rng.uniform(-SEED_OFFSET, SEED_OFFSET));
            Case {
                source,
                seed,
                pose: robot.forward(&source),
            }
        })
        .collect()
}
