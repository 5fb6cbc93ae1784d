//! Emission for `ik: numeric`: `InverseKinematics<N>` backed by the runtime's numeric solver on the
//! description's [`FixedChain`](dh_runtime::FixedChain), seeded by `current`.

use dh_runtime::{Convention, Description, Elementary, IkMode, JointKind};
use proc_macro2::TokenStream;
use quote::quote;

use super::literal::{borrowed_str, float};

fn elementary(e: &Elementary) -> TokenStream {
    let (variant, value) = match *e {
        Elementary::Tx(v) => (quote!(Tx), v),
        Elementary::Ty(v) => (quote!(Ty), v),
        Elementary::Tz(v) => (quote!(Tz), v),
        Elementary::Rx(v) => (quote!(Rx), v),
        Elementary::Ry(v) => (quote!(Ry), v),
        Elementary::Rz(v) => (quote!(Rz), v),
    };
    let value = float(value);
    quote!(::dh_runtime::Elementary::#variant(#value))
}

/// `description` as a `::dh_runtime::Description` expression usable in a `const`.
pub fn description_literal(description: &Description) -> TokenStream {
    let name = borrowed_str(&description.name);
    let convention = match description.convention {
        Convention::Modified => quote!(::dh_runtime::Convention::Modified),
        Convention::Standard => quote!(::dh_runtime::Convention::Standard),
    };
    let ik = match description.ik {
        IkMode::Closed => quote!(::dh_runtime::IkMode::Closed),
        IkMode::Numeric => quote!(::dh_runtime::IkMode::Numeric),
        IkMode::None => quote!(::dh_runtime::IkMode::None),
    };
    let joints = description.joints.iter().map(|j| {
        let name = borrowed_str(&j.name);
        let kind = match j.kind {
            JointKind::Revolute => quote!(::dh_runtime::JointKind::Revolute),
            JointKind::Prismatic => quote!(::dh_runtime::JointKind::Prismatic),
        };
        let (alpha, a, d, theta, sign) = (float(j.alpha), float(j.a), float(j.d), float(j.theta), float(j.sign));
        let limits = match j.limits {
            Some(l) => {
                let (lower, upper) = (float(l.lower), float(l.upper));
                quote!(::core::option::Option::Some(::dh_runtime::Limits { lower: #lower, upper: #upper }))
            }
            None => quote!(::core::option::Option::None),
        };
        let velocity = match j.velocity {
            Some(v) => {
                let v = float(v);
                quote!(::core::option::Option::Some(#v))
            }
            None => quote!(::core::option::Option::None),
        };
        quote! {
            ::dh_runtime::Joint {
                name: #name, kind: #kind, alpha: #alpha, a: #a, d: #d, theta: #theta, sign: #sign,
                limits: #limits, velocity: #velocity,
            }
        }
    });
    let base = description.base.iter().map(elementary);
    let tool = description.tool.iter().map(elementary);
    quote! {
        ::dh_runtime::Description {
            name: #name,
            convention: #convention,
            ik: #ik,
            joints: ::std::borrow::Cow::Borrowed(&[#(#joints),*]),
            base: ::std::borrow::Cow::Borrowed(&[#(#base),*]),
            tool: ::std::borrow::Cow::Borrowed(&[#(#tool),*]),
        }
    }
}

/// The numeric IK items for `ident`.
pub fn emit(description: &Description, ident: &syn::Ident) -> TokenStream {
    let n = description.dof();
    let literal = description_literal(description);
    quote! {
        impl #ident {
            /// The numeric chain behind this robot's inverse kinematics (`ik: numeric`), built on
            /// first use.
            pub fn numeric_chain() -> &'static ::dh_runtime::FixedChain<#n> {
                const DESCRIPTION: ::dh_runtime::Description = #literal;
                static CHAIN: ::std::sync::OnceLock<::dh_runtime::FixedChain<#n>> = ::std::sync::OnceLock::new();
                CHAIN.get_or_init(|| {
                    ::dh_runtime::FixedChain::from_description(&DESCRIPTION)
                        .expect("the joint count is the description's, checked at compile time")
                })
            }
        }

        impl ::dh_runtime::InverseKinematics<#n> for #ident {
            /// The distinct solutions the numeric solver reaches from its deterministic seeds
            /// (`ik: numeric`; see `dh_runtime::numeric_ik::inverse`).
            fn inverse(
                &self,
                pose: &::dh_runtime::nalgebra::Isometry3<f64>,
            ) -> ::core::result::Result<::dh_runtime::Solutions<#n>, ::dh_runtime::IkError> {
                ::dh_runtime::InverseKinematics::inverse(Self::numeric_chain(), pose)
            }

            /// The solution the numeric solver reaches from `current` (`ik: numeric`; see
            /// `dh_runtime::numeric_ik::inverse_nearest`).
            fn inverse_nearest(
                &self,
                pose: &::dh_runtime::nalgebra::Isometry3<f64>,
                current: &[f64; #n],
            ) -> ::core::result::Result<[f64; #n], ::dh_runtime::IkError> {
                ::dh_runtime::InverseKinematics::inverse_nearest(Self::numeric_chain(), pose, current)
            }
        }
    }
}
