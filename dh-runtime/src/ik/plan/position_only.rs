//! Position-only inverse kinematics with the wrist held: joints 1–3 placing the tool point while
//! joints 4–6 keep given values. With the wrist held, the tool point is a point rigidly attached to
//! link 3, so this is the plan's own [`Position`](super::Position) step, re-folded for that point
//! ([`Position::placing`](super::Position::placing)): the same subproblems, no second solver.

use alloc::borrow::Cow;

use nalgebra::{Point3, Vector3};

use super::super::angles::{equivalent, equivalent_range, LIMIT_TOLERANCE};
use super::super::failures::Failures;
use super::steps::{Angle, ArmBranch};
use super::{Family, Plan, VERIFY_POSITION_TOLERANCE};
use crate::{IkError, Solutions};

impl Plan {
    /// Every solution of joints 1–3 that puts the tool point (the origin of the tool frame) at
    /// `position` while joints 4–6 stay at `wrist`, into `out` (which must be empty), each as a
    /// full joint vector (`wrist` in its last three entries), each within the limits and verified
    /// by `tool_point` (forward kinematics of the tool point) to 1e-9 m. `seed` supplies joints 1–3
    /// where a singular position leaves them free; `name` the joint names of errors (0-based).
    ///
    /// Errors: [`IkError::NotSupported`] for a plan whose joints 1–3 are not the position joints
    /// (three parallel axes, or a spherical wrist at the shoulder); [`IkError::InvalidPose`] for a
    /// non-finite position; [`IkError::InvalidJoints`] for non-finite `wrist` or `seed`;
    /// [`IkError::OutsideLimits`] for a held wrist joint outside its limits, or when every
    /// solution is; [`IkError::Unreachable`] (with the distance) for a point out of reach.
    #[inline(always)]
    pub fn solve_position_into<const C: usize>(
        &self,
        position: &Point3<f64>,
        wrist: &[f64; 3],
        seed: &[f64; 3],
        out: &mut Solutions<6, C>,
        tool_point: impl Fn(&[f64; 6]) -> Vector3<f64>,
        name: impl Fn(usize) -> Cow<'static, str>,
    ) -> Result<(), IkError> {
        let spherical = match (&self.family, self.reversed) {
            (Family::Spherical(spherical), false) => spherical,
            _ => return Err(IkError::NotSupported {
                reason: Cow::Borrowed(
                    "the position-only inverse kinematics with the wrist held needs joints 1-3 \
                         to place a point of link 3, a spherical wrist at the tool end; this arm's \
                         closed form is of another family",
                ),
            }),
        };
        if !position.coords.iter().all(|x| x.is_finite()) {
            return Err(IkError::InvalidPose {
                reason: Cow::Borrowed("the position has a non-finite coordinate"),
            });
        }
        if !wrist.iter().chain(seed).all(|x| x.is_finite()) {
            return Err(IkError::InvalidJoints {
                reason: Cow::Borrowed("the wrist joints or the seed have a non-finite value"),
            });
        }
        let pairs = self.limit_pairs();
        for (k, &value) in wrist.iter().enumerate() {
            if let Some((lower, upper)) = pairs[3 + k] {
                if value < lower - LIMIT_TOLERANCE || value > upper + LIMIT_TOLERANCE {
                    return Err(IkError::OutsideLimits {
                        joint: 4 + k,
                        name: name(3 + k),
                        value,
                        lower,
                        upper,
                    });
                }
            }
        }
        let [w4, w5, w6] = *wrist;
        // The tool point with joints 1–3 at zero: where the step's point sits at q = 0.
        let zero = tool_point(&[0.0, 0.0, 0.0, w4, w5, w6]);
        let step = spherical.position.placing(&zero);
        let mut arms = [ArmBranch {
            q: [Angle {
                value: 0.0,
                sin_cos: (0.0, 1.0),
            }; 3],
            sum: (1.0, 0.0),
            index: [0, 0],
        }; 4];
        let mut failures = Failures::default();
        let count = step.solve(&position.coords, seed, &mut failures, &mut arms)?;
        for arm in &arms[..count] {
            let [q1, q2, q3] = arm.q.map(|a| a.value);
            let q = [q1, q2, q3, w4, w5, w6];
            let ranges = [0, 1, 2].map(|j| self.range(j, q[j]));
            if ranges.iter().any(|&(_, n)| n == 0) {
                failures.record_blocked(&q, &pairs, &self.prismatic);
                continue;
            }
            let miss2 = (tool_point(&q) - position.coords).norm_squared();
            if miss2 > VERIFY_POSITION_TOLERANCE * VERIFY_POSITION_TOLERANCE {
                failures.record_inaccurate(miss2, 0.0);
                continue;
            }
            let value = |j: usize, k: usize| {
                let (first, _) = ranges[j];
                if self.prismatic[j] {
                    first
                } else {
                    equivalent(first, k, pairs[j])
                }
            };
            for k1 in 0..ranges[0].1 {
                for k2 in 0..ranges[1].1 {
                    for k3 in 0..ranges[2].1 {
                        let solution = [value(0, k1), value(1, k2), value(2, k3), w4, w5, w6];
                        if !out.push(solution) {
                            return Ok(());
                        }
                    }
                }
            }
        }
        if out.is_empty() {
            return Err(failures.error(&pairs, name));
        }
        Ok(())
    }

    /// The first value within the limits of joint `j` equivalent to `value` and how many there are
    /// (a prismatic joint: the value, clamped, or none).
    #[inline(always)]
    fn range(&self, j: usize, value: f64) -> (f64, usize) {
        let limits = self.limits[j].map(|l| (l.lower, l.upper));
        match (self.prismatic[j], limits) {
            (true, Some((lower, upper))) => {
                let inside = value >= lower - LIMIT_TOLERANCE && value <= upper + LIMIT_TOLERANCE;
                (value.clamp(lower, upper), usize::from(inside))
            }
            (true, None) => (value, 1),
            (false, limits) => equivalent_range(value, limits),
        }
    }
}

/// The most solutions [`Plan::solve_position_into`] can return for `plan`: the position step's
/// four branches times the 2π-equivalents joints 1–3 can each take within their limits (1 for a
/// plan it does not apply to).
pub fn most_position_solutions(plan: &Plan) -> usize {
    let worst = |j: usize| match plan.limits[j] {
        _ if plan.prismatic[j] => 1,
        Some(l) => super::super::angles::max_equivalents(l.lower, l.upper),
        None => 1,
    };
    match (&plan.family, plan.reversed) {
        (Family::Spherical(_), false) => 4 * worst(0) * worst(1) * worst(2),
        _ => 1,
    }
}
