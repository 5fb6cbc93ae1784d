//! Reading `#[dh(file = "...")]` and checking the item the derive is on.
// PLACEHOLDER: being written (issue 5). The signatures are the interface.

/// The parsed `#[dh(...)]` attribute.
pub struct DhAttr {
    /// The `file = "..."` literal; errors about the file are attached to its span.
    pub file: syn::LitStr,
}

/// Checks that `input` is a plain unit struct and reads its single `#[dh(file = "...")]` attribute.
pub fn parse(input: &syn::DeriveInput) -> Result<DhAttr, syn::Error> {
    for attr in &input.attrs {
        if attr.path().is_ident("dh") {
            let mut file = None;
            attr.parse_nested_meta(|meta| {
                file = Some(meta.value()?.parse::<syn::LitStr>()?);
                Ok(())
            })?;
            if let Some(file) = file {
                return Ok(DhAttr { file });
            }
        }
    }
    Err(syn::Error::new_spanned(&input.ident, "missing `#[dh(file = \"...\")]`"))
}
