//! [`ArmAngle`]: the closed-form inverse kinematics of an S-R-S 7-joint arm (`free: arm_angle`),
//! its one-parameter family of solutions indexed by the arm angle.
//!
//! An S-R-S arm has a spherical shoulder (axes 1, 2, 3 meet in a point S), an elbow (joint 4) and
//! a spherical wrist (axes 5, 6, 7 meet in a point W). Joints 1–3 turn the arm about S and joints
//! 5–7 leave W where it is, so the pose fixes W and hence the distance |SW|, which fixes the elbow
//! (joint 4, subproblem 3: two values, the elbow's signs). The shoulder's rotation is then fixed
//! up to a turn about the line S→W: the **arm angle** ψ. Every shoulder rotation that puts W in
//! place is `Rot(S→W, ψ) · R₀`, where R₀ is the **reference**: the shoulder rotation with joint 3
//! at 0 (the usual choice, Shimizu et al. 2008, "Analytical inverse kinematic computation for
//! 7-DOF redundant manipulators with joint limits and its application to redundancy
//! resolution"), of the two that subproblem 2 gives the one whose intermediate vector has a
//! non-negative component along axis 1 × axis 2. So ψ is the angle by which the elbow has turned
//! about S→W (right-handed) from the arm plane (S, E, W) of that reference solution, for the same
//! wrist position and the same elbow value. Joints 1–3 come out of `Rot(S→W, ψ) · R₀` by
//! subproblem 2 and 1 (two shoulder branches), joints 5–7 out of the rest of the orientation by
//! subproblem 2 and 1 (two wrist branches): up to 8 solutions at one ψ, with their
//! 2π-equivalents within the limits.
//!
//! Singular values: with the arm stretched or folded (S, E, W collinear, the elbow at the edge
//! of its reach) the two elbow values meet and the arm plane is undefined, but `Rot(S→W, ψ) · R₀`
//! is still a shoulder rotation that places W, so the solutions are still exact (ψ then only
//! turns the whole arm about its own line). Where S→W lies along axis 1 the reference plane is
//! undefined (joint 1 is free in it) and is taken with joint 1 at 0; the shoulder (axes 1 and 3
//! in line) and the wrist (axes 5 and 7 in line) leave one of their joints to the seed.

use alloc::borrow::Cow;

use nalgebra::{Isometry3, Matrix3, SMatrix, Vector3};

use super::super::angles::{equivalent, equivalent_range, nearest_outside, trade_into, wrap};
use super::super::failures::Failures;
use super::super::subproblems::{
    dot, harmonic, perpendicular, planar_rotation, planar_rotation_from, rotate, scale, vector,
    Harmonic,
};
use super::refine::{Goal, OffFree};
use super::steps::WRIST_NEARLY_FREE_SINE;
use super::{Mode, Verify7, SNAPPED_TOLERANCE, VERIFY_ANGLE_TOLERANCE, VERIFY_POSITION_TOLERANCE};
use crate::{arctan, math, trig, IkError, Limits, Solutions};

/// The plan of an S-R-S arm's closed form with the arm angle free (see the module docs). Every
/// vector is in the base frame at q = 0 unless said otherwise.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmAngle {
    /// The joints' unit axes.
    pub axes: [[f64; 3]; 7],
    /// The shoulder S, where axes 1, 2, 3 meet.
    pub shoulder: [f64; 3],
    /// The wrist W (where axes 5, 6, 7 meet) in tool coordinates: `M⁻¹ W`.
    pub wrist_in_tool: [f64; 3],
    /// `W − p₄`, p₄ a point on axis 4.
    pub wrist_from_elbow: [f64; 3],
    /// `S − p₄`.
    pub shoulder_from_elbow: [f64; 3],
    /// The elbow's equation `A cos q₄ + B sin q₄ = K − |SW|²/2`: `[A, B, K, A² + B²]`.
    pub elbow: [f64; 4],
    /// The rows of `R_Mᵀ`, the transposed rotation of the tool pose at q = 0.
    pub tool_back: [[f64; 3]; 3],
    /// A unit vector perpendicular to axis 3, for joint 3's subproblem 1, and axis 3 × it.
    pub shoulder_reference: [[f64; 3]; 2],
    /// A unit vector perpendicular to axis 7, for joint 7's subproblem 1, and axis 7 × it.
    pub wrist_reference: [[f64; 3]; 2],
    /// The joints' limits.
    pub limits: [Option<Limits>; 7],
}

/// `(sin, cos)` of an angle.
type SinCos = (f64, f64);

/// The arm angle that `inverse` uses: 0, the reference plane itself.
pub const ARM_ANGLE_REFERENCE: f64 = 0.0;

