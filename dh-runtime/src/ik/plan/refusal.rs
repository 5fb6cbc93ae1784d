//! [`NotClosedForm`]: why an arm has no closed-form plan, with the joints involved, so that the
//! macro can point at their rows of the YAML file.

use alloc::boxed::Box;
use alloc::format;
use alloc::string::String;
use alloc::vec::Vec;
use core::fmt;

/// Why one family does not fit an arm. Joints are numbered from 1 as in the description.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum Mismatch {
    /// The family needs this joint revolute.
    Prismatic {
        /// The joint.
        joint: usize,
    },
    /// Three axes that must meet in one point do not.
    AxesDoNotMeet {
        /// The three joints.
        joints: [usize; 3],
        /// How far apart (metres): the common normal of the first two, or how far the third
        /// passes from where they meet.
        distance: f64,
    },
    /// Two axes that must meet do not.
    AxisPairDoesNotMeet {
        /// The two joints.
        joints: [usize; 2],
        /// Their common normal, metres.
        distance: f64,
    },
    /// Two axes that must not be parallel are.
    AxesParallel {
        /// The two joints.
        joints: [usize; 2],
    },
    /// Two axes that must be parallel are not.
    AxesNotParallel {
        /// The two joints.
        joints: [usize; 2],
        /// The angle between them, degrees.
        degrees: f64,
    },
    /// Two axes coincide, so the joints move the same way.
    AxesCoincide {
        /// The two joints.
        joints: [usize; 2],
    },
    /// The point a joint must move lies on its axis.
    PointOnAxis {
        /// The joint.
        joint: usize,
    },
    /// Joints 1–3 neither have axes 2 ∥ 3 nor axes 1 and 2 meeting.
    ArmNotDecoupled {
        /// The three joints.
        joints: [usize; 3],
        /// The angle between the second and third axes, degrees.
        degrees: f64,
        /// The common normal of the first and second axes, metres.
        distance: f64,
    },
}

impl Mismatch {
    /// The joints involved (1-based).
    pub fn joints(&self) -> Vec<usize> {
        match self {
            Mismatch::Prismatic { joint } | Mismatch::PointOnAxis { joint } => alloc::vec![*joint],
            Mismatch::AxesDoNotMeet { joints, .. } | Mismatch::ArmNotDecoupled { joints, .. } => {
                joints.to_vec()
            }
            Mismatch::AxesParallel { joints }
            | Mismatch::AxisPairDoesNotMeet { joints, .. }
            | Mismatch::AxesNotParallel { joints, .. }
            | Mismatch::AxesCoincide { joints } => joints.to_vec(),
        }
    }
}

/// "1, 2 and 3".
fn list(joints: &[usize]) -> String {
    match joints {
        [] => String::new(),
        [one] => format!("{one}"),
        [init @ .., last] => {
            let init: Vec<String> = init.iter().map(|j| format!("{j}")).collect();
            format!("{} and {last}", init.join(", "))
        }
    }
}

/// "1 or 7".
fn or_list(joints: &[usize]) -> String {
    list(joints).replace(" and ", " or ")
}

/// A length for a message: micrometre resolution, no trailing zeros (`0.09465 m`).
pub(super) fn metres(x: f64) -> String {
    let text = format!("{x:.6}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    format!("{text} m")
}

impl fmt::Display for Mismatch {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Mismatch::Prismatic { joint } => write!(f, "joint {joint} is prismatic"),
            Mismatch::AxesDoNotMeet { joints, distance } => write!(
                f,
                "joint axes {} do not meet in one point ({} apart)",
                list(joints),
                metres(*distance)
            ),
            Mismatch::AxesParallel { joints } => {
                write!(f, "joint axes {} are parallel", list(joints))
            }
            Mismatch::AxisPairDoesNotMeet { joints, distance } => write!(
                f,
                "joint axes {} do not meet ({} apart)",
                list(joints),
                metres(*distance)
            ),
            Mismatch::AxesNotParallel { joints, degrees } => write!(
                f,
                "joint axes {} are not parallel ({degrees:.6}° apart)",
                list(joints)
            ),
            Mismatch::AxesCoincide { joints } => {
                write!(f, "joint axes {} coincide", list(joints))
            }
            Mismatch::PointOnAxis { joint } => write!(
                f,
                "the point joint {joint} must move lies on its axis, so it cannot move it"
            ),
            Mismatch::ArmNotDecoupled {
                joints: [a, b, c],
                degrees,
                distance,
            } => write!(
                f,
                "joint axes {b} and {c} are not parallel ({degrees:.6}° apart) and joint axes {a} \
                 and {b} do not meet ({} apart)",
                metres(*distance)
            ),
        }
    }
}

