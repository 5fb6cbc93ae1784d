//! Compile-time behaviour of `#[derive(Kinematics)]`: what compiles, and the exact error a user sees
//! for each kind of mistake. Each `ui/fail/*.rs` has its expected `.stderr` (and its YAML) beside it;
//! regenerate with `TRYBUILD=overwrite cargo test -p dh-compile-tests --test ui` and read the diff.

#[test]
fn ui() {
    // trybuild builds the cases in a scratch crate under `target/`, which moves
    // `CARGO_MANIFEST_DIR`; the macro resolves `file = "..."` against this override first, so the
    // cases name their YAML relative to this crate (`ui/fail/x.yaml`).
    std::env::set_var("DH_MANIFEST_DIR", env!("CARGO_MANIFEST_DIR"));
    let cases = trybuild::TestCases::new();
    cases.pass("ui/pass/*.rs");
    cases.compile_fail("ui/fail/*.rs");
}
