//! A fused `sin_cos` for generated forward kinematics: one shared range reduction, a table and
//! two short polynomials, where the standard library on Linux makes two separate libm calls that
//! each reduce the argument on their own.
//!
//! Method: `n = round(x · 128/π)` (by the add-and-subtract-1.5·2⁵² trick, no libm call),
//! Cody–Waite reduction `r = x − n·π/128` with π/128 split into a 31-bit high part (so `n · high`
//! is exact for |n| < 2²²) and a low part, so |r| ≤ π/256. Then with `j = n mod 256` and the
//! tabulated `(sin, cos)(jπ/128)` (65 correctly rounded sines, the rest by symmetry):
//! `sin x = sin jπ/128 + (sin jπ/128 · (cos r − 1) + cos jπ/128 · sin r)` and likewise for the
//! cosine, with Taylor polynomials for `sin r` (to r⁵) and `cos r − 1` (to r⁶): truncation below
//! 8.3e-18 on |r| ≤ π/256. The only rounding that matters is the table entry's and the final
//! addition's. (A π/32 table needs a term more in each polynomial: four more floating-point
//! operations per call, about an eighth of the kernel.)
//!
//! Accuracy, measured against `f64::sin_cos` (the test `agrees_with_std_on_a_dense_grid` and the
//! 10⁷-point run recorded in its comment): max absolute difference 1.1e-16 (one ulp of values in
//! [½, 1)) on [−4π, 4π], on the multiples of π/2 with their neighbours and up to the reduction
//! bound [`REDUCED_RANGE`]; exact
//! results where std's are exact (`sin(±0) = ±0`, `cos(0) = 1`, tiny arguments, `sin(π/2) = 1`,
//! `cos(π) = −1`). Outside ±[`REDUCED_RANGE`] and for non-finite `x` it returns `f64::sin_cos(x)`.

/// Largest |x| reduced here; beyond it (and for NaN, ±∞) [`sin_cos`] returns `f64::sin_cos(x)`.
pub const REDUCED_RANGE: f64 = 1.0e5;

/// Below this |x|, `sin x` rounds to `x` and `cos x` to 1 (|x|³/6 and x²/2 are under half an ulp).
const TINY: f64 = 1.0 / 134_217_728.0; // 2⁻²⁷

const STEPS_PER_RADIAN: f64 = 128.0 * core::f64::consts::FRAC_1_PI;
/// π/128 rounded to 31 significant bits: `n · STEP_HIGH` is exact for |n| < 2²² (|x| ≤ 1.6e5).
const STEP_HIGH: f64 = 0.024543692605220713;
/// π/128 − `STEP_HIGH`.
const STEP_LOW: f64 = 9.495469541415925e-13;
/// 1.5 · 2⁵²: adding and subtracting it rounds to the nearest integer (|value| < 2⁵¹).
const ROUNDING_SHIFTER: f64 = 6_755_399_441_055_744.0;

/// sin(iπ/128) for i = 0..=64, each the double nearest the exact value (60-digit evaluation).
const QUARTER_SINES: [f64; 65] = [
    0.0,
    0.024541228522912288,
    0.049067674327418015,
    0.07356456359966743,
    0.0980171403295606,
    0.1224106751992162,
    0.14673047445536175,
    0.17096188876030122,
    0.19509032201612828,
    0.2191012401568698,
    0.2429801799032639,
    0.26671275747489837,
    0.2902846772544624,
    0.31368174039889146,
    0.33688985339222005,
    0.35989503653498817,
    0.3826834323650898,
    0.40524131400498986,
    0.4275550934302821,
    0.4496113296546066,
    0.47139673682599764,
    0.49289819222978404,
    0.5141027441932218,
    0.5349976198870973,
    0.5555702330196022,
    0.5758081914178453,
    0.5956993044924334,
    0.6152315905806268,
    0.6343932841636455,
    0.6531728429537768,
    0.6715589548470184,
    0.6895405447370669,
    core::f64::consts::FRAC_1_SQRT_2,
    0.7242470829514669,
    0.7409511253549591,
    0.7572088465064846,
    0.773010453362737,
    0.7883464276266062,
    0.8032075314806449,
    0.8175848131515837,
    0.8314696123025452,
    0.8448535652497071,
    0.8577286100002721,
    0.8700869911087115,
    0.881921264348355,
    0.8932243011955153,
    0.9039892931234433,
    0.9142097557035307,
    0.9238795325112867,
    0.9329927988347388,
    0.9415440651830208,
    0.9495281805930367,
    0.9569403357322088,
    0.9637760657954398,
    0.970031253194544,
    0.9757021300385286,
    0.9807852804032304,
    0.9852776423889412,
    0.989176509964781,
    0.99247953459871,
    0.9951847266721969,
    0.9972904566786902,
    0.9987954562051724,
    0.9996988186962042,
    1.0,
];

