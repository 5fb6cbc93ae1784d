//! Joint angles modulo 2π: wrapping, and every 2π-equivalent of an angle inside a joint's limits.

use core::f64::consts::{PI, TAU};

use crate::math;

/// How far (radians) a value may lie outside a limit and still count as inside; such a value is
/// clamped onto the limit (it reproduces the pose to the same tolerance).
pub const LIMIT_TOLERANCE: f64 = 1e-12;

/// Most 2π-equivalents of one joint the solver enumerates (the compile-time bound on the solutions of
/// a pose counts them, and sizes the robot's solution set by it).
pub const MAX_EQUIVALENTS: usize = 8;

/// Whether `[lower, upper]` spans a whole number of turns (within [`LIMIT_TOLERANCE`] relative to
/// the span): then the upper end is the lower end turned, and the range is taken as half-open,
/// `[lower, upper)`, so that a joint limited to exactly ±180° has one value per angle, not two.
#[inline(always)]
pub const fn whole_turns(lower: f64, upper: f64) -> bool {
    let span = upper - lower;
    if span < TAU - 1e-6 {
        return false;
    }
    // A positive span well within `u32`: the cast rounds as `floor` would, without a libm call.
    let turns = (span / TAU + 0.5) as u32 as f64;
    (span - turns * TAU).abs() <= LIMIT_TOLERANCE * (1.0 + span)
}

/// A joint's limits as the solver's hot path reads them: digested once (for generated code at
/// compile time, in its `const` plan), so that placing a value among its 2π-equivalents is a few
/// comparisons (the limits a generated solver reads are not always constants to the optimiser).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointRange {
    /// The limits as `(lower, upper)`; `None` for a joint that turns (or slides) freely.
    pub limits: Option<(f64, f64)>,
    /// A prismatic joint: the value itself, no 2π-equivalents.
    pub prismatic: bool,
    /// `lower − LIMIT_TOLERANCE`: values from here on are inside.
    low: f64,
    /// Values below this are inside: `upper + LIMIT_TOLERANCE` and its next double (the end is
    /// inside) for a closed range, `upper − LIMIT_TOLERANCE` for whole turns (half-open, see
    /// [`whole_turns`]).
    end: f64,
    /// For a value in `(−π, π]` (what the solver's steps return) the whole turns to its first
    /// equivalent are one of two: `shift` (`2π k` for the least `k` with `π + 2π k ≥ low`) or
    /// one turn more, so [`equivalents`](Self::equivalents) needs no loop there.
    shift: f64,
    /// How many equivalents a value at `low` has (at most [`MAX_EQUIVALENTS`]): a value in
    /// `[low, low + 2π)` has this many or one fewer.
    most: usize,
    /// `2π (most − 1)`, how far the last of `most` equivalents lies above the first (−∞ where
    /// every value has more than the cap).
    last: f64,
}

impl JointRange {
    /// The range of a joint with `limits` (`None`: free).
    pub const fn new(limits: Option<(f64, f64)>, prismatic: bool) -> Self {
        let Some((lower, upper)) = limits else {
            return JointRange {
                limits,
                prismatic,
                low: f64::NEG_INFINITY,
                end: f64::INFINITY,
                shift: 0.0,
                most: 1,
                last: 0.0,
            };
        };
        let end = if !prismatic && whole_turns(lower, upper) {
            upper - LIMIT_TOLERANCE
        } else {
            next_up(upper + LIMIT_TOLERANCE)
        };
        let low = lower - LIMIT_TOLERANCE;
        // By whole turns, not a division and a `ceil` (no libm in a `const fn`): a few steps
        // for any real joint's limits.
        let mut turns = 0.0;
        while PI + turns * TAU < low {
            turns += 1.0;
        }
        while PI + (turns - 1.0) * TAU >= low {
            turns -= 1.0;
        }
        // `low < end`, so a value at `low` has at least one equivalent.
        let mut at_low = 1;
        while at_low <= MAX_EQUIVALENTS && low + at_low as f64 * TAU < end {
            at_low += 1;
        }
        let (most, last) = if at_low > MAX_EQUIVALENTS {
            // Every value has more than the cap: always the cap (`first + last < end` holds).
            (MAX_EQUIVALENTS, f64::NEG_INFINITY)
        } else {
            (at_low, (at_low - 1) as f64 * TAU)
        };
        JointRange {
            limits,
            prismatic,
            low,
            end,
            shift: turns * TAU,
            most,
            last,
        }
    }