/// The families the closed form solves, for messages.
pub const FAMILIES: &str = "6 joints with (a) a spherical wrist (axes 4, 5, 6 meeting in one \
    point) after axes 2 ∥ 3 with axis 1 not parallel to them, or after axes 1 and 2 meeting (joint \
    3 revolute or prismatic); (b) axes 2 ∥ 3 ∥ 4 with axis 1 not parallel to them and axes 5 and 6 \
    meeting (the Universal Robots arms); and each of them read from the tool back to the base (a \
    spherical wrist at the shoulder)";

/// How to go on without a closed form, for messages.
pub const HOW_TO_PROCEED: &str = "write `ik: numeric` (the runtime's numeric solver, seeded by \
    `current`) or `ik: none` in the robot's YAML file";

/// Why a description has no closed-form inverse kinematics.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum NotClosedForm {
    /// The families are 6-joint arms.
    NotSixJoints {
        /// The joint count found.
        found: usize,
    },
    /// No family fits: why the spherical-wrist family does not, and why the three-parallel-axes
    /// family does not (the mirrored forms were tried as well).
    NoFamily {
        /// The spherical-wrist family's mismatch.
        spherical: Mismatch,
        /// The three-parallel-axes family's mismatch.
        parallel: Mismatch,
    },
    /// `free:` names a middle joint of a 7-joint arm: the 6-joint chain left would change its
    /// geometry with the held value.
    FreeJointInMiddle {
        /// The joint named (1-based).
        joint: usize,
        /// The joints that work (1-based: 1 and/or 7).
        works: Vec<usize>,
    },
    /// The joint to hold is prismatic (the free parameter is a revolute joint's angle).
    FreeJointPrismatic {
        /// The joint (1-based).
        joint: usize,
    },
    /// Holding this joint of a 7-joint arm leaves a 6-joint chain in no family.
    HeldChain {
        /// The held joint (1-based).
        joint: usize,
        /// Why the chain left has no plan.
        reason: Box<NotClosedForm>,
    },
    /// `free: arm_angle` on an arm that is not S-R-S (axes 1, 2, 3 meeting in the shoulder, axes
    /// 5, 6, 7 in the wrist, a revolute elbow that changes the shoulder–wrist distance).
    ArmAngleNotSrs {
        /// What was found instead.
        mismatch: Mismatch,
    },
    /// Without `free:`, neither holding the last joint nor the first leaves a closed form.
    NoFreeJoint {
        /// Why holding the last joint does not.
        last: Box<NotClosedForm>,
        /// Why holding the first joint does not.
        first: Box<NotClosedForm>,
    },
    /// The joint limits allow more solutions per pose than the solver holds.
    TooManySolutions {
        /// The bound the limits give.
        most: usize,
        /// The most the solver holds.
        limit: usize,
        /// The joints whose limits allow more than one turn (1-based).
        joints: Vec<usize>,
    },
}

impl NotClosedForm {
    /// The joints involved (1-based): the rows a message points at.
    pub fn joints(&self) -> Vec<usize> {
        match self {
            NotClosedForm::NotSixJoints { .. } => Vec::new(),
            NotClosedForm::NoFamily {
                spherical,
                parallel,
            } => {
                let mut joints = spherical.joints();
                for j in parallel.joints() {
                    if !joints.contains(&j) {
                        joints.push(j);
                    }
                }
                joints
            }
            NotClosedForm::TooManySolutions { joints, .. } => joints.clone(),
            NotClosedForm::FreeJointInMiddle { joint, .. }
            | NotClosedForm::FreeJointPrismatic { joint } => alloc::vec![*joint],
            NotClosedForm::HeldChain { joint, reason } => {
                let mut joints = alloc::vec![*joint];
                joints.extend(reason.joints().into_iter().filter(|j| j != joint));
                joints
            }
            NotClosedForm::NoFreeJoint { last, .. } => last.joints(),
            NotClosedForm::ArmAngleNotSrs { mismatch } => mismatch.joints(),
        }
    }

