//! `#[derive(Kinematics)]`: reads a robot's DH table from YAML at compile time and emits closed-form
//! forward and inverse kinematics as straight-line Rust.
//!
//! This is the only file that touches `proc_macro`; everything else works on `proc_macro2` types so
//! unit tests can call it.

mod attr;
mod codegen;
mod expand;
mod fallback;
mod ik;
mod input;
mod literal;
mod self_check;
mod symbolic;
#[cfg(test)]
mod test_robots;

/// Derives forward (and, where the structure allows, closed-form inverse) kinematics for a unit struct
/// from `#[dh(file = "robot.yaml")]`, a path relative to the crate's `CARGO_MANIFEST_DIR`, or from a
/// chain of a URDF, `#[dh(urdf = "robot.urdf", base = "base_link", tip = "tool0")]` (imported exactly
/// by `dh_runtime::urdf::import`; `base` defaults to the root link, `tip` to the only leaf).
///
/// The flag `generated_source` (`#[dh(file = "robot.yaml", generated_source)]`) adds
/// `GENERATED_SOURCE: &str`, the generated code as readable Rust (what `dh show ROBOT --format rust`
/// prints for the built-in robots). It is off by default because printing the code parses all of
/// it with syn, which at the opt-level 0 proc-macros are built with costs more than the rest of the
/// derive; `DH_MACRO_DUMP=DIR` writes the same text to `DIR/<robot>.rs` without the flag.
///
/// Test harnesses that compile code in a scratch crate (trybuild) set `DH_MANIFEST_DIR` to the real
/// crate's directory; it takes precedence for the crates cargo was asked to build (those with
/// `CARGO_PRIMARY_PACKAGE`), never for their dependencies. Problems are compile errors on the
/// `file = "..."` literal (or on the offending part of the item or attribute), the file's own shown
/// as `--> robot.yaml:line:column` (or `robot.urdf`) with the source line and a caret, all of them
/// at once.
#[proc_macro_derive(Kinematics, attributes(dh))]
pub fn derive_kinematics(input: proc_macro::TokenStream) -> proc_macro::TokenStream {
    let input = syn::parse_macro_input!(input as syn::DeriveInput);
    expand::derive(&input).into()
}
