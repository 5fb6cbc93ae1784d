//! Our numeric chains agree with two independent kinematics libraries on the same robots:
//! rs-opw-kinematics (closed-form OPW model, glam) and `k` (URDF-style joint chain, nalgebra 0.30).
//!
//! The peer set-up lives in `robots/benches/peers/mod.rs` and is included here by path, so the
//! benchmarks compare exactly the models this test proves equal.

#[allow(dead_code)]
#[path = "../../robots/benches/peers/mod.rs"]
mod peers;

use dh_runtime::nalgebra::Isometry3;
use dh_runtime::rng::SplitMix64;
use dh_runtime::{Description, FixedChain, ForwardKinematics};
use peers::OpwPeer;

const SAMPLES: usize = 10_000;
const TOLERANCE: f64 = 1e-9;

fn load(file: &str) -> Description {
    let path = format!("{}/../robots/{file}", env!("CARGO_MANIFEST_DIR"));
    Description::from_file(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// Our numeric reference chain of a six-joint description.
fn chain_of(description: &Description) -> FixedChain<6> {
    FixedChain::from_description(description).expect("six joints")
}

/// Uniform joint values within the limits (every robot used here has limits on every joint).
fn random_joints(description: &Description, rng: &mut SplitMix64) -> [f64; 6] {
    let mut q = [0.0; 6];
    for (value, joint) in q.iter_mut().zip(description.joints.iter()) {
        let limits = joint.limits.expect("joint limits");
        *value = rng.uniform(limits.lower, limits.upper);
    }
    q
}

/// Position error (m) and orientation error (rad) between two poses.
fn pose_error(a: &Isometry3<f64>, b: &Isometry3<f64>) -> (f64, f64) {
    let position = (a.translation.vector - b.translation.vector).norm();
    let orientation = a.rotation.angle_to(&b.rotation);
    (position, orientation)
}

/// The worst disagreement between our chain of `file` and `peer` over random joint vectors.
fn worst_against(file: &str, seed: u64, peer: impl Fn(&[f64; 6]) -> Isometry3<f64>) -> (f64, f64) {
    let description = load(file);
    let chain = chain_of(&description);
    let mut rng = SplitMix64::new(seed);
    let mut worst = (0.0_f64, 0.0_f64);
    for _ in 0..SAMPLES {
        let q = random_joints(&description, &mut rng);
        let (position, orientation) = pose_error(&chain.forward(&q), &peer(&q));
        assert!(
            position.is_finite() && orientation.is_finite(),
            "{file}: non-finite pose at {q:?}"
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
        worst_against("kr210.yaml", 1, |q| opw.forward(q)),
    );
}

#[test]
fn kr210_chain_equals_k_forward() {
    let chain = peers::k_kr210(&load("kr210.yaml"));
    assert_agree(
        "KR210 vs k",
        worst_against("kr210.yaml", 2, |q| peers::k_forward(&chain, q)),
    );
}

#[test]
fn irb2400_chain_equals_rs_opw_published_parameters() {
    let opw = OpwPeer::irb2400();
    assert_agree(
        "IRB 2400 vs rs-opw",
        worst_against("irb2400.yaml", 3, |q| opw.forward(q)),
    );
}

#[test]
fn m20ia_chain_equals_rs_opw_published_parameters() {
    let opw = OpwPeer::m20ia();
    assert_agree(
        "M-20iA vs rs-opw",
        worst_against("m20ia.yaml", 4, |q| opw.forward(q)),
    );
}

#[test]
fn puma560_chain_equals_its_opw_transcription() {
    let opw = OpwPeer::puma560();
    assert_agree(
        "PUMA 560 vs rs-opw",
        worst_against("puma560.yaml", 7, |q| opw.forward(q)),
    );
}

/// The pose conversion the inverse benchmark uses: rs-opw, given our tool pose, finds the joint
/// vector it came from (modulo 2π, which is how rs-opw reports joints).
#[test]
fn rs_opw_inverse_recovers_our_joints() {
    for (file, opw) in [
        ("kr210.yaml", OpwPeer::kr210()),
        ("irb2400.yaml", OpwPeer::irb2400()),
        ("m20ia.yaml", OpwPeer::m20ia()),
        ("puma560.yaml", OpwPeer::puma560()),
    ] {
        let description = load(file);
        let chain = chain_of(&description);
        let mut rng = SplitMix64::new(5);
        for _ in 0..1_000 {
            let q = random_joints(&description, &mut rng);
            let solutions = opw.inverse(&chain.forward(&q));
            let found = solutions.iter().any(|s| {
                s.iter().zip(q.iter()).all(|(a, b)| {
                    let d = (a - b).rem_euclid(std::f64::consts::TAU);
                    d.min(std::f64::consts::TAU - d) < 1e-6
                })
            });
            assert!(
                found,
                "{file}: rs-opw did not recover {q:?} from our pose; it found {solutions:?}"
            );
        }
    }
}

/// The `k` IK set-up of the inverse benchmark converges from a seed near the source.
#[test]
fn k_jacobian_ik_converges_near_the_source() {
    let description = load("kr210.yaml");
    let chain = chain_of(&description);
    let arm = peers::k_kr210(&description);
    let solver = k::JacobianIkSolver::new(1e-9, 1e-9, 0.5, 100);
    let mut rng = SplitMix64::new(6);
    for _ in 0..100 {
        let q = random_joints(&description, &mut rng);
        let seed = q.map(|v| v + rng.uniform(-0.05, 0.05));
        let pose = chain.forward(&q);
        let solved = peers::k_inverse(&solver, &arm, &peers::to_k(&pose), &seed)
            .unwrap_or_else(|e| panic!("k did not converge for {q:?} from {seed:?}: {e}"));
        let (position, orientation) = pose_error(&chain.forward(&solved), &pose);
        assert!(
            position < 1e-8 && orientation < 1e-8,
            "k's solution is off by {position:e} m, {orientation:e} rad"
        );
    }
}
