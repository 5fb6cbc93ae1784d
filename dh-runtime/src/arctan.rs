//! A fast `atan2` for the closed-form inverse kinematics, which turns every joint's (cos, sin) into
//! its angle: std's (glibc's, correctly rounded) `atan2` costs about as much as two `sin_cos`
//! calls, and a pose takes some thirty of them.
//!
//! Method: with `small ≤ large` the absolute values of the arguments, `t = small / large ∈ [0, 1]`
//! picks the nearest `c = j/16` (j = 0..=16), and
//! `atan t = atan c + atan r` with `r = (small − c·large) / (large + c·small)`, so |r| ≤ 1/32;
//! `atan r` is its Taylor polynomial to r¹¹ (truncation below 3e-21), `atan c` a tabulated
//! double-double (the doubles nearest the exact value and its remainder, 200-bit evaluation).
//! The octant is restored with π/2 and π as double-doubles (one rounding at the end), and the sign
//! of `y` (its sign bit, so `atan2(−0, −1) = −π`).
//!
//! Accuracy, against `f64::atan2` (the test `agrees_with_std_on_a_dense_grid`): within 2 ulp of
//! std's result, and 1 ulp wherever the octant's constant dominates; the 2-ulp cases are results
//! in [1/32, 1/16), where `atan(1/16)` and `atan r` nearly cancel (absolute: at most 4.5e-16
//! anywhere). Zeros give std's exact results (`±0`, `±π/2`, `±π`). For non-finite arguments, both
//! zero, or magnitudes beyond `[1e-150, 1e150]` it returns `math::atan2(y, x)`.

use crate::math;

/// Below and above these magnitudes of the larger argument [`atan2`] hands over to the platform's
/// function (so that `c·large` and `large + c·small` can neither overflow nor lose digits).
const KERNEL_RANGE: (f64, f64) = (1e-150, 1e150);

/// π/2 as a double-double.
const HALF_PI: (f64, f64) = (core::f64::consts::FRAC_PI_2, 6.123233995736766e-17);
/// π as a double-double.
const PI: (f64, f64) = (core::f64::consts::PI, 1.2246467991473532e-16);

/// atan(j/16) for j = 0..=16 as (nearest double, remainder rounded to a double).
const TABLE: [(f64, f64); 17] = [
    (0.0, 0.0),
    (0.06241880999595735, -1.5490756308295046e-18),
    (0.12435499454676144, -3.1253241424539383e-18),
    (0.18534794999569476, 4.180692268843079e-18),
    (0.24497866312686414, 1.0698755618734451e-17),
    (0.3028848683749714, -1.1010827903001369e-17),
    (0.35877067027057225, -2.4623815582638635e-17),
    (0.4124104415973873, -1.587652227770689e-17),
    (0.4636476090008061, 2.2698777452961687e-17),
    (0.5123894603107377, -2.5462781472855804e-17),
    (0.5585993153435624, -5.4556305485916264e-18),
    (0.6022873461349642, 2.950430737228402e-17),
    (0.6435011087932844, 1.5834785051444286e-17),
    (0.6823165548747481, 6.943223671560008e-18),
    (0.7188299996216245, -2.1478388444456983e-17),
    (0.7531512809621944, -2.4256934659182068e-17),
    (core::f64::consts::FRAC_PI_4, 3.061616997868383e-17),
];

/// The angle of the point (x, y) seen from the origin, in [−π, π]; argument order as
/// `f64::atan2` (`atan2(y, x)`). See the module docs for the method and its accuracy.
///
/// ```
/// use dh_runtime::arctan::atan2;
/// assert!((atan2(1.0, -2.0) - 1f64.atan2(-2.0)).abs() < 3e-16);
/// assert_eq!(atan2(0.0, -1.0), core::f64::consts::PI);
/// ```
#[inline(always)]
pub fn atan2(y: f64, x: f64) -> f64 {
    let (ax, ay) = (x.abs(), y.abs());
    let swapped = ay > ax;
    let (small, large) = if swapped { (ax, ay) } else { (ay, ax) };
    // NaN fails every comparison, so it goes to the platform as well.
    if !(large >= KERNEL_RANGE.0 && large <= KERNEL_RANGE.1 && small <= large) {
        return outside_kernel_range(y, x);
    }
    let t = small / large;
    // Round to the nearest sixteenth; t ∈ [0, 1], so j ∈ 0..=16 (`min` lets the index go unchecked).
    // Through `i32`, not `usize`: one conversion instruction each way on x86-64, where a float to
    // or from a 64-bit unsigned integer takes a branchy sequence.
    let sixteenths = ((t * 16.0 + 0.5) as i32).min(16);
    let j = sixteenths as usize;
    let c = f64::from(sixteenths) * (1.0 / 16.0);
    let r = (small - c * large) / (large + c * small);
    let r2 = r * r;
    let tail = r2
        * (-1.0 / 3.0
            + r2 * (1.0 / 5.0 + r2 * (-1.0 / 7.0 + r2 * (1.0 / 9.0 + r2 * (-1.0 / 11.0)))));
    let (high, low) = TABLE[j];
    // atan(small / large) = high + low', kept apart until the octant is restored.
    let low = low + (r + r * tail);
    let angle = match (swapped, x.is_sign_negative()) {
        (false, false) => high + low,
        (true, false) => sum(HALF_PI, -high, -low),
        (true, true) => sum(HALF_PI, high, low),
        (false, true) => sum(PI, -high, -low),
    };
    angle.copysign(y)
}

