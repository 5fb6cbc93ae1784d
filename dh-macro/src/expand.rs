//! The pipeline: attribute → description → symbolic model → code.
// PLACEHOLDER: being written (issue 3).

use proc_macro2::TokenStream;

pub fn derive(input: &syn::DeriveInput) -> TokenStream {
    syn::Error::new_spanned(&input.ident, "dh-macro: not yet implemented").into_compile_error()
}
