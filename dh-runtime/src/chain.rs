//! [`Chain`]: the plain numeric reference chain, a product of DH matrices evaluated with nalgebra.
//!
//! It is deliberately naive — one matrix per row, multiplied in order — so that it can serve as the
//! independent reference that generated code is checked against.

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

use crate::description::{Convention, Description, Elementary};

/// The numeric kinematic chain of a [`Description`].
#[derive(Debug, Clone)]
pub struct Chain {
    description: Description,
    base: Isometry3<f64>,
    tool: Isometry3<f64>,
}

impl Chain {
    /// Builds the chain of `description`.
    pub fn new(description: &Description) -> Self {
        Chain {
            base: compose(&description.base),
            tool: compose(&description.tool),
            description: description.clone(),
        }
    }

    /// The description this chain was built from.
    pub fn description(&self) -> &Description {
        &self.description
    }

    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.description.dof()
    }

    /// The fixed transform before the first joint.
    pub fn base(&self) -> &Isometry3<f64> {
        &self.base
    }

    /// The fixed transform after the last joint.
    pub fn tool(&self) -> &Isometry3<f64> {
        &self.tool
    }

    /// The transform of row `index` (0-based) at joint value `q`: frame `index` to frame `index + 1`.
    pub fn link_transform(&self, index: usize, q: f64) -> Isometry3<f64> {
        let joint = &self.description.joints[index];
        let (alpha, a, d, theta) = joint.parameters(q);
        dh_transform(self.description.convention, alpha, a, d, theta)
    }

    /// The tool pose in the base frame at joint values `q` (`q.len()` must equal [`dof`](Self::dof)).
    pub fn end_pose(&self, q: &[f64]) -> Isometry3<f64> {
        debug_assert_eq!(q.len(), self.dof());
        let mut pose = self.base;
        for (i, &qi) in q.iter().enumerate() {
            pose *= self.link_transform(i, qi);
        }
        pose * self.tool
    }
}

/// One DH link transform in the given convention.
pub fn dh_transform(convention: Convention, alpha: f64, a: f64, d: f64, theta: f64) -> Isometry3<f64> {
    let rot_x = Isometry3::from_parts(
        Translation3::identity(),
        UnitQuaternion::from_axis_angle(&Vector3::x_axis(), alpha),
    );
    let trans_x = Isometry3::translation(a, 0.0, 0.0);
    let rot_z = Isometry3::from_parts(
        Translation3::identity(),
        UnitQuaternion::from_axis_angle(&Vector3::z_axis(), theta),
    );
    let trans_z = Isometry3::translation(0.0, 0.0, d);
    match convention {
        Convention::Modified => rot_x * trans_x * rot_z * trans_z,
        Convention::Standard => rot_z * trans_z * trans_x * rot_x,
    }
}

/// The product of a list of elementary transforms, left to right.
pub fn compose(list: &[Elementary]) -> Isometry3<f64> {
    list.iter().fold(Isometry3::identity(), |acc, e| acc * elementary(e))
}

/// One elementary transform as an isometry.
pub fn elementary(e: &Elementary) -> Isometry3<f64> {
    let rot = |axis, angle| Isometry3::from_parts(Translation3::identity(), UnitQuaternion::from_axis_angle(&axis, angle));
    match *e {
        Elementary::Tx(v) => Isometry3::translation(v, 0.0, 0.0),
        Elementary::Ty(v) => Isometry3::translation(0.0, v, 0.0),
        Elementary::Tz(v) => Isometry3::translation(0.0, 0.0, v),
        Elementary::Rx(v) => rot(Vector3::x_axis(), v),
        Elementary::Ry(v) => rot(Vector3::y_axis(), v),
        Elementary::Rz(v) => rot(Vector3::z_axis(), v),
    }
}
