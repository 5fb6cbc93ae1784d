//! Emission of the closed-form inverse kinematics: the arm's plan as a `const` (every step's
//! constants folded), the `InverseKinematics<6>` impl that runs it with the generated forward
//! kinematics as its verification, and the inherent `wrist_centre` and `inverse_nearest_weighted`.
//!
//! The plan's interpreter, `Plan::solve_into`, is `#[inline(always)]` and its steps are written so
//! that constant coefficients fold (`subproblems::scale`): called on the `const` plan, the compiler
//! specialises it into straight-line code for this arm — zero terms and multiplications by ±1
//! dropped, the family's and the steps' compile-time branches (half-turn pairs, orthogonal wrists,
//! reversed chains, which joints have several 2π-equivalents) resolved. One algorithm, run by the
//! generated code and by the macro's own self-check alike.

use dh_runtime::ik::plan::{most_position_solutions, Family, Plan};
use proc_macro2::TokenStream;
use quote::quote;

use super::plan_literal;
use crate::literal::typed_float;

/// The closed-form IK items for `ident`, whose plan is `plan` and whose bound on the solutions of
/// one pose is `most`. `sin_cos_forward`: whether the type has `forward_parts_sin_cos` (all joints
/// revolute), with which branches are verified from the sines and cosines the solver already has.
pub fn emit(plan: &Plan, most: usize, ident: &syn::Ident, sin_cos_forward: bool) -> TokenStream {
    let plan_literal = plan_literal::plan(plan);
    let verify = if sin_cos_forward {
        quote!(|sin_cos: &[(f64, f64); 6], _q: &[f64; 6]| Self::forward_parts_sin_cos(sin_cos))
    } else {
        quote!(|_sin_cos: &[(f64, f64); 6], q: &[f64; 6]| Self::forward_parts(q))
    };
    let doc_plan = format!(
        "The plan of the closed-form inverse kinematics ({}), derived from the DH table at compile \
         time: the steps and their constants, from the joint axes as lines at q = 0. \
         `inverse` runs it (`dh_runtime::ik::plan::Plan::solve_into`).",
        plan.family_name()
    );
    let doc_most = format!(
        "The most solutions one pose can have within the joint limits ({most}): the capacity of \
         the solution set `inverse` returns, `dh_runtime::Solutions<6, {most}>`, which takes \
         {} bytes on the stack.",
        8 + 48 * most
    );
    let wrist_centre = match (&plan.family, plan.reversed) {
        (Family::Spherical(spherical), false) => {
            let [x, y, z] = spherical.wrist_in_tool.map(typed_float);
            quote! {
                /// The wrist centre of a tool pose: the point where joint axes 4, 5 and 6 meet
                /// when the tool is at `pose` (the write-up's equation (1), for any tool).
                #[inline]
                pub fn wrist_centre(
                    pose: &::dh_runtime::nalgebra::Isometry3<f64>,
                ) -> ::dh_runtime::nalgebra::Point3<f64> {
                    pose * ::dh_runtime::nalgebra::Point3::new(#x, #y, #z)
                }
            }
        }
        _ => TokenStream::new(),
    };
    let most_literal = proc_macro2::Literal::usize_unsuffixed(most);
    let position = position_only(ident, most_position_solutions(plan));
    quote! {
        impl #ident {
            #[doc = #doc_plan]
            pub const IK_PLAN: ::dh_runtime::__private::Plan = #plan_literal;

            #[doc = #doc_most]
            pub const MOST_SOLUTIONS: usize = #most_literal;

            #wrist_centre

            /// The closed-form solver, specialised to this arm: every solution (or one per
            /// branch) within the limits into `solutions` (which must be empty); `seed` supplies
            /// the joints kept at singularities.
            #[inline(always)]
            fn inverse_into<const C: usize>(
                pose: &::dh_runtime::nalgebra::Isometry3<f64>,
                seed: &[f64; 6],
                mode: ::dh_runtime::__private::Mode,
                solutions: &mut ::dh_runtime::Solutions<6, C>,
            ) -> ::core::result::Result<(), ::dh_runtime::IkError> {
                // A `const`, not a `static`: the interpreter is inlined into the caller's crate,
                // and only a constant's value is visible there (a `static` of the robot's crate is
                // an external symbol to it), so that the plan's fields fold.
                const PLAN: ::dh_runtime::__private::Plan = #ident::IK_PLAN;
                PLAN.solve_into(
                    pose,
                    seed,
                    mode,
                    solutions,
                    #verify,
                    |joint| ::dh_runtime::__private::Cow::Borrowed(Self::JOINT_NAMES[joint]),
                )
            }

            /// Every solution (`EVERY`) or one per branch of `pose` in a new set, built in place
            /// inside the result so that it is never copied on return. The mode is a const
            /// parameter: the closure that fills the set is a function of its own, and a mode
            /// it captured would be tested at run time on every branch.
            #[inline(always)]
            fn inverse_set<const C: usize, const EVERY: bool>(
                pose: &::dh_runtime::nalgebra::Isometry3<f64>,
                seed: &[f64; 6],
            ) -> ::core::result::Result<::dh_runtime::Solutions<6, C>, ::dh_runtime::IkError> {
                ::dh_runtime::__private::filled_in_place(|solutions| {
                    let mode = ::dh_runtime::__private::Mode::every(EVERY);
                    Self::inverse_into(pose, seed, mode, solutions)
                })
            }

            /// The solution nearest to `current` by the weighted squared joint distance
            /// Σ wᵢ (qᵢ − currentᵢ)², over every branch and every 2π-equivalent within the limits.
            /// `current` also supplies the joint values kept at singularities.
            ///
            /// Errors: as [`InverseKinematics::inverse`](::dh_runtime::InverseKinematics::inverse),
            /// and [`IkError::InvalidJoints`](::dh_runtime::IkError::InvalidJoints) for a non-finite
            /// `current` or negative or non-finite weights.
            #[inline]
            pub fn inverse_nearest_weighted(
                &self,
                pose: &::dh_runtime::nalgebra::Isometry3<f64>,
                current: &[f64; 6],
                weights: &[f64; 6],
            ) -> ::core::result::Result<[f64; 6], ::dh_runtime::IkError> {
                if !current.iter().all(|x| x.is_finite()) {
                    return ::core::result::Result::Err(::dh_runtime::IkError::InvalidJoints {
                        reason: ::dh_runtime::__private::Cow::Borrowed("`current` has a non-finite value"),
                    });
                }
                if !weights.iter().all(|w| w.is_finite() && *w >= 0.0) {
                    return ::core::result::Result::Err(::dh_runtime::IkError::InvalidJoints {
                        reason: ::dh_runtime::__private::Cow::Borrowed("the weights must be finite and non-negative"),
                    });
                }
                let mut solutions = ::dh_runtime::Solutions::<6, #most_literal>::new();
                Self::inverse_into(pose, current, ::dh_runtime::__private::Mode::Every, &mut solutions)?;
                // As `Solutions::nearest` (the first of equal minima), each distance computed once.
                let mut nearest: ::core::option::Option<(f64, [f64; 6])> = ::core::option::Option::None;
                for q in solutions.iter() {
                    let distance: f64 = (0..6)
                        .map(|j| weights[j] * (q[j] - current[j]) * (q[j] - current[j]))
                        .sum();
                    if nearest.is_none_or(|(best, _)| distance.total_cmp(&best).is_lt()) {
                        nearest = ::core::option::Option::Some((distance, *q));
                    }
                }
                match nearest {
                    ::core::option::Option::Some((_, q)) => ::core::result::Result::Ok(q),
                    // `inverse_into` returns an error rather than no solution.
                    ::core::option::Option::None => ::core::unreachable!(),
                }
            }
        }

        impl ::dh_runtime::InverseKinematics<6> for #ident {
            type Solutions = ::dh_runtime::Solutions<6, #most_literal>;
            // One solution per branch: at most 8.
            type Branches = ::dh_runtime::Solutions<6, { ::dh_runtime::__private::BRANCHES }>;

            /// Every solution within the joint limits, in closed form: every configuration
            /// branch, each with every 2π-equivalent inside the limits, each branch checked by the
            /// generated forward kinematics (1e-9 m, 1e-9 rad). Order: the branches as the plan's
            /// steps enumerate them, then the equivalents in ascending lexicographic order.
            /// Joints that a singular pose leaves free are 0.
            #[inline]
            fn inverse(
                &self,
                pose: &::dh_runtime::nalgebra::Isometry3<f64>,
            ) -> ::core::result::Result<Self::Solutions, ::dh_runtime::IkError> {
                Self::inverse_set::<_, true>(pose, &[0.0; 6])
            }

            /// One solution per configuration branch, each joint the 2π-equivalent nearest 0
            /// within its limits.
            #[inline]
            fn inverse_branches(
                &self,
                pose: &::dh_runtime::nalgebra::Isometry3<f64>,
            ) -> ::core::result::Result<Self::Branches, ::dh_runtime::IkError> {
                Self::inverse_set::<_, false>(pose, &[0.0; 6])
            }

            /// The solution nearest to `current` (every joint weighted 1); see
            #[doc = concat!("[`", stringify!(#ident), "::inverse_nearest_weighted`].")]
            #[inline]
            fn inverse_nearest(
                &self,
                pose: &::dh_runtime::nalgebra::Isometry3<f64>,
                current: &[f64; 6],
            ) -> ::core::result::Result<[f64; 6], ::dh_runtime::IkError> {
                self.inverse_nearest_weighted(pose, current, &[1.0; 6])
            }
        }

        #position
    }
}

