//! Emission of a 7-joint arm's closed-form inverse kinematics: the plan of the six joints left
//! when one end joint is held ([`Redundant`]) as a `const`, `InverseKinematics<7>` and
//! `RedundantInverseKinematics<7>` that run it with the generated forward kinematics as their
//! verification and the generated Jacobian for the search over the free parameter.

use dh_runtime::ik::plan::{Held, Redundant};
use dh_runtime::Description;
use proc_macro2::TokenStream;
use quote::quote;

use super::plan_literal;

/// The closed-form IK items for `ident`, a 7-joint arm whose plan is `redundant` and whose bound
/// on the solutions of one pose at one parameter value is `most`.
pub fn emit(
    description: &Description,
    redundant: &Redundant,
    most: usize,
    ident: &syn::Ident,
    sin_cos_forward: bool,
) -> TokenStream {
    let literal = plan_literal::redundant(redundant);
    let verify = if sin_cos_forward {
        quote!(|sin_cos: &[(f64, f64); 7], _q: &[f64; 7]| Self::forward_parts_sin_cos(sin_cos))
    } else {
        quote!(|_sin_cos: &[(f64, f64); 7], q: &[f64; 7]| Self::forward_parts(q))
    };
    let index = redundant.held_index();
    let joint_name = &description.joints[index].name;
    let end = match redundant.held {
        Held::First => "first",
        Held::Last => "last",
    };
    let doc_plan = format!(
        "The plan of the closed-form inverse kinematics, derived from the DH table at compile \
         time: joint {} (`{joint_name}`, the {end} joint) is held at the free parameter and the \
         other six are solved in closed form ({}). `inverse_at` runs it \
         (`dh_runtime::ik::plan::Redundant::solve_at_into`).",
        index + 1,
        redundant.plan.family_name()
    );
    let doc_free = format!(
        "The joint (0-based) whose value is the free parameter: joint {} (`{joint_name}`).",
        index + 1
    );
    let doc_most = format!(
        "The most solutions one pose can have at one value of the free parameter within the joint \
         limits ({most}): the capacity of the set `inverse_at` returns, \
         `dh_runtime::Solutions<7, {most}>`, which takes {} bytes on the stack.",
        8 + 56 * most
    );
    let doc_inverse = format!(
        "The solutions with the free parameter (joint {}, `{joint_name}`) at its reference value \
         {} rad: `inverse_at(pose, reference())`. Every configuration branch, each 2π-equivalent \
         within the limits, each checked by the generated forward kinematics (1e-9 m, 1e-9 rad).",
        index + 1,
        redundant.reference
    );
    let most_literal = proc_macro2::Literal::usize_unsuffixed(most);
    quote! {
        impl #ident {
            #[doc = #doc_plan]
            pub const IK_PLAN: ::dh_runtime::__private::Redundant = #literal;

            #[doc = #doc_free]
            pub const FREE_JOINT: usize = #index;

            #[doc = #doc_most]
            pub const MOST_SOLUTIONS: usize = #most_literal;

            /// The closed-form solver with the free parameter at `free`, specialised to this arm:
            /// every solution (or one per branch) within the limits into `solutions` (which must
            /// be empty); `seed` supplies the joints kept at singularities.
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
                const PLAN: ::dh_runtime::__private::Redundant = #ident::IK_PLAN;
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

            /// [`inverse_at_into`](Self::inverse_at_into) into a new set, built in place inside
            /// the result so that it is never copied on return.
            #[inline(always)]
            fn inverse_at_set<const C: usize>(
                pose: &::dh_runtime::nalgebra::Isometry3<f64>,
                free: f64,
                mode: ::dh_runtime::__private::Mode,
            ) -> ::core::result::Result<::dh_runtime::Solutions<7, C>, ::dh_runtime::IkError> {
                ::dh_runtime::__private::filled_in_place(|solutions| Self::inverse_at_into(pose, free, &[0.0; 7], mode, solutions))
            }
        }

        impl ::dh_runtime::InverseKinematics<7> for #ident {
            type Solutions = ::dh_runtime::Solutions<7, #most_literal>;
            // One solution per branch at one parameter value: at most 8.
            type Branches = ::dh_runtime::Solutions<7, { ::dh_runtime::__private::BRANCHES }>;

            #[doc = #doc_inverse]
            #[inline]
            fn inverse(
                &self,
                pose: &::dh_runtime::nalgebra::Isometry3<f64>,
            ) -> ::core::result::Result<Self::Solutions, ::dh_runtime::IkError> {
                Self::inverse_at_set(pose, Self::IK_PLAN.reference, ::dh_runtime::__private::Mode::Every)
            }

            /// One solution per configuration branch with the free parameter at its reference
            /// value, each joint the 2π-equivalent nearest 0 within its limits.
            #[inline]
            fn inverse_branches(
                &self,
                pose: &::dh_runtime::nalgebra::Isometry3<f64>,
            ) -> ::core::result::Result<Self::Branches, ::dh_runtime::IkError> {
                Self::inverse_at_set(pose, Self::IK_PLAN.reference, ::dh_runtime::__private::Mode::Branches)
            }

            /// The solution closest to `current` over the whole family (every joint weighted 1):
            /// the family's point nearest `current` found in joint space with the generated
            /// Jacobian, snapped onto the closed form at its free parameter (else a search over the
            /// free parameter seeded at `free_of(current)`; near a singularity of the seven joints
            /// the numeric solver's answer is followed too); the answer is an exact closed-form
            /// solution within the limits (see `dh_runtime::ik::plan::Redundant::nearest`).
            #[inline]
            fn inverse_nearest(
                &self,
                pose: &::dh_runtime::nalgebra::Isometry3<f64>,
                current: &[f64; 7],
            ) -> ::core::result::Result<[f64; 7], ::dh_runtime::IkError> {
                const PLAN: ::dh_runtime::__private::Redundant = #ident::IK_PLAN;
                PLAN.nearest(
                    pose,
                    current,
                    |free: f64, solutions: &mut ::dh_runtime::Solutions<7, #most_literal>| {
                        Self::inverse_at_into(
                            pose,
                            free,
                            current,
                            ::dh_runtime::__private::Mode::Every,
                            solutions,
                        )
                    },
                    |q: &[f64; 7]| ::dh_runtime::Jacobian::forward_with_jacobian(self, q),
                    || {
                        ::dh_runtime::numeric_ik::inverse_nearest_generated(
                            self,
                            &Self::DESCRIPTION.joints,
                            pose,
                            current,
                            &::dh_runtime::numeric_ik::NumericIkOptions::DEFAULT,
                        )
                        .ok()
                    },
                )
            }
        }

        impl ::dh_runtime::RedundantInverseKinematics<7> for #ident {
            /// Every solution with the free parameter (joint `FREE_JOINT`) at `free`, in closed
            /// form.
            #[inline]
            fn inverse_at(
                &self,
                pose: &::dh_runtime::nalgebra::Isometry3<f64>,
                free: f64,
            ) -> ::core::result::Result<Self::Solutions, ::dh_runtime::IkError> {
                Self::inverse_at_set(pose, free, ::dh_runtime::__private::Mode::Every)
            }

            /// The value of joint `FREE_JOINT`.
            #[inline]
            fn free_of(&self, q: &[f64; 7]) -> f64 {
                q[#index]
            }

            fn reference(&self) -> f64 {
                Self::IK_PLAN.reference
            }

            fn free_range(&self) -> (f64, f64) {
                Self::IK_PLAN.range()
            }
        }
    }
}