    /// What to do about it, for a `= help:` line.
    pub fn help(&self) -> String {
        match self {
            NotClosedForm::TooManySolutions { .. } => format!(
                "narrow the limits of the joints that turn more than once, or {HOW_TO_PROCEED}"
            ),
            NotClosedForm::FreeJointInMiddle { works, .. } if !works.is_empty() => format!(
                "write `free:` with the name of joint {} (or leave `free:` out and the compiler \
                 picks), or {HOW_TO_PROCEED}",
                or_list(works)
            ),
            NotClosedForm::FreeJointInMiddle { .. } | NotClosedForm::NoFreeJoint { .. } => {
                format!(
                    "{HOW_TO_PROCEED}; the closed form of a 7-joint arm holds its first or last \
                     joint and solves the other six, which must fall into a family: {FAMILIES}"
                )
            }
            NotClosedForm::HeldChain { reason, .. } => reason.help(),
            NotClosedForm::ArmAngleNotSrs { .. } => format!(
                "hold an end joint instead (`free:` with the name of joint 1 or 7, or leave \
                 `free:` out and the compiler picks), or {HOW_TO_PROCEED}"
            ),
            _ => format!("{HOW_TO_PROCEED}; the closed form solves {FAMILIES}"),
        }
    }
}

impl fmt::Display for NotClosedForm {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            NotClosedForm::NotSixJoints { found } => write!(
                f,
                "no closed-form inverse kinematics: the arm has {found} joints, not 6 (or 7, with \
                 a free joint)"
            ),
            NotClosedForm::FreeJointInMiddle { joint, works } => {
                write!(
                    f,
                    "no closed-form inverse kinematics with joint {joint} free: holding a middle \
                     joint of a 7-joint arm leaves a 6-joint chain whose geometry changes with the \
                     held value; "
                )?;
                if works.is_empty() {
                    write!(f, "holding joint 1 or joint 7 leaves no closed form either")
                } else {
                    write!(f, "joint {} works", or_list(works))
                }
            }
            NotClosedForm::FreeJointPrismatic { joint } => write!(
                f,
                "no closed-form inverse kinematics with joint {joint} free: it is prismatic, and \
                 the free parameter is a revolute joint's angle"
            ),
            NotClosedForm::HeldChain { joint, reason } => {
                let reason = reason.to_string();
                let reason = reason
                    .strip_prefix("no closed-form inverse kinematics: ")
                    .unwrap_or(&reason);
                write!(
                    f,
                    "no closed-form inverse kinematics with joint {joint} free: the other six \
                     joints have none: {reason}"
                )
            }
            NotClosedForm::NoFreeJoint { last, first } => write!(f, "{last}; {first}"),
            NotClosedForm::ArmAngleNotSrs { mismatch } => write!(
                f,
                "no closed-form inverse kinematics with `free: arm_angle`: the arm angle needs an \
                 S-R-S arm (axes 1, 2, 3 meeting in the shoulder, axes 5, 6, 7 in the wrist), and \
                 {mismatch}"
            ),
            NotClosedForm::NoFamily {
                spherical,
                parallel,
            } => write!(
                f,
                "no closed-form inverse kinematics: {spherical}, and {parallel}; read from the \
                 tool back to the base, neither family fits either"
            ),
            NotClosedForm::TooManySolutions {
                most,
                limit,
                joints,
            } => write!(
                f,
                "no closed-form inverse kinematics: the joint limits allow up to {most} solutions \
                 per pose (branches times the 2π-equivalents of joint{} {}, which turn more than \
                 once), more than the {limit} the solver holds",
                if joints.len() == 1 { "" } else { "s" },
                list(joints)
            ),
        }
    }
}

impl std::error::Error for NotClosedForm {}
