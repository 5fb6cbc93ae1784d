//! The standard and modified conventions agree on robots written both ways: the KR210 (modified in
//! `robots/`), the PUMA 560 (standard in `robots/`), and an irregular arm with non-right-angle twists,
//! a negated joint, a prismatic joint and base and tool transforms.
//!
//! Rewriting a modified table in the standard convention moves each row's (α, a) to the row before;
//! the first row's (α₀, a₀) becomes the base transforms `rx α₀`, `tx a₀` and the last standard row
//! gets α = a = 0. Both then describe the same frames at the base and the tool, so end poses,
//! Jacobians and tool frames must agree.

use dh_runtime::check::{self, random_joints};
use dh_runtime::pose::pose_error;
use dh_runtime::rng::SplitMix64;
use dh_runtime::{Chain, Convention, Description, FixedChain};
use dh_tests::parse;
use robots::{Kr210, Puma560};

const KR210_STANDARD: &str = "
name: KR210 in the standard convention
convention: standard
joints:
  - { alpha: -pi/2, a: 0.35,   d: 0.75, theta: q1,        limits: [-185deg, 185deg] }
  - { alpha: 0,     a: 1.25,   d: 0,    theta: q2 - pi/2, limits: [-45deg, 85deg] }
  - { alpha: -pi/2, a: -0.054, d: 0,    theta: q3,        limits: [-210deg, 65deg] }
  - { alpha: pi/2,  a: 0,      d: 1.5,  theta: q4,        limits: [-350deg, 350deg] }
  - { alpha: -pi/2, a: 0,      d: 0,    theta: q5,        limits: [-125deg, 125deg] }
  - { alpha: 0,     a: 0,      d: 0,    theta: q6,        limits: [-350deg, 350deg] }
tool:
  - tz: 0.303
  - rz: pi
  - ry: -pi/2
";

const PUMA560_MODIFIED: &str = "
name: PUMA 560 in the modified convention
convention: modified
joints:
  - { alpha: 0,     a: 0,      d: 0.672,   theta: q1, limits: [-160deg, 160deg] }
  - { alpha: pi/2,  a: 0,      d: 0,       theta: q2, limits: [-45deg, 225deg] }
  - { alpha: 0,     a: 0.4318, d: 0.15005, theta: q3, limits: [-225deg, 45deg] }
  - { alpha: -pi/2, a: 0.0203, d: 0.4318,  theta: q4, limits: [-110deg, 170deg] }
  - { alpha: pi/2,  a: 0,      d: 0,       theta: q5, limits: [-100deg, 100deg] }
  - { alpha: -pi/2, a: 0,      d: 0,       theta: q6, limits: [-266deg, 266deg] }
";

const IRREGULAR_MODIFIED: &str = "
name: irregular arm, modified
convention: modified
base:
  - tz: 0.1
  - rz: 30deg
joints:
  - { alpha: 20deg, a: 0.1,  d: 0.3,      theta: q1 }
  - { alpha: 60deg, a: 0.2,  d: 0.05,     theta: -q2 + 10deg }
  - { type: prismatic, alpha: -pi/2, a: 0.15, d: q3 + 0.2, theta: pi/6, limits: [0.1, 0.6] }
  - { alpha: 45deg, a: 0,    d: 0.25,     theta: q4 }
  - { alpha: -pi/2, a: 0.05, d: 0,        theta: q5 }
tool:
  - tz: 0.1
  - rx: 0.3
";

const IRREGULAR_STANDARD: &str = "
name: irregular arm, standard
convention: standard
base:
  - tz: 0.1
  - rz: 30deg
  - rx: 20deg
  - tx: 0.1
joints:
  - { alpha: 60deg, a: 0.2,  d: 0.3,      theta: q1 }
  - { alpha: -pi/2, a: 0.15, d: 0.05,     theta: -q2 + 10deg }
  - { type: prismatic, alpha: 45deg, a: 0, d: q3 + 0.2, theta: pi/6, limits: [0.1, 0.6] }
  - { alpha: -pi/2, a: 0.05, d: 0.25,     theta: q4 }
  - { alpha: 0,     a: 0,    d: 0,        theta: q5 }