/// Below this `ρ` (the product of the two lengths of a subproblem 1, relative to their scale) the
/// angle is free and the seed's is kept. At the shoulder's or the wrist's singularity both lengths
/// are about the sine of joint 2 (6), so the seed's angle misses the pose by up to twice that
/// sine, √ρ: 1e-26 keeps that within 2e-13 (at 1e-20, q6 = 9e-11 missed by 1.8e-10 rad), and
/// still above the rounding of a pose exactly at the singularity (lengths of 1e-16, ρ 1e-32),
/// where the seed is kept. Above it the angle comes from the two vectors, to rounding / their
/// lengths, which moves the pose by rounding only (the lengths times that).
const FREE_ANGLE: f64 = 1e-26;

/// The rotation by `(sin, cos)` about the constant unit `axis`, as a matrix (Rodrigues).
#[inline(always)]
fn rotation(axis: &[f64; 3], (s, c): SinCos) -> Matrix3<f64> {
    let [x, y, z] = *axis;
    let t = 1.0 - c;
    let diagonal = |k: f64| {
        if k == 1.0 || k == -1.0 {
            1.0
        } else {
            c + scale(k * k, t)
        }
    };
    Matrix3::new(
        diagonal(x),
        scale(x * y, t) + scale(-z, s),
        scale(x * z, t) + scale(y, s),
        scale(x * y, t) + scale(z, s),
        diagonal(y),
        scale(y * z, t) + scale(-x, s),
        scale(x * z, t) + scale(-y, s),
        scale(y * z, t) + scale(x, s),
        diagonal(z),
    )
}

/// The rotation by `(sin, cos)` about the unit `axis` known only at run time.
#[inline(always)]
fn rotation_about(axis: &Vector3<f64>, (s, c): SinCos) -> Matrix3<f64> {
    let t = 1.0 - c;
    let (x, y, z) = (axis.x, axis.y, axis.z);
    Matrix3::new(
        c + t * x * x,
        t * x * y - s * z,
        t * x * z + s * y,
        t * x * y + s * z,
        c + t * y * y,
        t * y * z - s * x,
        t * x * z - s * y,
        t * y * z + s * x,
        c + t * z * z,
    )
}

/// `(sin, cos)` of an unnormalised `(ρ cos θ, ρ sin θ)`, or `free` when ρ is negligible against
/// `scale` (the angle does not matter there).
#[inline(always)]
fn unit((rc, rs): (f64, f64), scale: f64, free: SinCos) -> SinCos {
    let rho = math::sqrt(rc * rc + rs * rs);
    if rho <= FREE_ANGLE * scale {
        free
    } else {
        (rs / rho, rc / rho)
    }
}

/// Subproblem 2 for axes `a1`, `a2` through one point (constant, unit, not parallel): the
/// rotations with `R(a1, θ1) R(a2, θ2) x = y` (|x| = |y|), as `(θ1, θ2)` sin/cos pairs, and how
/// many there are (1 where the two meet). The first has the intermediate vector `R(a2, θ2) x` on
/// the side of `a1 × a2`. `free1` is θ1 where it is free (y along a1). `Err(excess)`: |x|² short
/// of what the two need by `excess` (relative to |x|²).
#[inline(always)]
fn two_rotations(
    a1: &[f64; 3],
    a2: &[f64; 3],
    x: &Vector3<f64>,
    y: &Vector3<f64>,
    free1: SinCos,
) -> Result<(usize, [[SinCos; 2]; 2]), f64> {
    let k = a1[0] * a2[0] + a1[1] * a2[1] + a1[2] * a2[2];
    let normal = [
        a1[1] * a2[2] - a1[2] * a2[1],
        a1[2] * a2[0] - a1[0] * a2[2],
        a1[0] * a2[1] - a1[1] * a2[0],
    ];
    let n2 = normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2];
    let (p, q) = (dot(a1, y), dot(a2, x));
    let x2 = x.norm_squared();
    // γ² |a1 × a2|²: for orthogonal axes from |y × a1|², which keeps its digits where γ → 0 (the
    // shoulder's or the wrist's singularity), unlike |x|² − p².
    let (alpha, beta, gamma2) = if k == 0.0 {
        let across = y.cross(&vector(a1)).norm_squared();
        (p, q, across - q * q)
    } else {
        let alpha = (p - k * q) / n2;
        let beta = (q - k * p) / n2;
        (
            alpha,
            beta,
            x2 - alpha * alpha - beta * beta - 2.0 * k * alpha * beta,
        )
    };
    let gamma = if gamma2 >= 0.0 {
        math::sqrt(gamma2 / n2)
    } else if -gamma2 <= 1e-12 * x2 {
        0.0
    } else {
        return Err(-gamma2 / x2);
    };
    let count = if gamma == 0.0 { 1 } else { 2 };
    let mut out = [[(0.0, 1.0); 2]; 2];
    for (slot, sign) in out.iter_mut().zip([1.0, -1.0]).take(count) {
        let g = sign * gamma;
        let c = Vector3::new(
            alpha * a1[0] + beta * a2[0] + g * normal[0],
            alpha * a1[1] + beta * a2[1] + g * normal[1],
            alpha * a1[2] + beta * a2[2] + g * normal[2],
        );
        let second = unit(planar_rotation(a2, x, &c), x2, (0.0, 1.0));
        let first = unit(planar_rotation(a1, &c, y), x2, free1);
        *slot = [first, second];
    }
    Ok((count, out))
}

