//! The float functions that `core` lacks, from std when the `std` feature is on and from `libm`
//! otherwise, so that the runtime and the code generated for it build without std.
//!
//! `abs`, `min`, `max`, `clamp`, `signum` and `is_finite` are `core` methods and used as such; the
//! functions here are the rest (a square root, the inverse trigonometric functions, rounding).

macro_rules! float_functions {
    ($($(#[$doc:meta])* fn $name:ident($($arg:ident),+) => $std:ident / $libm:ident;)*) => {$(
        $(#[$doc])*
        #[inline(always)]
        pub fn $name($($arg: f64),+) -> f64 {
            #[cfg(feature = "std")]
            {
                float_functions!(@std $std, $($arg),+)
            }
            #[cfg(not(feature = "std"))]
            {
                libm::$libm($($arg),+)
            }
        }
    )*};
    (@std $method:ident, $first:ident $(, $rest:ident)*) => { $first.$method($($rest),*) };
}

float_functions! {
    /// √x.
    fn sqrt(x) => sqrt / sqrt;
    /// The angle of the point (x, y) seen from the origin, in (−π, π]; note the argument order
    /// `atan2(y, x)`, as `f64::atan2` is called on `y`.
    fn atan2(y, x) => atan2 / atan2;
    /// sin x (prefer [`trig::sin_cos`](crate::trig::sin_cos) for joint angles).
    fn sin(x) => sin / sin;
    /// cos x.
    fn cos(x) => cos / cos;
    /// arcsin x, in [−π/2, π/2].
    fn asin(x) => asin / asin;
    /// arccos x, in [0, π].
    fn acos(x) => acos / acos;
    /// The largest integer not above x.
    fn floor(x) => floor / floor;
    /// √(x² + y²) without undue overflow.
    fn hypot(x, y) => hypot / hypot;
}

/// `x mod m` in `[0, m)` for `m > 0` (as `f64::rem_euclid`).
#[inline]
pub fn rem_euclid(x: f64, m: f64) -> f64 {
    #[cfg(feature = "std")]
    {
        x.rem_euclid(m)
    }
    #[cfg(not(feature = "std"))]
    {
        let r = libm::fmod(x, m);
        if r < 0.0 {
            r + m.abs()
        } else {
            r
        }
    }
}

/// `(sin x, cos x)` from the platform's functions (std or libm), for arguments outside the range
/// [`trig::sin_cos`](crate::trig::sin_cos) reduces itself.
#[inline]
pub fn sin_cos(x: f64) -> (f64, f64) {
    #[cfg(feature = "std")]
    {
        x.sin_cos()
    }
    #[cfg(not(feature = "std"))]
    {
        libm::sincos(x)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn agree_with_std() {
        for x in [-3.5, -1.0, -0.25, 0.0, 0.3, 0.99, 2.0, 1e5] {
            assert_eq!(atan2(x, 0.7), x.atan2(0.7));
            assert_eq!(rem_euclid(x, 2.5), x.rem_euclid(2.5));
            assert_eq!(sin_cos(x), x.sin_cos());
            assert_eq!(floor(x), x.floor());
        }
        assert_eq!(sqrt(2.0), 2f64.sqrt());
    }
}