tool:
  - tz: 0.1
  - rx: 0.3
";

/// End poses, tool frames and Jacobians of `a` and `b` agree at 1000 random joint vectors.
fn assert_same_kinematics<const N: usize>(a: &Description, b: &Description) {
    assert_ne!(
        a.convention, b.convention,
        "the test compares two conventions"
    );
    let (chain_a, chain_b) = (Chain::new(a), Chain::new(b));
    let mut rng = SplitMix64::new(2026);
    for _ in 0..1000 {
        let q: [f64; N] = random_joints(&chain_a, &mut rng).unwrap();
        let (position, orientation) = pose_error(
            &chain_a.end_pose(&q).unwrap(),
            &chain_b.end_pose(&q).unwrap(),
        );
        assert!(
            position < 1e-13 && orientation < 1e-13,
            "{} vs {} at q = {q:?}: {position:e} m, {orientation:e} rad",
            a.name,
            b.name
        );
        let jacobian_a = chain_a.jacobian(&q).unwrap();
        let jacobian_b = chain_b.jacobian(&q).unwrap();
        let difference = (&jacobian_a - &jacobian_b).abs().max();
        assert!(
            difference < 1e-13,
            "Jacobians at q = {q:?} differ by {difference:e}"
        );
        let frames_a = chain_a.frames(&q).unwrap();
        let frames_b = chain_b.frames(&q).unwrap();
        let (tool_position, tool_orientation) = pose_error(&frames_a[N + 1], &frames_b[N + 1]);
        assert!(tool_position < 1e-13 && tool_orientation < 1e-13);
    }
    // The same through the check used for generated code.
    let fixed_b = FixedChain::<N>::new(chain_b).unwrap();
    let report = check::forward(&fixed_b, &chain_a, 10_000, 99).unwrap();
    assert!(report.within(1e-13, 1e-13), "{report}");
}

#[test]
fn kr210_modified_equals_kr210_standard() {
    let modified = Kr210::DESCRIPTION;
    assert_eq!(modified.convention, Convention::Modified);
    assert_same_kinematics::<6>(&modified, &parse(KR210_STANDARD, "KR210_STANDARD"));
}

#[test]
fn puma560_standard_equals_puma560_modified() {
    let standard = Puma560::DESCRIPTION;
    assert_eq!(standard.convention, Convention::Standard);
    assert_same_kinematics::<6>(&standard, &parse(PUMA560_MODIFIED, "PUMA560_MODIFIED"));
}

#[test]
fn irregular_arm_agrees_in_both_conventions() {
    assert_same_kinematics::<5>(
        &parse(IRREGULAR_MODIFIED, "IRREGULAR_MODIFIED"),
        &parse(IRREGULAR_STANDARD, "IRREGULAR_STANDARD"),
    );
}

#[test]
fn frames_differ_between_conventions_but_base_and_tool_agree() {
    // The KR210 written both ways: intermediate frames are placed differently (so the test above is
    // not comparing a chain with itself), while frame 0 and the tool frame coincide.
    let modified = Chain::new(&Kr210::DESCRIPTION);
    let standard = Chain::new(&parse(KR210_STANDARD, "KR210_STANDARD"));
    let q = [0.1, 0.2, -0.3, 0.4, 0.5, -0.6];
    let (a, b) = (modified.frames(&q).unwrap(), standard.frames(&q).unwrap());
    assert!(pose_error(&a[0], &b[0]).0 < 1e-15);
    assert!(
        pose_error(&a[1], &b[1]).0 > 0.1,
        "frame 1 sits at the shoulder in one, not the other"
    );
    let (position, orientation) = pose_error(&a[7], &b[7]);
    assert!(position < 1e-13 && orientation < 1e-13);
}