impl ArmAngle {
    /// The range of the arm angle: (−π, π] (it is periodic; values outside are taken modulo 2π).
    pub fn range(&self) -> (f64, f64) {
        (-core::f64::consts::PI, core::f64::consts::PI)
    }

    /// The limits as `(lower, upper)` pairs.
    #[inline(always)]
    fn pairs(&self) -> [Option<(f64, f64)>; 7] {
        core::array::from_fn(|j| self.limits[j].map(|l| (l.lower, l.upper)))
    }

    /// `p₄ + R(axis 4, q₄)(W − p₄) − S`: the shoulder-to-wrist vector before the shoulder turns it.
    #[inline(always)]
    fn upper_and_forearm(&self, elbow: SinCos) -> Vector3<f64> {
        rotate(
            &self.axes[3],
            elbow.1,
            elbow.0,
            &vector(&self.wrist_from_elbow),
        ) - vector(&self.shoulder_from_elbow)
    }

    /// The reference shoulder rotation R₀ for the arm vector `v` (before the shoulder) and `d`
    /// (S→W in the base frame): joint 3 at 0, subproblem 2's first branch, joint 1 at 0 where
    /// it is free.
    #[inline(always)]
    fn reference(&self, v: &Vector3<f64>, d: &Vector3<f64>) -> Result<Matrix3<f64>, IkError> {
        match two_rotations(&self.axes[0], &self.axes[1], v, d, (0.0, 1.0)) {
            Ok((_, [[first, second], _])) => {
                Ok(rotation(&self.axes[0], first) * rotation(&self.axes[1], second))
            }
            Err(_) => Err(no_reference()),
        }
    }

    /// The arm angle of the configuration `q` (see the module docs): `inverse_at(forward(q),
    /// free_of(q))` contains `q`. In (−π, π]; 0 where the reference is undefined; non-finite for
    /// a non-finite `q`.
    pub fn free_of(&self, q: &[f64; 7]) -> f64 {
        let sc = |j: usize| trig::sin_cos(q[j]);
        let shoulder = rotation(&self.axes[0], sc(0))
            * rotation(&self.axes[1], sc(1))
            * rotation(&self.axes[2], sc(2));
        let v = self.upper_and_forearm(sc(3));
        let d = shoulder * v;
        let length = d.norm();
        if length.is_nan() || length <= 0.0 {
            return if q.iter().all(|x| x.is_finite()) {
                0.0
            } else {
                f64::NAN
            };
        }
        let Ok(reference) = self.reference(&v, &d) else {
            return 0.0;
        };
        // Rot(u, ψ) = shoulder · R₀ᵀ: its axial vector is sin ψ · u, its trace 1 + 2 cos ψ.
        let turn = shoulder * reference.transpose();
        let u = d / length;
        let sin = 0.5
            * ((turn[(2, 1)] - turn[(1, 2)]) * u.x
                + (turn[(0, 2)] - turn[(2, 0)]) * u.y
                + (turn[(1, 0)] - turn[(0, 1)]) * u.z);
        let cos = 0.5 * (turn.trace() - 1.0);
        arctan::atan2(sin, cos)
    }