/// `base + high + low` for a double-double `base` with `|base.0| ≥ |high|`: the rounding error of
/// `base.0 + high` is recovered exactly (Fast2Sum) and added with the low parts, so the result
/// is rounded once, up to the low parts' own error.
#[inline(always)]
fn sum(base: (f64, f64), high: f64, low: f64) -> f64 {
    let head = base.0 + high;
    let error = (base.0 - head) + high;
    head + (error + (base.1 + low))
}

/// The platform's `atan2` (std or libm), out of line: the rare arguments the kernel leaves out.
#[cold]
#[inline(never)]
fn outside_kernel_range(y: f64, x: f64) -> f64 {
    math::atan2(y, x)
}

#[cfg(all(test, feature = "std"))]
mod tests {
    use super::*;

    /// The largest |atan2 − f64::atan2| over `points`, in units in the last place of std's value.
    fn worst_ulps(points: impl Iterator<Item = (f64, f64)>) -> f64 {
        points
            .map(|(y, x)| {
                let expected = y.atan2(x).abs();
                let ulp = f64::from_bits(expected.to_bits() + 1) - expected;
                (atan2(y, x).abs() - expected).abs() / ulp
            })
            .fold(0.0, f64::max)
    }

    #[test]
    fn agrees_with_std_on_a_dense_grid() {
        // Angles all round the circle at radii from 1e-140 to 1e140, and the neighbourhoods of
        // the sixteenths where the table index changes, in every octant.
        let circle = (0..200_000).flat_map(|i| {
            let angle = -core::f64::consts::PI + i as f64 * (core::f64::consts::TAU / 200_000.0);
            [1e-140, 1e-3, 0.7, 1.0, 3.0, 1e140]
                .map(|radius| (radius * angle.sin(), radius * angle.cos()))
        });
        let circle = worst_ulps(circle);
        let edges = (0..=16).flat_map(|j| {
            let c = j as f64 / 16.0;
            (-50..=50).flat_map(move |k| {
                let t = c + k as f64 * 1e-3 / 16.0;
                [(t, 1.0), (1.0, t), (-t, 1.0), (t, -1.0), (-1.0, -t)]
            })
        });
        let edges = worst_ulps(edges);
        assert!(circle <= 2.0 && edges <= 2.0, "{circle} ulp, {edges} ulp");
    }

    #[test]
    fn zeros_and_axes_are_exact() {
        for (y, x) in [
            (0.0, 1.0),
            (-0.0, 1.0),
            (0.0, -1.0),
            (-0.0, -1.0),
            (2.0, 0.0),
            (-2.0, 0.0),
            (2.0, -0.0),
            (1.0, 1.0),
            (-1.0, -1.0),
            (0.0, 0.0),
            (-0.0, -0.0),
        ] {
            assert_eq!(
                atan2(y, x).to_bits(),
                y.atan2(x).to_bits(),
                "atan2({y}, {x})"
            );
        }
    }

    #[test]
    fn outside_the_kernel_range_it_is_std() {
        let inf = f64::INFINITY;
        for (y, x) in [
            (inf, 1.0),
            (1.0, -inf),
            (inf, -inf),
            (1e300, 3e299),
            (1e-300, -2e-300),
            (5e-320, 1e-310),
        ] {
            assert_eq!(atan2(y, x).to_bits(), y.atan2(x).to_bits());
        }
        assert!(atan2(f64::NAN, 1.0).is_nan() && atan2(1.0, f64::NAN).is_nan());
    }
}
