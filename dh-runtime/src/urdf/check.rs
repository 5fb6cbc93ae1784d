//! The import's own check: the imported description's [`Chain`] against the URDF chain it came from,
//! at random joint vectors within limits.

use std::fmt;

use super::chain::UrdfChain;
use crate::pose::pose_error;
use crate::rng::SplitMix64;
use crate::{Chain, Description};

/// Joint vectors the import compares.
pub const CHECK_SAMPLES: usize = 10_000;

/// The largest FK difference (metres and radians) an import may have.
pub const CHECK_TOLERANCE: f64 = 1e-12;

/// The seed of the import's random joint vectors: an import is reproducible.
pub const CHECK_SEED: u64 = 0x0DF1_2012;

/// The worst forward-kinematics difference between an imported description and its URDF chain.
#[derive(Debug, Clone, PartialEq)]
pub struct ImportCheck {
    /// Joint vectors compared (drawn within the limits; [−π, π] for `continuous` joints).
    pub samples: usize,
    /// Largest distance between the two tool positions, metres.
    pub worst_position: f64,
    /// Largest angle between the two tool orientations, radians.
    pub worst_orientation: f64,
    /// The joint vector with the largest sum of both.
    pub worst_q: Vec<f64>,
}

impl ImportCheck {
    /// Whether both differences are within [`CHECK_TOLERANCE`].
    pub fn passes(&self) -> bool {
        self.worst_position <= CHECK_TOLERANCE && self.worst_orientation <= CHECK_TOLERANCE
    }
}

impl fmt::Display for ImportCheck {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "worst FK difference to the URDF chain over {} random joint vectors within limits: \
             {:.1e} m, {:.1e} rad",
            self.samples, self.worst_position, self.worst_orientation
        )
    }
}

/// Compares `description`'s chain with `urdf` at `samples` joint vectors drawn from `seed`.
pub(crate) fn compare(
    description: &Description,
    urdf: &UrdfChain,
    samples: usize,
    seed: u64,
) -> ImportCheck {
    let chain = Chain::new(description);
    let mut rng = SplitMix64::new(seed);
    let mut q = vec![0.0; description.dof()];
    let mut check = ImportCheck {
        samples,
        worst_position: 0.0,
        worst_orientation: 0.0,
        worst_q: q.clone(),
    };
    let mut worst = -1.0;
    for _ in 0..samples {
        for (value, joint) in q.iter_mut().zip(description.joints.iter()) {
            let (lower, upper) = joint.sample_range();
            *value = rng.uniform(lower, upper);
        }
        let imported = chain
            .end_pose(&q)
            .unwrap_or_else(|_| urdf.pose(&q).inverse());
        let (position, orientation) = pose_error(&imported, &urdf.pose(&q));
        let (position, orientation) = (nan_is_infinite(position), nan_is_infinite(orientation));
        check.worst_position = check.worst_position.max(position);
        check.worst_orientation = check.worst_orientation.max(orientation);
        if position + orientation > worst {
            worst = position + orientation;
            check.worst_q.copy_from_slice(&q);
        }
    }
    check
}

fn nan_is_infinite(x: f64) -> f64 {
    if x.is_nan() {
        f64::INFINITY
    } else {
        x
    }
}