/// (sin, cos)(jπ/128) for j = 0..256, from [`QUARTER_SINES`] by the exact quadrant symmetries.
/// 4 KiB: a finer table than π/32 lets both polynomials drop a term (|r| ≤ π/256).
const TABLE: [(f64, f64); 256] = {
    let mut table = [(0.0, 0.0); 256];
    let mut j = 0;
    while j < 256 {
        let (i, quadrant) = (j % 64, j / 64);
        let (rising, falling) = (QUARTER_SINES[i], QUARTER_SINES[64 - i]);
        table[j] = match quadrant {
            0 => (rising, falling),
            1 => (falling, -rising),
            2 => (-rising, -falling),
            _ => (-falling, rising),
        };
        j += 1;
    }
    table
};

// Taylor coefficients of sin r = r + r³·(S3 + r²·S5) and cos r − 1 = r²·(−1/2 + r²·(C4 + r²·C6));
// on |r| ≤ π/256 the first terms left out (r⁷/5040 and r⁸/40320) are below 8.3e-18.
const S3: f64 = -1.0 / 6.0;
const S5: f64 = 1.0 / 120.0;
const C4: f64 = 1.0 / 24.0;
const C6: f64 = -1.0 / 720.0;

/// `(sin x, cos x)` with one range reduction for both; within 1.1e-16 (absolute, measured) of
/// `f64::sin_cos` for |x| ≤ [`REDUCED_RANGE`], and `f64::sin_cos(x)` itself beyond.
///
/// ```
/// use dh_runtime::trig::sin_cos;
/// let (s, c) = sin_cos(0.5);
/// assert!((s - 0.5f64.sin()).abs() <= 2.5e-16 && (c - 0.5f64.cos()).abs() <= 2.5e-16);
/// assert_eq!(sin_cos(0.0), (0.0, 1.0));
/// assert!(sin_cos(f64::INFINITY).0.is_nan());
/// ```
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    let magnitude = x.abs();
    // one predictable branch: every joint angle lands in the fast path
    if !(TINY..=REDUCED_RANGE).contains(&magnitude) {
        return outside_reduced_range(x);
    }
    let shifted = x * STEPS_PER_RADIAN + ROUNDING_SHIFTER;
    let n = shifted - ROUNDING_SHIFTER;
    // the low bits of `shifted` hold n in two's complement: j = n mod 256
    let (sin_j, cos_j) = TABLE[(shifted.to_bits() & 255) as usize];
    // `x − n · STEP_HIGH` is exact (a 53-bit product within a factor 2 of x); r's own rounding
    // error is below 4e-18
    let r = (x - n * STEP_HIGH) - n * STEP_LOW;
    let z = r * r;
    let sin_r = r + r * z * (S3 + z * S5);
    let cos_r_minus_1 = z * (-0.5 + z * (C4 + z * C6));
    (
        sin_j + (sin_j * cos_r_minus_1 + cos_j * sin_r),
        cos_j + (cos_j * cos_r_minus_1 - sin_j * sin_r),
    )
}