    /// Every solution of `pose` (or one per branch, by `mode`) with the arm angle at `psi` into
    /// `out` (which must be empty), each verified by `verify` on the whole arm (1e-9 m, 1e-9
    /// rad); `seed` supplies the joints a singular shoulder or wrist leaves free and `name` the
    /// joint names of errors (0-based).
    ///
    /// Errors: [`IkError::InvalidPose`], [`IkError::InvalidJoints`] for a non-finite `psi`,
    /// [`IkError::Unreachable`] (the wrist out of the elbow's reach), [`IkError::OutsideLimits`]
    /// (the least-blocked branch's joint), [`IkError::NotSupported`] where the reference plane
    /// does not exist (no shoulder rotation with joint 3 at 0 places the wrist: not for arms
    /// whose axes 1 ⟂ 2 and 2 ⟂ 3), [`IkError::Inaccurate`] (a numerical failure).
    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    pub fn solve_at_into<const C: usize>(
        &self,
        pose: &Isometry3<f64>,
        psi: f64,
        seed: &[f64; 7],
        mode: Mode,
        out: &mut Solutions<7, C>,
        verify: impl Verify7,
        name: impl Fn(usize) -> Cow<'static, str>,
    ) -> Result<(), IkError> {
        let rotation_target = crate::pose::validated_rotation(pose)?;
        if !psi.is_finite() || !seed.iter().all(|x| x.is_finite()) {
            return Err(IkError::InvalidJoints {
                reason: Cow::Borrowed("the arm angle or the seed is not finite"),
            });
        }
        let translation = pose.translation.vector;
        let d =
            rotation_target * vector(&self.wrist_in_tool) + translation - vector(&self.shoulder);
        let length2 = d.norm_squared();
        let [a, b, k, r2] = self.elbow;
        let elbows = match harmonic(a, b, k - 0.5 * length2, r2, 0.0) {
            Harmonic::Two(pairs) => [(pairs[0].1, pairs[0].0), (pairs[1].1, pairs[1].0)],
            Harmonic::One((c, s)) => [(s, c), (s, c)],
            Harmonic::None { .. } | Harmonic::Degenerate => {
                return Err(self.unreachable(length2));
            }
        };
        let elbow_count = if elbows[0] == elbows[1] { 1 } else { 2 };
        let length = math::sqrt(length2);
        if length.is_nan() || length <= 0.0 {
            return Err(no_reference());
        }
        let u = d / length;
        let turn = rotation_about(&u, trig::sin_cos(psi));
        // R₁ ⋯ R₇ = R R_Mᵀ.
        let tool_back = Matrix3::from_fn(|r, c| self.tool_back[r][c]);
        let arm_rotation = rotation_target * tool_back;
        let seed_sc: [SinCos; 7] = core::array::from_fn(|j| trig::sin_cos(seed[j]));
        let limits = self.pairs();
        let mut failures = Failures::default();
        let before = out.len();
        // Held beside the pose where a branch's joints move onto their limits (cold path).
        let off_arm_angle = |q: &[f64; 7]| wrap(self.free_of(q) - psi);
        for &elbow in &elbows[..elbow_count] {
            let v = self.upper_and_forearm(elbow);
            let shoulder = turn * self.reference(&v, &d)?;
            let axis3 = shoulder * vector(&self.axes[2]);
            let shoulder_trade = trade_of(&self.axes[0], &axis3);
            let Ok((shoulder_count, shoulders)) = two_rotations(
                &self.axes[0],
                &self.axes[1],
                &vector(&self.axes[2]),
                &axis3,
                seed_sc[0],
            ) else {
                continue;
            };
            for &[first, second] in &shoulders[..shoulder_count] {
                let r12 = rotation(&self.axes[0], first) * rotation(&self.axes[1], second);
                let to = r12.transpose() * (shoulder * vector(&self.shoulder_reference[0]));
                let [from, from_turned] = &self.shoulder_reference;
                let third = unit(
                    planar_rotation_from(&self.axes[2], from, from_turned, &to),
                    1.0,
                    seed_sc[2],
                );
                // The joints found, not `shoulder`: the wrist takes up their rounding.
                let r1234 = r12 * rotation(&self.axes[2], third) * rotation(&self.axes[3], elbow);
                let wrist = r1234.transpose() * arm_rotation;
                let axis7 = wrist * vector(&self.axes[6]);
                let wrist_trade = trade_of(&self.axes[4], &axis7);
                let Ok((wrist_count, wrists)) = two_rotations(
                    &self.axes[4],
                    &self.axes[5],
                    &vector(&self.axes[6]),
                    &axis7,
                    seed_sc[4],
                ) else {
                    continue;
                };
                for &[fifth, sixth] in &wrists[..wrist_count] {
                    let r56 = rotation(&self.axes[4], fifth) * rotation(&self.axes[5], sixth);
                    let to = r56.transpose() * (wrist * vector(&self.wrist_reference[0]));
                    let [from, from_turned] = &self.wrist_reference;
                    let seventh = unit(
                        planar_rotation_from(&self.axes[6], from, from_turned, &to),
                        1.0,
                        seed_sc[6],
                    );
                    let sin_cos = [first, second, third, elbow, fifth, sixth, seventh];
                    push(
                        &sin_cos,
                        [shoulder_trade, wrist_trade],
                        &limits,
                        mode,
                        out,
                        &verify,
                        (&rotation_target, &translation),
                        &off_arm_angle,
                        &mut failures,
                    );
                }
            }
        }
        if out.len() == before {
            return Err(failures.error(&limits, name));
        }
        Ok(())
    }

