//! Emission for `ik: numeric`: `InverseKinematics<N>` backed by the runtime's numeric solver on the
//! robot's own generated `forward` and `forward_with_jacobian`
//! ([`numeric_ik::Generated`](dh_runtime::numeric_ik::Generated), with the joints and limits of the
//! generated `DESCRIPTION`), seeded by `current`. `numeric_chain()` stays for the chain's solver.

use dh_runtime::Description;
use proc_macro2::TokenStream;
use quote::quote;

/// The numeric IK items for `ident`.
pub fn emit(description: &Description, ident: &syn::Ident) -> TokenStream {
    let n = description.dof();
    quote! {
        impl #ident {
            /// The numeric chain behind this robot's inverse kinematics (`ik: numeric`): the
            /// product of the DH matrices of `DESCRIPTION`. Building it costs two short products
            /// of fixed transforms, nothing next to one numeric solve.
            pub fn numeric_chain() -> ::dh_runtime::FixedChain<#n> {
                match ::dh_runtime::FixedChain::from_description(&Self::DESCRIPTION) {
                    ::core::result::Result::Ok(chain) => chain,
                    // The joint count is the description's own, checked when it was generated.
                    ::core::result::Result::Err(_) => ::core::unreachable!(),
                }
            }
        }

        impl ::dh_runtime::InverseKinematics<#n> for #ident {
            type Solutions = ::dh_runtime::Solutions<#n, { ::dh_runtime::numeric_ik::NUMERIC_CAPACITY }>;
            type Branches = Self::Solutions;

            /// The distinct solutions the numeric solver reaches from its deterministic seeds
            /// (`ik: numeric`; see `dh_runtime::numeric_ik::inverse`).
            fn inverse(
                &self,
                pose: &::dh_runtime::nalgebra::Isometry3<f64>,
            ) -> ::core::result::Result<Self::Solutions, ::dh_runtime::IkError> {
                ::dh_runtime::numeric_ik::inverse_generated(
                    self,
                    &Self::DESCRIPTION.joints,
                    pose,
                    &::dh_runtime::numeric_ik::NumericIkOptions::DEFAULT,
                )
            }

            /// As `inverse`: the numeric solver knows no branches.
            fn inverse_branches(
                &self,
                pose: &::dh_runtime::nalgebra::Isometry3<f64>,
            ) -> ::core::result::Result<Self::Branches, ::dh_runtime::IkError> {
                ::dh_runtime::InverseKinematics::inverse(self, pose)
            }

            /// The solution the numeric solver reaches from `current` (`ik: numeric`; see
            /// `dh_runtime::numeric_ik::inverse_nearest`).
            fn inverse_nearest(
                &self,
                pose: &::dh_runtime::nalgebra::Isometry3<f64>,
                current: &[f64; #n],
            ) -> ::core::result::Result<[f64; #n], ::dh_runtime::IkError> {
                ::dh_runtime::numeric_ik::inverse_nearest_generated(
                    self,
                    &Self::DESCRIPTION.joints,
                    pose,
                    current,
                    &::dh_runtime::numeric_ik::NumericIkOptions::DEFAULT,
                )
            }
        }
    }
}
