//! Solution counts of the three-parallel-axes family (the UR arms) agree with an independent
//! closed-form solver, the `ik-geo` crate (IK-Geo's subproblem decomposition), on 10 000 poses per
//! robot: half from random joint vectors within the limits, half random positions and orientations
//! in a box around the arm (many out of reach). Solutions are compared modulo 2π, ik-geo's kept
//! when some 2π-equivalent lies within our limits (and when it is exact, not least-squares). The
//! KR210 is compared too (IK-Geo's spherical wrist with two parallel axes). The peer's own answers
//! are checked: each kept solution reproduces the pose (1e-9), so the set-up is the same arm.

mod inverse_support;
#[allow(dead_code)]
#[path = "../../robots/benches/peers/mod.rs"]
mod peers;

use dh_runtime::ik::angles::equivalent_range;
use dh_runtime::nalgebra::{Isometry3, Translation3};
use dh_runtime::rng::SplitMix64;
use dh_runtime::{Chain, Description, InverseKinematics};
use inverse_support::{distinct_modulo_turns, load, random_joints, random_rotation};
use peers::IkGeoPeer;
use robots::{Kr210, Ur10e, Ur5};

const POSES: usize = 10_000;

fn compare<K: InverseKinematics<6>>(ours: &K, file: &str, seed: u64) {
    let description: Description = load(file);
    let chain = Chain::new(&description);
    let limits: [Option<(f64, f64)>; 6] =
        std::array::from_fn(|j| description.joints[j].limits.map(|l| (l.lower, l.upper)));
    let peer = IkGeoPeer::new(&description);
    let reach = 2.0;
    let mut rng = SplitMix64::new(seed);
    let (mut reachable, mut total) = (0, 0);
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
            .filter(|q| (0..6).all(|j| equivalent_range(q[j], limits[j]).1 > 0))
            .collect();
        for q in &theirs {
            let (position, angle) =
                dh_runtime::pose::pose_error(&chain.end_pose(q).unwrap(), &pose);
            assert!(
                position < 1e-9 && angle < 1e-9,
                "{file} pose {i}: ik-geo's {q:?} misses by {position:e} m, {angle:e} rad"
            );
        }
        let (n_ours, n_theirs) = (
            distinct_modulo_turns(&our_solutions),
            distinct_modulo_turns(&theirs),
        );
        assert_eq!(
            n_ours, n_theirs,
            "{file}, pose {i} {pose:?}: we find {n_ours} solutions modulo 2π, ik-geo {n_theirs}\nours: {our_solutions:?}\ntheirs: {theirs:?}"
        );
        if n_ours > 0 {
            reachable += 1;
        }
        total += n_ours;
    }
    eprintln!("{file}: {reachable} of {POSES} poses reachable within the limits, {total} solutions modulo 2π, equal counts on every pose");
    assert!((POSES / 2..POSES).contains(&reachable), "{reachable}");
}

#[test]
fn ur5_counts_agree_with_ik_geo() {
    compare(&Ur5, "ur5.yaml", 21);
}

#[test]
fn ur10e_counts_agree_with_ik_geo() {
    compare(&Ur10e, "ur10e.yaml", 22);
}

#[test]
fn kr210_counts_agree_with_ik_geo() {
    compare(&Kr210, "kr210.yaml", 23);
}
