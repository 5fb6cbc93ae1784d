//! The URDF chain from base to tip: its forward kinematics (the reference the import is checked
//! against) and its joint axes as lines in the base link's frame at q = 0.

use nalgebra::{Isometry3, Translation3, Unit, UnitQuaternion, Vector3};

use super::tree::Path;
use super::xml::{JointType, Place, Robot};
use crate::Diagnostic;

/// An axis shorter than this on a moving joint is refused: it has no direction.
const ZERO_AXIS: f64 = 1e-9;

/// How a chain joint moves.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Motion {
    Fixed,
    /// Turns about the unit axis (joint frame), radians.
    Revolute(Unit<Vector3<f64>>),
    /// Slides along the unit axis (joint frame), metres.
    Prismatic(Unit<Vector3<f64>>),
}

/// One joint of the chain: the fixed origin (parent link to joint frame), then the motion.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Segment {
    /// The URDF joint's name.
    pub name: String,
    pub origin: Isometry3<f64>,
    pub motion: Motion,
}

/// A moving joint of the chain, with what the DH row carries over.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Moving {
    pub name: String,
    pub kind: JointType,
    /// `[lower, upper]` of `<limit>` (not for `continuous` joints).
    pub limits: Option<(f64, f64)>,
    pub velocity: Option<f64>,
    /// Where the joint is written.
    pub at: Place,
    /// Where its origin is written.
    pub origin_at: Place,
}

/// A joint axis at q = 0 in the base link's frame: a point on it and the URDF's unit direction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Line {
    pub point: Vector3<f64>,
    pub direction: Vector3<f64>,
    pub prismatic: bool,
}

/// The serial chain between two links of a URDF.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct UrdfChain {
    pub segments: Vec<Segment>,
    /// The moving joints, base to tip (one per joint variable).
    pub moving: Vec<Moving>,
}

impl UrdfChain {
    /// The chain along `path`, refusing what a DH table cannot carry: mimic joints, planar and
    /// floating joints, moving joints without an axis. Every such joint on the path is reported.
    pub fn new(robot: &Robot, path: &Path) -> Result<UrdfChain, Vec<Diagnostic>> {
        let mut problems = Vec::new();
        let mut segments = Vec::new();
        let mut moving = Vec::new();
        for &index in &path.joints {
            let joint = &robot.joints[index];
            let name = &joint.name;
            if let Some(mimic) = joint.mimic_at {
                problems.push(
                    mimic
                        .diagnostic(format!(
                            "joint `{name}` mimics another joint: a DH table has one independent \
                             variable per joint"
                        ))
                        .with_label("a mimic joint on the chain")
                        .with_help("choose a tip before this joint, or remove the `<mimic>` and make it an independent joint"),
                );
            }
            let motion = match joint.kind {
                JointType::Fixed => Motion::Fixed,
                JointType::Planar | JointType::Floating => {
                    problems.push(
                        joint
                            .kind_at
                            .diagnostic(format!(
                                "joint `{name}` is {}: it moves in {} directions, a DH row in one",
                                joint.kind.name(),
                                if joint.kind == JointType::Planar {
                                    "three"
                                } else {
                                    "six"
                                }
                            ))
                            .with_label("not representable in a DH table")
                            .with_help("choose a base below this joint, or make it `fixed`"),
                    );
                    continue;
                }
                kind => {
                    let length = joint.axis.norm();
                    if length.is_nan() || length <= ZERO_AXIS {
                        problems.push(
                            joint
                                .axis_at
                                .diagnostic(format!(
                                    "the axis of {} joint `{name}` has zero length",
                                    kind.name()
                                ))
                                .with_label("no direction")
                                .with_help("write the joint's axis as a non-zero vector, like `<axis xyz=\"0 0 1\"/>` (only a fixed joint may have `0 0 0`)"),
                        );
                        continue;
                    }
                    let axis = Unit::new_normalize(joint.axis);
                    moving.push(Moving {
                        name: name.clone(),
                        kind,
                        limits: match kind {
                            JointType::Continuous => None,
                            _ => joint.limits,
                        },
                        velocity: joint.velocity,
                        at: joint.at,
                        origin_at: joint.origin_at,
                    });
                    match kind {
                        JointType::Prismatic => Motion::Prismatic(axis),
                        _ => Motion::Revolute(axis),
                    }
                }
            };
            segments.push(Segment {
                name: name.clone(),
                origin: joint.origin,
                motion,
            });
        }
        if problems.is_empty() {
            Ok(UrdfChain { segments, moving })
        } else {
            Err(problems)
        }
    }

    /// The tip link's pose in the base link's frame at joint values `q` (one per moving joint; a
    /// shorter `q` leaves the rest at zero).
    pub fn pose(&self, q: &[f64]) -> Isometry3<f64> {
        let mut values = q.iter().copied();
        let mut pose = Isometry3::identity();
        for segment in &self.segments {
            pose *= segment.origin;
            match segment.motion {
                Motion::Fixed => {}
                Motion::Revolute(axis) => {
                    let angle = values.next().unwrap_or(0.0);
                    pose *= UnitQuaternion::from_axis_angle(&axis, angle);
                }
                Motion::Prismatic(axis) => {
                    let distance = values.next().unwrap_or(0.0);
                    pose *= Translation3::from(axis.into_inner() * distance);
                }
            }
        }
        pose
    }

    /// The moving joints' axes at q = 0, in the base link's frame.
    pub fn lines_at_zero(&self) -> Vec<Line> {
        let mut pose = Isometry3::identity();
        let mut lines = Vec::with_capacity(self.moving.len());
        for segment in &self.segments {
            pose *= segment.origin;
            let (axis, prismatic) = match segment.motion {
                Motion::Fixed => continue,
                Motion::Revolute(axis) => (axis, false),
                Motion::Prismatic(axis) => (axis, true),
            };
            lines.push(Line {
                point: pose.translation.vector,
                direction: (pose.rotation * axis).into_inner(),
                prismatic,
            });
        }
        lines
    }
}

impl UrdfChain {
    /// The fixed joints of the chain, each with the number of moving joints before it: 0 for those
    /// folded into the base transform, the joint count for those folded into the tool, anything
    /// between for those folded into a link.
    pub fn fixed_joints(&self) -> Vec<(usize, &str)> {
        let mut before = 0;
        let mut fixed = Vec::new();
        for segment in &self.segments {
            match segment.motion {
                Motion::Fixed => fixed.push((before, segment.name.as_str())),
                _ => before += 1,
            }
        }
        fixed
    }
}
