//! Inverse kinematics: the plan built at compile time and the emission of its solver.
//!
//! `ik: closed` (the default) builds the arm's plan ([`dh_runtime::ik::plan::Plan::build`]),
//! runs the IK self-check on it (`self_check::inverse`) and emits it ([`closed`]); an arm outside
//! the families is a compile error that says what was found, points at the rows of the joints
//! involved and says how to proceed. A 7-joint arm holds its first or last joint at the free
//! parameter and solves the other six by their plan ([`redundant`]); with `free: arm_angle` an
//! S-R-S arm is solved at a value of its arm angle ([`arm_angle`]). `ik: numeric` emits the runtime's numeric solver
//! ([`numeric`]); `ik: none` emits nothing.

mod arm_angle;
mod closed;
mod numeric;
mod plan_literal;
mod redundant;
mod seven;

use dh_runtime::ik::plan::{most_solutions, ArmAngle, NotClosedForm, Plan, Redundant};
use dh_runtime::{Description, Free, IkMode};
use proc_macro2::TokenStream;

/// Why no IK could be emitted.
#[derive(Debug)]
pub enum Refusal {
    /// The arm has no closed form.
    NotClosedForm(NotClosedForm),
    /// The IK self-check failed (a bug in dh-runtime's plan or dh-macro).
    SelfCheck(String),
}

