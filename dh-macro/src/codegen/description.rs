//! The description as a `const` expression of `::dh_runtime` types (every `Cow` borrowed).

use dh_runtime::{Convention, Description, Elementary, IkMode, Joint, JointKind, Limits};
use proc_macro2::{Literal, TokenStream};
use quote::quote;

/// `::dh_runtime::Description { ... }`, usable in a `const`.
pub fn tokens(description: &Description) -> TokenStream {
    let name = description.name.as_ref();
    let convention = match description.convention {
        Convention::Modified => quote! { Modified },
        Convention::Standard => quote! { Standard },
    };
    let ik = match description.ik {
        IkMode::Closed => quote! { Closed },
        IkMode::Numeric => quote! { Numeric },
        IkMode::None => quote! { None },
    };
    let joints = description.joints.iter().map(joint);
    let base = description.base.iter().map(elementary);
    let tool = description.tool.iter().map(elementary);
    quote! {
        ::dh_runtime::Description {
            name: ::std::borrow::Cow::Borrowed(#name),
            convention: ::dh_runtime::Convention::#convention,
            ik: ::dh_runtime::IkMode::#ik,
            joints: ::std::borrow::Cow::Borrowed(&[#(#joints),*]),
            base: ::std::borrow::Cow::Borrowed(&[#(#base),*]),
            tool: ::std::borrow::Cow::Borrowed(&[#(#tool),*]),
        }
    }
}

/// An f64 literal that reads back to the same bits (`-` as a separate token).
pub fn number(value: f64) -> TokenStream {
    let literal = Literal::f64_unsuffixed(value.abs());
    if value.is_sign_negative() {
        quote! { -#literal }
    } else {
        quote! { #literal }
    }
}

/// `::dh_runtime::Limits { lower, upper }`.
pub fn limits(limits: &Limits) -> TokenStream {
    let (lower, upper) = (number(limits.lower), number(limits.upper));
    quote! { ::dh_runtime::Limits { lower: #lower, upper: #upper } }
}

fn joint(joint: &Joint) -> TokenStream {
    let name = joint.name.as_ref();
    let kind = match joint.kind {
        JointKind::Revolute => quote! { Revolute },
        JointKind::Prismatic => quote! { Prismatic },
    };
    let [alpha, a, d, theta, sign] =
        [joint.alpha, joint.a, joint.d, joint.theta, joint.sign].map(number);
    let limits = match &joint.limits {
        Some(l) => {
            let l = limits(l);
            quote! { ::core::option::Option::Some(#l) }
        }
        None => quote! { ::core::option::Option::None },
    };
    let velocity = match joint.velocity {
        Some(v) => {
            let v = number(v);
            quote! { ::core::option::Option::Some(#v) }
        }
        None => quote! { ::core::option::Option::None },
    };
    quote! {
        ::dh_runtime::Joint {
            name: ::std::borrow::Cow::Borrowed(#name),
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
    let value = number(value);
    quote! { ::dh_runtime::Elementary::#variant(#value) }
}