    /// How far out of the elbow's reach the wrist is, for a squared shoulder–wrist distance.
    #[cold]
    fn unreachable(&self, length2: f64) -> IkError {
        let [_, _, k, r2] = self.elbow;
        let r = math::sqrt(r2);
        let far = math::sqrt(2.0 * (k + r));
        let near = math::sqrt((2.0 * (k - r)).max(0.0));
        let length = math::sqrt(length2);
        IkError::Unreachable {
            distance: (length - far).max(near - length).max(0.0),
        }
    }

    /// The tangent of the self-motion at `q` with the arm angle as its parameter: the joint
    /// velocity that keeps the tool still (the null space of the base-frame `jacobian`, from its
    /// 6 × 6 minors) scaled to move the arm angle at 1 (measured by [`free_of`](Self::free_of)
    /// across a small step); `None` at a singularity of the arm.
    pub fn tangent(
        &self,
        q: &[f64; 7],
        jacobian: &SMatrix<f64, 6, 7>,
    ) -> Option<SMatrix<f64, 7, 1>> {
        let mut null = SMatrix::<f64, 7, 1>::zeros();
        for j in 0..7 {
            let minor =
                nalgebra::Matrix6::from_fn(|r, c| jacobian[(r, if c < j { c } else { c + 1 })]);
            let sign = if j % 2 == 0 { 1.0 } else { -1.0 };
            null[j] = sign * minor.determinant();
        }
        let largest = null.amax();
        if largest.is_nan() || largest <= 0.0 {
            return None;
        }
        null /= largest;
        let h = 1e-6;
        let ahead: [f64; 7] = core::array::from_fn(|j| q[j] + h * null[j]);
        let behind: [f64; 7] = core::array::from_fn(|j| q[j] - h * null[j]);
        let rate =
            super::super::angles::wrap(self.free_of(&ahead) - self.free_of(&behind)) / (2.0 * h);
        if !rate.is_finite() || rate.abs() <= 1e-9 {
            return None;
        }
        Some(null / rate)
    }
}

impl super::FreeParameter for ArmAngle {
    fn range(&self) -> (f64, f64) {
        ArmAngle::range(self)
    }

    fn periodic(&self) -> bool {
        true
    }

    fn free_of(&self, q: &[f64; 7]) -> f64 {
        ArmAngle::free_of(self, q)
    }

    fn joint_limits(&self, joint: usize) -> Option<Limits> {
        self.limits[joint]
    }

    fn is_parameter(&self, _joint: usize) -> bool {
        false
    }

    fn tangent(&self, q: &[f64; 7], jacobian: &SMatrix<f64, 6, 7>) -> Option<SMatrix<f64, 7, 1>> {
        ArmAngle::tangent(self, q, jacobian)
    }
}

/// Where the reference plane does not exist.
#[cold]
fn no_reference() -> IkError {
    IkError::NotSupported {
        reason: Cow::Borrowed(
            "the arm angle is undefined for this pose: no shoulder rotation with joint 3 at 0 \
             places the wrist (the reference plane), or the wrist is at the shoulder",
        ),
    }
}