    /// The values of a joint at `value` inside the range, as an arithmetic progression (step
    /// 2π): the smallest and how many. A revolute joint: its 2π-equivalents (a free one: `value`
    /// wrapped into `(−π, π]`); a prismatic joint: `value` clamped onto the limits, once if it
    /// lies within them (up to [`LIMIT_TOLERANCE`]), else not at all.
    #[inline(always)]
    pub fn equivalents(&self, value: f64) -> (f64, usize) {
        let Some((lower, upper)) = self.limits else {
            return (if self.prismatic { value } else { wrap(value) }, 1);
        };
        if self.prismatic {
            let inside = value >= self.low && value < self.end;
            return (value.clamp(lower, upper), usize::from(inside));
        }
        if value > -PI && value <= PI {
            // What the solver's steps return: two comparisons (see `shift`, `most`).
            let mut first = value + self.shift;
            if first < self.low {
                first += TAU;
            }
            let count = if first + self.last < self.end {
                self.most
            } else {
                self.most - 1
            };
            return (first, count);
        }
        self.stepped(value)
    }

    /// [`equivalents`](Self::equivalents) of a revolute joint with limits, for any value: by
    /// whole turns from the value (no division, no floor).
    #[inline]
    fn stepped(&self, value: f64) -> (f64, usize) {
        let mut first = if value.abs() <= 4.0 * PI {
            value
        } else {
            wrap(value)
        };
        while first - TAU >= self.low {
            first -= TAU;
        }
        while first < self.low {
            first += TAU;
        }
        let mut count = 0;
        let mut next = first;
        while next < self.end && count < MAX_EQUIVALENTS {
            count += 1;
            next += TAU;
        }
        (first, count)
    }

    /// Whether `value` is itself the joint's value nearest 0 inside the range (what
    /// `inverse_branches` returns): within the limits themselves (not the tolerance band, where
    /// the equivalent is clamped) and, for a revolute joint, in (−π, π), where every other
    /// equivalent is farther from 0 (at ±π the tie goes to the lower one).
    #[inline(always)]
    pub fn is_nearest_zero(&self, value: f64) -> bool {
        let turn = self.prismatic || (value > -PI && value < PI);
        match self.limits {
            Some((lower, upper)) => turn && value >= lower && value <= upper,
            None => turn,
        }
    }

    /// Whether some value of the joint equivalent to `value` lies inside the range.
    #[inline(always)]
    pub fn contains(&self, value: f64) -> bool {
        self.equivalents(value).1 > 0
    }

    /// Element `k` of a progression from [`equivalents`](Self::equivalents), clamped onto the
    /// limits (it may lie up to [`LIMIT_TOLERANCE`] outside them).
    #[inline(always)]
    pub fn equivalent(&self, first: f64, k: usize) -> f64 {
        match self.limits {
            Some((lower, upper)) if !self.prismatic => {
                // By hand, not `f64::clamp`: its check of `lower <= upper` is not free when the
                // limits are not constants to the optimiser, and this runs for every solution.
                // k < MAX_EQUIVALENTS: through `u32`, one conversion instruction on x86-64
                let value = first + TAU * f64::from(k as u32);
                if value < lower {
                    lower
                } else if value > upper {
                    upper
                } else {
                    value
                }
            }
            _ => first,
        }
    }
}

/// The next double above a finite `x` (`f64::next_up`, here usable in a `const fn`).
const fn next_up(x: f64) -> f64 {
    if x == 0.0 {
        return f64::from_bits(1);
    }
    let bits = x.to_bits();
    f64::from_bits(if x > 0.0 { bits + 1 } else { bits - 1 })
}

