//! [`Geometry`]: an arm as a product of exponentials — each joint's axis as a line (or a
//! direction, for a prismatic joint) at q = 0 and the zero pose M — read from the numeric chain,
//! so that it does not depend on the DH convention, the joint offsets or signs, the base or the tool.
//!
//! Forward kinematics is `e^{ξ1 q1} ⋯ e^{ξn qn} · M`. The plan builder takes a geometry, not a
//! description: the mirrored families are the same builder on [`Geometry::reversed`], and a
//! redundant arm becomes a 6-joint one by [`Geometry::lock`].

use alloc::string::{String, ToString};
use alloc::vec::Vec;

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

use crate::chain::{compose, dh_transform};
use crate::{Chain, Convention, Description, JointKind};

/// One joint of a [`Geometry`].
#[derive(Debug, Clone, PartialEq)]
pub struct GeometryJoint {
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Unit direction (joint sign included): a revolute joint turns right-handed about it, a
    /// prismatic one slides along it, for positive values.
    pub direction: Vector3<f64>,
    /// A point on the axis (revolute joints; for prismatic ones where the axis is drawn).
    pub point: Vector3<f64>,
    /// Limits `(lower, upper)` of the joint value, if any.
    pub limits: Option<(f64, f64)>,
    /// The joint's name.
    pub name: String,
    /// The joint's 1-based row in the description it came from (kept through reversal and
    /// locking, for messages).
    pub row: usize,
}

/// An arm as a product of exponentials (see the module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct Geometry {
    /// The joints, base to tip.
    pub joints: Vec<GeometryJoint>,
    /// The tool pose at q = 0 (M).
    pub zero: Isometry3<f64>,
    /// Whether this is a description's chain read from the tool back to the base.
    pub reversed: bool,
}

/// Removes rounding residues such as cos(π/2) = 6e-17 so that exact geometry stays exact.
pub(super) fn snap(x: Vector3<f64>) -> Vector3<f64> {
    x.map(|c| if c.abs() < 1e-14 { 0.0 } else { c })
}

impl Geometry {
    /// The geometry of `description` at q = 0, in its world frame (base transform included).
    pub fn from_description(description: &Description) -> Geometry {
        let mut frame: Isometry3<f64> = compose(&description.base);
        let mut joints = Vec::with_capacity(description.dof());
        for (i, joint) in description.joints.iter().enumerate() {
            let (alpha, a, d, theta) = joint.parameters(0.0);
            // The frame in which the row's RotZ(θ) (or TransZ(d)) acts.
            let acting = match description.convention {
                Convention::Modified => {
                    frame * dh_transform(Convention::Modified, alpha, a, 0.0, 0.0)
                }
                Convention::Standard => frame,
            };
            let z = acting.rotation * Vector3::z();
            joints.push(GeometryJoint {
                kind: joint.kind,
                direction: snap(z * joint.sign).normalize(),
                point: snap(acting.translation.vector),
                limits: joint.limits.map(|l| (l.lower, l.upper)),
                name: joint.name.to_string(),
                row: i + 1,
            });
            frame *= dh_transform(description.convention, alpha, a, d, theta);
        }
        let zero = Chain::new(description).end_pose_unchecked(&alloc::vec![0.0; description.dof()]);
        Geometry {
            joints,
            zero,
            reversed: false,
        }
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.joints.len()
    }

    /// The same arm read from the tool back to the base: `T⁻¹ = e^{ξ'1 qn} ⋯ e^{ξ'n q1} · M⁻¹` with
    /// `ξ'i = −Ad_{M⁻¹} ξ_{n+1−i}`. Its joint i is the original joint n + 1 − i.
    pub fn reversed(&self) -> Geometry {
        let inverse = self.zero.inverse();
        let joints = self
            .joints
            .iter()
            .rev()
            .map(|joint| GeometryJoint {
                direction: snap(-(inverse.rotation * joint.direction)),
                point: snap(inverse.transform_point(&joint.point.into()).coords),
                ..joint.clone()
            })
            .collect();
        Geometry {
            joints,
            zero: inverse,
            reversed: !self.reversed,
        }
    }

    /// The arm with joint `index` (0-based) held at `value`: its motion folded into the joints
    /// after it and the zero pose (a redundant arm becomes one joint shorter).
    pub fn lock(&self, index: usize, value: f64) -> Geometry {
        let motion = self.joints[index].motion(value);
        let mut joints = self.joints.clone();
        joints.remove(index);
        for joint in joints.iter_mut().skip(index) {
            joint.direction = snap(motion.rotation * joint.direction);
            joint.point = snap(motion.transform_point(&joint.point.into()).coords);
        }
        Geometry {
            joints,
            zero: motion * self.zero,
            reversed: self.reversed,
        }
    }

    /// The tool pose at `q` (one value per joint), as the product of exponentials.
    pub fn forward(&self, q: &[f64]) -> Isometry3<f64> {
        self.joints
            .iter()
            .zip(q)
            .fold(Isometry3::identity(), |pose, (joint, &value)| {
                pose * joint.motion(value)
            })
            * self.zero
    }
}

impl GeometryJoint {
    /// `e^{ξ q}`: the rigid motion of this joint at value `q`.
    pub fn motion(&self, q: f64) -> Isometry3<f64> {
        match self.kind {
            JointKind::Revolute => {
                let rotation = UnitQuaternion::from_scaled_axis(self.direction * q);
                // Rotation about the line through `point`: p + R (x − p).
                let translation = self.point - rotation * self.point;
                Isometry3::from_parts(Translation3::from(translation), rotation)
            }
            JointKind::Prismatic => Isometry3::from_parts(
                Translation3::from(self.direction * q),
                UnitQuaternion::identity(),
            ),
        }
    }
}
