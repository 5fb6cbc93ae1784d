//! Emission of a 7-joint arm's closed-form inverse kinematics: the plan of the six joints left
//! when one end joint is held ([`Redundant`]) as a `const`, `InverseKinematics<7>` and
//! `RedundantInverseKinematics<7>` that run it with the generated forward kinematics as their
//! verification and the generated Jacobian for the search over the free parameter.

use dh_runtime::ik::plan::{Held, Redundant};
use dh_runtime::Description;
use proc_macro2::TokenStream;
use quote::quote;

use super::{plan_literal, seven};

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
    let solver_at = seven::solver_at(
        ident,
        &quote!(::dh_runtime::__private::Redundant),
        sin_cos_forward,
        "The closed-form solver with the free parameter at `free`, specialised to this arm: every \
         solution (or one per branch) within the limits into `solutions` (which must be empty); \
         `seed` supplies the joints kept at singularities.",
    );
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
    let at_reference = seven::at_reference(most, &quote!(Self::IK_PLAN.reference), &doc_inverse);
    quote! {
        impl #ident {
            #[doc = #doc_plan]
            pub const IK_PLAN: ::dh_runtime::__private::Redundant = #literal;

            #[doc = #doc_free]
            pub const FREE_JOINT: usize = #index;

            #[doc = #doc_most]
            pub const MOST_SOLUTIONS: usize = #most_literal;

            #solver_at
        }

        impl ::dh_runtime::InverseKinematics<7> for #ident {
            #at_reference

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
                Self::inverse_at_set::<_, true>(pose, free)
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
