//! The pipeline: attribute → description → symbolic model → code.
// PLACEHOLDER: being written (issue 3).

use proc_macro2::TokenStream;

use crate::{attr, fallback, ik, input};

/// Expands `#[derive(Kinematics)]` on `input`; errors become `compile_error!` plus stubs.
pub fn derive(input: &syn::DeriveInput) -> TokenStream {
    try_derive(input).unwrap_or_else(|error| fallback::emit(input, error))
}

fn try_derive(input: &syn::DeriveInput) -> Result<TokenStream, syn::Error> {
    let attr = attr::parse(input)?;
    let loaded = input::load(&attr)?;
    let inverse = ik::emit(&loaded.description, &input.ident)
        .map_err(|message| syn::Error::new(attr.file.span(), message))?;
    Ok(inverse)
}
