//! The IK plan as a `const` expression of `::dh_runtime::__private` types, step by step: what the
//! generated robot holds and runs.

use dh_runtime::ik::plan::{
    ArmAngle, Elbow, Family, Held, Parallel, Plan, Position, Redundant, Shoulder, Spherical, Third,
    Wrist,
};
use proc_macro2::TokenStream;
use quote::quote;

use crate::literal::{typed_float as float, vector};

/// The plan as a `const` expression in the robot's `impl` (its limits are `Self::LIMITS`).
pub fn plan(plan: &Plan) -> TokenStream {
    with_limits(plan, quote!(Self::LIMITS))
}

/// The plan of a 7-joint arm with one joint held, as a `const` expression in the robot's `impl`:
/// the 6-joint chain's limits are the robot's `LIMITS` without the held joint's.
pub fn redundant(redundant: &Redundant) -> TokenStream {
    let (held, chain) = match redundant.held {
        Held::First => (quote!(First), [1usize, 2, 3, 4, 5, 6]),
        Held::Last => (quote!(Last), [0usize, 1, 2, 3, 4, 5]),
    };
    let index = redundant.held_index();
    let plan = with_limits(&redundant.plan, quote!([#(Self::LIMITS[#chain]),*]));
    let (axis, point) = (vector(&redundant.axis), vector(&redundant.point));
    let reference = float(redundant.reference);
    quote! {
        ::dh_runtime::__private::Redundant {
            plan: #plan,
            held: ::dh_runtime::__private::Held::#held,
            axis: #axis,
            point: #point,
            limits: Self::LIMITS[#index],
            reference: #reference,
        }
    }
}

/// The plan of an S-R-S arm with the arm angle free, as a `const` expression in the robot's
/// `impl` (its limits are `Self::LIMITS`).
pub fn arm_angle(plan: &ArmAngle) -> TokenStream {
    let axes = plan.axes.iter().map(vector);
    let (shoulder, wrist_in_tool) = (vector(&plan.shoulder), vector(&plan.wrist_in_tool));
    let (wrist_from_elbow, shoulder_from_elbow) = (
        vector(&plan.wrist_from_elbow),
        vector(&plan.shoulder_from_elbow),
    );
    let elbow = plan.elbow.map(float);
    let tool_back = plan.tool_back.iter().map(vector);
    let shoulder_reference = plan.shoulder_reference.iter().map(vector);
    let wrist_reference = plan.wrist_reference.iter().map(vector);
    quote! {
        ::dh_runtime::__private::ArmAngle {
            axes: [#(#axes),*],
            shoulder: #shoulder,
            wrist_in_tool: #wrist_in_tool,
            wrist_from_elbow: #wrist_from_elbow,
            shoulder_from_elbow: #shoulder_from_elbow,
            elbow: [#(#elbow),*],
            tool_back: [#(#tool_back),*],
            shoulder_reference: [#(#shoulder_reference),*],
            wrist_reference: [#(#wrist_reference),*],
            limits: Self::LIMITS,
        }
    }
}

fn with_limits(plan: &Plan, limits: TokenStream) -> TokenStream {
    let family = match &plan.family {
        Family::Spherical(s) => {
            let s = spherical(s);
            quote!(::dh_runtime::__private::Family::Spherical(#s))
        }
        Family::Parallel(p) => {
            let p = parallel(p);
            quote!(::dh_runtime::__private::Family::Parallel(#p))
        }
    };
    let reversed = plan.reversed;
    let prismatic = plan.prismatic;
    // The limits are the robot's own `LIMITS`, emitted once by the forward kinematics.
    quote! {
        ::dh_runtime::__private::Plan {
            family: #family,
            reversed: #reversed,
            limits: #limits,
            prismatic: [#(#prismatic),*],
            ranges: ::dh_runtime::__private::Plan::joint_ranges(&#limits, &[#(#prismatic),*]),
        }
    }
}

fn spherical(s: &Spherical) -> TokenStream {
    let (wrist_in_tool, tool_axis6, tool_reference) = (
        vector(&s.wrist_in_tool),
        vector(&s.tool_axis6),
        vector(&s.tool_reference),
    );
    let position = position(&s.position);
    let wrist = wrist(&s.wrist);
    quote! {
        ::dh_runtime::__private::Spherical {
            wrist_in_tool: #wrist_in_tool,
            tool_axis6: #tool_axis6,
            tool_reference: #tool_reference,
            position: #position,
            wrist: #wrist,
        }
    }
}

fn position(p: &Position) -> TokenStream {
    match p {
        Position::Parallel {
            shoulder: s,
            point2,
            elbow: e,
        } => {
            let (s, point2, e) = (shoulder(s), vector(point2), elbow(e));
            quote! {
                ::dh_runtime::__private::Position::Parallel {
                    shoulder: #s,
                    point2: #point2,
                    elbow: #e,
                }
            }
        }
        Position::Intersecting {
            centre,
            axis1,
            axis2,
            dot12,
            cross12,
            third,
            reach,
        } => {
            let [centre, axis1, axis2, cross12] = [centre, axis1, axis2, cross12].map(vector);
            let (dot12, reach) = (float(*dot12), float(*reach));
            let third = match third {
                Third::Revolute {
                    axis,
                    arm,
                    centre,
                    cos_coefficient,
                    sin_coefficient,
                    offset,
                    r2,
                    reach: (near, far),
                } => {
                    let [axis, arm, centre] = [axis, arm, centre].map(vector);
                    let [a, b, offset, r2, near, far] = [
                        *cos_coefficient,
                        *sin_coefficient,
                        *offset,
                        *r2,
                        *near,
                        *far,
                    ]
                    .map(float);
                    quote! {
                        ::dh_runtime::__private::Third::Revolute {
                            axis: #axis, arm: #arm, centre: #centre,
                            cos_coefficient: #a, sin_coefficient: #b, offset: #offset, r2: #r2,
                            reach: (#near, #far),
                        }
                    }
                }
                Third::Prismatic {
                    direction,
                    offset,
                    along,
                    across2,
                } => {
                    let [direction, offset] = [direction, offset].map(vector);
                    let [along, across2] = [*along, *across2].map(float);
                    quote! {
                        ::dh_runtime::__private::Third::Prismatic {
                            direction: #direction, offset: #offset, along: #along, across2: #across2,
                        }
                    }
                }
            };
            quote! {
                ::dh_runtime::__private::Position::Intersecting {
                    centre: #centre, axis1: #axis1, axis2: #axis2, dot12: #dot12,
                    cross12: #cross12, third: #third, reach: #reach,
                }
            }
        }
    }
}

fn shoulder(s: &Shoulder) -> TokenStream {
    let [axis, point, normal, cross] = [&s.axis, &s.point, &s.normal, &s.cross].map(vector);
    let [dot, height, reach] = [s.dot, s.height, s.reach].map(float);
    let half_turn = s.half_turn;
    quote! {
        ::dh_runtime::__private::Shoulder {
            axis: #axis, point: #point, normal: #normal, cross: #cross, dot: #dot,
            height: #height, half_turn: #half_turn, reach: #reach,
        }
    }
}

fn elbow(e: &Elbow) -> TokenStream {
    let [axis2, forearm, forearm_turned, upper_arm] =
        [&e.axis2, &e.forearm, &e.forearm_turned, &e.upper_arm].map(vector);
    let [cos_k, sin_k, half_sum, r2, near, far, twice_phase, sign] = [
        e.cos_coefficient,
        e.sin_coefficient,
        e.half_square_sum,
        e.r2,
        e.reach.0,
        e.reach.1,
        e.twice_phase,
        e.parallel_sign,
    ]
    .map(float);
    quote! {
        ::dh_runtime::__private::Elbow {
            axis2: #axis2, forearm: #forearm, forearm_turned: #forearm_turned,
            upper_arm: #upper_arm, cos_coefficient: #cos_k, sin_coefficient: #sin_k,
            half_square_sum: #half_sum, r2: #r2, reach: (#near, #far),
            twice_phase: #twice_phase, parallel_sign: #sign,
        }
    }
}

fn wrist(w: &Wrist) -> TokenStream {
    let [axis4, axis5, axis6, cross45, cross56, perpendicular, reference, turned] = [
        &w.axis4,
        &w.axis5,
        &w.axis6,
        &w.cross45,
        &w.cross56,
        &w.axis6_perpendicular,
        &w.reference,
        &w.reference_turned,
    ]
    .map(vector);
    let [dot45, dot56] = [w.dot45, w.dot56].map(float);
    let flip5 = vector(&w.flip5);
    let orthogonal = w.orthogonal;
    quote! {
        ::dh_runtime::__private::Wrist {
            axis4: #axis4, axis5: #axis5, axis6: #axis6, cross45: #cross45,
            orthogonal: #orthogonal, dot45: #dot45, dot56: #dot56, cross56: #cross56,
            axis6_perpendicular: #perpendicular, reference: #reference,
            reference_turned: #turned, flip5: #flip5,
        }
    }
}

fn parallel(p: &Parallel) -> TokenStream {
    let shoulder = shoulder(&p.shoulder);
    let elbow = elbow(&p.elbow);
    let w = &p.wrist;
    let [normal, axis5, axis6, spin, spin_turned] =
        [&w.normal, &w.axis5, &w.axis6, &w.spin, &w.spin_turned].map(vector);
    let [a, b, offset, r2, twice_phase] = [
        w.cos_coefficient,
        w.sin_coefficient,
        w.offset,
        w.r2,
        w.twice_phase,
    ]
    .map(float);
    let orthogonal = w.orthogonal;
    let [point2, in_tool, tool_axis6, offset_vector] =
        [&p.point2, &p.intersection_in_tool, &p.tool_axis6, &p.offset].map(vector);
    let rows = |m: &[[f64; 3]; 3]| {
        let [a, b, c] = m.each_ref().map(vector);
        quote!([#a, #b, #c])
    };
    let (rotation, transposed) = (rows(&p.tool_rotation), rows(&p.tool_rotation_transposed));
    let [sign3, sign4] = [p.sign3, p.sign4].map(float);
    quote! {
        ::dh_runtime::__private::Parallel {
            shoulder: #shoulder,
            point2: #point2,
            elbow: #elbow,
            wrist: ::dh_runtime::__private::ParallelWrist {
                normal: #normal, axis5: #axis5, axis6: #axis6, cos_coefficient: #a,
                sin_coefficient: #b, offset: #offset, r2: #r2, orthogonal: #orthogonal,
                spin: #spin, spin_turned: #spin_turned, twice_phase: #twice_phase,
            },
            intersection_in_tool: #in_tool,
            tool_axis6: #tool_axis6,
            tool_rotation: #rotation,
            tool_rotation_transposed: #transposed,
            offset: #offset_vector,
            sign3: #sign3,
            sign4: #sign4,
        }
    }
}