/// Pushes the branch whose joints' `(sin, cos)` are `sin_cos`: checked against the limits,
/// verified, expanded into its 2π-equivalents (or wrapped nearest 0, by `mode`).
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn push<const C: usize>(
    sin_cos: &[SinCos; 7],
    trades: [Option<(f64, f64)>; 2],
    limits: &[Option<(f64, f64)>; 7],
    mode: Mode,
    out: &mut Solutions<7, C>,
    verify: &impl Verify7,
    (rotation, translation): (&Matrix3<f64>, &Vector3<f64>),
    off_arm_angle: &OffFree<'_, 7>,
    failures: &mut Failures,
) {
    let mut q: [f64; 7] = core::array::from_fn(|j| arctan::atan2(sin_cos[j].0, sin_cos[j].1));
    let mut sin_cos = *sin_cos;
    let inside = |q: &[f64; 7]| (0..7).all(|j| equivalent_range(q[j], limits[j]).1 > 0);
    let miss =
        |q: &[f64; 7], sin_cos: &[SinCos; 7]| miss(verify, (rotation, translation), q, sin_cos);
    let snapped2 = SNAPPED_TOLERANCE * SNAPPED_TOLERANCE;
    let mut traded = false;
    if !inside(&q) {
        // At or near the shoulder's (wrist's) singularity joints 1 and 3 (5 and 7) trade: within
        // the limits, if they can.
        for ((a, b), trade) in [(0, 2), (4, 6)].into_iter().zip(trades) {
            traded |= trade_within_limits(&mut q, &mut sin_cos, limits, (a, b), trade);
        }
    }
    if !inside(&q) {
        // A joint exactly at its limit comes out a hair beyond it near a singularity.
        let original = q;
        if !snap_onto_limits(
            &mut q,
            &mut sin_cos,
            limits,
            verify,
            (rotation, translation),
            off_arm_angle,
        ) {
            q = original;
        }
        if !failures.record_blocked(&q, limits, &[false; 7]) {
            return;
        }
        let (position2, angle2) = miss(&q, &sin_cos);
        if !(position2 <= snapped2 && angle2 <= snapped2) {
            failures.record_inaccurate(position2, angle2);
            return;
        }
    } else {
        let (position2, angle2) = miss(&q, &sin_cos);
        let within = position2 <= VERIFY_POSITION_TOLERANCE * VERIFY_POSITION_TOLERANCE
            && angle2 <= VERIFY_ANGLE_TOLERANCE * VERIFY_ANGLE_TOLERANCE;
        if !within {
            failures.record_inaccurate(position2, angle2);
            return;
        }
        if !(position2 <= snapped2 && angle2 <= snapped2) {
            // Near a singularity (the shoulder's: q2 within 1e-10 of 0 missed by 1.2e-10 m):
            // polished to the tighter tolerance where the steps get there, else kept, unless
            // a trade moved it there (then it is a correction, held to the snapped tolerance).
            let mut polished = q;
            if snap_onto_limits(
                &mut polished,
                &mut sin_cos.clone(),
                limits,
                verify,
                (rotation, translation),
                off_arm_angle,
            ) {
                q = polished;
            } else if traded {
                failures.record_inaccurate(position2, angle2);
                return;
            }
        }
    }
    let ranges: [(f64, usize); 7] = core::array::from_fn(|j| equivalent_range(q[j], limits[j]));
    match mode {
        Mode::Branches => {
            let nearest_zero: [f64; 7] = core::array::from_fn(|j| {
                (0..ranges[j].1)
                    .map(|k| equivalent(ranges[j].0, k, limits[j]))
                    .fold(
                        f64::INFINITY,
                        |best, x| if x.abs() < best.abs() { x } else { best },
                    )
            });
            out.push(nearest_zero);
        }
        Mode::Every => {
            // Every combination of the joints' equivalents, last joint fastest.
            let mut index = [0usize; 7];
            loop {
                let q: [f64; 7] =
                    core::array::from_fn(|j| equivalent(ranges[j].0, index[j], limits[j]));
                if !out.push(q) {
                    return;
                }
                let mut j = 7;
                loop {
                    if j == 0 {
                        return;
                    }
                    j -= 1;
                    index[j] += 1;
                    if index[j] < ranges[j].1 {
                        break;
                    }
                    index[j] = 0;
                }
            }
        }
    }
}

/// How far beyond a limit the arm angle's solver moves a joint onto it, and holds one that the
/// followers of a held joint pushed beyond its own ([`Goal::hold_on_limits`]). Near the stretched
/// elbow with the shoulder near its singularity, a joint exactly at its limit comes out up to
/// some 1e-6 beyond it (the distance fixes the elbow only to √(rounding), and joint 1 divides
/// the upper arm's direction by sin q2 ≈ 1e-3); the followers hold the arm angle beside the pose
/// (the goal's `free`), so a branch that lies truly beyond a limit finds no followers there and
/// stays blocked (without that row they moved along the self-motion, off the arm angle asked for).
const ARM_ANGLE_LIMIT_SNAP: f64 = 1e-5;

/// Where the axis `turned` (the axis of joint 3 or 7 as the two joints before it must place it)
/// nearly lines up with `axis` (joint 1's or 5's; [`WRIST_NEARLY_FREE_SINE`]): the sign of the
/// trade between the two joints (see [`trade_into`]) and the sine of the angle between the axes.
#[inline(always)]
fn trade_of(axis: &[f64; 3], turned: &Vector3<f64>) -> Option<(f64, f64)> {
    let sine = perpendicular(axis, turned).norm();
    (sine < WRIST_NEARLY_FREE_SINE).then(|| (dot(axis, turned).signum(), sine))
}

