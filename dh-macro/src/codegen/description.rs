//! The description as a `const` expression of `::dh_runtime` types (every `Cow` borrowed).

use dh_runtime::{Convention, Description, Elementary, Free, IkMode, Joint, JointKind, Limits};
use proc_macro2::TokenStream;
use quote::quote;

use crate::literal::{borrowed_str, float};

/// `::dh_runtime::Description { ... }`, usable in a `const`.
pub fn tokens(description: &Description) -> TokenStream {
    let name = borrowed_str(&description.name);
    let convention = match description.convention {
        Convention::Modified => quote! { Modified },
        Convention::Standard => quote! { Standard },
    };
    let ik = match description.ik {
        IkMode::Closed => quote! { Closed },
        IkMode::Numeric => quote! { Numeric },
        IkMode::None => quote! { None },
    };
    let free = match description.free {
        Free::Auto => quote! { Auto },
        Free::Joint(index) => quote! { Joint(#index) },
        Free::ArmAngle => quote! { ArmAngle },
    };
    let joints = description.joints.iter().map(joint);
    let base = description.base.iter().map(elementary);
    let tool = description.tool.iter().map(elementary);
    quote! {
        ::dh_runtime::Description {
            name: #name,
            convention: ::dh_runtime::Convention::#convention,
            ik: ::dh_runtime::IkMode::#ik,
            free: ::dh_runtime::Free::#free,
            joints: ::dh_runtime::__private::Cow::Borrowed(&[#(#joints),*]),
            base: ::dh_runtime::__private::Cow::Borrowed(&[#(#base),*]),
            tool: ::dh_runtime::__private::Cow::Borrowed(&[#(#tool),*]),
        }
    }
}

/// `::dh_runtime::Limits { lower, upper }`.
pub fn limits(limits: &Limits) -> TokenStream {
    let (lower, upper) = (float(limits.lower), float(limits.upper));
    quote! { ::dh_runtime::Limits { lower: #lower, upper: #upper } }
}

fn joint(joint: &Joint) -> TokenStream {
    let name = borrowed_str(&joint.name);
    let kind = match joint.kind {
        JointKind::Revolute => quote! { Revolute },
        JointKind::Prismatic => quote! { Prismatic },
    };
    let [alpha, a, d, theta, sign] =
        [joint.alpha, joint.a, joint.d, joint.theta, joint.sign].map(float);
    let limits = match &joint.limits {
        Some(l) => {
            let l = limits(l);
            quote! { ::core::option::Option::Some(#l) }
        }
        None => quote! { ::core::option::Option::None },
    };
    let velocity = match joint.velocity {
        Some(v) => {
            let v = float(v);
            quote! { ::core::option::Option::Some(#v) }
        }
        None => quote! { ::core::option::Option::None },
    };
    quote! {
        ::dh_runtime::Joint {
            name: #name,
            kind: ::dh_runtime::JointKind::#kind,
            alpha: #alpha,
            a: #a,
            d: #d,
            theta: #theta,
            sign: #sign,
            limits: #limits,
            velocity: #velocity,
        }
    }
}

fn elementary(e: &Elementary) -> TokenStream {
    let (variant, value) = match *e {
        Elementary::Tx(v) => (quote! { Tx }, v),
        Elementary::Ty(v) => (quote! { Ty }, v),
        Elementary::Tz(v) => (quote! { Tz }, v),
        Elementary::Rx(v) => (quote! { Rx }, v),
        Elementary::Ry(v) => (quote! { Ry }, v),
        Elementary::Rz(v) => (quote! { Rz }, v),
    };
    let value = float(value);
    quote! { ::dh_runtime::Elementary::#variant(#value) }
}
