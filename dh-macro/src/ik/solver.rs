//! The closed-form solver emitted as Rust specialised to one arm: the algorithm of
//! [`SphericalWristArm::solve`](dh_runtime::ik::SphericalWristArm::solve) (the reference it is
//! tested against) with every geometric constant folded in ([`fold`](super::fold)), every
//! compile-time decision taken here (half-turn shoulders and wrists, which joints have several
//! 2π-equivalents, free joints), and each branch verified by the arm's forward kinematics from the
//! sines and cosines the solver already has (`forward_parts_sin_cos`: no trigonometry in the check).

use std::f64::consts::TAU;

use dh_runtime::ik::angles::max_equivalents;
use dh_runtime::ik::spherical_wrist::{
    FAR_AWAY, SHOULDER_SINGULAR_DISTANCE, VERIFY_ANGLE_TOLERANCE, VERIFY_POSITION_TOLERANCE,
    WRIST_SINGULAR_SINE,
};
use dh_runtime::ik::subproblems::CLAMP_TOLERANCE;
use dh_runtime::ik::SphericalWristArm;
use proc_macro2::TokenStream;
use quote::{format_ident, quote};

use super::fold::{self, Block, Lin, V3};
use super::literal::{array, borrowed_str, float, limits};

/// The names `{stem}_x`, `{stem}_y`, `{stem}_z` as a runtime vector.
fn named(stem: &str) -> V3 {
    ["x", "y", "z"].map(|c| {
        let ident = format_ident!("{stem}_{c}");
        Lin::atom(quote!(#ident))
    })
}

/// `let [a_x, a_y, a_z] = expression;`.
fn destructure(stem: &str, expression: TokenStream) -> TokenStream {
    let [x, y, z] = ["x", "y", "z"].map(|c| format_ident!("{stem}_{c}"));
    quote! { let [#x, #y, #z] = #expression; }
}

/// `i` as an index literal without suffix (`q[2]`, not `q[2usize]`).
fn index(i: usize) -> proc_macro2::Literal {
    proc_macro2::Literal::usize_unsuffixed(i)
}

/// `[x, y, z]` of a folded vector.
fn vector_expression(v: &V3) -> TokenStream {
    let [x, y, z] = v.each_ref().map(Lin::emit);
    quote!([#x, #y, #z])
}

/// `rotation · c` for the pose's runtime rotation matrix and a constant vector.
fn rotate_constant(c: &[f64; 3]) -> V3 {
    std::array::from_fn(|i| {
        let row: V3 = std::array::from_fn(|j| {
            let (i, j) = (index(i), index(j));
            Lin::atom(quote!(rotation[(#i, #j)]))
        });
        fold::dot_constant(c, &row)
    })
}

/// The pose's translation as a runtime vector.
fn translation() -> V3 {
    [
        quote!(translation.x),
        quote!(translation.y),
        quote!(translation.z),
    ]
    .map(Lin::atom)
}

/// Whether joint `j`'s value `q` has a 2π-equivalent within its limits (always, for a free joint).
fn within_limits_check(arm: &SphericalWristArm, j: usize, q: &TokenStream) -> Option<TokenStream> {
    arm.limits[j].map(|_| {
        let l = limits(&arm.limits[j]);
        quote!(::dh_runtime::ik::angles::equivalent_range(#q, #l).1 > 0)
    })
}

/// Everything the generated `impl` needs from the solver emission.
pub struct Emitted {
    /// `fn inverse_into(pose, seed, solutions) -> Result<(), IkError>`, an inherent (private) fn.
    pub inverse_into: TokenStream,
    /// The body of `wrist_centre(pose) -> Point3<f64>`.
    pub wrist_centre: TokenStream,
    /// `const IK_JOINT_NAMES` and `const IK_LIMITS` for error messages.
    pub constants: TokenStream,
}

/// The solver of `arm` for the type `ident` (which has `forward_parts_sin_cos`).
pub fn emit(arm: &SphericalWristArm, ident: &syn::Ident) -> Emitted {
    let names = array(arm.names.iter().map(|n| borrowed_str(n)));
    let limit_list = array(arm.limits.iter().map(limits));
    let constants = quote! {
        /// Joint names, for the errors of the closed-form solver.
        const IK_JOINT_NAMES: [::std::borrow::Cow<'static, str>; 6] = #names;
        /// Joint limits `(lower, upper)` of the closed-form solver; `None` for a free joint.
        const IK_LIMITS: [::core::option::Option<(f64, f64)>; 6] = #limit_list;
    };
    let pose_parts = quote! {
        let rotation = pose.rotation.to_rotation_matrix().into_inner();
        let translation = pose.translation.vector;
    };
    let wrist_in_base = {
        let turned = rotate_constant(&arm.wrist_centre_in_tool);
        fold::plus_scaled(&turned, 1.0, &translation())
    };
    let wrist_centre = {
        let w = vector_expression(&wrist_in_base);
        quote! {
            #pose_parts
            ::dh_runtime::nalgebra::Point3::from(#w)
        }
    };
    let arms = arm_branches(arm, &wrist_in_base, &pose_parts);
    let wrist = wrist_branches(arm);
    let push = push_within_limits(arm, ident);
    let arm_within = (0..3)
        .filter_map(|j| {
            let q = {
                let j = index(j);
                quote!(arm.q[#j])
            };
            within_limits_check(arm, j, &q)
        })
        .collect::<Vec<_>>();
    let arm_within = if arm_within.is_empty() {
        quote!(true)
    } else {
        quote!(#(#arm_within)&&*)
    };
    let inverse_into = quote! {
        /// The closed-form solver, specialised to this arm: every solution within the limits into
        /// `solutions` (which must be empty); `seed` supplies the joints kept at singularities.
        #[inline(always)]
        fn inverse_into(
            pose: &::dh_runtime::nalgebra::Isometry3<f64>,
            seed: &[f64; 6],
            solutions: &mut ::dh_runtime::Solutions<6>,
        ) -> ::core::result::Result<(), ::dh_runtime::IkError> {
            // One arm branch: joints 1–3, their sines and cosines, and the tool's axis 6 and
            // reference vector seen from frame 3.
            struct Arm {
                q: [f64; 3],
                sin_cos: [(f64, f64); 3],
                axis6: [f64; 3],
                reference: [f64; 3],
            }
            // One wrist branch: joints 4–6 and their sines and cosines.
            type Wrist = ([f64; 3], [(f64, f64); 3]);
            #wrist
            #push
            ::dh_runtime::pose::validate(pose)?;
            let mut failures = ::dh_runtime::ik::spherical_wrist::Failures::default();
            let mut arms = [const { ::core::option::Option::None::<Arm> }; 4];
            #arms
            let target_rotation = rotation;
            let target_translation = translation;
            let mut arm_blocked = false;
            for arm in arms.iter().flatten() {
                // An arm branch outside the limits of joints 1–3 needs no wrist.
                if !(#arm_within) {
                    arm_blocked = true;
                    continue;
                }
                let mut wrists: [Wrist; 2] = [([0.0; 3], [(0.0, 1.0); 3]); 2];
                let count = wrist(arm, seed[3], &mut wrists);
                for (w, sc) in &wrists[..count] {
                    push(
                        &target_rotation,
                        &target_translation,
                        &[arm.q[0], arm.q[1], arm.q[2], w[0], w[1], w[2]],
                        &[arm.sin_cos[0], arm.sin_cos[1], arm.sin_cos[2], sc[0], sc[1], sc[2]],
                        solutions,
                        &mut failures,
                    );
                }
            }
            if solutions.is_empty() {
                if arm_blocked {
                    // Only on failure: score every branch over all six joints to name the joint.
                    for arm in arms.iter().flatten() {
                        let mut wrists: [Wrist; 2] = [([0.0; 3], [(0.0, 1.0); 3]); 2];
                        let count = wrist(arm, seed[3], &mut wrists);
                        for (w, _) in &wrists[..count] {
                            let q = [arm.q[0], arm.q[1], arm.q[2], w[0], w[1], w[2]];
                            failures.record_blocked(&q, &Self::IK_LIMITS);
                        }
                    }
                }
                return ::core::result::Result::Err(
                    failures.error(&Self::IK_JOINT_NAMES, &Self::IK_LIMITS),
                );
            }
            ::core::result::Result::Ok(())
        }
    };
    Emitted {
        inverse_into,
        wrist_centre,
        constants,
    }
}

/// Statements that fill `arms` (joints 1–3 of every shoulder and elbow branch) and leave
/// `rotation` and `translation` of the pose bound.
fn arm_branches(
    arm: &SphericalWristArm,
    wrist_in_base: &V3,
    pose_parts: &TokenStream,
) -> TokenStream {
    let (w1, w2) = (&arm.axes[0], &arm.axes[1]);
    let (p1, p2) = (&arm.points[0], &arm.points[1]);
    let mut block = Block::default();
    let wrist = block.bind_vector("wrist", wrist_in_base);
    let axis6 = block.bind_vector("axis6", &rotate_constant(&arm.tool_axis6));
    let reference = block.bind_vector("reference", &rotate_constant(&arm.tool_reference));
    let u = block.bind_vector("u", &fold::plus_scaled(&wrist, -1.0, &fold::constant(p1)));
    let u_norm2 = block.dot(&u, &u);
    let u_norm2 = block.bind_named("u_norm2", &u_norm2);
    let far2 = float(FAR_AWAY * FAR_AWAY);
    let far = float(arm.elbow_reach.1);
    block.push(quote! {
        if #u_norm2 > #far2 {
            // Beyond any arm (and safe from overflow in the squares below).
            return ::core::result::Result::Err(::dh_runtime::IkError::Unreachable {
                distance: #u_norm2.sqrt() - #far,
            });
        }
    });
    let along1 = fold::dot_constant(w1, &u);
    let along1 = block.bind("along1", &along1);
    let a = fold::dot_constant(w2, &u).plus_scaled(-arm.shoulder_dot, &along1);
    let a = block.bind_named("a", &a);
    let b = block.bind_named("b", &fold::dot_constant(&arm.shoulder_cross, &u));
    let d = Lin::constant(arm.shoulder_height).plus_scaled(-arm.shoulder_dot, &along1);
    let d = block.bind_named("d", &d);
    let singular_r2 = float(SHOULDER_SINGULAR_DISTANCE * SHOULDER_SINGULAR_DISTANCE);
    let singular_distance = float(SHOULDER_SINGULAR_DISTANCE);
    block.push(quote! {
        let mut shoulders = [(0.0, 0.0); 2];
        let mut shoulder_singular = false;
        let shoulder_count = match ::dh_runtime::ik::subproblems::harmonic(
            #a, #b, #d, #a * #a + #b * #b, #singular_r2,
        ) {
            ::dh_runtime::ik::subproblems::Harmonic::Two(pair) => {
                shoulders = pair;
                2
            }
            ::dh_runtime::ik::subproblems::Harmonic::One(single) => {
                shoulders[0] = single;
                1
            }
            ::dh_runtime::ik::subproblems::Harmonic::Degenerate if #d.abs() <= #singular_distance => {
                // Wrist centre on axis 1: any q1 works; keep the seed and its half-turn.
                let (s, c) = ::dh_runtime::trig::sin_cos(::dh_runtime::ik::angles::wrap(seed[0]));
                shoulders = [(c, s), (-c, -s)];
                shoulder_singular = true;
                2
            }
            ::dh_runtime::ik::subproblems::Harmonic::Degenerate => {
                return ::core::result::Result::Err(::dh_runtime::IkError::Unreachable {
                    distance: #d.abs(),
                });
            }
            ::dh_runtime::ik::subproblems::Harmonic::None { excess } => {
                return ::core::result::Result::Err(::dh_runtime::IkError::Unreachable {
                    distance: excess,
                });
            }
        };
    });
    let head = block.take();

    // Per shoulder: joint 1 undone from the wrist centre and the tool's directions.
    let (c1, s1) = (quote!(c1), quote!(s1));
    let x = fold::plus_scaled(
        &fold::plus_scaled(
            &block.rotate(w1, &c1, &s1, -1.0, &u),
            1.0,
            &fold::constant(p1),
        ),
        -1.0,
        &fold::constant(p2),
    );
    let x = block.bind_vector("x", &x);
    let axis6_1 = block.rotate(w1, &c1, &s1, -1.0, &axis6);
    let axis6_1 = block.bind_vector("axis6_1", &axis6_1);
    let reference_1 = block.rotate(w1, &c1, &s1, -1.0, &reference);
    let reference_1 = block.bind_vector("reference_1", &reference_1);
    let across = block.bind_vector("across", &fold::perpendicular(w2, &x));
    let distance2 = block.dot(&across, &across);
    let distance2 = block.bind_named("distance2", &distance2);
    let shoulder_statements = block.take();
    let second_q1 = if arm.shoulder_half_turn {
        quote! {
            else if shoulder == 1 {
                // φ ± π/2: the second shoulder is the first turned by half a turn.
                ::dh_runtime::ik::spherical_wrist::half_turn(first_q1)
            }
        }
    } else {
        TokenStream::new()
    };
    let (cos_k, sin_k) = (
        float(arm.elbow_cos_coefficient),
        float(arm.elbow_sin_coefficient),
    );
    let (half_sum, r2) = (float(arm.elbow_half_square_sum), float(arm.elbow_r2));
    let reach = {
        let (near, far) = (float(arm.elbow_reach.0), float(arm.elbow_reach.1));
        quote!((#near, #far))
    };
    let twice_phase = float(2.0 * arm.elbow_phase);

    // Per elbow: joint 2 turns the elbow's wrist centre onto the target; then joints 2 and 3 are
    // undone together (parallel axes) from the tool's directions.
    let (c3, s3) = (Lin::atom(quote!(c3)), Lin::atom(quote!(s3)));
    let reached = fold::plus_scaled(
        &fold::plus_scaled(
            &fold::constant_times(&arm.elbow_forearm, &c3),
            1.0,
            &fold::constant_times(&arm.elbow_forearm_turned, &s3),
        ),
        -1.0,
        &fold::constant(&arm.elbow_upper_arm),
    );
    let from = block.bind_vector("from", &fold::perpendicular(w2, &reached));
    let rc = block.dot(&from, &across);
    let rc = block.bind_named("rc", &rc);
    let rs = block.triple(w2, &from, &across);
    let rs = block.bind_named("rs", &rs);
    let joint2 = block.take();
    let sign = arm.parallel_sign;
    let (cos_sum, sin_sum) = if sign > 0.0 {
        (quote!(c2 * c3 - s2 * s3), quote!(s2 * c3 + c2 * s3))
    } else {
        (quote!(c2 * c3 + s2 * s3), quote!(s2 * c3 - c2 * s3))
    };
    let (cs, ss) = (quote!(cos_sum), quote!(sin_sum));
    let axis6_3 = block.rotate(w2, &cs, &ss, -1.0, &axis6_1);
    let axis6_3 = vector_expression(&axis6_3);
    let reference_3 = block.rotate(w2, &cs, &ss, -1.0, &reference_1);
    let reference_3 = vector_expression(&reference_3);
    let undo = block.take();
    quote! {
        #pose_parts
        #head
        let mut slot = 0;
        let mut first_q1 = 0.0;
        for shoulder in 0..shoulder_count {
            let (c1, s1) = shoulders[shoulder];
            let q1 = if shoulder_singular {
                // Keep the seed's value (wrapped) rather than atan2 of its sine and cosine.
                let kept = ::dh_runtime::ik::angles::wrap(seed[0]);
                if shoulder == 0 {
                    kept
                } else {
                    ::dh_runtime::ik::spherical_wrist::half_turn(kept)
                }
            } #second_q1 else {
                s1.atan2(c1)
            };
            first_q1 = q1;
            #shoulder_statements
            let mut pair = [(0.0, 0.0); 2];
            let elbow_count = match ::dh_runtime::ik::subproblems::harmonic(
                #cos_k, #sin_k, #half_sum - 0.5 * #distance2, #r2, 0.0,
            ) {
                ::dh_runtime::ik::subproblems::Harmonic::Two(two) => {
                    pair = two;
                    2
                }
                ::dh_runtime::ik::subproblems::Harmonic::One(one) => {
                    pair[0] = one;
                    1
                }
                ::dh_runtime::ik::subproblems::Harmonic::Degenerate
                | ::dh_runtime::ik::subproblems::Harmonic::None { .. } => {
                    failures.record_reach(#distance2, #reach);
                    0
                }
            };
            let mut first_q3 = 0.0;
            for (elbow, &(c3, s3)) in pair[..elbow_count].iter().enumerate() {
                // The elbow pair is φ3 ± β: the second is 2φ3 − the first.
                let q3 = if elbow == 0 {
                    s3.atan2(c3)
                } else {
                    // 2φ3 ∈ (−2π, 2π] and q3 ∈ (−π, π]: one exact step of 2π wraps it.
                    let q3 = #twice_phase - first_q3;
                    if q3 > ::core::f64::consts::PI {
                        q3 - ::core::f64::consts::TAU
                    } else if q3 <= -::core::f64::consts::PI {
                        q3 + ::core::f64::consts::TAU
                    } else {
                        q3
                    }
                };
                first_q3 = q3;
                #joint2
                let norm = (#rc * #rc + #rs * #rs).sqrt();
                let (q2, c2, s2) = if norm > 0.0 {
                    (#rs.atan2(#rc), #rc / norm, #rs / norm)
                } else {
                    // Wrist centre on axis 2: q2 does not move it; keep the seed.
                    let kept = ::dh_runtime::ik::angles::wrap(seed[1]);
                    let (s, c) = ::dh_runtime::trig::sin_cos(kept);
                    (kept, c, s)
                };
                let cos_sum = #cos_sum;
                let sin_sum = #sin_sum;
                #undo
                arms[slot] = ::core::option::Option::Some(Arm {
                    q: [q1, q2, q3],
                    sin_cos: [(s1, c1), (s2, c2), (s3, c3)],
                    axis6: #axis6_3,
                    reference: #reference_3,
                });
                slot += 1;
            }
        }
    }
}

/// `value / den` bound to `name` (a constant stays a constant; no division by 1).
fn quotient(block: &mut Block, name: &str, value: &Lin, den: f64) -> Lin {
    if den == 1.0 {
        return block.bind(name, value);
    }
    if let Some(k) = value.as_constant() {
        return Lin::constant(k / den);
    }
    let ident = quotient_named(block, name, value, den);
    Lin::atom(ident)
}

/// `let name = value / den;` (no division by 1), returned as the name.
fn quotient_named(block: &mut Block, name: &str, value: &Lin, den: f64) -> TokenStream {
    if den == 1.0 {
        return block.bind_named(name, value);
    }
    let ident = format_ident!("{name}");
    let (value, den) = (value.emit(), float(den));
    block.push(quote! { let #ident = (#value) / #den; });
    quote!(#ident)
}

/// `fn wrist(arm, seed4, out) -> usize`: joints 4–6 of one arm branch (subproblem 2 on axis 6,
/// then subproblem 1 for joint 6), how many wrist branches were written.
fn wrist_branches(arm: &SphericalWristArm) -> TokenStream {
    let (w4, w5) = (&arm.axes[3], &arm.axes[4]);
    let (k45, c56) = (arm.wrist_dot_45, arm.wrist_dot_56);
    let mut block = Block::default();
    let target = named("target");
    let tau = block.bind("tau", &fold::dot_constant(w4, &target));
    let den = 1.0 - k45 * k45;
    let a = quotient(&mut block, "a", &tau.plus(&Lin::constant(-k45 * c56)), den);
    let b = quotient(
        &mut block,
        "b",
        &Lin::constant(c56).plus_scaled(-k45, &tau),
        den,
    );
    let off = block.bind_vector("off_axis4", &fold::perpendicular(w4, &target));
    let off_norm2 = block.dot(&off, &off);
    let off_norm2 = block.bind_named("off_norm2", &off_norm2);
    let singular_sine = float(WRIST_SINGULAR_SINE);
    let g = if arm.half_turn_flip {
        // ω4 ⟂ ω5 and ω6 ∥ ω4: a = τ, b = 0 and g = |t⊥| exactly.
        quote! { let g = off_axis4; }
    } else {
        let a_tokens = a.emit();
        let b_tokens = b.emit();
        let (k, den) = (float(k45), float(den));
        let clamp = float(CLAMP_TOLERANCE);
        quote! {
            let g2 = (1.0 - #a_tokens * #a_tokens - #b_tokens * #b_tokens
                - 2.0 * #a_tokens * #b_tokens * #k) / #den;
            if g2 < -#clamp {
                // Only a non-orthogonal wrist can miss an orientation.
                return 0;
            }
            let g = g2.max(0.0).sqrt();
        }
    };
    block.push(quote! {
        let off_axis4 = #off_norm2.sqrt();
        let singular = off_axis4 < #singular_sine;
        #g
        let one_branch = singular || g == 0.0;
    });
    let head = block.take();

    // One wrist branch, for the sign `signed_g = ±g` of subproblem 2.
    let g = Lin::atom(quote!(signed_g));
    let z = fold::plus_scaled(
        &fold::plus_scaled(
            &fold::constant_times(w4, &a),
            1.0,
            &fold::constant_times(w5, &b),
        ),
        1.0,
        &fold::constant_times(&arm.wrist_cross_45, &g),
    );
    let norm5 = 1.0 - c56 * c56;
    let c5 = fold::dot_constant(&arm.wrist_axis6_perpendicular, &z);
    let c5 = quotient_named(&mut block, "c5", &c5, norm5);
    let s5 = fold::dot_constant(&arm.wrist_cross_56, &z);
    let s5 = quotient_named(&mut block, "s5", &s5, norm5);
    let joint5 = block.take();
    let from = block.bind_vector("from", &fold::perpendicular(w4, &z));
    let rc = block.dot(&from, &off);
    let rc = block.bind_named("rc", &rc);
    let rs = block.triple(w4, &from, &off);
    let rs = block.bind_named("rs", &rs);
    let joint4 = block.take();
    let reference = named("reference");
    let (c4, s4) = (quote!(c4), quote!(s4));
    let rest = block.rotate(w4, &c4, &s4, -1.0, &reference);
    let rest = block.rotate(w5, &c5, &s5, -1.0, &rest);
    let c6 = block.bind_named("c6", &fold::dot_constant(&arm.wrist_reference, &rest));
    let s6 = block.bind_named(
        "s6",
        &fold::dot_constant(&arm.wrist_reference_turned, &rest),
    );
    let joint6 = block.take();
    let branch = quote! {
        #joint5
        let (q4, c4, s4) = if singular {
            // Wrapped first, so that the angle and its sine and cosine agree for any seed.
            let kept = ::dh_runtime::ik::angles::wrap(seed4);
            let (s, c) = ::dh_runtime::trig::sin_cos(kept);
            (kept, c, s)
        } else {
            #joint4
            let norm = (#rc * #rc + #rs * #rs).sqrt();
            (#rs.atan2(#rc), #rc / norm, #rs / norm)
        };
        #joint6
        ([q4, #s5.atan2(#c5), #s6.atan2(#c6)], [(s4, c4), (#s5, #c5), (#s6, #c6)])
    };
    let branches = if arm.half_turn_flip {
        quote! {
            let signed_g = g;
            out[0] = { #branch };
            if one_branch {
                return 1;
            }
            // The flipped wrist is (q4 + π, −q5, q6 + π).
            let ([q4, q5, q6], [(s4, c4), (s5, c5), (s6, c6)]) = out[0];
            out[1] = (
                [
                    ::dh_runtime::ik::spherical_wrist::half_turn(q4),
                    -q5,
                    ::dh_runtime::ik::spherical_wrist::half_turn(q6),
                ],
                [(-s4, -c4), (-s5, c5), (-s6, -c6)],
            );
            2
        }
    } else {
        quote! {
            let flips = if one_branch { 1 } else { 2 };
            for (flip, slot) in out.iter_mut().enumerate().take(flips) {
                let signed_g = if flip == 0 { g } else { -g };
                *slot = { #branch };
            }
            flips
        }
    };
    let target_destructure = destructure("target", quote!(arm.axis6));
    let reference_destructure = destructure("reference", quote!(arm.reference));
    quote! {
        #[inline(always)]
        fn wrist(arm: &Arm, seed4: f64, out: &mut [Wrist; 2]) -> usize {
            #target_destructure
            #reference_destructure
            #head
            #branches
        }
    }
}

/// `fn push(…)`: verifies a branch by forward kinematics from its sines and cosines and appends
/// every 2π-equivalent of it within the limits (loops only for joints whose range allows several).
fn push_within_limits(arm: &SphericalWristArm, ident: &syn::Ident) -> TokenStream {
    let mut ranges = TokenStream::new();
    let mut wrist_checks = Vec::new();
    let mut loops: Vec<usize> = Vec::new();
    let mut values = Vec::new();
    for j in 0..6 {
        let at = index(j);
        let first = format_ident!("first{}", j + 1);
        let count = format_ident!("count{}", j + 1);
        let value = format_ident!("q{}", j + 1);
        match arm.limits[j] {
            None => {
                ranges.extend(quote! { let #value = ::dh_runtime::ik::angles::wrap(q[#at]); });
            }
            Some((lower, upper)) => {
                let l = limits(&arm.limits[j]);
                ranges.extend(quote! {
                    let (#first, #count) = ::dh_runtime::ik::angles::equivalent_range(q[#at], #l);
                });
                if j >= 3 {
                    wrist_checks.push(quote!(#count == 0));
                }
                let (lo, hi) = (float(lower), float(upper));
                if max_equivalents(lower, upper) > 1 {
                    loops.push(j);
                } else {
                    ranges.extend(quote! { let #value = #first.clamp(#lo, #hi); });
                }
            }
        }
        values.push(value);
    }
    let blocked = if wrist_checks.is_empty() {
        quote! { let _ = failures; }
    } else {
        quote! {
            // Joints 1–3 are within their limits already.
            if #(#wrist_checks)||* {
                failures.record_blocked(q, &#ident::IK_LIMITS);
                return;
            }
        }
    };
    // Nested loops, last joint innermost: ascending lexicographic order of the equivalents.
    let mut innermost = quote! {
        if !solutions.push([#(#values),*]) {
            return;
        }
    };
    for &j in loops.iter().rev() {
        let (lower, upper) = arm.limits[j].expect("looped joints have limits");
        let (first, count, k, value) = (
            format_ident!("first{}", j + 1),
            format_ident!("count{}", j + 1),
            format_ident!("k{}", j + 1),
            format_ident!("q{}", j + 1),
        );
        let (lo, hi, tau) = (float(lower), float(upper), float(TAU));
        innermost = quote! {
            for #k in 0..#count {
                let #value = (#first + #tau * #k as f64).clamp(#lo, #hi);
                #innermost
            }
        };
    }
    let position2 = float(VERIFY_POSITION_TOLERANCE * VERIFY_POSITION_TOLERANCE);
    let angle2 = float(VERIFY_ANGLE_TOLERANCE * VERIFY_ANGLE_TOLERANCE);
    quote! {
        #[inline(always)]
        fn push(
            target_rotation: &::dh_runtime::nalgebra::Matrix3<f64>,
            target_translation: &::dh_runtime::nalgebra::Vector3<f64>,
            q: &[f64; 6],
            sin_cos: &[(f64, f64); 6],
            solutions: &mut ::dh_runtime::Solutions<6>,
            failures: &mut ::dh_runtime::ik::spherical_wrist::Failures,
        ) {
            #ranges
            #blocked
            // ‖R₁ − R₂‖²_F = 8 sin²(θ/2) ≈ 2θ² for the angle θ between the rotations.
            let (rotation, translation) = #ident::forward_parts_sin_cos(sin_cos);
            let angle2 = 0.5 * (rotation - target_rotation).norm_squared();
            let position2 = (translation - target_translation).norm_squared();
            if !(position2 <= #position2 && angle2 <= #angle2) {
                return;
            }
            #innermost
        }
    }
}
