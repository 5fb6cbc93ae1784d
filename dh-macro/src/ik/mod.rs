//! Closed-form inverse kinematics: structure analysis and emission of the solver.
// PLACEHOLDER: being written (issue 4). The signature is the interface.

use dh_runtime::Description;
use proc_macro2::TokenStream;

/// The `InverseKinematics` impl (and inherent IK items) for `ident`, or why none can be derived
/// (a message for a compile error attached to the `file = "..."` literal).
pub fn emit(_description: &Description, _ident: &syn::Ident) -> Result<TokenStream, String> {
    Ok(TokenStream::new())
}