/// `angle` wrapped into `(−π, π]`.
///
/// ```
/// use dh_runtime::ik::angles::wrap;
/// assert!((wrap(3.0 * core::f64::consts::PI) - core::f64::consts::PI).abs() < 1e-15);
/// assert_eq!(wrap(0.5), 0.5);
/// ```
#[inline]
pub fn wrap(angle: f64) -> f64 {
    if angle > -PI && angle <= PI {
        return angle;
    }
    // rem_euclid stays within [0, 2π) even for huge angles (whose digits are noise anyway).
    let wrapped = math::rem_euclid(angle + PI, TAU) - PI;
    if wrapped <= -PI {
        wrapped + TAU
    } else {
        wrapped.min(PI)
    }
}

/// [`wrap`] for an angle within [−3π, 3π] (a sum or difference of three angles in [−π, π]):
/// at most two exact steps of 2π, no division.
///
/// ```
/// use dh_runtime::ik::angles::wrap_three;
/// use std::f64::consts::PI;
/// assert!((wrap_three(2.5 * PI) - 0.5 * PI).abs() < 1e-15);
/// assert_eq!(wrap_three(-3.0 * PI), PI);
/// assert_eq!(wrap_three(0.5), 0.5);
/// ```
#[inline(always)]
pub fn wrap_three(angle: f64) -> f64 {
    let once = if angle > PI {
        angle - TAU
    } else if angle <= -PI {
        angle + TAU
    } else {
        return angle;
    };
    if once <= -PI {
        once + TAU
    } else {
        once
    }
}

/// The most 2π-equivalents any angle can have inside `[lower, upper]` (a range of whole turns
/// counts as half-open, see [`whole_turns`]).
///
/// ```
/// use dh_runtime::ik::angles::max_equivalents;
/// assert_eq!(max_equivalents(-350f64.to_radians(), 350f64.to_radians()), 2);
/// assert_eq!(max_equivalents(-45f64.to_radians(), 85f64.to_radians()), 1);
/// assert_eq!(max_equivalents(-180f64.to_radians(), 180f64.to_radians()), 1);
/// assert_eq!(max_equivalents(-360f64.to_radians(), 360f64.to_radians()), 2);
/// ```
pub fn max_equivalents(lower: f64, upper: f64) -> usize {
    let n = if whole_turns(lower, upper) {
        math::floor((upper - lower) / TAU + 0.5) as usize
    } else {
        math::floor((upper - lower + 2.0 * LIMIT_TOLERANCE) / TAU) as usize + 1
    };
    n.min(MAX_EQUIVALENTS)
}

/// The 2π-equivalents of `angle` inside `[lower, upper]` as an arithmetic progression: the smallest
/// one and how many there are (step 2π; see [`equivalent`]). `None` limits mean the joint turns
/// freely: the single value is `angle` wrapped into `(−π, π]`. (The solver's hot path holds the
/// limits digested, as a [`JointRange`].)
#[inline(always)]
pub fn equivalent_range(angle: f64, limits: Option<(f64, f64)>) -> (f64, usize) {
    JointRange::new(limits, false).equivalents(angle)
}

/// Element `k` of a progression from [`equivalent_range`], clamped onto the limits (it may lie up
/// to [`LIMIT_TOLERANCE`] outside them).
#[inline(always)]
pub fn equivalent(first: f64, k: usize, limits: Option<(f64, f64)>) -> f64 {
    JointRange::new(limits, false).equivalent(first, k)
}

/// Writes every `angle + 2πk` inside `[lower, upper]` (ascending) into `out` and returns how many;
/// `None` limits mean the joint turns freely, and the single value is `angle` wrapped into `(−π, π]`.
pub fn equivalents(
    angle: f64,
    limits: Option<(f64, f64)>,
    out: &mut [f64; MAX_EQUIVALENTS],
) -> usize {
    let (first, count) = equivalent_range(angle, limits);
    for (k, slot) in out.iter_mut().enumerate().take(count) {
        *slot = equivalent(first, k, limits);
    }
    count
}

