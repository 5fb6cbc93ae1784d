//! [`Chain`]: the plain numeric reference chain, a product of DH matrices evaluated with nalgebra.
//!
//! It is deliberately naive — one matrix per row, multiplied in order — so that it can serve as the
//! independent reference that generated code is checked against.
//!
//! # Joint vectors of the wrong length
//!
//! A `Chain` takes its joint values as a slice, whose length is only known at run time. Every method
//! that takes one checks the length first and returns [`JointCountMismatch`] when it differs from
//! [`Chain::dof`]; nothing panics, in debug or release. Code that knows the joint count at compile time
//! uses [`FixedChain`](crate::FixedChain), which checks once when it is built and then takes `[f64; N]`.

use alloc::string::ToString;
use alloc::vec;
use alloc::vec::Vec;

use nalgebra::{DMatrix, Isometry3, Translation3, UnitQuaternion, Vector3, Vector6};

use crate::description::{Convention, Description, Elementary, JointKind};
use crate::IkError;

/// A joint vector whose length differs from the chain's number of joints.
///
/// ```
/// use dh_runtime::chain::JointCountMismatch;
/// let e = JointCountMismatch { expected: 6, found: 5 };
/// assert_eq!(e.to_string(), "expected 6 joint values (one per joint of the chain), got 5");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, thiserror::Error)]
#[error("expected {expected} joint values (one per joint of the chain), got {found}")]
pub struct JointCountMismatch {
    /// The chain's number of joints.
    pub expected: usize,
    /// The length that was given.
    pub found: usize,
}

impl From<JointCountMismatch> for IkError {
    fn from(e: JointCountMismatch) -> Self {
        IkError::InvalidJoints {
            reason: e.to_string().into(),
        }
    }
}

/// The numeric kinematic chain of a [`Description`].
///
/// Frames are numbered as in the DH table: frame 0 is the arm's base frame (after the description's
/// `base:` transforms), frame i is the frame of link i, and the tool frame follows frame N by the
/// `tool:` transforms. Every pose is expressed in the world frame that `base:` starts from.
///
/// ```
/// use dh_runtime::{Chain, Convention, Description, Free, IkMode, Joint, JointKind};
/// let joint = Joint {
///     name: "joint_1".into(), kind: JointKind::Revolute,
///     alpha: 0.0, a: 1.0, d: 0.0, theta: 0.0, sign: 1.0, limits: None, velocity: None,
/// };
/// let description = Description {
///     name: "one link".into(), convention: Convention::Standard, ik: IkMode::None, free: Free::Auto,
///     joints: vec![joint].into(), base: (&[][..]).into(), tool: (&[][..]).into(),
/// };
/// let chain = Chain::new(&description);
/// let pose = chain.end_pose(&[core::f64::consts::FRAC_PI_2]).unwrap();
/// assert!((pose.translation.vector.y - 1.0).abs() < 1e-15);
/// assert!(chain.end_pose(&[0.0, 0.0]).is_err());
/// ```
#[derive(Debug, Clone)]
pub struct Chain {
    description: Description,
    base: Isometry3<f64>,
    tool: Isometry3<f64>,
}

impl Chain {
    /// Builds the chain of `description`.
    ///
    /// Allocation-free when the description borrows its tables (as generated `const` tables do).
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
    ///
    /// `None` when `index` is not below [`dof`](Self::dof).
    pub fn link_transform(&self, index: usize, q: f64) -> Option<Isometry3<f64>> {
        let joint = self.description.joints.get(index)?;
        let (alpha, a, d, theta) = joint.parameters(q);
        Some(dh_transform(
            self.description.convention,
            alpha,
            a,
            d,
            theta,
        ))
    }

    /// Fails unless `q` holds exactly one value per joint.
    pub fn check_len(&self, q: &[f64]) -> Result<(), JointCountMismatch> {
        if q.len() == self.dof() {
            Ok(())
        } else {
            Err(JointCountMismatch {
                expected: self.dof(),
                found: q.len(),
            })
        }
    }

    /// The tool pose in the world frame at joint values `q`.
    pub fn end_pose(&self, q: &[f64]) -> Result<Isometry3<f64>, JointCountMismatch> {
        self.check_len(q)?;
        Ok(self.end_pose_unchecked(q))
    }

    /// The pose of every frame at `q`: frame 0 (the base), frames 1 to N, then the tool frame;
    /// `dof() + 2` poses in all.
    pub fn frames(&self, q: &[f64]) -> Result<Vec<Isometry3<f64>>, JointCountMismatch> {
        self.check_len(q)?;
        let mut frames = Vec::with_capacity(q.len() + 2);
        let mut pose = self.base;
        frames.push(pose);
        for (i, &qi) in q.iter().enumerate() {
            pose *= self.link(i, qi);
            frames.push(pose);
        }
        frames.push(pose * self.tool);
        Ok(frames)
    }

