//! Paden–Kahan subproblems, in the form the closed-form solver needs them: every rotation is carried
//! as its cosine and sine, so callers chain rotations without evaluating trigonometric functions.
//!
//! Constant vectors (joint axes, points, folded geometry) are passed as `[f64; 3]` and combined
//! through [`scale`], which drops zero terms and multiplications by ±1. The solver is inlined into
//! generated code with its plan as a `const`, so these tests are decided at compile time and the
//! machine code is what hand-folded straight-line code would be (`0.0 * x` cannot be folded by the
//! compiler on its own: it is `-0.0` or NaN for some `x`). In the run-time interpreter they are
//! cheap, well-predicted branches.

use nalgebra::Vector3;

use crate::{arctan, math};

/// Relative tolerance within which `|D| > r` in `A cos θ + B sin θ = D` is treated as rounding
/// (and clamped to the boundary) rather than as "no solution".
pub const CLAMP_TOLERANCE: f64 = 1e-12;

/// `k · x` for a constant `k`: `-0.0` for `k = 0` (the additive identity, so a sum drops the term),
/// `±x` for `k = ±1`.
#[inline(always)]
pub fn scale(k: f64, x: f64) -> f64 {
    if k == 0.0 {
        -0.0
    } else if k == 1.0 {
        x
    } else if k == -1.0 {
        -x
    } else {
        k * x
    }
}

/// `c · v` for a constant `c`.
#[inline(always)]
pub fn dot(c: &[f64; 3], v: &Vector3<f64>) -> f64 {
    scale(c[0], v.x) + scale(c[1], v.y) + scale(c[2], v.z)
}

/// `c × v` for a constant `c`.
#[inline(always)]
pub fn cross(c: &[f64; 3], v: &Vector3<f64>) -> Vector3<f64> {
    Vector3::new(
        scale(c[1], v.z) + scale(-c[2], v.y),
        scale(c[2], v.x) + scale(-c[0], v.z),
        scale(c[0], v.y) + scale(-c[1], v.x),
    )
}

/// `k · c` for a constant vector `c` and a runtime scalar `k`.
#[inline(always)]
pub fn times(c: &[f64; 3], k: f64) -> Vector3<f64> {
    Vector3::new(scale(c[0], k), scale(c[1], k), scale(c[2], k))
}

/// The constant `c` as a vector.
#[inline(always)]
pub fn vector(c: &[f64; 3]) -> Vector3<f64> {
    Vector3::new(c[0], c[1], c[2])
}

/// `m · v` for a constant matrix `m` (rows).
#[inline(always)]
pub fn mat_vec(m: &[[f64; 3]; 3], v: &Vector3<f64>) -> Vector3<f64> {
    Vector3::new(dot(&m[0], v), dot(&m[1], v), dot(&m[2], v))
}

/// `v` without its component along the constant unit `axis`.
#[inline(always)]
pub fn perpendicular(axis: &[f64; 3], v: &Vector3<f64>) -> Vector3<f64> {
    let along = dot(axis, v);
    Vector3::new(
        v.x - scale(axis[0], along),
        v.y - scale(axis[1], along),
        v.z - scale(axis[2], along),
    )
}

/// Rotates `v` about the constant unit `axis` by the angle whose cosine and sine are `cos` and
/// `sin` (Rodrigues' formula). About ±e_k the k-th component is `v_k` itself, exactly.
#[inline(always)]
pub fn rotate(axis: &[f64; 3], cos: f64, sin: f64, v: &Vector3<f64>) -> Vector3<f64> {
    let across = cross(axis, v);
    let along = dot(axis, v) * (1.0 - cos);
    let component = |i: usize| {
        if axis[i] == 1.0 || axis[i] == -1.0 {
            v[i]
        } else {
            v[i] * cos + across[i] * sin + scale(axis[i], along)
        }
    };
    Vector3::new(component(0), component(1), component(2))
}

/// The solutions of `A cos θ + B sin θ = D`, as `(cos θ, sin θ)` pairs.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Harmonic {
    /// Two distinct solutions; the first has `sin(θ − φ) ≥ 0` where `φ = atan2(B, A)`.
    Two([(f64, f64); 2]),
    /// The two solutions coincide (`|D| = r`, within [`CLAMP_TOLERANCE`]).
    One((f64, f64)),
    /// `A = B = 0`: every angle solves it when `D = 0`, none otherwise; the caller decides.
    Degenerate,
    /// `|D|` exceeds `r = √(A² + B²)` by `excess` (same unit as `D`): no solution.
    None {
        /// `|D| − r`.
        excess: f64,
    },
}

/// Solves `A cos θ + B sin θ = D` (the core of subproblems 3 and 4), with `r² = A² + B²` given
/// because callers often know it in closed form. `degenerate_r2` is the `r²` below which the
/// equation is treated as degenerate.
#[inline(always)]
pub fn harmonic(a: f64, b: f64, d: f64, r2: f64, degenerate_r2: f64) -> Harmonic {
    if r2 <= degenerate_r2 {
        return Harmonic::Degenerate;
    }
    let d2 = d * d;
    let margin = r2 - d2;
    if margin < 0.0 {
        // |D| > r: accept rounding-level excess as the boundary case, reject anything larger.
        let r = math::sqrt(r2);
        let excess = d.abs() - r;
        if excess > CLAMP_TOLERANCE * r {
            return Harmonic::None { excess };
        }
        let d = d.signum() * r;
        return Harmonic::One(((a * d) / r2, (b * d) / r2));
    }
    if margin == 0.0 {
        return Harmonic::One(((a * d) / r2, (b * d) / r2));
    }
    harmonic_with_sigma(a, b, d, math::sqrt(margin), 1.0 / r2)
}

