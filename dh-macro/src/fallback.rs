//! What a failed derive emits: the error, plus stubs so the user sees one error, not a cascade.
//!
//! Without stubs, every `robot.forward(&q)` in the user's crate would add "no method named `forward`"
//! to the real problem. The stubs are generic over the joint count (the YAML may not say it), so any
//! use the success path would accept type-checks too; their bodies never run, because the crate does
//! not compile.

use proc_macro2::TokenStream;
use quote::quote;

/// The compile error plus stub items for `input`.
pub fn emit(input: &syn::DeriveInput, error: syn::Error) -> TokenStream {
    let error = error.into_compile_error();
    let stubs = stubs(input);
    quote! {
        #error
        #stubs
    }
}

/// Trait impls and inherent items with the names the success path emits.
fn stubs(input: &syn::DeriveInput) -> TokenStream {
    let ident = &input.ident;
    // Keep the user's generics (an error of its own) so the stubs themselves add no error.
    let (_, type_generics, where_clause) = input.generics.split_for_impl();
    let mut with_joint_count = input.generics.clone();
    with_joint_count
        .params
        .push(syn::parse_quote!(const __DH_N: usize));
    let (impl_joint_count, _, _) = with_joint_count.split_for_impl();
    let (impl_generics, _, _) = input.generics.split_for_impl();
    let message = "the derive failed; this stub never runs";
    quote! {
        impl #impl_joint_count ::dh_runtime::ForwardKinematics<__DH_N> for #ident #type_generics #where_clause {
            fn forward(&self, _q: &[f64; __DH_N]) -> ::dh_runtime::nalgebra::Isometry3<f64> {
                ::core::unreachable!(#message)
            }
        }

        impl #impl_joint_count ::dh_runtime::InverseKinematics<__DH_N> for #ident #type_generics #where_clause {
            fn inverse(
                &self,
                _pose: &::dh_runtime::nalgebra::Isometry3<f64>,
            ) -> ::core::result::Result<::dh_runtime::Solutions<__DH_N>, ::dh_runtime::IkError> {
                ::core::unreachable!(#message)
            }

            fn inverse_nearest(
                &self,
                _pose: &::dh_runtime::nalgebra::Isometry3<f64>,
                _current: &[f64; __DH_N],
            ) -> ::core::result::Result<[f64; __DH_N], ::dh_runtime::IkError> {
                ::core::unreachable!(#message)
            }
        }

        impl #impl_generics #ident #type_generics #where_clause {
            #[doc(hidden)]
            pub const DOF: usize = 0;
        }
    }
}