#[cold]
fn outside_reduced_range(x: f64) -> (f64, f64) {
    if x.abs() < TINY {
        (x, 1.0)
    } else {
        crate::math::sin_cos(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use core::f64::consts::{FRAC_PI_2, PI};

    const TOLERANCE: f64 = 2.5e-16;

    fn max_error(points: impl Iterator<Item = f64>) -> (f64, f64) {
        let mut worst = (0.0f64, 0.0f64);
        for x in points {
            let (s, c) = sin_cos(x);
            let (rs, rc) = x.sin_cos();
            let error = (s - rs).abs().max((c - rc).abs());
            if error > worst.0 {
                worst = (error, x);
            }
        }
        worst
    }

    /// 10⁶ points here; the same run with `POINTS = 10_000_000` gave max 1.1e-16 (2026-12-14, and
    /// 2026-12-22 with the π/128 table).
    #[test]
    fn agrees_with_std_on_a_dense_grid() {
        const POINTS: usize = 1_000_000;
        let step = 8.0 * PI / POINTS as f64;
        let (error, at) = max_error((0..=POINTS).map(|i| -4.0 * PI + i as f64 * step));
        assert!(error <= TOLERANCE, "error {error:e} at x = {at}");
    }

    #[test]
    fn agrees_with_std_at_quadrant_boundaries_and_their_neighbours() {
        let points = (-2000i32..=2000).flat_map(|k| {
            let centre = f64::from(k) * FRAC_PI_2;
            let mut near = vec![centre];
            let (mut up, mut down) = (centre, centre);
            for _ in 0..8 {
                up = up.next_up();
                down = down.next_down();
                near.extend([up, down]);
            }
            // the midpoints between quadrants, where n changes
            near.extend([
                centre + FRAC_PI_2 / 2.0,
                (centre + FRAC_PI_2 / 2.0).next_up(),
            ]);
            near
        });
        let (error, at) = max_error(points);
        assert!(error <= TOLERANCE, "error {error:e} at x = {at}");
    }

    #[test]
    fn agrees_with_std_near_the_range_bound_and_falls_back_beyond() {
        let near_bound = (0..10_000).flat_map(|i| {
            let x = REDUCED_RANGE - f64::from(i) * 0.0137;
            [x, -x]
        });
        let (error, at) = max_error(near_bound);
        assert!(error <= TOLERANCE, "error {error:e} at x = {at}");
        for x in [REDUCED_RANGE.next_up(), 1e6, -3e9, 1e300, f64::MAX] {
            assert_eq!(sin_cos(x), x.sin_cos());
        }
    }

    #[test]
    fn exact_where_std_is_exact() {
        assert_eq!(sin_cos(0.0), (0.0, 1.0));
        let (s, c) = sin_cos(-0.0);
        assert!(s == 0.0 && s.is_sign_negative() && c == 1.0);
        for x in [1e-300, -1e-300, 1e-20, -3e-12, f64::MIN_POSITIVE, 5e-324] {
            assert_eq!(sin_cos(x), x.sin_cos(), "x = {x:e}");
        }
        assert_eq!(sin_cos(FRAC_PI_2).0, 1.0);
        assert_eq!(sin_cos(PI).1, -1.0);
        assert_eq!(sin_cos(-PI).1, -1.0);
        assert_eq!(sin_cos(3.0 * FRAC_PI_2).0, -1.0);
    }

    #[test]
    fn signs_follow_the_quadrant() {
        for k in -40..40 {
            let x = (f64::from(k) + 0.5) * FRAC_PI_2;
            let (s, c) = sin_cos(x);
            let (rs, rc) = x.sin_cos();
            assert_eq!(
                (s.signum(), c.signum()),
                (rs.signum(), rc.signum()),
                "x = {x}"
            );
        }
    }

    #[test]
    fn table_holds_the_sines_and_cosines_of_multiples_of_pi_over_128() {
        // iπ/128 ≤ π/2 keeps the reference's own argument rounding small
        for (i, &sine) in QUARTER_SINES.iter().enumerate() {
            let (rs, rc) = (i as f64 * PI / 128.0).sin_cos();
            assert!((sine - rs).abs() <= TOLERANCE, "i = {i}");
            assert_eq!(TABLE[i % 256], (sine, QUARTER_SINES[64 - i]));
            assert!((QUARTER_SINES[64 - i] - rc).abs() <= TOLERANCE, "i = {i}");
        }
        // each quarter turn maps (sin, cos) to (cos, −sin), exactly
        for j in 0..256 {
            let (s, c) = TABLE[j];
            assert_eq!(TABLE[(j + 64) % 256], (c, -s), "j = {j}");
        }
    }

    #[test]
    fn non_finite_gives_nan_like_std() {
        for x in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            let (s, c) = sin_cos(x);
            assert!(s.is_nan() && c.is_nan());
        }
    }
}
