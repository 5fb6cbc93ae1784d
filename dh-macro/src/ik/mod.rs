//! Inverse kinematics: structure analysis at compile time and emission of the solver.
//!
//! `ik: closed` (the default) runs [`dh_runtime::ik::analyse`] on the description and emits the
//! closed-form solver as straight-line code specialised to the arm ([`closed`], [`solver`], with
//! the constant folding of [`fold`]); a structure outside
//! the class is a compile error that says what was found and how to proceed. `ik: numeric` emits the
//! runtime's numeric solver ([`numeric`]); `ik: none` emits nothing.

mod closed;
mod fold;
mod literal;
mod numeric;
mod solver;

use dh_runtime::{Description, IkMode};
use proc_macro2::TokenStream;

/// The `InverseKinematics` impl (and inherent IK items) for `ident`, or why none can be derived
/// (a message for a compile error attached to the `file = "..."` literal).
pub fn emit(description: &Description, ident: &syn::Ident) -> Result<TokenStream, String> {
    match description.ik {
        IkMode::None => Ok(TokenStream::new()),
        IkMode::Numeric => Ok(numeric::emit(description, ident)),
        IkMode::Closed => {
            let arm = dh_runtime::ik::analyse(description)
                .map_err(|refusal| format!("robot `{}`: {}", description.name, refusal.reason))?;
            Ok(closed::emit(&arm, ident))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn load(file: &str) -> Description {
        let path = format!("{}/../robots/{file}", env!("CARGO_MANIFEST_DIR"));
        Description::from_file(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
    }

    #[test]
    fn closed_form_parses_as_items() {
        let tokens = emit(&load("kr210.yaml"), &syn::parse_quote!(Kr210)).unwrap();
        let file: syn::File = syn::parse2(tokens).unwrap();
        assert_eq!(file.items.len(), 2);
    }

    #[test]
    fn numeric_parses_as_items() {
        let mut description = load("kr210.yaml");
        description.ik = IkMode::Numeric;
        let tokens = emit(&description, &syn::parse_quote!(Kr210)).unwrap();
        let file: syn::File = syn::parse2(tokens).unwrap();
        assert_eq!(file.items.len(), 2);
    }

    #[test]
    fn none_emits_nothing() {
        let mut description = load("kr210.yaml");
        description.ik = IkMode::None;
        assert!(emit(&description, &syn::parse_quote!(Kr210))
            .unwrap()
            .is_empty());
    }

    #[test]
    fn non_spherical_wrist_is_refused_with_the_reason() {
        let mut description = load("kr210.yaml");
        description.joints.to_mut()[5].a = 0.1;
        let message = emit(&description, &syn::parse_quote!(Kr210)).unwrap_err();
        assert!(
            message.contains("joint axes 4, 5, 6 do not meet"),
            "{message}"
        );
        assert!(
            message.contains("`ik: numeric`") && message.contains("`ik: none`"),
            "{message}"
        );
    }
}
