//! The items both 7-joint parameterisations emit alike ([`redundant`](super::redundant): a held
//! joint; [`arm_angle`](super::arm_angle): the arm angle): the inherent solver at one parameter
//! value into a set and into a new set, and `inverse` / `inverse_branches` at the reference value.

use proc_macro2::TokenStream;
use quote::quote;

/// `inverse_at_into` (the plan `plan_type` of `ident`'s `IK_PLAN` run at one value of the free
/// parameter, verified by the generated forward kinematics) and `inverse_at_set`, as inherent items;
/// `doc` says what the parameter is.
pub fn solver_at(
    ident: &syn::Ident,
    plan_type: &TokenStream,
    sin_cos_forward: bool,
    doc: &str,
) -> TokenStream {
    let verify = if sin_cos_forward {
        quote!(|sin_cos: &[(f64, f64); 7], _q: &[f64; 7]| Self::forward_parts_sin_cos(sin_cos))
    } else {
        quote!(|_sin_cos: &[(f64, f64); 7], q: &[f64; 7]| Self::forward_parts(q))
    };
    quote! {
        #[doc = #doc]
        #[inline(always)]
        fn inverse_at_into<const C: usize>(
            pose: &::dh_runtime::nalgebra::Isometry3<f64>,
            free: f64,
            seed: &[f64; 7],
            mode: ::dh_runtime::__private::Mode,
            solutions: &mut ::dh_runtime::Solutions<7, C>,
        ) -> ::core::result::Result<(), ::dh_runtime::IkError> {
            // A `const`, not a `static` (see the six-joint solver): only a constant's value
            // is visible in the caller's crate, where the interpreter is inlined.
            const PLAN: #plan_type = #ident::IK_PLAN;
            PLAN.solve_at_into(
                pose,
                free,
                seed,
                mode,
                solutions,
                #verify,
                |joint| ::dh_runtime::__private::Cow::Borrowed(Self::JOINT_NAMES[joint]),
            )
        }

        /// [`inverse_at_into`](Self::inverse_at_into) (every solution, `EVERY`, or one per
        /// branch) into a new set, built in place inside the result so that it is never copied
        /// on return. The mode is a const parameter: the closure that fills the set is a
        /// function of its own, and a mode it captured would be tested at run time.
        #[inline(always)]
        fn inverse_at_set<const C: usize, const EVERY: bool>(
            pose: &::dh_runtime::nalgebra::Isometry3<f64>,
            free: f64,
        ) -> ::core::result::Result<::dh_runtime::Solutions<7, C>, ::dh_runtime::IkError> {
            ::dh_runtime::__private::filled_in_place(|solutions| {
                let mode = ::dh_runtime::__private::Mode::every(EVERY);
                Self::inverse_at_into(pose, free, &[0.0; 7], mode, solutions)
            })
        }
    }
}

/// `InverseKinematics<7>`'s associated types (`most` solutions at one value) and its `inverse` /
/// `inverse_branches` at the parameter value `reference`; `doc_inverse` documents `inverse`.
pub fn at_reference(most: usize, reference: &TokenStream, doc_inverse: &str) -> TokenStream {
    let most = proc_macro2::Literal::usize_unsuffixed(most);
    quote! {
        type Solutions = ::dh_runtime::Solutions<7, #most>;
        // One solution per branch at one parameter value: at most 8.
        type Branches = ::dh_runtime::Solutions<7, { ::dh_runtime::__private::BRANCHES }>;

        #[doc = #doc_inverse]
        #[inline]
        fn inverse(
            &self,
            pose: &::dh_runtime::nalgebra::Isometry3<f64>,
        ) -> ::core::result::Result<Self::Solutions, ::dh_runtime::IkError> {
            Self::inverse_at_set::<_, true>(pose, #reference)
        }

        /// One solution per configuration branch with the free parameter at its reference
        /// value, each joint the 2π-equivalent nearest 0 within its limits.
        #[inline]
        fn inverse_branches(
            &self,
            pose: &::dh_runtime::nalgebra::Isometry3<f64>,
        ) -> ::core::result::Result<Self::Branches, ::dh_runtime::IkError> {
            Self::inverse_at_set::<_, false>(pose, #reference)
        }
    }
}
