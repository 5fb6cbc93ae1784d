//! [`FreeParameter`]: the search for the solution nearest a configuration over a 7-joint arm's
//! one-parameter family of solutions, for any parameterisation of the family (a held joint,
//! [`Redundant`](super::Redundant); the arm angle, [`ArmAngle`](super::ArmAngle)).

use alloc::borrow::Cow;

use nalgebra::SMatrix;

use super::super::angles::wrap;
use super::{
    BRANCH_MISSING, CONVERGED_STEP, FOLD_NEIGHBOUR, LIMIT_MARGIN, MORE_STARTS, NEAREST_OFFSETS,
    NEAREST_SCAN, NEAREST_STEPS, RUNNER_UP,
};
use crate::{IkError, Limits, Solutions};

/// A parameterisation of a 7-joint arm's self-motion: what the family search needs of it.
pub trait FreeParameter {
    /// The range of the parameter: `(lower, upper)`.
    fn range(&self) -> (f64, f64);

    /// Whether the parameter is an angle taken modulo 2π over its range (the arm angle), rather
    /// than bounded by it (a held joint's limits).
    fn periodic(&self) -> bool;

    /// The parameter of the configuration `q`.
    fn free_of(&self, q: &[f64; 7]) -> f64;

    /// The limits of joint `joint` (0-based, of the seven).
    fn joint_limits(&self, joint: usize) -> Option<Limits>;

    /// Whether joint `joint` is the parameter itself (a held joint).
    fn is_parameter(&self, joint: usize) -> bool;

    /// The joint velocity along the self-motion at `q` (base-frame Jacobian `jacobian`) that
    /// moves the parameter at 1; `None` where the arm is singular.
    fn tangent(&self, q: &[f64; 7], jacobian: &SMatrix<f64, 6, 7>) -> Option<SMatrix<f64, 7, 1>>;

    /// `v` as a parameter value: wrapped for a periodic parameter, `None` outside the range of a
    /// bounded one.
    fn admit(&self, v: f64) -> Option<f64> {
        let (lower, upper) = self.range();
        if self.periodic() {
            Some(wrap(v))
        } else if v < lower || v > upper {
            None
        } else {
            Some(v)
        }
    }

    /// The parameter `step` on from `free`: wrapped, or clamped to the range.
    fn advance(&self, free: f64, step: f64) -> f64 {
        let (lower, upper) = self.range();
        if self.periodic() {
            wrap(free + step)
        } else {
            (free + step).clamp(lower, upper)
        }
    }

    /// `a − b` (for a periodic parameter the shorter way round).
    fn difference(&self, a: f64, b: f64) -> f64 {
        if self.periodic() {
            wrap(a - b)
        } else {
            a - b
        }
    }

