//! Our numeric chains agree with two independent kinematics libraries on the same robots:
//! rs-opw-kinematics (closed-form OPW model, glam) and `k` (URDF-style joint chain, nalgebra 0.30).
//!
//! The peer set-up lives in `robots/benches/peers/mod.rs` and is included here by path, so the
//! benchmarks compare exactly the models this test proves equal.

#[allow(dead_code)]
#[path = "../../robots/benches/peers/mod.rs"]
mod peers;

use dh_runtime::check::random_joints;
use dh_runtime::nalgebra::Isometry3;
use dh_runtime::pose::pose_error;
use dh_runtime::rng::SplitMix64;
use dh_runtime::{Chain, Description, FixedChain, ForwardKinematics};
use peers::OpwPeer;
use robots::{AbbIrb2400, FanucM20ia, Kr210, Puma560};

const SAMPLES: usize = 10_000;
const TOLERANCE: f64 = 1e-9;

/// Our numeric reference chain of a six-joint description, and the chain that draws its joints.
fn chains_of(description: &Description) -> (FixedChain<6>, Chain) {
    let chain = Chain::new(description);
    (FixedChain::new(chain.clone()).expect("six joints"), chain)
}

/// The worst disagreement between our chain of `description` and `peer` over random joint vectors.
fn worst_against(
    description: &Description,
    seed: u64,
    peer: impl Fn(&[f64; 6]) -> Isometry3<f64>,
) -> (f64, f64) {
    let (fixed, chain) = chains_of(description);
    let mut rng = SplitMix64::new(seed);
    let mut worst = (0.0_f64, 0.0_f64);
    for _ in 0..SAMPLES {
        let q = random_joints(&chain, &mut rng).unwrap();
        let (position, orientation) = pose_error(&fixed.forward(&q), &peer(&q));
        assert!(
            position.is_finite() && orientation.is_finite(),
            "{}: non-finite pose at {q:?}",
            description.name
        );
        worst = (worst.0.max(position), worst.1.max(orientation));
    }
    worst
}

fn assert_agree(what: &str, (position, orientation): (f64, f64)) {
    assert!(
        position <= TOLERANCE && orientation <= TOLERANCE,
        "{what}: worst position error {position:e} m, orientation error {orientation:e} rad"
    );
}

#[test]
fn kr210_chain_equals_rs_opw_forward() {
    let opw = OpwPeer::kr210();
    assert_agree(
        "KR210 vs rs-opw",
        worst_against(&Kr210::DESCRIPTION, 1, |q| opw.forward(q)),
    );
}

#[test]
fn kr210_chain_equals_k_forward() {
    let chain = peers::k_kr210(&Kr210::DESCRIPTION);
    assert_agree(
        "KR210 vs k",
        worst_against(&Kr210::DESCRIPTION, 2, |q| peers::k_forward(&chain, q)),
    );
}

#[test]
fn irb2400_chain_equals_rs_opw_published_parameters() {
    let opw = OpwPeer::irb2400();
    assert_agree(
        "IRB 2400 vs rs-opw",
        worst_against(&AbbIrb2400::DESCRIPTION, 3, |q| opw.forward(q)),
    );
}

#[test]
fn m20ia_chain_equals_rs_opw_published_parameters() {
    let opw = OpwPeer::m20ia();
    assert_agree(
        "M-20iA vs rs-opw",
        worst_against(&FanucM20ia::DESCRIPTION, 4, |q| opw.forward(q)),
    );
}

#[test]
fn puma560_chain_equals_its_opw_transcription() {
    let opw = OpwPeer::puma560();
    assert_agree(
        "PUMA 560 vs rs-opw",
        worst_against(&Puma560::DESCRIPTION, 7, |q| opw.forward(q)),
    );
}

/// The pose conversion the inverse benchmark uses: rs-opw, given our tool pose, finds the joint
/// vector it came from (modulo 2π, which is how rs-opw reports joints).
#[test]
fn rs_opw_inverse_recovers_our_joints() {
    for (description, opw) in [
        (&Kr210::DESCRIPTION, OpwPeer::kr210()),
        (&AbbIrb2400::DESCRIPTION, OpwPeer::irb2400()),
        (&FanucM20ia::DESCRIPTION, OpwPeer::m20ia()),
        (&Puma560::DESCRIPTION, OpwPeer::puma560()),
    ] {
        let (fixed, chain) = chains_of(description);
        let mut rng = SplitMix64::new(5);
        for _ in 0..1_000 {
            let q = random_joints(&chain, &mut rng).unwrap();
            let solutions = opw.inverse(&fixed.forward(&q));
            let found = solutions.iter().any(|s| {
                s.iter().zip(q.iter()).all(|(a, b)| {
                    let d = (a - b).rem_euclid(std::f64::consts::TAU);
                    d.min(std::f64::consts::TAU - d) < 1e-6
                })
            });
            assert!(
                found,
                "{}: rs-opw did not recover {q:?} from our pose; it found {solutions:?}",
                description.name
            );
        }
    }
}

/// The `k` IK set-up of the inverse benchmark converges from a seed near the source.
#[test]
fn k_jacobian_ik_converges_near_the_source() {
    let (fixed, chain) = chains_of(&Kr210::DESCRIPTION);
    let arm = peers::k_kr210(&Kr210::DESCRIPTION);
    let solver = k::JacobianIkSolver::new(1e-9, 1e-9, 0.5, 100);
    let mut rng = SplitMix64::new(6);
    for _ in 0..100 {
        let q: [f64; 6] = random_joints(&chain, &mut rng).unwrap();
        let seed = q.map(|v| v + rng.uniform(-0.05, 0.05));
        let pose = fixed.forward(&q);
        let solved = peers::k_inverse(&solver, &arm, &peers::to_k(&pose), &seed)
            .unwrap_or_else(|e| panic!("k did not converge for {q:?} from {seed:?}: {e}"));
        let (position, orientation) = pose_error(&fixed.forward(&solved), &pose);
        assert!(
            position < 1e-8 && orientation < 1e-8,
            "k's solution is off by {position:e} m, {orientation:e} rad"
        );
    }
}