/// The two solutions of `A cos θ + B sin θ = D` given `σ = √(r² − D²)` and `1 / r²`, for callers
/// that know σ more accurately than `r² − D²` can give it (near `|D| = r` that difference cancels).
#[inline(always)]
pub fn harmonic_with_sigma(a: f64, b: f64, d: f64, sigma: f64, inverse_r2: f64) -> Harmonic {
    if sigma == 0.0 {
        return Harmonic::One((a * d * inverse_r2, b * d * inverse_r2));
    }
    Harmonic::Two([
        (
            (a * d - b * sigma) * inverse_r2,
            (b * d + a * sigma) * inverse_r2,
        ),
        (
            (a * d + b * sigma) * inverse_r2,
            (b * d - a * sigma) * inverse_r2,
        ),
    ])
}

/// Subproblem 1 in the plane: the rotation about the constant unit `axis` that turns `from` towards
/// `to` (both taken perpendicular to `axis`), as unnormalised `(ρ cos θ, ρ sin θ)` with
/// `ρ = |from⊥||to⊥|`.
#[inline(always)]
pub fn planar_rotation(axis: &[f64; 3], from: &Vector3<f64>, to: &Vector3<f64>) -> (f64, f64) {
    // Project first: `from · to − (ω·from)(ω·to)` would cancel catastrophically for vectors near ω.
    let from = perpendicular(axis, from);
    let to = perpendicular(axis, to);
    (from.dot(&to), dot(axis, &from.cross(&to)))
}

/// Subproblem 1 for a constant `from`: as [`planar_rotation`], with `from` already perpendicular
/// to `axis` and `axis × from` given (both folded at compile time).
#[inline(always)]
pub fn planar_rotation_from(
    axis: &[f64; 3],
    from: &[f64; 3],
    from_turned: &[f64; 3],
    to: &Vector3<f64>,
) -> (f64, f64) {
    let to = perpendicular(axis, to);
    (dot(from, &to), dot(from_turned, &to))
}

/// `(angle, cos, sin)` of an unnormalised `(ρ cos θ, ρ sin θ)`, or `None` when ρ = 0.
#[inline(always)]
pub fn angle_of((rc, rs): (f64, f64)) -> Option<(f64, f64, f64)> {
    let norm = math::sqrt(rc * rc + rs * rs);
    (norm > 0.0).then(|| (arctan::atan2(rs, rc), rc / norm, rs / norm))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rotate_matches_nalgebra() {
        let axis = Vector3::new(1.0, 2.0, -0.5).normalize();
        let v = Vector3::new(0.3, -1.1, 2.0);
        let angle = 0.77_f64;
        let expected =
            nalgebra::Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(axis), angle) * v;
        let got = rotate(&[axis.x, axis.y, axis.z], angle.cos(), angle.sin(), &v);
        assert!((got - expected).norm() < 1e-15);
        let about_z = rotate(&[0.0, 0.0, -1.0], angle.cos(), angle.sin(), &v);
        assert_eq!(about_z.z, v.z);
        let expected = nalgebra::Rotation3::from_axis_angle(&-Vector3::z_axis(), angle) * v;
        assert!((about_z - expected).norm() < 1e-15);
    }

    #[test]
    fn folded_products_agree_with_plain_ones() {
        let c = [0.0, -1.0, 0.25];
        let v = Vector3::new(0.3, -1.1, 2.0);
        assert_eq!(dot(&c, &v), vector(&c).dot(&v));
        assert!((cross(&c, &v) - vector(&c).cross(&v)).norm() < 1e-16);
        assert_eq!(scale(0.0, 5.0) + 2.0, 2.0);
    }

    #[test]
    fn harmonic_two_solutions_satisfy_the_equation() {
        let (a, b, d) = (0.3, -0.8, 0.5);
        let Harmonic::Two(solutions) = harmonic(a, b, d, a * a + b * b, 1e-30) else {
            panic!("expected two solutions");
        };
        for (c, s) in solutions {
            assert!((a * c + b * s - d).abs() < 1e-15);
            assert!((c * c + s * s - 1.0).abs() < 1e-15);
        }
        assert!(solutions[0] != solutions[1]);
    }

    #[test]
    fn harmonic_clamps_rounding_and_rejects_real_excess() {
        let (a, b) = (0.6, 0.8);
        match harmonic(a, b, 1.0 + 1e-15, 1.0, 1e-30) {
            Harmonic::One((c, s)) => assert!((c - 0.6).abs() < 1e-15 && (s - 0.8).abs() < 1e-15),
            other => panic!("expected a clamped solution, got {other:?}"),
        }
        match harmonic(a, b, 1.1, 1.0, 1e-30) {
            Harmonic::None { excess } => assert!((excess - 0.1).abs() < 1e-12),
            other => panic!("expected no solution, got {other:?}"),
        }
        assert_eq!(harmonic(0.0, 0.0, 0.0, 0.0, 1e-30), Harmonic::Degenerate);
    }

    #[test]
    fn planar_rotation_recovers_the_angle() {
        let axis = [0.0, 0.0, 1.0];
        let from = Vector3::new(1.0, 0.0, 0.4);
        let to = rotate(&axis, 0.2_f64.cos(), 0.2_f64.sin(), &from);
        let (c, s) = planar_rotation(&axis, &from, &to);
        assert!((s.atan2(c) - 0.2).abs() < 1e-15);
    }
}
