//! Resolving the YAML path and loading the description, with errors on the path literal.
// PLACEHOLDER: being written (issue 5). The signatures are the interface.

use std::path::PathBuf;

use dh_runtime::Description;

use crate::attr::DhAttr;

/// A loaded, validated description and where it came from.
pub struct Loaded {
    /// The validated description.
    pub description: Description,
    /// Absolute path of the file (for `include_str!`, so editing it rebuilds the crate).
    pub path: PathBuf,
}

/// Resolves `attr.file` against the manifest directory and loads it.
pub fn load(attr: &DhAttr) -> Result<Loaded, syn::Error> {
    let dir = std::env::var("CARGO_MANIFEST_DIR").unwrap_or_default();
    let path = PathBuf::from(dir).join(attr.file.value());
    let description = Description::from_file(&path)
        .map_err(|e| syn::Error::new(attr.file.span(), e.to_string()))?;
    Ok(Loaded { description, path })
}