/// The `InverseKinematics` impl (and inherent IK items) for `ident`, or why none can be derived.
/// `sin_cos_forward`: whether the type has `forward_parts_sin_cos`.
pub fn emit(
    description: &Description,
    ident: &syn::Ident,
    sin_cos_forward: bool,
) -> Result<TokenStream, Refusal> {
    match description.ik {
        IkMode::None => Ok(TokenStream::new()),
        IkMode::Numeric => Ok(numeric::emit(description, ident)),
        IkMode::Closed if description.free == Free::ArmAngle => {
            let plan = ArmAngle::build(description).map_err(Refusal::NotClosedForm)?;
            crate::self_check::inverse_arm_angle(description, &plan).map_err(Refusal::SelfCheck)?;
            Ok(arm_angle::emit(
                &plan,
                plan.most_solutions(),
                ident,
                sin_cos_forward,
            ))
        }
        IkMode::Closed if description.dof() == 7 => {
            let plan = Redundant::build(description).map_err(Refusal::NotClosedForm)?;
            crate::self_check::inverse_redundant(description, &plan).map_err(Refusal::SelfCheck)?;
            Ok(redundant::emit(
                description,
                &plan,
                most_solutions(&plan.plan),
                ident,
                sin_cos_forward,
            ))
        }
        IkMode::Closed => {
            let plan = Plan::build(description).map_err(Refusal::NotClosedForm)?;
            crate::self_check::inverse(description, &plan).map_err(Refusal::SelfCheck)?;
            Ok(closed::emit(
                &plan,
                most_solutions(&plan),
                ident,
                sin_cos_forward,
            ))
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::test_robots::load;

    #[test]
    fn closed_form_parses_as_items() {
        for file in ["kr210.yaml", "ur5.yaml", "stanford.yaml"] {
            let tokens = emit(
                &load(file),
                &syn::parse_quote!(Robot),
                file != "stanford.yaml",
            )
            .unwrap_or_else(|e| panic!("{file}: {e:?}"));
            let file: syn::File = syn::parse2(tokens).unwrap();
            // The solver's inherent items and `InverseKinematics`, the position-only ones and
            // `InversePositionKinematics`.
            assert_eq!(file.items.len(), 4);
        }
    }

    #[test]
    fn seven_joint_closed_form_parses_as_items() {
        for file in ["iiwa14.yaml", "panda.yaml"] {
            let tokens = emit(&load(file), &syn::parse_quote!(Robot), true)
                .unwrap_or_else(|e| panic!("{file}: {e:?}"));
            let file: syn::File = syn::parse2(tokens).unwrap();
            // The inherent items, `InverseKinematics<7>` and `RedundantInverseKinematics<7>`.
            assert_eq!(file.items.len(), 3);
        }
    }

    #[test]
    fn a_seven_joint_arm_holds_a_joint_that_works() {
        use dh_runtime::ik::plan::Held;
        use dh_runtime::Free;
        // Without `free:` the last joint, which works for both arms.
        for file in ["iiwa14.yaml", "panda.yaml"] {
            let mut description = load(file);
            description.free = Free::Auto;
            let plan = Redundant::build(&description).unwrap();
            assert_eq!(plan.held, Held::Last, "{file}");
            assert_eq!(
                plan.plan.family_name(),
                "spherical wrist at the shoulder (mirrored)"
            );
        }
        // The iiwa with joint 1 held: the forward spherical wrist (axes 5, 6, 7 meet).
        let mut iiwa = load("iiwa14.yaml");
        iiwa.free = Free::Joint(0);
        let plan = Redundant::build(&iiwa).unwrap();
        assert_eq!(plan.held, Held::First);
        assert_eq!(plan.plan.family_name(), "spherical wrist");
        crate::self_check::inverse_redundant(&iiwa, &plan).unwrap();
        // The Panda with joint 1 held leaves no family (axes 5, 6, 7 do not meet).
        let mut panda = load("panda.yaml");
        panda.free = Free::Joint(0);
        let message = Redundant::build(&panda).unwrap_err().to_string();
        assert!(
            message.starts_with(
                "no closed-form inverse kinematics with joint 1 free: the other six joints have none"
            ),
            "{message}"
        );
        // A middle joint is refused, naming the joints that work.
        panda.free = Free::Joint(3);
        let refusal = Redundant::build(&panda).unwrap_err();
        assert!(refusal.to_string().ends_with("joint 7 works"), "{refusal}");
        assert!(refusal.help().contains("joint 7"), "{}", refusal.help());
    }

    #[test]
    fn the_arm_angle_needs_an_srs_arm() {
        let mut iiwa = load("iiwa14.yaml");
        iiwa.free = Free::ArmAngle;
        let tokens = emit(&iiwa, &syn::parse_quote!(Robot), true).unwrap();
        let file: syn::File = syn::parse2(tokens).unwrap();
        assert_eq!(file.items.len(), 3);
        // The Panda's wrist does not meet in a point (a7 = 0.088).
        let mut panda = load("panda.yaml");
        panda.free = Free::ArmAngle;
        match emit(&panda, &syn::parse_quote!(Robot), true) {
            Err(Refusal::NotClosedForm(refusal)) => {
                let message = refusal.to_string();
                assert!(
                    message
                        .contains("joint axes 5, 6 and 7 do not meet in one point (0.088 m apart)"),
                    "{message}"
                );
                assert_eq!(refusal.joints(), vec![5, 6, 7]);
            }
            other => panic!("expected a refusal, got {other:?}"),
        }
    }

    #[test]
    fn numeric_parses_as_items() {
        let mut description = load("kr210.yaml");
        description.ik = IkMode::Numeric;
        let tokens = emit(&description, &syn::parse_quote!(Kr210), true).unwrap();
        let file: syn::File = syn::parse2(tokens).unwrap();
        assert_eq!(file.items.len(), 2);
    }

    #[test]
    fn none_emits_nothing() {
        let mut description = load("kr210.yaml");
        description.ik = IkMode::None;
        assert!(emit(&description, &syn::parse_quote!(Kr210), true)
            .unwrap()
            .is_empty());
    }

    #[test]
    fn an_arm_in_no_family_is_refused_with_the_joints() {
        let mut description = load("kr210.yaml");
        description.joints.to_mut()[5].a = 0.1;
        description.joints.to_mut()[2].alpha = 0.3;
        match emit(&description, &syn::parse_quote!(Kr210), true) {
            Err(Refusal::NotClosedForm(refusal)) => {
                let message = refusal.to_string();
                assert!(
                    message.contains("joint axes 4, 5 and 6 do not meet"),
                    "{message}"
                );
                assert!(refusal.joints().contains(&6), "{refusal:?}");
                assert!(
                    refusal.help().contains("`ik: numeric`"),
                    "{}",
                    refusal.help()
                );
            }
            other => panic!("expected a refusal, got {other:?}"),
        }
    }
}
