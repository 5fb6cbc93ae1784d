//! The generated code of an arm that exercises every feature of the symbolic engine
//! (`forward_features.yaml`), held against the numeric chain: forward, frames and link transforms.

use dh_runtime::pose::pose_error;
use dh_runtime::ForwardKinematics;
use dh_tests::{assert_forward, assert_frames_and_links};

/// The feature test arm.
#[derive(dh_macro::Kinematics)]
#[dh(file = "tests/forward_features.yaml", generated_source)]
struct Features;

#[test]
fn forward_matches_the_chain() {
    assert_forward(
        &Features,
        &Features::DESCRIPTION,
        100_000,
        3,
        (1e-14, 1e-14),
    );
}

#[test]
fn frames_and_links_match_the_chain() {
    assert_frames_and_links(
        &Features::DESCRIPTION,
        Features::frames,
        Features::link_transforms,
        10_000,
        11,
        1e-14,
    );
}

#[test]
fn symbolic_forms_keep_what_they_should() {
    let text = Features::SYMBOLIC_TEXT;
    // anti-parallel axes 2 and 3 (alpha_2 = pi) share one difference angle in the frames
    assert!(text.contains("q2 - q3"), "{text}");
    // the non-right-angle offset stays inside the angle; the -pi/2 one does not
    assert!(
        text.contains("sin(q2 + 0.3)") || text.contains("cos(q2 + 0.3)"),
        "{text}"
    );
    assert!(!text.contains("1.5707963267948966"), "{text}");
    // the prismatic variable with its sign
    assert!(
        text.contains("-q4 + 0.2") || text.contains("0.2 - q4"),
        "{text}"
    );
    assert!(Features::GENERATED_SOURCE.contains("q[3]"));
    // the last frame is the tool pose (computed in another association order, so to rounding)
    let (p, o) = pose_error(
        &Features.forward(&[0.1; 5]),
        &Features::frames(&[0.1; 5])[6],
    );
    assert!(p <= 1e-15 && o <= 1e-15, "{p:e} m, {o:e} rad");
}
