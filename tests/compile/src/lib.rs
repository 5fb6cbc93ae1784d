//! The trybuild suite of `#[derive(Kinematics)]` lives in `tests/ui.rs` and `ui/`; this library is
//! empty. The crate exists so that trybuild's scratch crate, which gets this crate's dependencies,
//! compiles only what a user of the derive compiles (dh-macro, dh-runtime), not the dependencies
//! of the integration tests in `tests/` (the robots, the `dh` tool, the peer libraries).