    /// The geometric Jacobian at `q`: 6 × N, linear-velocity rows (x, y, z) then angular-velocity rows,
    /// in the world frame, for the origin of the tool frame.
    ///
    /// Column i is `[zᵢ × (p − oᵢ); zᵢ]` for a revolute joint and `[zᵢ; 0]` for a prismatic one, where
    /// zᵢ is the joint's axis, oᵢ a point on it and p the tool point. A joint whose `sign` is −1 turns
    /// (or slides) against its axis, so its column is negated.
    pub fn jacobian(&self, q: &[f64]) -> Result<DMatrix<f64>, JointCountMismatch> {
        self.check_len(q)?;
        let mut columns = vec![Vector6::zeros(); q.len()];
        self.jacobian_columns_unchecked(q, &mut columns);
        Ok(DMatrix::from_fn(6, q.len(), |row, col| columns[col][row]))
    }

    /// The tool pose at `q`, writing the Jacobian's columns (see [`jacobian`](Self::jacobian)) into
    /// `columns`, one per joint; allocation-free. A `q` or `columns` of the wrong length is a
    /// [`JointCountMismatch`] (whose `found` is the offending length).
    pub fn jacobian_into(
        &self,
        q: &[f64],
        columns: &mut [Vector6<f64>],
    ) -> Result<Isometry3<f64>, JointCountMismatch> {
        self.check_len(q)?;
        if columns.len() != q.len() {
            return Err(JointCountMismatch {
                expected: self.dof(),
                found: columns.len(),
            });
        }
        Ok(self.jacobian_columns_unchecked(q, columns))
    }

    /// The tool pose; `q.len()` must already be known to equal `dof()`.
    pub(crate) fn end_pose_unchecked(&self, q: &[f64]) -> Isometry3<f64> {
        let mut pose = self.base;
        for (i, &qi) in q.iter().enumerate() {
            pose *= self.link(i, qi);
        }
        pose * self.tool
    }

    /// Fills `columns` (same length as `q`, checked by the caller) and returns the tool pose.
    pub(crate) fn jacobian_columns_unchecked(
        &self,
        q: &[f64],
        columns: &mut [Vector6<f64>],
    ) -> Isometry3<f64> {
        let convention = self.description.convention;
        let mut pose = self.base;
        // First pass: store each joint's axis (angular part) and a point on it (linear part).
        for (i, (&qi, column)) in q.iter().zip(columns.iter_mut()).enumerate() {
            let link = self.link(i, qi);
            // Modified: joint i moves about z of frame i (after its link transform);
            // standard: about z of frame i−1 (before it).
            let axis_frame = match convention {
                Convention::Modified => pose * link,
                Convention::Standard => pose,
            };
            let axis = axis_frame.rotation * Vector3::z();
            let point = axis_frame.translation.vector;
            column.fixed_rows_mut::<3>(0).copy_from(&point);
            column.fixed_rows_mut::<3>(3).copy_from(&axis);
            pose *= link;
        }
        let end = pose * self.tool;
        let tip = end.translation.vector;
        for (joint, column) in self.description.joints.iter().zip(columns.iter_mut()) {
            let point: Vector3<f64> = column.fixed_rows::<3>(0).into_owned();
            let axis: Vector3<f64> = column.fixed_rows::<3>(3).into_owned();
            let (linear, angular) = match joint.kind {
                JointKind::Revolute => (axis.cross(&(tip - point)), axis),
                JointKind::Prismatic => (axis, Vector3::zeros()),
            };
            column
                .fixed_rows_mut::<3>(0)
                .copy_from(&(linear * joint.sign));
            column
                .fixed_rows_mut::<3>(3)
                .copy_from(&(angular * joint.sign));
        }
        end
    }

    /// The link transform of a row known to exist.
    fn link(&self, index: usize, q: f64) -> Isometry3<f64> {
        let (alpha, a, d, theta) = self.description.joints[index].parameters(q);
        dh_transform(self.description.convention, alpha, a, d, theta)
    }
}

/// One DH link transform in the given convention.
///
/// Modified (Craig): RotX(α)·TransX(a)·RotZ(θ)·TransZ(d); standard (Paul): RotZ(θ)·TransZ(d)·TransX(a)·RotX(α).
pub fn dh_transform(
    convention: Convention,
    alpha: f64,
    a: f64,
    d: f64,
    theta: f64,
) -> Isometry3<f64> {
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
    list.iter()
        .fold(Isometry3::identity(), |acc, e| acc * elementary(e))
}

/// One elementary transform as an isometry.
pub fn elementary(e: &Elementary) -> Isometry3<f64> {
    let rot = |axis, angle| {
        Isometry3::from_parts(
            Translation3::identity(),
            UnitQuaternion::from_axis_angle(&axis, angle),
        )
    };
    match *e {
        Elementary::Tx(v) => Isometry3::translation(v, 0.0, 0.0),
        Elementary::Ty(v) => Isometry3::translation(0.0, v, 0.0),
        Elementary::Tz(v) => Isometry3::translation(0.0, 0.0, v),
        Elementary::Rx(v) => rot(Vector3::x_axis(), v),
        Elementary::Ry(v) => rot(Vector3::y_axis(), v),
        Elementary::Rz(v) => rot(Vector3::z_axis(), v),
    }
}