/// For two joints a singularity leaves free along `a + δ`, `b − sign · δ` (only their
/// combination is determined): the shift δ of least |δ| that puts some 2π-equivalent of each
/// within its limits (`None` limits: anything goes), or `None` if no shift does.
#[cold]
pub fn trade_into(
    a: f64,
    a_limits: Option<(f64, f64)>,
    b: f64,
    b_limits: Option<(f64, f64)>,
    sign: f64,
) -> Option<f64> {
    // The shifts that put a within its limits, and those that put b within its, turn by turn.
    let for_a = |k: i32| a_limits.map(|(l, u)| (l - a + TAU * k as f64, u - a + TAU * k as f64));
    let for_b = |m: i32| {
        b_limits.map(|(l, u)| {
            let (low, high) = if sign > 0.0 {
                (b - u, b - l)
            } else {
                (l - b, u - b)
            };
            (low + TAU * m as f64, high + TAU * m as f64)
        })
    };
    let mut best: Option<f64> = None;
    for k in -2..=2 {
        for m in -2..=2 {
            let (low, high) = match (for_a(k), for_b(m)) {
                (Some((l1, h1)), Some((l2, h2))) => (l1.max(l2), h1.min(h2)),
                (Some(range), None) | (None, Some(range)) => range,
                (None, None) => return Some(0.0),
            };
            if low <= high {
                let shift = 0.0f64.clamp(low, high);
                if best.is_none_or(|b: f64| shift.abs() < b.abs()) {
                    best = Some(shift);
                }
            }
        }
    }
    best
}