    /// A solution of `pose` close to `current` over the whole one-parameter family (squared joint
    /// distance, every joint weighted 1): a local search over the parameter, seeded at
    /// `free_of(current)` moved into its limits. `solve` gives every solution at a value (exact,
    /// verified); the search starts from the nearest of them (and the others within
    /// [`RUNNER_UP`]), steps the value by Gauss–Newton and then Newton with a secant derivative
    /// on the distance along the self-motion, whose tangent comes from `jacobian` (the base-frame
    /// Jacobian), stops short of the limits the family runs into ([`LIMIT_MARGIN`]), keeps a step
    /// only when the nearest solution at the new value is not farther (else halves it, up to three
    /// times), and at the end tries the branch that meets the found one at a fold
    /// ([`FOLD_NEIGHBOUR`]). When the seed's branch is missing at its value (outside the limits
    /// there) the values [`NEAREST_OFFSETS`] away are tried, and when nothing has a solution there
    /// [`NEAREST_SCAN`] values over the range.
    ///
    /// Being local, it can stop at a farther point where the family folds back in the parameter
    /// or two branches come close (near singularities of the six joints): the tests measure how
    /// often the numeric solver from the same seed lands closer (about 0.5 % of random seeds).
    ///
    /// Errors: a non-finite `current` is [`IkError::InvalidJoints`]; when no value tried has a
    /// solution, the error `solve` gave at the seed's value (which names the blocking joint).
    fn nearest<const C: usize>(
        &self,
        current: &[f64; 7],
        mut solve: impl FnMut(f64, &mut Solutions<7, C>) -> Result<(), IkError>,
        jacobian: impl Fn(&[f64; 7]) -> SMatrix<f64, 6, 7>,
    ) -> Result<[f64; 7], IkError>
    where
        Self: Sized,
    {
        if !current.iter().all(|x| x.is_finite()) {
            return Err(IkError::InvalidJoints {
                reason: Cow::Borrowed("`current` has a non-finite value"),
            });
        }
        let (lower, upper) = self.range();
        let mut set = Solutions::<7, C>::new();
        // The solution at `v` nearest `target`.
        let mut closest_to = |v: f64, target: &[f64; 7], set: &mut Solutions<7, C>| {
            set.clear();
            solve(v, set)?;
            // `solve` returns an error rather than no solution.
            set.nearest(target, &[1.0; 7])
                .ok_or(IkError::Unreachable { distance: 0.0 })
        };
        let start = self.free_of(current).clamp(lower, upper);
        let mut best = match closest_to(start, current, &mut set) {
            Ok(q) => (squared_distance(&q, current), q),
            Err(error) => {
                let mut found: Option<(f64, [f64; 7])> = None;
                let around = NEAREST_OFFSETS.iter().flat_map(|o| [start + o, start - o]);
                let over = (0..NEAREST_SCAN)
                    .map(|k| lower + (upper - lower) * (k as f64 + 0.5) / NEAREST_SCAN as f64);
                for v in around.chain(over) {
                    let Some(v) = self.admit(v) else {
                        continue;
                    };
                    if let Ok(q) = closest_to(v, current, &mut set) {
                        let d = squared_distance(&q, current);
                        if found.is_none_or(|(best, _)| d < best) {
                            found = Some((d, q));
                        }
                    }
                }
                match found {
                    Some(found) => found,
                    None => return Err(error),
                }
            }
        };
        if max_difference(&best.1, current) > BRANCH_MISSING {
            // The seed's own branch is not at its value (outside the limits there): look for it
            // at values around it.
            for offset in NEAREST_OFFSETS {
                for v in [start + offset, start - offset] {
                    let Some(v) = self.admit(v) else {
                        continue;
                    };
                    if let Ok(q) = closest_to(v, current, &mut set) {
                        let d = squared_distance(&q, current);
                        if d < best.0 {
                            best = (d, q);
                        }
                    }
                }
            }
        }
        // The other solutions near the seed at the start value too (near the elbow's or the
        // wrist's singularity branches come close there and any may lead to the closest point).
        let mut starts = [(0.0, [0.0; 7]); MORE_STARTS];
        let mut count = 0;
        if closest_to(self.free_of(&best.1), current, &mut set).is_ok() {
            for q in set.iter() {
                if count < MORE_STARTS
                    && max_difference(q, &best.1) > 1e-9
                    && max_difference(q, current) <= RUNNER_UP
                {
                    starts[count] = (squared_distance(q, current), *q);
                    count += 1;
                }
            }
        }
        best = self.descend(best, current, &mut closest_to, &jacobian, &mut set);
        for start in &starts[..count] {
            let other = self.descend(*start, current, &mut closest_to, &jacobian, &mut set);
            if other.0 < best.0 {
                best = other;
            }
        }
        // Where the family turns back in the parameter (a fold: two branches meet), the closest
        // point may lie past the fold, on the neighbouring branch at the same value.
        if closest_to(self.free_of(&best.1), &best.1, &mut set).is_ok() {
            let mut neighbours = [[0.0; 7]; 2];
            let mut count = 0;
            for q in set.iter() {
                let apart = max_difference(q, &best.1);
                if apart > 1e-9 && apart <= FOLD_NEIGHBOUR && count < neighbours.len() {
                    neighbours[count] = *q;
                    count += 1;
                }
            }
            for q in &neighbours[..count] {
                let other = self.descend(
                    (squared_distance(q, current), *q),
                    current,
                    &mut closest_to,
                    &jacobian,
                    &mut set,
                );
                if other.0 < best.0 {
                    best = other;
                }
            }
        }
        Ok(best.1)
    }