/// Joints `a` and `b` of `q` that a (near) singularity lets trade (`trade`: its sign and sine):
/// shifted along the trade by the least amount that puts both within their limits, where the
/// shift times the sine is within the verification's tolerance; whether they moved. Near the
/// singularity the solved pair carries rounding / sine of error, and the shift that corrects it
/// moves the pose by about that much: the branch is then polished and kept only within
/// [`SNAPPED_TOLERANCE`] (q2 = 2.2e-4 with the elbow 1e-7 off stretched put joint 3 1e-6 beyond
/// its limit, past the snap's window: the trade moves the pose by some 2e-10).
#[cold]
fn trade_within_limits(
    q: &mut [f64; 7],
    sin_cos: &mut [SinCos; 7],
    limits: &[Option<(f64, f64)>; 7],
    (a, b): (usize, usize),
    trade: Option<(f64, f64)>,
) -> bool {
    let Some((sign, sine)) = trade else {
        return false;
    };
    let inside = |j: usize, q: &[f64; 7]| equivalent_range(q[j], limits[j]).1 > 0;
    if inside(a, q) && inside(b, q) {
        return false;
    }
    let shift = trade_into(q[a], limits[a], q[b], limits[b], sign);
    let Some(shift) = shift.filter(|s| s.abs() * sine <= VERIFY_POSITION_TOLERANCE) else {
        return false;
    };
    q[a] += shift;
    q[b] -= sign * shift;
    sin_cos[a] = trig::sin_cos(q[a]);
    sin_cos[b] = trig::sin_cos(q[b]);
    true
}

/// The squared position and angle errors of the forward kinematics of `q` against the pose.
#[inline(always)]
fn miss(
    verify: &impl Verify7,
    (rotation, translation): (&Matrix3<f64>, &Vector3<f64>),
    q: &[f64; 7],
    sin_cos: &[SinCos; 7],
) -> (f64, f64) {
    let (found_rotation, found_translation) = verify(sin_cos, q);
    // ‖R₁ − R₂‖²_F = 8 sin²(θ/2) ≈ 2θ² for the angle θ between the rotations.
    (
        (found_translation - translation).norm_squared(),
        0.5 * (found_rotation - rotation).norm_squared(),
    )
}

/// Moves each joint of `q` outside its limits by at most [`ARM_ANGLE_LIMIT_SNAP`] onto the limit,
/// with its `(sin, cos)`, the other joints following the move (Gauss–Newton steps) where it alone
/// misses the pose, and those they push beyond their limits in turn ([`Goal::hold_on_limits`]); true
/// when the moved branch is within the limits and reproduces the pose within
/// [`SNAPPED_TOLERANCE`] (false: `q` partly moved): near the stretched arm or a singular shoulder
/// or wrist the closed form gives a joint that is exactly at its limit only to the rounding of
/// the configuration over its distance from the singularity, and the joints solved after it
/// carry that error too. With every joint within its limits this polishes the branch.
#[cold]
fn snap_onto_limits(
    q: &mut [f64; 7],
    sin_cos: &mut [SinCos; 7],
    limits: &[Option<(f64, f64)>; 7],
    verify: &impl Verify7,
    (rotation, translation): (&Matrix3<f64>, &Vector3<f64>),
    off_arm_angle: &OffFree<'_, 7>,
) -> bool {
    let beyond = |j: usize, value: f64| {
        let (lower, upper) = limits[j]?;
        if equivalent_range(value, limits[j]).1 > 0 {
            return None;
        }
        let (gap, nearest) = nearest_outside(value, lower, upper);
        Some((gap, if nearest < lower { lower } else { upper }))
    };
    let goal = Goal {
        verify,
        rotation,
        translation,
        prismatic: &[false; 7],
        free: Some(off_arm_angle),
    };
    goal.hold_on_limits(
        ARM_ANGLE_LIMIT_SNAP,
        beyond,
        |q, sin_cos| miss(verify, (rotation, translation), q, sin_cos),
        SNAPPED_TOLERANCE * SNAPPED_TOLERANCE,
        q,
        sin_cos,
    )
}

#[cfg(feature = "loader")]
mod build {
    use nalgebra::Vector3;

    use super::super::super::angles::max_equivalents;
    use super::super::build::{meeting_point, reference_for, revolute, MAX_SOLUTIONS};
    use super::super::geometry::snap;
    use super::super::{Geometry, Mismatch, NotClosedForm, STRUCTURE_TOLERANCE};
    use super::ArmAngle;
    use crate::{Description, Limits};

    fn array(x: Vector3<f64>) -> [f64; 3] {
        let x = snap(x);
        [x.x, x.y, x.z]
    }