/// The position-only inverse kinematics with the wrist held, `InversePositionKinematics`: the
/// plan's position step re-folded for the tool point (`Plan::solve_position_into`), verified by
/// the generated forward kinematics. For a plan it does not apply to, the same call returns the
/// runtime's typed error; `most` is the capacity of its solution set.
fn position_only(ident: &syn::Ident, most: usize) -> TokenStream {
    let most = proc_macro2::Literal::usize_unsuffixed(most);
    quote! {
        impl #ident {
            /// The position-only solver with the wrist held at `wrist`, specialised to this arm:
            /// every solution into `solutions` (which must be empty); `seed` supplies joints 1–3
            /// where a singular position leaves them free.
            #[inline(always)]
            fn inverse_position_into(
                position: &::dh_runtime::nalgebra::Point3<f64>,
                wrist: &[f64; 3],
                seed: &[f64; 3],
                solutions: &mut ::dh_runtime::Solutions<6, #most>,
            ) -> ::core::result::Result<(), ::dh_runtime::IkError> {
                const PLAN: ::dh_runtime::__private::Plan = #ident::IK_PLAN;
                PLAN.solve_position_into(
                    position,
                    wrist,
                    seed,
                    solutions,
                    |q: &[f64; 6]| ::dh_runtime::ForwardKinematics::forward(&#ident, q).translation.vector,
                    |joint| ::dh_runtime::__private::Cow::Borrowed(Self::JOINT_NAMES[joint]),
                )
            }
        }

        impl ::dh_runtime::InversePositionKinematics for #ident {
            type PositionSolutions = ::dh_runtime::Solutions<6, #most>;

            /// Every solution of joints 1–3 within their limits placing the tool point at
            /// `position` with joints 4–6 held at `wrist`, in closed form (the IK plan's position
            /// step, re-folded for the tool point), each checked by the generated forward
            /// kinematics (1e-9 m).
            #[inline]
            fn inverse_position_with_wrist(
                &self,
                position: &::dh_runtime::nalgebra::Point3<f64>,
                wrist: &[f64; 3],
            ) -> ::core::result::Result<Self::PositionSolutions, ::dh_runtime::IkError> {
                let mut solutions = ::dh_runtime::Solutions::new();
                Self::inverse_position_into(position, wrist, &[0.0; 3], &mut solutions)?;
                ::core::result::Result::Ok(solutions)
            }

            /// The solution with the wrist held at `current`'s nearest to `current`.
            #[inline]
            fn inverse_position_nearest(
                &self,
                position: &::dh_runtime::nalgebra::Point3<f64>,
                current: &[f64; 6],
            ) -> ::core::result::Result<[f64; 6], ::dh_runtime::IkError> {
                let [q1, q2, q3, q4, q5, q6] = *current;
                let mut solutions = ::dh_runtime::Solutions::<6, #most>::new();
                Self::inverse_position_into(position, &[q4, q5, q6], &[q1, q2, q3], &mut solutions)?;
                solutions
                    .nearest(current, &[1.0; 6])
                    .ok_or(::dh_runtime::IkError::Unreachable { distance: 0.0 })
            }
        }
    }
}
