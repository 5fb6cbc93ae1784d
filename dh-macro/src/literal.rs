//! Rust literals for the numbers, strings and small aggregates that generated code holds as
//! constants: one place for both sides of the emission (the forward kinematics and the description
//! in `codegen`, the inverse kinematics in `ik`).
//!
//! Every float is emitted so that it reads back to the same bits, with a leading `-` as a token of
//! its own (a literal itself is never negative), so that `-0.054 * s23` prints as written.

use proc_macro2::{Literal, TokenStream};
use quote::quote;

/// `x` as an unsuffixed `f64` literal (`0.35`, `-0.054`): where the context makes it an `f64` (a
/// struct field, an operand of `f64` arithmetic), which is everywhere in readable generated code.
pub fn float(x: f64) -> TokenStream {
    signed(Literal::f64_unsuffixed(x.abs()), x)
}

/// `x` as an `f64` literal with its suffix (`0.35f64`): where nothing else fixes the type.
pub fn typed_float(x: f64) -> TokenStream {
    signed(Literal::f64_suffixed(x.abs()), x)
}

/// `literal` (the magnitude of `x`) with `x`'s sign.
fn signed(literal: Literal, x: f64) -> TokenStream {
    debug_assert!(x.is_finite(), "{x} has no literal");
    if x.is_sign_negative() {
        quote!(-#literal)
    } else {
        quote!(#literal)
    }
}

/// `[x, y, z]`, typed.
pub fn vector(v: &[f64; 3]) -> TokenStream {
    let [x, y, z] = v.map(typed_float);
    quote!([#x, #y, #z])
}

/// A `Cow::Borrowed` string (through the runtime's door for generated code, so that it builds
/// without std).
pub fn borrowed_str(s: &str) -> TokenStream {
    quote!(::dh_runtime::__private::Cow::Borrowed(#s))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floats_read_back_exactly() {
        for x in [
            0.35,
            -0.054,
            1e-17,
            -0.0,
            std::f64::consts::PI,
            1.0 / 3.0,
            1e300,
        ] {
            for (tokens, suffix) in [(float(x), ""), (typed_float(x), "f64")] {
                let text = tokens.to_string().replace(' ', "");
                let parsed: f64 = text.strip_suffix(suffix).unwrap().parse().unwrap();
                assert_eq!(parsed.to_bits(), x.to_bits(), "{text}");
            }
        }
    }

    #[test]
    fn the_sign_is_a_token_of_its_own() {
        let tokens: Vec<String> = float(-0.054).into_iter().map(|t| t.to_string()).collect();
        assert_eq!(tokens, ["-", "0.054"]);
        assert_eq!(typed_float(2.0).to_string(), "2f64");
        assert_eq!(float(2.0).to_string(), "2.0");
    }
}