    /// The local search of [`nearest`](Self::nearest) from `best` (squared distance to `current`
    /// and the solution): steps of the parameter along the tracked branch.
    fn descend<const C: usize>(
        &self,
        mut best: (f64, [f64; 7]),
        current: &[f64; 7],
        closest_to: &mut impl FnMut(f64, &[f64; 7], &mut Solutions<7, C>) -> Result<[f64; 7], IkError>,
        jacobian: &impl Fn(&[f64; 7]) -> SMatrix<f64, 6, 7>,
        set: &mut Solutions<7, C>,
    ) -> (f64, [f64; 7])
    where
        Self: Sized,
    {
        // The last accepted value and the distance's half-derivative there, for the secant.
        let mut previous: Option<(f64, f64)> = None;
        for _ in 0..NEAREST_STEPS {
            let q = best.1;
            let free = self.free_of(&q);
            let Some(tangent) = self.tangent(&q, &jacobian(&q)) else {
                break;
            };
            // g = ½ d/dv |q(v) − current|² = t · (q − current).
            let slope: f64 = (0..7).map(|j| tangent[j] * (q[j] - current[j])).sum();
            let gauss_newton = -slope / tangent.norm_squared();
            // Newton on g with its derivative from the last two values (superlinear), where
            // that derivative is positive (a minimum); else Gauss–Newton.
            let mut step = match previous {
                Some((v0, g0)) if free != v0 => {
                    let curvature = (slope - g0) / self.difference(free, v0);
                    if curvature > 0.0 {
                        -slope / curvature
                    } else {
                        gauss_newton
                    }
                }
                _ => gauss_newton,
            };
            previous = Some((free, slope));
            // Not past a limit of the tracked branch (to first order): the closest point of a
            // family that leaves the limits is where it meets them.
            step = self.within_limits(&q, &tangent, step);
            let mut improved = false;
            for _ in 0..4 {
                let v = self.advance(free, step);
                let taken = self.difference(v, free);
                if taken.abs() < 1e-14 {
                    break;
                }
                // The nearest at the new value over every branch (near a fold the first-order
                // prediction of the tracked one is poor, and a nearer branch is better anyway).
                if let Ok(candidate) = closest_to(v, current, set) {
                    let d = squared_distance(&candidate, current);
                    // A solution moved onto a limit by the solver reproduces the pose only to
                    // its looser tolerance: step short of the limit instead.
                    // Not farther, within the rounding of the distance itself (the solutions'
                    // last bits move it by up to ~1e-11 of itself): there the steps, Newton on
                    // the slope, decide.
                    let rounding = 1e-8 * best.0 + 1e-24;
                    if d < best.0 + rounding && !self.on_a_limit(&candidate) {
                        best = (d, candidate);
                        improved = true;
                        break;
                    }
                }
                step *= 0.5;
            }
            // Newton's steps shrink superlinearly: one this small leaves nothing to gain.
            if !improved || step.abs() < CONVERGED_STEP {
                break;
            }
        }
        best
    }

    /// Whether a joint of `q` (other than one the parameter is) is exactly at one of its limits.
    fn on_a_limit(&self, q: &[f64; 7]) -> bool {
        (0..7).any(|j| {
            !self.is_parameter(j)
                && self
                    .joint_limits(j)
                    .is_some_and(|l| q[j] == l.lower || q[j] == l.upper)
        })
    }

    /// `step` along `tangent` from `q` shortened so that no joint's first-order prediction passes
    /// within [`LIMIT_MARGIN`] of its limits (a joint already there: not shortened for it).
    fn within_limits(&self, q: &[f64; 7], tangent: &SMatrix<f64, 7, 1>, step: f64) -> f64 {
        let mut step = step;
        for j in 0..7 {
            let Some(limits) = self.joint_limits(j) else {
                continue;
            };
            let rate = tangent[j] * step;
            let room = if rate > 0.0 {
                limits.upper - LIMIT_MARGIN - q[j]
            } else {
                q[j] - limits.lower - LIMIT_MARGIN
            };
            if room > 0.0 && rate.abs() > room {
                step *= room / rate.abs();
            }
        }
        step
    }
}

pub(super) fn squared_distance(a: &[f64; 7], b: &[f64; 7]) -> f64 {
    a.iter().zip(b).map(|(x, y)| (x - y) * (x - y)).sum()
}

pub(super) fn max_difference(a: &[f64; 7], b: &[f64; 7]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}
