//! What a failed derive emits: the error, plus stubs so the user sees one error, not a cascade.
// PLACEHOLDER: being written (issue 5). The signature is the interface.

use proc_macro2::TokenStream;

/// The compile error plus stub items for `input`.
pub fn emit(_input: &syn::DeriveInput, error: syn::Error) -> TokenStream {
    error.into_compile_error()
}
