//! Emission of the closed-form solver: the straight-line solver specialised to the arm
//! ([`solver`](super::solver)), the `InverseKinematics<6>` impl and the inherent `wrist_centre`
//! and `inverse_nearest_weighted`, and the arm's geometry as a `const` of literals (the input of
//! the runtime reference solver, for tests and tools).

use dh_runtime::ik::SphericalWristArm;
use proc_macro2::TokenStream;
use quote::quote;

use super::literal::{array, borrowed_str, float, limits, vector};
use super::solver;

/// The geometry as a `::dh_runtime::ik::SphericalWristArm { .. }` expression.
fn geometry(arm: &SphericalWristArm) -> TokenStream {
    let names = array(arm.names.iter().map(|n| borrowed_str(n)));
    let limit_list = array(arm.limits.iter().map(limits));
    let axes = array(arm.axes.iter().map(vector));
    let points = array(arm.points.iter().map(vector));
    let v = vector;
    let f = |x: f64| float(x);
    let wrist_centre_zero = v(&arm.wrist_centre_zero);
    let wrist_centre_in_tool = v(&arm.wrist_centre_in_tool);
    let shoulder_cross = v(&arm.shoulder_cross);
    let shoulder_dot = f(arm.shoulder_dot);
    let shoulder_height = f(arm.shoulder_height);
    let shoulder_half_turn = arm.shoulder_half_turn;
    let elbow_phase = f(arm.elbow_phase);
    let elbow_forearm = v(&arm.elbow_forearm);
    let elbow_forearm_turned = v(&arm.elbow_forearm_turned);
    let elbow_upper_arm = v(&arm.elbow_upper_arm);
    let elbow_cos_coefficient = f(arm.elbow_cos_coefficient);
    let elbow_sin_coefficient = f(arm.elbow_sin_coefficient);
    let elbow_half_square_sum = f(arm.elbow_half_square_sum);
    let elbow_r2 = f(arm.elbow_r2);
    let (near, far) = (f(arm.elbow_reach.0), f(arm.elbow_reach.1));
    let parallel_sign = f(arm.parallel_sign);
    let wrist_dot_45 = f(arm.wrist_dot_45);
    let wrist_dot_56 = f(arm.wrist_dot_56);
    let wrist_cross_45 = v(&arm.wrist_cross_45);
    let wrist_cross_56 = v(&arm.wrist_cross_56);
    let wrist_axis6_perpendicular = v(&arm.wrist_axis6_perpendicular);
    let wrist_reference = v(&arm.wrist_reference);
    let wrist_reference_turned = v(&arm.wrist_reference_turned);
    let tool_axis6 = v(&arm.tool_axis6);
    let tool_reference = v(&arm.tool_reference);
    let half_turn_flip = arm.half_turn_flip;
    quote! {
        ::dh_runtime::ik::SphericalWristArm {
            names: #names,
            limits: #limit_list,
            axes: #axes,
            points: #points,
            wrist_centre_zero: #wrist_centre_zero,
            wrist_centre_in_tool: #wrist_centre_in_tool,
            shoulder_cross: #shoulder_cross,
            shoulder_dot: #shoulder_dot,
            shoulder_height: #shoulder_height,
            shoulder_half_turn: #shoulder_half_turn,
            elbow_forearm: #elbow_forearm,
            elbow_forearm_turned: #elbow_forearm_turned,
            elbow_upper_arm: #elbow_upper_arm,
            elbow_cos_coefficient: #elbow_cos_coefficient,
            elbow_sin_coefficient: #elbow_sin_coefficient,
            elbow_phase: #elbow_phase,
            elbow_half_square_sum: #elbow_half_square_sum,
            elbow_r2: #elbow_r2,
            elbow_reach: (#near, #far),
            parallel_sign: #parallel_sign,
            wrist_dot_45: #wrist_dot_45,
            wrist_dot_56: #wrist_dot_56,
            wrist_cross_45: #wrist_cross_45,
            wrist_cross_56: #wrist_cross_56,
            wrist_axis6_perpendicular: #wrist_axis6_perpendicular,
            wrist_reference: #wrist_reference,
            wrist_reference_turned: #wrist_reference_turned,
            tool_axis6: #tool_axis6,
            tool_reference: #tool_reference,
            half_turn_flip: #half_turn_flip,
        }
    }
}

/// The closed-form IK items for `ident`, whose geometry is `arm`.
pub fn emit(arm: &SphericalWristArm, ident: &syn::Ident) -> TokenStream {
    let geometry = geometry(arm);
    let doc_geometry = format!(
        "The geometry of the closed-form inverse kinematics, derived from the DH table at compile \
         time: joint axes as lines at q = 0 (wrist centre at q = 0: {:?} m; wrist centre in tool \
         coordinates: {:?} m). The emitted solver has it folded in; \
         `INVERSE_GEOMETRY.solve(pose, seed, Self::forward_parts)` is the runtime reference it is \
         tested against.",
        arm.wrist_centre_zero, arm.wrist_centre_in_tool
    );
    let solver::Emitted {
        inverse_into,
        wrist_centre,
        constants,
    } = solver::emit(arm, ident);
    let inverse_into = super::fold::prune_unused_lets(inverse_into);
    quote! {
        impl #ident {
            #[doc = #doc_geometry]
            pub const INVERSE_GEOMETRY: ::dh_runtime::ik::SphericalWristArm = #geometry;

            #constants

            /// The wrist centre of a tool pose: the point where joint axes 4, 5 and 6 meet when the
            /// tool is at `pose` (the write-up's equation (1), for any tool).
            #[inline]
            pub fn wrist_centre(
                pose: &::dh_runtime::nalgebra::Isometry3<f64>,
            ) -> ::dh_runtime::nalgebra::Point3<f64> {
                #wrist_centre
            }

            #inverse_into

            /// The solution nearest to `current` by the weighted squared joint distance
            /// Σ wᵢ (qᵢ − currentᵢ)², over every branch and every 2π-equivalent within the limits.
            /// `current` also supplies the joint values kept at singularities (joint 1 with the
            /// wrist centre on axis 1, joint 4 when axes 4 and 6 line up).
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
                        reason: "`current` has a non-finite value".into(),
                    });
                }
                if !weights.iter().all(|w| w.is_finite() && *w >= 0.0) {
                    return ::core::result::Result::Err(::dh_runtime::IkError::InvalidJoints {
                        reason: "the weights must be finite and non-negative".into(),
                    });
                }
                let mut solutions = ::dh_runtime::Solutions::new();
                Self::inverse_into(pose, current, &mut solutions)?;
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
                nearest.map(|(_, q)| q).ok_or_else(|| {
                    ::dh_runtime::ik::spherical_wrist::Failures::default()
                        .error(&Self::IK_JOINT_NAMES, &Self::IK_LIMITS)
                })
            }
        }

        impl ::dh_runtime::InverseKinematics<6> for #ident {
            /// Every solution within the joint limits, in closed form: shoulder × elbow × wrist
            /// branches (up to 8), each with every 2π-equivalent inside the limits, each branch
            /// checked by the generated forward kinematics from the branch's sines and cosines
            /// (1e-9 m, 1e-9 rad). Order: shoulder, elbow, wrist
            /// branch, then the equivalents in ascending lexicographic order. Singular joints
            /// (joint 1 with the wrist centre on axis 1, joint 4 at a wrist singularity) are 0.
            #[inline]
            fn inverse(
                &self,
                pose: &::dh_runtime::nalgebra::Isometry3<f64>,
            ) -> ::core::result::Result<::dh_runtime::Solutions<6>, ::dh_runtime::IkError> {
                // Built in place inside the result, so the 3 KB set is never copied on return.
                let mut result = ::core::result::Result::Ok(::dh_runtime::Solutions::new());
                if let ::core::result::Result::Ok(solutions) = &mut result {
                    if let ::core::result::Result::Err(error) =
                        Self::inverse_into(pose, &[0.0; 6], solutions)
                    {
                        result = ::core::result::Result::Err(error);
                    }
                }
                result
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
    }
}
