//! Rust literals for the numbers and small aggregates that the emitted IK code holds as constants.

use proc_macro2::{Literal, TokenStream};
use quote::quote;

/// `x` as an `f64` literal that reads back bit-exactly (a leading `-` as its own token, so that
/// the literal itself is never negative).
pub fn float(x: f64) -> TokenStream {
    debug_assert!(x.is_finite());
    let literal = Literal::f64_suffixed(x.abs());
    if x.is_sign_negative() {
        quote!(-#literal)
    } else {
        quote!(#literal)
    }
}

/// `[x, y, z]`.
pub fn vector(v: &[f64; 3]) -> TokenStream {
    let [x, y, z] = v.map(float);
    quote!([#x, #y, #z])
}

/// An array literal of `items`.
pub fn array(items: impl IntoIterator<Item = TokenStream>) -> TokenStream {
    let items = items.into_iter();
    quote!([#(#items),*])
}

/// `Some((lower, upper))` or `None`.
pub fn limits(limits: &Option<(f64, f64)>) -> TokenStream {
    match limits {
        Some((lower, upper)) => {
            let (lower, upper) = (float(*lower), float(*upper));
            quote!(::core::option::Option::Some((#lower, #upper)))
        }
        None => quote!(::core::option::Option::None),
    }
}

/// A `Cow::Borrowed` string.
pub fn borrowed_str(s: &str) -> TokenStream {
    quote!(::std::borrow::Cow::Borrowed(#s))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floats_read_back_exactly() {
        for x in [0.35, -0.054, 1e-17, -0.0, std::f64::consts::PI, 1.0 / 3.0] {
            let text = float(x).to_string().replace(' ', "");
            let parsed: f64 = text.trim_end_matches("f64").parse().unwrap();
            assert_eq!(parsed.to_bits(), x.to_bits(), "{text}");
        }
    }
}
