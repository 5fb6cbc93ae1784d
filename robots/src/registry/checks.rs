//! The reports of [`Robot::check_forward`](super::Robot::check_forward) and
//! [`Robot::check_inverse`](super::Robot::check_inverse), free of the joint count.

use dh_runtime::{check, IkError};

/// Round trips with |sin q5| below this are skipped by [`Robot::check_inverse`](super::Robot::check_inverse): at the wrist
/// singularity only q4 + q6 (or q4 − q6) is determined, so the source vector cannot be recovered.
pub const WRIST_SINGULARITY: f64 = 1e-6;

/// The outcome of [`Robot::check_forward`](super::Robot::check_forward) (see [`dh_runtime::check::forward`]).
#[derive(Debug, Clone, PartialEq)]
pub struct ForwardCheck {
    /// Joint vectors compared.
    pub samples: usize,
    /// Largest position difference, metres.
    pub worst_position: f64,
    /// Largest orientation difference, radians.
    pub worst_orientation: f64,
    /// The joint vector with the largest combined difference.
    pub worst_q: Vec<f64>,
}

impl ForwardCheck {
    /// Combines the checks of two batches.
    pub fn merge(self, other: ForwardCheck) -> ForwardCheck {
        let self_total = self.worst_position + self.worst_orientation;
        let other_total = other.worst_position + other.worst_orientation;
        ForwardCheck {
            samples: self.samples + other.samples,
            worst_position: self.worst_position.max(other.worst_position),
            worst_orientation: self.worst_orientation.max(other.worst_orientation),
            worst_q: if other_total > self_total {
                other.worst_q
            } else {
                self.worst_q
            },
        }
    }
}

/// The outcome of [`Robot::check_inverse`](super::Robot::check_inverse) (see [`dh_runtime::check::inverse`] for each count).
#[derive(Debug, Clone, PartialEq)]
pub struct InverseCheck {
    /// Joint vectors drawn.
    pub samples: usize,
    /// Of those, skipped near a wrist singularity.
    pub skipped: usize,
    /// Checked vectors not found among the solutions of their pose.
    pub misses: usize,
    /// The first such vector.
    pub first_miss: Option<Vec<f64>>,
    /// Checked vectors whose pose gave an error.
    pub errors: usize,
    /// The first error.
    pub first_error: Option<IkError>,
    /// Solutions returned in all.
    pub solutions: usize,
    /// Solutions outside a joint limit.
    pub outside_limits: usize,
    /// Largest pose error of any solution, metres.
    pub worst_position: f64,
    /// Largest pose error of any solution, radians.
    pub worst_orientation: f64,
    /// Checked vectors that `inverse_nearest`, seeded near them, did not return.
    pub nearest_misses: usize,
}

impl InverseCheck {
    /// Vectors actually checked.
    pub fn checked(&self) -> usize {
        self.samples - self.skipped
    }

    /// Combines the checks of two batches.
    pub fn merge(self, other: InverseCheck) -> InverseCheck {
        InverseCheck {
            samples: self.samples + other.samples,
            skipped: self.skipped + other.skipped,
            misses: self.misses + other.misses,
            first_miss: self.first_miss.or(other.first_miss),
            errors: self.errors + other.errors,
            first_error: self.first_error.or(other.first_error),
            solutions: self.solutions + other.solutions,
            outside_limits: self.outside_limits + other.outside_limits,
            worst_position: self.worst_position.max(other.worst_position),
            worst_orientation: self.worst_orientation.max(other.worst_orientation),
            nearest_misses: self.nearest_misses + other.nearest_misses,
        }
    }
}

impl<const N: usize> From<check::ForwardReport<N>> for ForwardCheck {
    fn from(r: check::ForwardReport<N>) -> Self {
        ForwardCheck {
            samples: r.samples,
            worst_position: r.worst_position,
            worst_orientation: r.worst_orientation,
            worst_q: r.worst_q.to_vec(),
        }
    }
}

impl<const N: usize> From<check::InverseReport<N>> for InverseCheck {
    fn from(r: check::InverseReport<N>) -> Self {
        InverseCheck {
            samples: r.samples,
            skipped: r.skipped,
            misses: r.misses,
            first_miss: r.first_miss.map(|q| q.to_vec()),
            errors: r.errors,
            first_error: r.first_error,
            solutions: r.solutions,
            outside_limits: r.outside_limits,
            worst_position: r.worst_position,
            worst_orientation: r.worst_orientation,
            nearest_misses: r.nearest_misses,
        }
    }
}