    impl ArmAngle {
        /// The plan of `description`, a 7-joint S-R-S arm, with the arm angle free, or why it
        /// has none (not S-R-S: what was found).
        ///
        /// ```
        /// use dh_runtime::ik::plan::ArmAngle;
        /// use dh_runtime::Description;
        /// let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/iiwa14.yaml");
        /// let plan = ArmAngle::build(&Description::from_file(path)?)?;
        /// assert_eq!(plan.shoulder, [0.0, 0.0, 0.36]);
        /// let panda = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/panda.yaml");
        /// let refusal = ArmAngle::build(&Description::from_file(panda)?).unwrap_err();
        /// assert!(refusal.to_string().contains("joint axes 5, 6 and 7 do not meet"));
        /// # Ok::<(), Box<dyn std::error::Error>>(())
        /// ```
        pub fn build(description: &Description) -> Result<ArmAngle, NotClosedForm> {
            Self::from_geometry(&Geometry::from_description(description))
        }

        /// The plan of a 7-joint arm's geometry with the arm angle free.
        pub fn from_geometry(g: &Geometry) -> Result<ArmAngle, NotClosedForm> {
            if g.dof() != 7 {
                return Err(NotClosedForm::NotSixJoints { found: g.dof() });
            }
            let not_srs = |mismatch: Mismatch| NotClosedForm::ArmAngleNotSrs { mismatch };
            revolute(g, &[0, 1, 2, 3, 4, 5, 6]).map_err(not_srs)?;
            let shoulder = meeting_point(g, 0, 1, 2).map_err(not_srs)?;
            let wrist = meeting_point(g, 4, 5, 6).map_err(not_srs)?;
            let elbow = &g.joints[3];
            let omega = elbow.direction;
            let a = wrist - elbow.point;
            let b = shoulder - elbow.point;
            let across = |x: Vector3<f64>| x - omega * omega.dot(&x);
            // The elbow must change |SW|: neither point on its axis.
            if across(a).norm() < STRUCTURE_TOLERANCE || across(b).norm() < STRUCTURE_TOLERANCE {
                return Err(not_srs(Mismatch::PointOnAxis { joint: elbow.row }));
            }
            let along = omega.dot(&a) * omega.dot(&b);
            let coefficient_a = across(a).dot(&across(b));
            let coefficient_b = omega.dot(&a.cross(&b));
            let k = 0.5 * (a.norm_squared() + b.norm_squared()) - along;
            let r2 = coefficient_a * coefficient_a + coefficient_b * coefficient_b;
            let tool = g.zero.inverse();
            let back = g
                .zero
                .rotation
                .to_rotation_matrix()
                .into_inner()
                .transpose();
            let axes: [[f64; 3]; 7] = core::array::from_fn(|j| array(g.joints[j].direction));
            let reference = |axis: Vector3<f64>| {
                let from = reference_for(&axis);
                [array(from), array(axis.cross(&from))]
            };
            let limits: [Option<Limits>; 7] = core::array::from_fn(|j| {
                g.joints[j]
                    .limits
                    .map(|(lower, upper)| Limits { lower, upper })
            });
            let plan = ArmAngle {
                axes,
                shoulder: array(shoulder),
                wrist_in_tool: array(tool.transform_point(&wrist.into()).coords),
                wrist_from_elbow: array(a),
                shoulder_from_elbow: array(b),
                elbow: [coefficient_a, coefficient_b, k, r2],
                tool_back: core::array::from_fn(|r| {
                    array(Vector3::new(back[(r, 0)], back[(r, 1)], back[(r, 2)]))
                }),
                shoulder_reference: reference(g.joints[2].direction),
                wrist_reference: reference(g.joints[6].direction),
                limits,
            };
            let most = plan.most_solutions();
            if most > MAX_SOLUTIONS {
                return Err(NotClosedForm::TooManySolutions {
                    most,
                    limit: MAX_SOLUTIONS,
                    joints: (1..=7)
                        .filter(|&j| {
                            limits[j - 1].is_some_and(|l| max_equivalents(l.lower, l.upper) > 1)
                        })
                        .collect(),
                });
            }
            Ok(plan)
        }

        /// The most solutions one pose can have at one arm angle: 8 branches (two elbows, two
        /// shoulders, two wrists), each with every combination of 2π-equivalents the limits
        /// allow.
        pub fn most_solutions(&self) -> usize {
            self.limits.iter().fold(8, |most, limits| {
                most * limits.map_or(1, |l| max_equivalents(l.lower, l.upper))
            })
        }
    }
}
