//! Proof that generated kinematics need neither std nor any YAML crate: a `#![no_std]` library that
//! derives the KR210 and calls `forward`, `inverse` and `inverse_nearest`.
//!
//! CI builds it for `thumbv7em-none-eabihf`, whose sysroot holds only `core` and `alloc`
//! (`cargo build -p dh-no-std-check --target thumbv7em-none-eabihf`); on the host it also runs its
//! test, so the same code is checked to work.
#![cfg_attr(not(test), no_std)]

use dh_runtime::nalgebra::Isometry3;
use dh_runtime::{ForwardKinematics, IkError, InverseKinematics};

/// The KUKA KR210 of the repository's `robots/kr210.yaml`.
#[derive(dh_macro::Kinematics)]
#[dh(file = "../../robots/kr210.yaml")]
pub struct Kr210;

/// The tool pose at joints `q`.
pub fn pose_of(q: &[f64; 6]) -> Isometry3<f64> {
    Kr210.forward(q)
}

/// How many solutions `pose` has within the limits.
pub fn solution_count(pose: &Isometry3<f64>) -> Result<usize, IkError> {
    Ok(Kr210.inverse(pose)?.len())
}

/// The solution of `pose` nearest to `current`: what a controller calls every cycle.
pub fn next_joints(pose: &Isometry3<f64>, current: &[f64; 6]) -> Result<[f64; 6], IkError> {
    Kr210.inverse_nearest(pose, current)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_what_it_moves_to() {
        let q = [0.3, 0.2, -0.4, 0.5, 0.6, -0.7];
        let pose = pose_of(&q);
        assert!(solution_count(&pose).unwrap() >= 8);
        let next = next_joints(&pose, &q).unwrap();
        for (a, b) in next.iter().zip(&q) {
            assert!((a - b).abs() < 1e-9, "{next:?} vs {q:?}");
        }
    }
}
