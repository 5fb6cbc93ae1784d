//! What a failed derive emits: the error, plus stubs so the user sees one error, not a cascade.
//!
//! Without stubs, every `robot.forward(&q)` in the user's crate would add "no method named `forward`"
//! to the real problem. With stubs for an arbitrary joint count, calls like `robot.inverse(&pose)`
//! would add "type annotations needed", and a wrong guess "expected `[f64; 6]`". So the joint count
//! of the stubs is a constant whose body *is* the compile error: rustc reports the error once, and
//! every type built from that constant (`[f64; N]`, `Solutions<N>`, the `InverseKinematics<N>` impl)
//! is an error type, about which rustc says nothing more. The stub bodies never run.

use proc_macro2::TokenStream;
use quote::{format_ident, quote};

/// The compile error plus stub items for `input`.
pub fn emit(input: &syn::DeriveInput, error: syn::Error) -> TokenStream {
    let failed = format_ident!("__DH_DERIVE_FAILED_{}", input.ident);
    // Each error is a `compile_error! { .. }` on its own span; as the block's statements and tail
    // they make the constant's value an error.
    let errors = error.into_compile_error();
    let stubs = stubs(input, &failed);
    quote! {
        #[doc(hidden)]
        #[allow(non_upper_case_globals)]
        const #failed: usize = { #errors };
        #stubs
    }
}

/// Trait impls and inherent items with the names and shapes the success path emits
/// (`codegen::forward`, `codegen::source_const` and `ik::emit`), with `n` as the joint count.
fn stubs(input: &syn::DeriveInput, n: &syn::Ident) -> TokenStream {
    let ident = &input.ident;
    // Keep the user's generics (an error of its own) so the stubs themselves add no error.
    let (impl_generics, type_generics, where_clause) = input.generics.split_for_impl();
    let message = "the derive failed; this stub never runs";
    let isometry = quote!(::dh_runtime::nalgebra::Isometry3<f64>);
    let result = quote!(::core::result::Result);
    let ik_error = quote!(::dh_runtime::IkError);
    quote! {
        impl #impl_generics ::dh_runtime::ForwardKinematics<#n> for #ident #type_generics #where_clause {
            fn forward(&self, _q: &[f64; #n]) -> #isometry {
                ::core::unreachable!(#message)
            }
        }

        impl #impl_generics ::dh_runtime::InverseKinematics<#n> for #ident #type_generics #where_clause {
            type Solutions = ::dh_runtime::Solutions<#n, 1>;
            type Branches = ::dh_runtime::Solutions<#n, 1>;

            fn inverse(&self, _pose: &#isometry) -> #result<Self::Solutions, #ik_error> {
                ::core::unreachable!(#message)
            }

            fn inverse_branches(&self, _pose: &#isometry) -> #result<Self::Branches, #ik_error> {
                ::core::unreachable!(#message)
            }

            fn inverse_nearest(&self, _pose: &#isometry, _current: &[f64; #n]) -> #result<[f64; #n], #ik_error> {
                ::core::unreachable!(#message)
            }
        }

        #[doc(hidden)]
        #[allow(dead_code)]
        impl #impl_generics #ident #type_generics #where_clause {
            pub const DOF: usize = #n;
            pub const JOINT_NAMES: [&'static str; #n] = [""; #n];
            pub const LIMITS: [::core::option::Option<::dh_runtime::Limits>; #n] = [::core::option::Option::None; #n];
            pub const OP_COUNTS: ::dh_runtime::OpCounts = ::dh_runtime::OpCounts {
                sin_cos: 0,
                multiplications: 0,
                additions: 0,
            };
            pub const DESCRIPTION: ::dh_runtime::Description = ::dh_runtime::Description {
                name: ::dh_runtime::__private::Cow::Borrowed(""),
                convention: ::dh_runtime::Convention::Modified,
                ik: ::dh_runtime::IkMode::None,
                free: ::dh_runtime::Free::Auto,
                joints: ::dh_runtime::__private::Cow::Borrowed(&[]),
                base: ::dh_runtime::__private::Cow::Borrowed(&[]),
                tool: ::dh_runtime::__private::Cow::Borrowed(&[]),
            };
            pub const SYMBOLIC_TEXT: &'static str = "";
            pub const SYMBOLIC_LATEX: &'static str = "";
            pub const GENERATED_SOURCE: &'static str = "";
            pub const MOST_SOLUTIONS: usize = 1;

            pub fn forward_parts(
                _q: &[f64; #n],
            ) -> (::dh_runtime::nalgebra::Matrix3<f64>, ::dh_runtime::nalgebra::Vector3<f64>) {
                ::core::unreachable!(#message)
            }

            pub fn frames(_q: &[f64; #n]) -> [#isometry; #n] {
                ::core::unreachable!(#message)
            }

            pub fn link_transforms(_q: &[f64; #n]) -> [#isometry; #n] {
                ::core::unreachable!(#message)
            }

            pub fn wrist_centre(_pose: &#isometry) -> ::dh_runtime::nalgebra::Point3<f64> {
                ::core::unreachable!(#message)
            }

            pub fn inverse_nearest_weighted(
                &self,
                _pose: &#isometry,
                _current: &[f64; #n],
                _weights: &[f64; #n],
            ) -> #result<[f64; #n], #ik_error> {
                ::core::unreachable!(#message)
            }

            pub fn numeric_chain() -> ::dh_runtime::FixedChain<#n> {
                ::core::unreachable!(#message)
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_error_is_in_the_joint_count_constant() {
        let input: syn::DeriveInput = syn::parse_quote!(
            pub struct Arm;
        );
        let mut error = syn::Error::new(proc_macro2::Span::call_site(), "first");
        error.combine(syn::Error::new(proc_macro2::Span::call_site(), "second"));
        let file: syn::File =
            syn::parse2(emit(&input, error)).expect("the fallback parses as items");
        let syn::Item::Const(constant) = &file.items[0] else {
            panic!("the first item is the constant");
        };
        assert_eq!(constant.ident, "__DH_DERIVE_FAILED_Arm");
        let body = quote::ToTokens::to_token_stream(&constant.expr).to_string();
        assert_eq!(body.matches("compile_error").count(), 2, "{body}");
        assert!(
            body.contains("\"first\"") && body.contains("\"second\""),
            "{body}"
        );
    }

    #[test]
    fn stubs_keep_the_users_generics() {
        let input: syn::DeriveInput = syn::parse_quote!(
            pub struct Arm<const M: usize>;
        );
        let error = syn::Error::new(proc_macro2::Span::call_site(), "generic");
        let code = emit(&input, error).to_string();
        assert!(code.contains("for Arm < M >"), "{code}");
    }
}
