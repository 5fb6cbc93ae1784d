//! The generated closed-form solver finds as many solutions as rs-opw-kinematics, with the same joint limits
//! and counted modulo 2π, on 10 000 random poses per robot: half from random joint vectors within
//! the limits, half random positions and orientations in a box around the arm (many out of reach).

mod inverse_support;
#[allow(dead_code)]
#[path = "../../robots/benches/peers/mod.rs"]
mod peers;

use dh_runtime::nalgebra::{Isometry3, Translation3};
use dh_runtime::rng::SplitMix64;
use dh_runtime::{Description, InverseKinematics};
use inverse_support::{distinct_modulo_turns, load, random_joints, random_rotation};
use peers::OpwPeer;
use robots::{AbbIrb2400, FanucM20ia, Kr210};
use rs_opw_kinematics::constraints::{Constraints, BY_PREV};

const POSES: usize = 10_000;

fn compare<K: InverseKinematics<6>>(ours: &K, file: &str, peer: OpwPeer, seed: u64) {
    let description: Description = load(file);
    let limits = |end: fn(&dh_runtime::Limits) -> f64| -> [f64; 6] {
        std::array::from_fn(|i| end(&description.joints[i].limits.expect("limits")))
    };
    let constraints = Constraints::new(limits(|l| l.lower), limits(|l| l.upper), BY_PREV);
    let reach = 4.0;
    let mut rng = SplitMix64::new(seed);
    let (mut reachable, mut total_solutions) = (0, 0);
    for i in 0..POSES {
        let pose = if i % 2 == 0 {
            ours.forward(&random_joints(&description, &mut rng))
        } else {
            let t = Translation3::new(
                rng.uniform(-reach, reach),
                rng.uniform(-reach, reach),
                rng.uniform(-reach, reach),
            );
            Isometry3::from_parts(t, random_rotation(&mut rng))
        };
        let our_solutions: Vec<[f64; 6]> = match ours.inverse(&pose) {
            Ok(solutions) => solutions.to_vec(),
            Err(_) => Vec::new(),
        };
        let theirs: Vec<[f64; 6]> = peer
            .inverse(&pose)
            .into_iter()
            .filter(|q| constraints.compliant(q))
            .collect();
        let (n_ours, n_theirs) = (
            distinct_modulo_turns(&our_solutions),
            distinct_modulo_turns(&theirs),
        );
        assert_eq!(
            n_ours, n_theirs,
            "{file}, pose {i} {pose:?}: we find {n_ours} solutions modulo 2π, rs-opw {n_theirs}\nours: {our_solutions:?}\ntheirs: {theirs:?}"
        );
        if n_ours > 0 {
            reachable += 1;
        }
        total_solutions += n_ours;
    }
    eprintln!("{file}: {reachable} of {POSES} poses reachable within the limits, {total_solutions} solutions modulo 2π");
    // Both halves contribute: the FK half is always reachable, and the box half is mostly not.
    assert!((POSES / 2..POSES).contains(&reachable), "{reachable}");
}

#[test]
fn kr210_counts_agree_with_rs_opw() {
    compare(&Kr210, "kr210.yaml", OpwPeer::kr210(), 11);
}

#[test]
fn irb2400_counts_agree_with_rs_opw() {
    compare(&AbbIrb2400, "irb2400.yaml", OpwPeer::irb2400(), 12);
}

#[test]
fn m20ia_counts_agree_with_rs_opw() {
    compare(&FanucM20ia, "m20ia.yaml", OpwPeer::m20ia(), 13);
}
