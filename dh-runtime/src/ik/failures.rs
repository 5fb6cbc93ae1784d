//! [`Failures`]: why the closed-form solver produced nothing, gathered while it runs, so that the
//! error says what failed: out of reach and by how much, blocked by a limit and which joint, or
//! (never reported as a limit) a numerical failure to reproduce the pose.

use alloc::borrow::Cow;

use super::angles::{equivalent_range, nearest_outside, LIMIT_TOLERANCE};
use crate::{math, IkError};

/// What went wrong on the way to no solution.
#[derive(Debug, Default, Clone, Copy)]
pub struct Failures {
    /// Smallest distance (metres) by which a branch missed the reach.
    reach_excess: Option<f64>,
    /// Smallest angle (radians) by which a branch's wrist missed the orientation.
    orientation_excess: Option<f64>,
    /// The blocked branch with the smallest total limit violation over all joints:
    /// (total, worst joint, its value).
    limit: Option<(f64, usize, f64)>,
    /// The smallest `(position², angle²)` error of a branch within the limits that did not
    /// reproduce the pose.
    inaccurate: Option<(f64, f64)>,
}

impl Failures {
    /// Records an elbow that cannot reach: the point lies `√distance2` from the elbow's base axis
    /// in the plane of motion, and the arm reaches `(near, far)`.
    #[cold]
    pub fn record_reach(&mut self, distance2: f64, (near, far): (f64, f64)) {
        let distance = math::sqrt(distance2);
        self.record_excess((distance - far).max(near - distance).max(0.0));
    }

    /// Records a branch that misses the reach by `excess` metres.
    #[cold]
    pub fn record_excess(&mut self, excess: f64) {
        self.reach_excess = Some(self.reach_excess.map_or(excess, |e: f64| e.min(excess)));
    }

    /// Records a wrist that cannot reach the orientation, by `excess` radians.
    #[cold]
    pub fn record_orientation(&mut self, excess: f64) {
        let excess = excess.max(0.0);
        self.orientation_excess = Some(self.orientation_excess.map_or(excess, |e| e.min(excess)));
    }

    /// Records a branch within the limits whose forward kinematics missed the pose.
    #[cold]
    pub fn record_inaccurate(&mut self, position2: f64, angle2: f64) {
        if self
            .inaccurate
            .is_none_or(|(p, a)| position2 + angle2 < p + a)
        {
            self.inaccurate = Some((position2, angle2));
        }
    }

    /// Whether every joint of `q` has a value within `limits` (revolute joints: a 2π-equivalent;
    /// joints marked `prismatic`: the value itself); if not, records the branch (scored by its
    /// total violation, with its worst joint) and returns false.
    #[inline]
    pub fn record_blocked<const N: usize>(
        &mut self,
        q: &[f64; N],
        limits: &[Option<(f64, f64)>; N],
        prismatic: &[bool; N],
    ) -> bool {
        let mut total_gap = 0.0;
        let mut worst: Option<(f64, usize, f64)> = None;
        for (j, &value) in q.iter().enumerate() {
            let Some((lower, upper)) = limits[j] else {
                continue;
            };
            let (gap, nearest) = if prismatic[j] {
                let gap = (lower - value).max(value - upper);
                if gap <= LIMIT_TOLERANCE {
                    continue;
                }
                (gap, value)
            } else {
                if equivalent_range(value, limits[j]).1 > 0 {
                    continue;
                }
                nearest_outside(value, lower, upper)
            };
            total_gap += gap;
            if worst.is_none_or(|(largest, _, _)| gap > largest) {
                worst = Some((gap, j, nearest));
            }
        }
        match worst {
            None => true,
            Some((_, joint, value)) => {
                if self.limit.is_none_or(|(best, _, _)| total_gap < best) {
                    self.limit = Some((total_gap, joint, value));
                }
                false
            }
        }
    }

    /// The error for a pose that produced no solution: a numerical failure if a branch within the
    /// limits missed the pose, else the joint of the least-blocked branch, else how far the pose
    /// is out of reach. `name` gives the name of a joint (0-based).
    #[cold]
    pub fn error<const N: usize>(
        &self,
        limits: &[Option<(f64, f64)>; N],
        name: impl Fn(usize) -> Cow<'static, str>,
    ) -> IkError {
        if let Some((position2, angle2)) = self.inaccurate {
            return IkError::Inaccurate {
                position: math::sqrt(position2),
                orientation: math::sqrt(angle2),
            };
        }
        if let Some((_, joint, value)) = self.limit {
            let (lower, upper) =
                limits[joint].unwrap_or((-core::f64::consts::PI, core::f64::consts::PI));
            return IkError::OutsideLimits {
                joint: joint + 1,
                name: name(joint),
                value,
                lower,
                upper,
            };
        }
        if let (None, Some(angle)) = (self.reach_excess, self.orientation_excess) {
            return IkError::OrientationUnreachable { angle };
        }
        IkError::Unreachable {
            distance: self.reach_excess.unwrap_or(0.0),
        }
    }
}
