//! Emission of an S-R-S 7-joint arm's closed-form inverse kinematics with the arm angle free
//! (`free: arm_angle`): its plan ([`ArmAngle`]) as a `const`, `InverseKinematics<7>` and
//! `RedundantInverseKinematics<7>` that run it with the generated forward kinematics as their
//! verification and the generated Jacobian for the search over the arm angle.

use dh_runtime::ik::plan::{ArmAngle, ARM_ANGLE_REFERENCE};
use proc_macro2::TokenStream;
use quote::quote;

use super::plan_literal;

/// The closed-form IK items for `ident`, an S-R-S arm whose plan is `plan` and whose bound on
/// the solutions of one pose at one arm angle is `most`.
pub fn emit(
    plan: &ArmAngle,
    most: usize,
    ident: &syn::Ident,
    sin_cos_forward: bool,
) -> TokenStream {
    let literal = plan_literal::arm_angle(plan);
    let verify = if sin_cos_forward {
        quote!(|sin_cos: &[(f64, f64); 7], _q: &[f64; 7]| Self::forward_parts_sin_cos(sin_cos))
    } else {
        quote!(|_sin_cos: &[(f64, f64); 7], q: &[f64; 7]| Self::forward_parts(q))
    };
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
    quote! {
        impl #ident {
            #[doc = #doc_plan]
            pub const IK_PLAN: ::dh_runtime::__private::ArmAngle = #literal;

            #[doc = #doc_most]
            pub const MOST_SOLUTIONS: usize = #most_literal;

            /// The closed-form solver with the arm angle at `psi`, specialised to this arm: every
            /// solution (or one per branch) within the limits into `solutions` (which must be
            /// empty); `seed` supplies the joints a singular shoulder or wrist leaves free.
            #[inline(always)]
            fn inverse_at_into<const C: usize>(
                pose: &::dh_runtime::nalgebra::Isometry3<f64>,
                psi: f64,
                seed: &[f64; 7],
                mode: ::dh_runtime::__private::Mode,
                solutions: &mut ::dh_runtime::Solutions<7, C>,
            ) -> ::core::result::Result<(), ::dh_runtime::IkError> {
                // A `const`, not a `static` (see the six-joint solver): only a constant's value
                // is visible in the caller's crate, where the solver is inlined.
                const PLAN: ::dh_runtime::__private::ArmAngle = #ident::IK_PLAN;
                PLAN.solve_at_into(
                    pose,
                    psi,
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
                psi: f64,
                mode: ::dh_runtime::__private::Mode,
            ) -> ::core::result::Result<::dh_runtime::Solutions<7, C>, ::dh_runtime::IkError> {
                ::dh_runtime::__private::filled_in_place(|solutions| Self::inverse_at_into(pose, psi, &[0.0; 7], mode, solutions))
            }
        }

        impl ::dh_runtime::InverseKinematics<7> for #ident {
            type Solutions = ::dh_runtime::Solutions<7, #most_literal>;
            // One solution per branch at one arm angle: at most 8.
            type Branches = ::dh_runtime::Solutions<7, { ::dh_runtime::__private::BRANCHES }>;

            #[doc = #doc_inverse]
            #[inline]
            fn inverse(
                &self,
                pose: &::dh_runtime::nalgebra::Isometry3<f64>,
            ) -> ::core::result::Result<Self::Solutions, ::dh_runtime::IkError> {
                Self::inverse_at_set(pose, #reference, ::dh_runtime::__private::Mode::Every)
            }

            /// One solution per configuration branch with the arm angle at its reference value,
            /// each joint the 2π-equivalent nearest 0 within its limits.
            #[inline]
            fn inverse_branches(
                &self,
                pose: &::dh_runtime::nalgebra::Isometry3<f64>,
            ) -> ::core::result::Result<Self::Branches, ::dh_runtime::IkError> {
                Self::inverse_at_set(pose, #reference, ::dh_runtime::__private::Mode::Branches)
            }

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
                Self::inverse_at_set(pose, free, ::dh_runtime::__private::Mode::Every)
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
