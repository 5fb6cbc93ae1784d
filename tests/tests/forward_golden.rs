//! Golden file of the KR210's generated `forward_parts`: any change to the emitted code shows up in
//! `git diff` of `forward_golden/kr210_forward_parts.rs.txt`. Refresh it with
//! `DH_GOLDEN=overwrite cargo test -p dh-tests --test forward_golden` and review the diff.

use robots::{Kr210, Puma560};

const GOLDEN: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/forward_golden/kr210_forward_parts.rs.txt"
);

/// The text of `forward_parts` in a generated source.
fn forward_parts(source: &str) -> &str {
    let start = source
        .find("    pub fn forward_parts(")
        .expect("forward_parts is generated");
    let end = source[start..].find("\n    }\n").expect("function ends") + start + "\n    }\n".len();
    &source[start..end]
}

#[test]
fn kr210_forward_parts_is_unchanged() {
    let generated = forward_parts(Kr210::GENERATED_SOURCE);
    if std::env::var("DH_GOLDEN").as_deref() == Ok("overwrite") {
        std::fs::write(GOLDEN, generated).unwrap();
    }
    let golden = std::fs::read_to_string(GOLDEN).unwrap();
    assert_eq!(
        generated, golden,
        "the generated code changed; if that is intended, refresh with DH_GOLDEN=overwrite"
    );
}

/// Right-angle twists and offsets leave no rounding residue (`6.123233995736766e-17`) and no π/2
/// literal in the code: they became exact zeros, ones and sin/cos swaps.
#[test]
fn right_angles_leave_no_residue() {
    for source in [Kr210::GENERATED_SOURCE, Puma560::GENERATED_SOURCE] {
        let code = forward_parts(source);
        assert!(!code.contains("e-1"), "{code}");
        assert!(!code.contains("1.5707963267948966"), "{code}");
        assert!(!code.contains("6.123"), "{code}");
    }
}
