//! Emission of an S-R-S 7-joint arm's closed-form inverse kinematics with the arm angle free
//! (`free: arm_angle`): its plan ([`ArmAngle`]) as a `const`, `InverseKinematics<7>` and
//! `RedundantInverseKinematics<7>` that run it with the generated forward kinematics as their
//! verification and the generated Jacobian for the search over the arm angle.

use dh_runtime::ik::plan::{ArmAngle, ARM_ANGLE_REFERENCE};
use proc_macro2::TokenStream;
use quote::quote;

use super::{plan_literal, seven};

/// The closed-form IK items for `ident`, an S-R-S arm whose plan is `plan` and whose bound on
/// the solutions of one pose at one arm angle is `most`.
pub fn emit(
    plan: &ArmAngle,
    most: usize,
    ident: &syn::Ident,
    sin_cos_forward: bool,
) -> TokenStream {
    let literal = plan_literal::arm_angle(plan);
    let solver_at = seven::solver_at(
        ident,
        &quote!(::dh_runtime::__private::ArmAngle),
        sin_cos_forward,
        "The closed-form solver with the arm angle at `free`, specialised to this arm: every \
         solution (or one per branch) within the limits into `solutions` (which must be empty); \
         `seed` supplies the joints a singular shoulder or wrist leaves free.",
    );
    let doc_plan = "The plan of the closed-form inverse kinematics, derived from the DH table at \
         compile time: the arm is S-R-S (axes 1, 2, 3 meet in the shoulder S, axes 5, 6, 7 in \
         the wrist W) and the free parameter is the arm angle ψ, the turn of the arm plane \
         (shoulder, elbow, wrist) about the line S→W (right-handed) from the reference plane: the \
         arm plane of the solution with joint 3 at 0 for the same wrist position and elbow \
         (Shimizu et al. 2008). `inverse_at` runs it \
         (`dh_runtime::ik::plan::ArmAngle::solve_at_into`)."
        .to_string();
    let doc_most = format!(
        "The most solutions one pose can have at one arm angle within the joint limits ({most}): \
         the capacity of the set `inverse_at` returns, `dh_runtime::Solutions<7, {most}>`, which \
         takes {} bytes on the stack.",
        8 + 56 * most
    );
    let doc_inverse = format!(
        "The solutions with the arm angle at its reference value {ARM_ANGLE_REFERENCE} rad (the \
         reference plane itself): `inverse_at(pose, reference())`. Every configuration branch \
         (elbow, shoulder, wrist), each 2π-equivalent within the limits, each checked by the \
         generated forward kinematics (1e-9 m, 1e-9 rad)."
    );
    let reference = proc_macro2::Literal::f64_suffixed(ARM_ANGLE_REFERENCE);
    let most_literal = proc_macro2::Literal::usize_unsuffixed(most);
    let at_reference = seven::at_reference(most, &quote!(#reference), &doc_inverse);
    quote! {
        impl #ident {
            #[doc = #doc_plan]
            pub const IK_PLAN: ::dh_runtime::__private::ArmAngle = #literal;

            #[doc = #doc_most]
            pub const MOST_SOLUTIONS: usize = #most_literal;

            #solver_at
        }

        impl ::dh_runtime::InverseKinematics<7> for #ident {
            #at_reference

            /// The solution closest to `current` over the whole family (every joint weighted 1):
            /// a search over the arm angle seeded at `free_of(current)`, every candidate an exact
            /// closed-form solution within the limits (see
            /// `dh_runtime::ik::plan::FreeParameter::nearest`).
            #[inline]
            fn inverse_nearest(
                &self,
                pose: &::dh_runtime::nalgebra::Isometry3<f64>,
                current: &[f64; 7],
            ) -> ::core::result::Result<[f64; 7], ::dh_runtime::IkError> {
                const PLAN: ::dh_runtime::__private::ArmAngle = #ident::IK_PLAN;
                ::dh_runtime::__private::FreeParameter::nearest(
                    &PLAN,
                    current,
                    |psi: f64, solutions: &mut ::dh_runtime::Solutions<7, #most_literal>| {
                        Self::inverse_at_into(
                            pose,
                            psi,
                            current,
                            ::dh_runtime::__private::Mode::Every,
                            solutions,
                        )
                    },
                    |q: &[f64; 7]| ::dh_runtime::Jacobian::jacobian(self, q),
                )
            }
        }

        impl ::dh_runtime::RedundantInverseKinematics<7> for #ident {
            /// Every solution with the arm angle at `free` (radians, taken modulo 2π), in closed
            /// form.
            #[inline]
            fn inverse_at(
                &self,
                pose: &::dh_runtime::nalgebra::Isometry3<f64>,
                free: f64,
            ) -> ::core::result::Result<Self::Solutions, ::dh_runtime::IkError> {
                Self::inverse_at_set::<_, true>(pose, free)
            }

            /// The arm angle of `q`, in (−π, π].
            #[inline]
            fn free_of(&self, q: &[f64; 7]) -> f64 {
                Self::IK_PLAN.free_of(q)
            }

            fn reference(&self) -> f64 {
                #reference
            }

            fn free_range(&self) -> (f64, f64) {
                Self::IK_PLAN.range()
            }
        }
    }
}
