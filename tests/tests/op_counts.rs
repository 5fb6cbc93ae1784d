//! Operation counts of the generated tool pose: the KR210 needs exactly 6 `sin_cos` evaluations, at
//! most 50 multiplications and 30 additions (a hand-optimised PUMA-class pose needs 48 and 23). The
//! constants are checked against the generated source itself, counted independently.

use dh_runtime::OpCounts;
use robots::{Kr210, Puma560};

/// The body of `forward_parts` in `source`.
fn forward_parts(source: &str) -> &str {
    let start = source
        .find("pub fn forward_parts(")
        .expect("forward_parts is generated");
    let end = source[start..].find("\n    }\n").expect("function ends") + start;
    &source[start..end]
}

/// Counts the operations in the text of the function: binary operators are printed with spaces.
fn count(body: &str) -> OpCounts {
    let code = &body[body.find('{').expect("body")..];
    OpCounts {
        // the emitted trigonometry (also `trig::sin_cos(x).0` where only the sine is used), and
        // std's calls in case any slip in
        sin_cos: code.matches("::dh_runtime::trig::sin_cos(").count()
            + code.matches(".sin_cos()").count()
            + code.matches(".sin()").count()
            + code.matches(".cos()").count(),
        multiplications: code.matches(" * ").count(),
        // angle arguments like `(q[1] + q[2])` are additions too
        additions: code.matches(" + ").count() + code.matches(" - ").count(),
    }
}

#[test]
fn kr210_pose_is_cheap() {
    let counts = Kr210::OP_COUNTS;
    println!("KR210 forward: {counts}");
    assert_eq!(counts.sin_cos, 6);
    assert!(counts.multiplications <= 50, "{counts}");
    assert!(counts.additions <= 30, "{counts}");
}

#[test]
fn puma560_matches_the_hand_optimised_count() {
    let counts = Puma560::OP_COUNTS;
    println!("PUMA 560 forward: {counts}");
    assert_eq!(counts.sin_cos, 6);
    // 23 additions of the hand-optimised pose, plus the `q2 + q3` of the sum angle's argument
    assert!(
        counts.multiplications <= 48 && counts.additions <= 24,
        "{counts}"
    );
}

#[test]
fn counts_agree_with_the_generated_source() {
    for (source, counts) in [
        (Kr210::GENERATED_SOURCE, Kr210::OP_COUNTS),
        (Puma560::GENERATED_SOURCE, Puma560::OP_COUNTS),
    ] {
        let found = count(forward_parts(source));
        assert_eq!(found, counts);
    }
}
