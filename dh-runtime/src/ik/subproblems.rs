//! Paden–Kahan subproblems, in the form the closed-form solver needs them: every rotation is carried
//! as its cosine and sine, so callers chain rotations without evaluating trigonometric functions.

use nalgebra::Vector3;

/// Relative tolerance within which `|D| > r` in `A cos θ + B sin θ = D` is treated as rounding
/// (and clamped to the boundary) rather than as "no solution".
pub const CLAMP_TOLERANCE: f64 = 1e-12;

/// Rotates `v` about the unit axis `axis` by the angle whose cosine and sine are `cos` and `sin`
/// (Rodrigues' formula).
#[inline(always)]
pub fn rotate(axis: &Vector3<f64>, cos: f64, sin: f64, v: &Vector3<f64>) -> Vector3<f64> {
    v * cos + axis.cross(v) * sin + axis * (axis.dot(v) * (1.0 - cos))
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
        let r = r2.sqrt();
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
    let sigma = margin.sqrt();
    let inv = 1.0 / r2;
    Harmonic::Two([
        ((a * d - b * sigma) * inv, (b * d + a * sigma) * inv),
        ((a * d + b * sigma) * inv, (b * d - a * sigma) * inv),
    ])
}

/// Subproblem 1 in the plane: the rotation about the unit `axis` that turns `from` towards `to`
/// (both taken perpendicular to `axis`), as unnormalised `(ρ cos θ, ρ sin θ)` with `ρ = |from⊥||to⊥|`.
#[inline(always)]
pub fn planar_rotation(axis: &Vector3<f64>, from: &Vector3<f64>, to: &Vector3<f64>) -> (f64, f64) {
    // Project first: `from · to − (ω·from)(ω·to)` would cancel catastrophically for vectors near ω.
    let from = from - axis * axis.dot(from);
    let to = to - axis * axis.dot(to);
    (from.dot(&to), axis.dot(&from.cross(&to)))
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
        let got = rotate(&axis, angle.cos(), angle.sin(), &v);
        assert!((got - expected).norm() < 1e-15);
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
        let axis = Vector3::new(0.0, 0.0, 1.0);
        let from = Vector3::new(1.0, 0.0, 0.4);
        let to = rotate(&axis, 0.2_f64.cos(), 0.2_f64.sin(), &from);
        let (c, s) = planar_rotation(&axis, &from, &to);
        assert!((s.atan2(c) - 0.2).abs() < 1e-15);
    }
}