/// How far the 2π-equivalent of `angle` nearest to `[lower, upper]` lies outside it, and that value.
pub fn nearest_outside(angle: f64, lower: f64, upper: f64) -> (f64, f64) {
    let below = angle + TAU * math::floor((upper - angle) / TAU);
    let above = below + TAU;
    let (gap_below, gap_above) = (lower - below, above - upper);
    if gap_below <= gap_above {
        (gap_below.max(0.0), below)
    } else {
        (gap_above.max(0.0), above)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrap_stays_in_half_open_interval() {
        for k in -5..=5 {
            for base in [-PI + 1e-9, -1.0, 0.0, 2.0, PI] {
                let w = wrap(base + TAU * k as f64);
                assert!(w > -PI && w <= PI, "{w}");
                assert!((w - base).abs() < 1e-12, "{base} {k} {w}");
            }
        }
    }

    /// The loop-free path for values in (−π, π] against the loop of whole turns: the same count,
    /// the same first value up to the rounding of one addition against several.
    #[test]
    fn the_solver_range_path_agrees_with_stepping_by_turns() {
        let degrees = [
            (-180.0, 180.0),
            (-360.0, 360.0),
            (-350.0, 350.0),
            (-132.0, 230.0),
            (-45.0, 85.0),
            (200.0, 500.0),
            (-700.0, -300.0),
            (-400.0, 400.0),
            (0.0, 0.0),
            (-1440.0, 1440.0),
            (-3000.0, 3000.0),
        ];
        let mut rng = crate::rng::SplitMix64::new(11);
        let mut ranges: std::vec::Vec<(f64, f64)> = degrees
            .iter()
            .map(|&(l, u): &(f64, f64)| (l.to_radians(), u.to_radians()))
            .collect();
        for _ in 0..200 {
            let lower = rng.uniform(-12.0, 12.0);
            ranges.push((lower, lower + rng.uniform(0.0, 20.0)));
        }
        for (lower, upper) in ranges {
            let range = JointRange::new(Some((lower, upper)), false);
            let mut values =
                std::vec![PI, -PI + 1e-16, 0.0, lower, upper, wrap(lower), wrap(upper)];
            values.extend((0..500).map(|_| rng.uniform(-PI, PI)));
            for value in values.into_iter().filter(|v| *v > -PI && *v <= PI) {
                let (first, count) = range.equivalents(value);
                let (stepped_first, stepped_count) = range.stepped(value);
                assert_eq!(count, stepped_count, "{value} in [{lower}, {upper}]");
                assert!(
                    (first - stepped_first).abs() <= 1e-14,
                    "{value} in [{lower}, {upper}]: {first} against {stepped_first}"
                );
            }
        }
    }

    #[test]
    fn equivalents_cover_multi_turn_ranges() {
        let mut out = [0.0; MAX_EQUIVALENTS];
        let limits = Some((-350f64.to_radians(), 350f64.to_radians()));
        let n = equivalents(0.5, limits, &mut out);
        assert_eq!(&out[..n], &[0.5 - TAU, 0.5]);
        let n = equivalents(-6.0, limits, &mut out);
        assert_eq!(n, 2);
        assert!((out[0] + 6.0).abs() < 1e-15 && (out[1] - (TAU - 6.0)).abs() < 1e-15);
        let n = equivalents(
            3.0,
            Some((-45f64.to_radians(), 85f64.to_radians())),
            &mut out,
        );
        assert_eq!(n, 0);
        let n = equivalents(
            -3.0,
            Some((-210f64.to_radians(), 65f64.to_radians())),
            &mut out,
        );
        assert_eq!(&out[..n], &[-3.0]);
        let n = equivalents(
            3.0,
            Some((-210f64.to_radians(), 65f64.to_radians())),
            &mut out,
        );
        assert_eq!(&out[..n], &[3.0 - TAU]);
    }

    #[test]
    fn whole_turn_ranges_are_half_open() {
        let mut out = [0.0; MAX_EQUIVALENTS];
        let half = Some((-PI, PI));
        assert_eq!(equivalents(PI, half, &mut out), 1);
        assert_eq!(out[0], -PI);
        assert_eq!(equivalents(0.3, half, &mut out), 1);
        let two = Some((-TAU, TAU));
        assert_eq!(equivalents(0.0, two, &mut out), 2);
        assert_eq!(&out[..2], &[-TAU, 0.0]);
        assert!(whole_turns(-PI, PI) && !whole_turns(-3.0, 3.0));
    }

    #[test]
    fn huge_angles_stay_bounded() {
        for angle in [1e300, -1e300, 1e17, f64::MAX] {
            let w = wrap(angle);
            assert!(w > -PI && w <= PI, "{angle} -> {w}");
            let (first, count) = equivalent_range(angle, Some((-1.0, 1.0)));
            assert!(count <= 1 && first.is_finite());
        }
    }

    #[test]
    fn equivalents_clamp_values_within_tolerance_onto_the_limit() {
        let mut out = [0.0; MAX_EQUIVALENTS];
        let n = equivalents(1.0 + 1e-13, Some((-1.0, 1.0)), &mut out);
        assert_eq!(&out[..n], &[1.0]);
    }

    #[test]
    fn trade_into_finds_the_least_shift() {
        let limits = Some((-170f64.to_radians(), 170f64.to_radians()));
        // a + b = 175°: a = 0 leaves b outside; a = 5° and b = 170° is the least shift.
        let shift = trade_into(0.0, limits, 175f64.to_radians(), limits, 1.0).unwrap();
        assert!((shift - 5f64.to_radians()).abs() < 1e-15, "{shift}");
        // Both inside: no shift.
        assert_eq!(trade_into(0.1, limits, 0.2, limits, -1.0), Some(0.0));
        // a − b fixed (sign −1): b = 175° needs b − 5°, so a − 5°.
        let shift = trade_into(0.0, limits, 175f64.to_radians(), limits, -1.0).unwrap();
        assert!((shift + 5f64.to_radians()).abs() < 1e-15, "{shift}");
        // No room at all.
        let narrow = Some((0.0, 0.1));
        assert_eq!(trade_into(0.0, narrow, 1.0, narrow, 1.0), None);
    }

    #[test]
    fn nearest_outside_reports_the_smallest_gap() {
        let (gap, value) = nearest_outside(3.0, -1.0, 1.0);
        assert!((gap - 2.0).abs() < 1e-15 && value == 3.0);
        let (gap, value) = nearest_outside(-2.0, -1.0, 1.0);
        assert!((gap - 1.0).abs() < 1e-15 && value == -2.0);
        assert_eq!(nearest_outside(0.5, -1.0, 1.0).0, 0.0);
    }
}
