//! The typed steps of a plan, each with every geometric constant folded in at compile time, and
//! how each is solved. Rotations are carried as (cos, sin); joint (sin, cos) pairs as `(s, c)`.

use nalgebra::Vector3;

use super::super::angles::{wrap, wrap_three};
use super::super::failures::Failures;
use super::super::subproblems::{
    angle_of, dot, harmonic, harmonic_with_sigma, perpendicular, planar_rotation,
    planar_rotation_from, rotate, scale, times, vector, Harmonic,
};
use crate::{arctan, math, trig};

/// Below this distance (metres) of the point from axis 1 the shoulder is singular: joint 1 keeps
/// its seed value (and its half-turn), which reproduces the pose to well within the tolerance.
pub const SHOULDER_SINGULAR_DISTANCE: f64 = 1e-12;
/// How far (metres) a choice of a nearly free joint 1 may move the point it places (see
/// [`Position::nearly_free_first`]): well below the verification's tolerance.
pub const SHOULDER_NEARLY_FREE: f64 = 1e-11;
/// Within this distance (metres) of where joint 1 cannot move the point (for parallel axes 2 and
/// 3: the wrist centre on axis 1) joint 1 counts as nearly free (see
/// [`Position::nearly_free_first`]); farther, its error is within [`LIMIT_SNAP`](super::LIMIT_SNAP).
pub const SHOULDER_NEARLY_SINGULAR: f64 = 1e-6;
/// Below this `|sin|` of the angle between the first wrist axis and the axis it must point along,
/// the wrist is singular: that joint keeps its seed value and the last one takes the rest.
pub const WRIST_SINGULAR_SINE: f64 = 1e-13;
/// Below this `|sin|` of the angle between axes 4 and 6 of a three-parallel-axes wrist (q5 at its
/// singularity) joint 6 is free: only q6 together with the sum of joints 2–4 is determined. Joint 6
/// then keeps its seed (moved within its limits) unless that puts the elbow out of reach; a
/// choice off the true value by δ moves the pose by at most this sine times δ (≤ π · 1e-11).
pub const WRIST_FREE_SINE: f64 = 1e-11;
/// Below this `|sin|` of the angle between the wrist axes that line up at its singularity (4 and
/// 6), the joints that trade there are nearly free: trading them by δ moves the orientation by
/// this sine times δ, of which a trade may spend up to π · [`WRIST_FREE_SINE`]. Near the
/// singularity the solved values carry rounding / sine of error, which can put a joint at its
/// limit beyond it, or (three parallel axes) a stretched or folded elbow's point out of reach.
pub const WRIST_NEARLY_FREE_SINE: f64 = 1e-3;
/// How far (metres) beyond the elbow's reach a three-parallel-axes arm's point may come out and
/// be pulled onto the edge of the reach, the branch then polished onto the pose by Gauss–Newton
/// steps (and kept only where that reproduces the pose within the snapped tolerance): near the
/// shoulder singularity joint 1 carries √(rounding) of error (1e-8 rad), which moves the point of
/// a stretched or folded elbow out of reach by that times the arm's length.
pub const ELBOW_CLAMP: f64 = 1e-6;
/// [`ELBOW_CLAMP`] where joint 6 is nearly free too ([`WRIST_NEARLY_FREE_SINE`]): joints 5 and 6
/// carry joint 1's error divided by sin q5, and the point moves by that times the offset of axis
/// 5 along axis 4: 2e-6 m for a UR5 with q5 1.9e-4 rad off, 8e-4 m with q5 and q3 1e-6 off
/// (`tests/tests/inverse_singular_bands.rs`). Only unsolvable poses this near the edge pay for
/// the polish, and what it does not bring onto the pose is dropped.
pub const NEARLY_FREE_WRIST_ELBOW_CLAMP: f64 = 1e-3;
/// Points farther than this (metres) from axis 1 are rejected as unreachable before any
/// arithmetic that could overflow.
pub const FAR_AWAY: f64 = 1e12;

/// A joint value with its `(sin, cos)`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Angle {
    /// The value (radians, or metres for a prismatic joint).
    pub value: f64,
    /// `(sin, cos)` of a revolute joint's value (`(0, 1)` for a prismatic joint).
    pub sin_cos: (f64, f64),
}

impl Angle {
    /// From `(cos, sin)` of a solved rotation.
    #[inline(always)]
    fn from_cos_sin(c: f64, s: f64) -> Self {
        Angle {
            value: arctan::atan2(s, c),
            sin_cos: (s, c),
        }
    }

    /// A joint kept at its seed (a singular configuration), wrapped so that the value and its
    /// sine and cosine agree for any seed.
    #[inline(always)]
    pub(super) fn kept(seed: f64) -> Self {
        let value = wrap(seed);
        Angle {
            value,
            sin_cos: trig::sin_cos(value),
        }
    }

    /// Half a turn further, in (−π, π].
    #[inline(always)]
    pub(super) fn half_turn(self) -> Self {
        let (s, c) = self.sin_cos;
        Angle {
            value: half_turn(self.value),
            sin_cos: (-s, -c),
        }
    }

    #[inline(always)]
    fn cos(&self) -> f64 {
        self.sin_cos.1
    }

    #[inline(always)]
    fn sin(&self) -> f64 {
        self.sin_cos.0
    }
}

/// The flip of a joint by half a turn, kept in (−π, π].
#[inline(always)]
pub fn half_turn(angle: f64) -> f64 {
    if angle > 0.0 {
        angle - core::f64::consts::PI
    } else {
        angle + core::f64::consts::PI
    }
}

/// Joint 1 by subproblem 4: turn a point about axis 1 so that its component along the normal `n`
/// of the parallel axes that follow takes the value those axes cannot change.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Shoulder {
    /// ω1.
    pub axis: [f64; 3],
    /// A point p1 on axis 1.
    pub point: [f64; 3],
    /// n: the direction the next joints keep the component along.
    pub normal: [f64; 3],
    /// ω1 × n.
    pub cross: [f64; 3],
    /// n · ω1.
    pub dot: f64,
    /// n · (P0 − p1): the component the point must have, seen from axis 1 turned back.
    pub height: f64,
    /// `dot` and `height` are exactly 0: the two solutions are exactly half a turn apart.
    pub half_turn: bool,
    /// How far the arm reaches from p1 at most (for the far-away error).
    pub reach: f64,
}

impl Shoulder {
    /// The joint-1 solutions for the point at `u = P − p1` (one or two; two when singular, the
    /// seed and its half-turn).
    #[inline(always)]
    pub fn solve(
        &self,
        u: &Vector3<f64>,
        seed: f64,
        out: &mut [Angle; 2],
    ) -> Result<usize, crate::IkError> {
        if u.norm_squared() > FAR_AWAY * FAR_AWAY {
            return Err(crate::IkError::Unreachable {
                distance: u.norm() - self.reach,
            });
        }
        let along1 = dot(&self.axis, u);
        let a = dot(&self.normal, u) - scale(self.dot, along1);
        let b = dot(&self.cross, u);
        let d = self.height - scale(self.dot, along1);
        let singular2 = SHOULDER_SINGULAR_DISTANCE * SHOULDER_SINGULAR_DISTANCE;
        match harmonic(a, b, d, a * a + b * b, singular2) {
            Harmonic::Two([(c0, s0), (c1, s1)]) => {
                out[0] = Angle::from_cos_sin(c0, s0);
                out[1] = if self.half_turn {
                    out[0].half_turn()
                } else {
                    Angle::from_cos_sin(c1, s1)
                };
                Ok(2)
            }
            Harmonic::One((c, s)) => {
                out[0] = Angle::from_cos_sin(c, s);
                Ok(1)
            }
            Harmonic::Degenerate if d.abs() <= SHOULDER_SINGULAR_DISTANCE => {
                // The point on axis 1: any q1 works; keep the seed and its half-turn.
                out[0] = Angle::kept(seed);
                out[1] = out[0].half_turn();
                Ok(2)
            }
            Harmonic::Degenerate => Err(crate::IkError::Unreachable { distance: d.abs() }),
            Harmonic::None { excess } => Err(crate::IkError::Unreachable { distance: excess }),
        }
    }
}

/// One elbow solution: joints 2 and 3, and (cos, sin) of the rotation by q2 ± q3 they make
/// together about their common direction.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElbowBranch {
    /// Joint 2.
    pub q2: Angle,
    /// Joint 3.
    pub q3: Angle,
    /// (cos, sin) of q2 + (ω3 · ω2) q3.
    pub sum: (f64, f64),
}

/// Joints 2 and 3 on parallel axes: subproblem 3 for joint 3 (the point's distance from axis 2),
/// then subproblem 1 for joint 2.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Elbow {
    /// ω2.
    pub axis2: [f64; 3],
    /// P0 − p3 perpendicular to axis 3 (the forearm in the plane of motion).
    pub forearm: [f64; 3],
    /// ω3 × `forearm`.
    pub forearm_turned: [f64; 3],
    /// p2 − p3 perpendicular to axis 3 (the upper arm, seen from the elbow).
    pub upper_arm: [f64; 3],
    /// `upper_arm · forearm` (the A of subproblem 3).
    pub cos_coefficient: f64,
    /// `upper_arm · forearm_turned` (the B of subproblem 3).
    pub sin_coefficient: f64,
    /// (|forearm|² + |upper arm|²) / 2.
    pub half_square_sum: f64,
    /// (|forearm| · |upper arm|)².
    pub r2: f64,
    /// The in-plane reach from axis 2: `(| |u| − |v| |, |u| + |v|)`.
    pub reach: (f64, f64),
    /// 2 atan2(B, A): the elbow pair is φ ± β, so the second is 2φ − the first.
    pub twice_phase: f64,
    /// ω2 · ω3: +1 or −1.
    pub parallel_sign: f64,
}

impl Elbow {
    /// The elbow solutions that put the point at `x` (relative to a point on axis 2, with the
    /// joints before axis 2 undone); `seed2` is kept for joint 2 when the point is on axis 2.
    #[inline(always)]
    pub fn solve(
        &self,
        x: &Vector3<f64>,
        seed2: f64,
        failures: &mut Failures,
        out: &mut [ElbowBranch; 2],
    ) -> usize {
        let across = perpendicular(&self.axis2, x);
        let distance2 = across.norm_squared();
        let elbows = harmonic(
            self.cos_coefficient,
            self.sin_coefficient,
            self.half_square_sum - 0.5 * distance2,
            self.r2,
            0.0,
        );
        let (pair, count) = match elbows {
            Harmonic::Two(two) => (two, 2),
            Harmonic::One(one) => ([one, one], 1),
            Harmonic::Degenerate | Harmonic::None { .. } => {
                failures.record_reach(distance2, self.reach);
                return 0;
            }
        };
        let mut first_q3 = 0.0;
        for (elbow, &(c3, s3)) in pair[..count].iter().enumerate() {
            let q3 = if elbow == 0 {
                arctan::atan2(s3, c3)
            } else {
                // 2φ ∈ (−2π, 2π] and q3 ∈ [−π, π]: exact steps of 2π wrap it.
                wrap_three(self.twice_phase - first_q3)
            };
            first_q3 = q3;
            // Joint 2: turn the elbow's point onto the target about axis 2.
            let reached = times(&self.forearm, c3) + times(&self.forearm_turned, s3)
                - vector(&self.upper_arm);
            let q2 = match angle_of(planar_rotation(&self.axis2, &reached, &across)) {
                Some((value, c, s)) => Angle {
                    value,
                    sin_cos: (s, c),
                },
                // The point on axis 2: q2 does not move it; keep the seed.
                None => Angle::kept(seed2),
            };
            let (s2, c2) = q2.sin_cos;
            let sum = if self.parallel_sign > 0.0 {
                (c2 * c3 - s2 * s3, s2 * c3 + c2 * s3)
            } else {
                (c2 * c3 + s2 * s3, s2 * c3 - c2 * s3)
            };
            out[elbow] = ElbowBranch {
                q2,
                q3: Angle {
                    value: q3,
                    sin_cos: (s3, c3),
                },
                sum,
            };
        }
        count
    }
}

impl Elbow {
    /// Where the point at `x` (as for [`solve`](Self::solve)) lies beyond the elbow's reach by
    /// at most `clamp` ([`ELBOW_CLAMP`]), or by at most `wider.0`
    /// ([`NEARLY_FREE_WRIST_ELBOW_CLAMP`]) where `wider.1` says so (asked only for such a
    /// point: it is not free): the elbow solutions with it pulled onto the edge of the reach (one
    /// stretched or folded elbow), which the caller polishes; 0 elsewhere.
    #[cold]
    pub fn solve_clamped(
        &self,
        x: &Vector3<f64>,
        seed2: f64,
        clamp: f64,
        wider: (f64, impl FnOnce() -> bool),
        out: &mut [ElbowBranch; 2],
    ) -> usize {
        let across = perpendicular(&self.axis2, x);
        let distance = math::sqrt(across.norm_squared());
        let (near, far) = self.reach;
        let edge = if distance > far { far } else { near };
        let beyond = (distance - edge).abs();
        // NaN-failing, as the test below.
        let within = beyond <= clamp || (beyond <= wider.0 && (wider.1)());
        if !(within && distance > 0.0) {
            return 0;
        }
        let pulled = x - across + across * (edge / distance);
        self.solve(&pulled, seed2, &mut Failures::default(), out)
    }
}

/// The third joint of an arm whose axes 1 and 2 meet: what sets the point's distance from where
/// they meet.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Third {
    /// A revolute joint: subproblem 3 (turn the point about axis 3 to a distance from the centre).
    Revolute {
        /// ω3.
        axis: [f64; 3],
        /// P0 − p3.
        arm: [f64; 3],
        /// c − p3 (the centre seen from axis 3).
        centre: [f64; 3],
        /// A of `A cos q3 + B sin q3 = D0 − ρ²/2`.
        cos_coefficient: f64,
        /// B of it.
        sin_coefficient: f64,
        /// D0.
        offset: f64,
        /// A² + B².
        r2: f64,
        /// The distances from the centre the point can take: (nearest, farthest).
        reach: (f64, f64),
    },
    /// A prismatic joint: the distance is quadratic in its value.
    Prismatic {
        /// The unit direction it slides along (joint sign included).
        direction: [f64; 3],
        /// P0 − c.
        offset: [f64; 3],
        /// direction · (P0 − c).
        along: f64,
        /// |(P0 − c) ⟂ direction|²: the nearest the point comes to the centre, squared.
        across2: f64,
    },
}

/// One branch of an arm (joints 1–3).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArmBranch {
    /// Joints 1, 2, 3.
    pub q: [Angle; 3],
    /// (cos, sin) of the rotation of joints 2 and 3 together (parallel axes only).
    pub sum: (f64, f64),
    /// Which output of the first and of the second two-way step this branch is (0 or 1).
    pub index: [u8; 2],
}

/// Joints 1–3 placing a point fixed to link 3 (the wrist centre): the position part of a
/// decoupled arm, reusable on its own (position-only inverse kinematics).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Position {
    /// Axes 2 and 3 parallel, axis 1 not: subproblem 4 (joint 1), 3 (joint 3), 1 (joint 2).
    Parallel {
        /// Joint 1.
        shoulder: Shoulder,
        /// A point p2 on axis 2.
        point2: [f64; 3],
        /// Joints 2 and 3.
        elbow: Elbow,
    },
    /// Axes 1 and 2 meet at a point: joint 3 sets the distance from it (subproblem 3, or a
    /// quadratic for a prismatic joint), then subproblem 2 gives joints 1 and 2.
    Intersecting {
        /// Where axes 1 and 2 meet.
        centre: [f64; 3],
        /// ω1.
        axis1: [f64; 3],
        /// ω2.
        axis2: [f64; 3],
        /// ω1 · ω2.
        dot12: f64,
        /// ω1 × ω2.
        cross12: [f64; 3],
        /// Joint 3.
        third: Third,
        /// How far the point can be from the centre at most (for the far-away error).
        reach: f64,
    },
}

/// The arm branches of parallel axes 2 and 3 for each of `shoulders` (joint 1) with the point at
/// `u` from axis 1: joints 2 and 3 by the elbow; how many.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn elbows_after(
    shoulder: &Shoulder,
    point2: &[f64; 3],
    elbow: &Elbow,
    u: &Vector3<f64>,
    shoulders: &[Angle],
    seed2: f64,
    failures: &mut Failures,
    out: &mut [ArmBranch; 4],
) -> usize {
    let mut slot = 0;
    for (first, q1) in shoulders.iter().enumerate() {
        let x = rotate(&shoulder.axis, q1.cos(), -q1.sin(), u)
            + (vector(&shoulder.point) - vector(point2));
        let mut elbows = [ElbowBranch {
            q2: *q1,
            q3: *q1,
            sum: (1.0, 0.0),
        }; 2];
        let n = elbow.solve(&x, seed2, failures, &mut elbows);
        for (second, e) in elbows[..n].iter().enumerate() {
            out[slot] = ArmBranch {
                q: [*q1, e.q2, e.q3],
                sum: e.sum,
                index: [first as u8, second as u8],
            };
            slot += 1;
        }
    }
    slot
}

impl Position {
    /// For parallel axes 2 and 3 with the point at `target` within [`SHOULDER_NEARLY_SINGULAR`]
    /// of where joint 1 cannot move it (the wrist centre on axis 1): that distance r. Joint 1 is
    /// then all but free: turning it by δ from a solution moves the point by about r·δ, and the
    /// value the solver computes carries rounding / r of error, so the limits of the joints after
    /// it may block that value though a value within [`SHOULDER_NEARLY_FREE`] / r of it fits.
    #[cold]
    pub fn nearly_free_first(&self, target: &Vector3<f64>) -> Option<f64> {
        let Position::Parallel { shoulder, .. } = self else {
            return None;
        };
        let u = target - vector(&shoulder.point);
        let along1 = dot(&shoulder.axis, &u);
        let a = dot(&shoulder.normal, &u) - scale(shoulder.dot, along1);
        let b = dot(&shoulder.cross, &u);
        let d = shoulder.height - scale(shoulder.dot, along1);
        let r = math::sqrt(a * a + b * b).max(d.abs());
        (r <= SHOULDER_NEARLY_SINGULAR).then_some(r)
    }

    /// The arm branches with joint 1 at `q1` for parallel axes 2 and 3 (0 for other positions),
    /// where [`nearly_free_first`](Self::nearly_free_first) holds.
    #[cold]
    pub fn solve_with_first(
        &self,
        target: &Vector3<f64>,
        q1: f64,
        seed2: f64,
        failures: &mut Failures,
        out: &mut [ArmBranch; 4],
    ) -> usize {
        let Position::Parallel {
            shoulder,
            point2,
            elbow,
        } = self
        else {
            return 0;
        };
        let u = target - vector(&shoulder.point);
        elbows_after(
            shoulder,
            point2,
            elbow,
            &u,
            &[Angle::kept(q1)],
            seed2,
            failures,
            out,
        )
    }

    /// Every arm branch that puts the point at `target` (up to 4), `seed` supplying joints kept
    /// at singularities.
    #[inline(always)]
    pub fn solve(
        &self,
        target: &Vector3<f64>,
        seed: &[f64; 3],
        failures: &mut Failures,
        out: &mut [ArmBranch; 4],
    ) -> Result<usize, crate::IkError> {
        self.solve_member(target, seed, 0.0, failures, out)
    }

    /// For axes 1 and 2 that meet, with joint 3 at its fold (see [`off_the_fold`]): the arm
    /// branches of the member `member` ∈ (0, 1] of the family the pose fixes only to rounding
    /// there, the point a set `member` · [`FOLD_MEMBERS`] · ρ off ω2 (ρ its distance from the
    /// centre) rather than the least offset the pose needs, so that joints 1 and 2 turn it by
    /// γ of subproblem 2 both ways and the joints after them trade along with it (the 7-joint
    /// arms' stretched elbow: joints 3 and 5 trade, joints 2 and 6 move by up to
    /// [`FOLD_MEMBERS`]); one branch each side of the fold. 0 branches for a point not at the
    /// fold and for other positions.
    #[cold]
    pub fn solve_along_fold(
        &self,
        target: &Vector3<f64>,
        seed: &[f64; 3],
        member: f64,
        failures: &mut Failures,
        out: &mut [ArmBranch; 4],
    ) -> usize {
        if member > 0.0 && matches!(self, Position::Intersecting { .. }) {
            self.solve_member(target, seed, member, failures, out)
                .unwrap_or(0)
        } else {
            0
        }
    }

    /// [`solve`](Self::solve) (`member` 0) or [`solve_along_fold`](Self::solve_along_fold).
    #[inline(always)]
    fn solve_member(
        &self,
        target: &Vector3<f64>,
        seed: &[f64; 3],
        member: f64,
        failures: &mut Failures,
        out: &mut [ArmBranch; 4],
    ) -> Result<usize, crate::IkError> {
        // A literal 0 on the common path: every test of it folds away.
        let along_fold = member > 0.0;
        match self {
            Position::Parallel {
                shoulder,
                point2,
                elbow,
            } => {
                let u = target - vector(&shoulder.point);
                let mut shoulders = [Angle::kept(0.0); 2];
                let count = shoulder.solve(&u, seed[0], &mut shoulders)?;
                Ok(elbows_after(
                    shoulder,
                    point2,
                    elbow,
                    &u,
                    &shoulders[..count],
                    seed[1],
                    failures,
                    out,
                ))
            }
            Position::Intersecting {
                centre,
                axis1,
                axis2,
                dot12,
                cross12,
                third,
                reach,
            } => {
                let b = target - vector(centre);
                let rho2 = b.norm_squared();
                if rho2 > FAR_AWAY * FAR_AWAY {
                    return Err(crate::IkError::Unreachable {
                        distance: b.norm() - reach,
                    });
                }
                // Joint 3: the point at distance ρ from the centre, as a vector from it.
                let mut thirds = [(Angle::kept(0.0), Vector3::zeros()); 2];
                let count = match third {
                    Third::Revolute {
                        axis,
                        arm,
                        centre: seen,
                        cos_coefficient,
                        sin_coefficient,
                        offset,
                        r2,
                        reach,
                    } => {
                        let d = offset - 0.5 * rho2;
                        let (pair, n) =
                            match harmonic(*cos_coefficient, *sin_coefficient, d, *r2, 0.0) {
                                Harmonic::Two(two) => (two, 2),
                                Harmonic::One(one) => ([one, one], 1),
                                Harmonic::Degenerate | Harmonic::None { .. } => {
                                    failures.record_reach(rho2, *reach);
                                    return Ok(0);
                                }
                            };
                        for (slot, &(c, s)) in thirds.iter_mut().zip(&pair[..n]) {
                            let a = rotate(axis, c, s, &vector(arm)) - vector(seen);
                            *slot = (Angle::from_cos_sin(c, s), a);
                        }
                        // Along the fold, one member each side of it, from the one value at
                        // the fold itself too.
                        if along_fold {
                            thirds[1] = thirds[0];
                            2
                        } else {
                            n
                        }
                    }
                    Third::Prismatic {
                        direction,
                        offset,
                        along,
                        across2,
                    } => {
                        let discriminant = rho2 - across2;
                        if discriminant
                            < -super::super::subproblems::CLAMP_TOLERANCE * rho2.max(*across2)
                        {
                            failures.record_excess(math::sqrt(*across2) - math::sqrt(rho2));
                            return Ok(0);
                        }
                        let sigma = math::sqrt(discriminant.max(0.0));
                        let n = if sigma > 0.0 { 2 } else { 1 };
                        for (k, slot) in thirds.iter_mut().take(n).enumerate() {
                            let value = -along + if k == 0 { sigma } else { -sigma };
                            let a = vector(offset) + times(direction, value);
                            *slot = (
                                Angle {
                                    value,
                                    sin_cos: (0.0, 1.0),
                                },
                                a,
                            );
                        }
                        n
                    }
                };
                // Joints 1 and 2: subproblem 2, R1 R2 a = b.
                let mut slot = 0;
                let inverse = 1.0 / (1.0 - dot12 * dot12);
                let along_b = dot(axis1, &b);
                for (first, (q3, a)) in thirds[..count].iter().enumerate() {
                    let (mut q3, mut a) = (*q3, *a);
                    let mut along_a = dot(axis2, &a);
                    let mut alpha = (along_b - scale(*dot12, along_a)) * inverse;
                    if let Third::Revolute {
                        axis,
                        arm,
                        centre: seen,
                        ..
                    } = third
                    {
                        // a on ω2 within √(rounding) (joint 3 at its fold, the stretched elbow
                        // of the 7-joint arms): see `off_the_fold`.
                        let needed2 = alpha * alpha * (1.0 - dot12 * dot12);
                        let across_a2 = perpendicular(axis2, &a).norm_squared();
                        let at_fold = across_a2 < FOLD_NEAR * rho2;
                        if at_fold && (across_a2 < needed2 || along_fold) {
                            let (offset2, side, tolerance) = if along_fold {
                                let r = member * FOLD_MEMBERS;
                                let side = if first == 0 { 1.0 } else { -1.0 };
                                (needed2 + r * r * rho2, side, FOLD_MEMBER_DISTANCE)
                            } else {
                                (needed2, 0.0, FOLD_DISTANCE)
                            };
                            let shifted = off_the_fold(
                                axis, arm, seen, axis2, q3, offset2, rho2, side, tolerance,
                            );
                            match shifted {
                                Some(shifted) => {
                                    (q3, a) = shifted;
                                    along_a = dot(axis2, &a);
                                    alpha = (along_b - scale(*dot12, along_a)) * inverse;
                                }
                                None if along_fold => continue,
                                None => {}
                            }
                        } else if along_fold {
                            continue;
                        }
                    } else if along_fold {
                        continue;
                    }
                    let (q3, a) = (&q3, &a);
                    let beta = (along_a - scale(*dot12, along_b)) * inverse;
                    // z = α ω1 + β ω2 + γ ω1 × ω2 has |z ⟂ ω2|² = (α² + γ²)(1 − k²), which
                    // must be |a ⟂ ω2|², and |z ⟂ ω1|² = (β² + γ²)(1 − k²), which must be
                    // |b ⟂ ω1|²: either gives γ². |a| and |b| agree only up to rounding (joint
                    // 3 set |a|), and the step not used for γ absorbs that mismatch over its
                    // own length: z lands off its circle by mismatch / (2 |a ⟂ ω2|), or q1
                    // turns it short of b by mismatch / (2 |b ⟂ ω1|). So γ comes from the
                    // shorter of the two: a on ω2 within 1e-8 (a stretched elbow of a
                    // spherical wrist at the shoulder, the 7-joint arms) would otherwise miss
                    // the pose by 1e-8 m.
                    let across_a2 = perpendicular(axis2, a).norm_squared();
                    let across_b2 = perpendicular(axis1, &b).norm_squared();
                    let gamma2 = if across_a2 < across_b2 {
                        across_a2 * inverse - alpha * alpha
                    } else {
                        across_b2 * inverse - beta * beta
                    };
                    if gamma2 < -super::super::subproblems::CLAMP_TOLERANCE * rho2 {
                        failures.record_excess(math::sqrt(-gamma2));
                        continue;
                    }
                    let gamma = math::sqrt(gamma2.max(0.0));
                    let signs: &[f64] = if gamma > 0.0 { &[1.0, -1.0] } else { &[1.0] };
                    for (second, &sign) in signs.iter().enumerate() {
                        let z =
                            times(axis1, alpha) + times(axis2, beta) + times(cross12, sign * gamma);
                        let q2 = match angle_of(planar_rotation(axis2, a, &z)) {
                            Some((value, c, s)) => Angle {
                                value,
                                sin_cos: (s, c),
                            },
                            None => Angle::kept(seed[1]),
                        };
                        let q1 = match angle_of(planar_rotation(axis1, &z, &b)) {
                            Some((value, c, s)) => Angle {
                                value,
                                sin_cos: (s, c),
                            },
                            None => Angle::kept(seed[0]),
                        };
                        out[slot] = ArmBranch {
                            q: [q1, q2, *q3],
                            sum: (1.0, 0.0),
                            index: [first as u8, second as u8],
                        };
                        slot += 1;
                    }
                }
                Ok(slot)
            }
        }
    }

    /// The same step placing another point fixed to link 3, `point` at q1 = q2 = q3 = 0 (base
    /// frame): the point-independent constants (axes, points on them, the upper arm) are kept, the
    /// ones folded from the wrist centre are worked out again for `point`. What the position-only
    /// inverse kinematics with the wrist held solves with (the tool point is then a point of link
    /// 3); no allocation, a few dozen flops and one `atan2`.
    #[inline]
    pub fn placing(&self, point: &Vector3<f64>) -> Position {
        match self {
            Position::Parallel {
                shoulder,
                point2,
                elbow,
            } => {
                let axis2 = vector(&elbow.axis2);
                let upper_arm = vector(&elbow.upper_arm);
                // P − p3 ⟂ axis 3 = (P − p2) ⟂ axis 2 + (p2 − p3) ⟂ axis 3 (the axes are parallel).
                let relative = point - vector(point2);
                let forearm = relative - axis2 * axis2.dot(&relative) + upper_arm;
                let turned = (axis2 * elbow.parallel_sign).cross(&forearm);
                let (u2, v2) = (forearm.norm_squared(), upper_arm.norm_squared());
                let (u, v) = (math::sqrt(u2), math::sqrt(v2));
                let (cos_k, sin_k) = (upper_arm.dot(&forearm), upper_arm.dot(&turned));
                let elbow = Elbow {
                    forearm: [forearm.x, forearm.y, forearm.z],
                    forearm_turned: [turned.x, turned.y, turned.z],
                    cos_coefficient: cos_k,
                    sin_coefficient: sin_k,
                    half_square_sum: 0.5 * (u2 + v2),
                    r2: u2 * v2,
                    reach: ((u - v).abs(), u + v),
                    twice_phase: 2.0 * math::atan2(sin_k, cos_k),
                    ..*elbow
                };
                let height = vector(&shoulder.normal).dot(&(point - vector(&shoulder.point)));
                let height = if height.abs() < 1e-14 { 0.0 } else { height };
                let shoulder = Shoulder {
                    height,
                    half_turn: shoulder.dot == 0.0 && height == 0.0,
                    reach: elbow.reach.1 + (vector(point2) - vector(&shoulder.point)).norm(),
                    ..*shoulder
                };
                Position::Parallel {
                    shoulder,
                    point2: *point2,
                    elbow,
                }
            }
            Position::Intersecting {
                centre,
                third,
                reach,
                ..
            } => {
                let from_centre = point - vector(centre);
                let (third, reach) = match third {
                    Third::Revolute {
                        axis, centre: seen, ..
                    } => {
                        let (w3, seen) = (vector(axis), vector(seen));
                        // P − p3 = (P − c) + (c − p3).
                        let arm = from_centre + seen;
                        let arm_across = arm - w3 * w3.dot(&arm);
                        let cos_k = seen.dot(&arm_across);
                        let sin_k = seen.dot(&w3.cross(&arm));
                        let k0 = seen.dot(&w3) * w3.dot(&arm);
                        let r2 = cos_k * cos_k + sin_k * sin_k;
                        let base = arm.norm_squared() + seen.norm_squared() - 2.0 * k0;
                        let r = math::sqrt(r2);
                        let near_far = (
                            math::sqrt((base - 2.0 * r).max(0.0)),
                            math::sqrt(base + 2.0 * r),
                        );
                        (
                            Third::Revolute {
                                axis: *axis,
                                arm: [arm.x, arm.y, arm.z],
                                centre: [seen.x, seen.y, seen.z],
                                cos_coefficient: cos_k,
                                sin_coefficient: sin_k,
                                offset: 0.5 * (arm.norm_squared() + seen.norm_squared()) - k0,
                                r2,
                                reach: near_far,
                            },
                            near_far.1,
                        )
                    }
                    Third::Prismatic {
                        direction, offset, ..
                    } => {
                        let v = vector(direction);
                        let along = v.dot(&from_centre);
                        // The reach was |P0 − c| plus the stroke: keep the stroke.
                        let stroke = reach - vector(offset).norm();
                        (
                            Third::Prismatic {
                                direction: *direction,
                                offset: [from_centre.x, from_centre.y, from_centre.z],
                                along,
                                across2: (from_centre - v * along).norm_squared(),
                            },
                            from_centre.norm() + stroke,
                        )
                    }
                };
                let mut placed = *self;
                if let Position::Intersecting {
                    third: t, reach: r, ..
                } = &mut placed
                {
                    *t = third;
                    *r = reach;
                }
                placed
            }
        }
    }

    /// `v` with the rotations of joints 1–3 of `arm` undone.
    #[inline(always)]
    pub fn undo(&self, arm: &ArmBranch, v: &Vector3<f64>) -> Vector3<f64> {
        let [q1, q2, q3] = &arm.q;
        match self {
            Position::Parallel {
                shoulder, elbow, ..
            } => {
                let v = rotate(&shoulder.axis, q1.cos(), -q1.sin(), v);
                rotate(&elbow.axis2, arm.sum.0, -arm.sum.1, &v)
            }
            Position::Intersecting {
                axis1,
                axis2,
                third,
                ..
            } => {
                let v = rotate(axis1, q1.cos(), -q1.sin(), v);
                let v = rotate(axis2, q2.cos(), -q2.sin(), &v);
                match third {
                    Third::Revolute { axis, .. } => rotate(axis, q3.cos(), -q3.sin(), &v),
                    Third::Prismatic { .. } => v,
                }
            }
        }
    }
}

/// Below this |a ⟂ ω2|² / |a|² joint 3 counts as at its fold with a on ω2 (see
/// [`off_the_fold`]): the distance gives joint 3 to √(rounding) there, which moves a by that
/// times the arm.
const FOLD_NEAR: f64 = 1e-12;

/// How much (relative) [`off_the_fold`] may change |a|²: rounding.
const FOLD_DISTANCE: f64 = 1e-15;

/// How far off ω2 (relative to ρ) [`Position::solve_along_fold`] puts the point at most: the
/// joints that turn it (and the wrist after them) move by up to this (radians) along the family,
/// over the √(rounding) by which the closed form's value of a joint at its limit comes out beyond
/// it there (what the sink's snap onto the limits closes, [`LIMIT_SNAP`](super::LIMIT_SNAP)).
pub const FOLD_MEMBERS: f64 = 3e-7;

/// How much (relative) [`Position::solve_along_fold`] may change |a|²: for the 7-joint arms
/// [`FOLD_MEMBERS`] changes it by some 1e-13 (the distance by 1e-13 m, well within the
/// verification's tolerance).
const FOLD_MEMBER_DISTANCE: f64 = 1e-12;

/// Joint 3 of an arm whose axes 1 and 2 meet, `q3` at (or within √(rounding) of) the fold of
/// the distance it sets (the point at its farthest or nearest from where the axes meet), where
/// `a` (the point seen from there) lies on ω2 within √(rounding) times the arm: joints 1 and 2
/// turn a onto b only if |a ⟂ ω2|² reaches `needed2` = α²(1 − k²) of subproblem 2 (b's offset
/// from ω1's cone, which b gives exactly), while the distance gives q3 only to √(rounding), so
/// |a ⟂ ω2| only to that times the arm (at the fold itself q3 comes out exactly there, a on ω2,
/// and q2 keeps its seed: the pose is then missed by all of b's offset, which no local step on
/// the joints closes, as q2 sets the plane the elbow would have to bend in). Moves q3 the least
/// that gives |a ⟂ ω2|² = `needed2` (γ = 0; to first order: a ⟂ ω2 + δ (ω3 × R3 arm) ⟂ ω2),
/// which at the fold leaves |a|² where joint 3 put it within rounding (`tolerance`, relative to
/// `rho2`: [`FOLD_DISTANCE`]; `None` otherwise). With `side` ±1 the root that puts the point on that side of the fold
/// (its offset from ω2 along ±the velocity) instead ([`Position::solve_along_fold`]).
#[cold]
#[allow(clippy::too_many_arguments)]
fn off_the_fold(
    axis3: &[f64; 3],
    arm: &[f64; 3],
    seen: &[f64; 3],
    axis2: &[f64; 3],
    q3: Angle,
    needed2: f64,
    rho2: f64,
    side: f64,
    tolerance: f64,
) -> Option<(Angle, Vector3<f64>)> {
    let (s, c) = q3.sin_cos;
    let turned = rotate(axis3, c, s, &vector(arm));
    let unshifted = turned - vector(seen);
    let across = perpendicular(axis2, &unshifted);
    let velocity = perpendicular(axis2, &super::super::subproblems::cross(axis3, &turned));
    // |across + δ velocity|² = needed2: the root of least |δ| (moving away from the fold).
    let (p, q) = (across.dot(&velocity), velocity.norm_squared());
    let discriminant = p * p - q * (across.norm_squared() - needed2);
    if !(q > 0.0 && discriminant >= 0.0) {
        return None;
    }
    let root = math::sqrt(discriminant);
    // The offset afterwards is across + δ velocity, whose component along the velocity is
    // (p + δ q) / |velocity| = ±root / |velocity|: the sign of the root is the side.
    let plus = if side == 0.0 { p > 0.0 } else { side > 0.0 };
    let delta = if plus {
        (root - p) / q
    } else {
        -(root + p) / q
    };
    let (sd, cd) = trig::sin_cos(delta);
    let (c, s) = (c * cd - s * sd, s * cd + c * sd);
    let a = rotate(axis3, c, s, &vector(arm)) - vector(seen);
    // NaN-failing: a shift that is not finite is refused too. Measured from the unshifted
    // distance, not ρ²: at the fold the elbow's step may have clamped a ρ a little beyond the
    // reach, which is the pose's rounding and not the shift's.
    let kept = (a.norm_squared() - unshifted.norm_squared()).abs() <= tolerance * rho2;
    kept.then(|| (Angle::from_cos_sin(c, s), a))
}

/// One wrist branch: joints 4, 5, 6.
pub type WristBranch = [Angle; 3];

/// Joints 4–6 of a spherical wrist: subproblem 2 puts axis 6 where the pose has it (for an
/// orthogonal wrist: subproblem 4 for joint 4, which is exact at any q5, then subproblem 1 for
/// joint 5), then subproblem 1 gives joint 6.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wrist {
    /// ω4.
    pub axis4: [f64; 3],
    /// ω5.
    pub axis5: [f64; 3],
    /// ω6.
    pub axis6: [f64; 3],
    /// ω4 × ω5.
    pub cross45: [f64; 3],
    /// ω4 ⟂ ω5 and ω5 ⟂ ω6 (whatever the angle of ω4 and ω6 at q = 0).
    pub orthogonal: bool,
    /// ω4 · ω5.
    pub dot45: f64,
    /// ω5 · ω6.
    pub dot56: f64,
    /// ω5 × ω6.
    pub cross56: [f64; 3],
    /// ω6 − (ω5 · ω6) ω5.
    pub axis6_perpendicular: [f64; 3],
    /// A unit vector e ⟂ ω6 that measures the rotation of joint 6.
    pub reference: [f64; 3],
    /// ω6 × e.
    pub reference_turned: [f64; 3],
    /// For an orthogonal wrist, `[2β, cos 2β, sin 2β]` with β the angle about ω5 from ω4 to ω6 at
    /// q = 0 (0 for a straight wrist there): the second branch is (q4 + π, −q5 − 2β, q6 + π), no
    /// step of its own ([`Wrist::flipped`]).
    pub flip5: [f64; 3],
}

impl Wrist {
    /// The wrist branches that turn axis 6 onto `target` and the reference onto `reference`
    /// (both with joints 1–3 undone); `seed4` is kept at the singularity.
    #[inline(always)]
    pub fn solve(
        &self,
        target: &Vector3<f64>,
        reference: &Vector3<f64>,
        seed4: f64,
        failures: &mut Failures,
        out: &mut [WristBranch; 2],
    ) -> usize {
        let count = if self.orthogonal {
            self.orthogonal_branches(target, seed4, out)
        } else {
            match self.general_branches(target, seed4, out) {
                Some(n) => n,
                None => {
                    failures.record_orientation(0.0);
                    return 0;
                }
            }
        };
        // An orthogonal wrist's second branch follows from its first (see `flip5`).
        let solved = if self.orthogonal { 1 } else { count };
        for branch in out[..solved].iter_mut() {
            let [q4, q5, _] = *branch;
            let rest = rotate(
                &self.axis5,
                q5.cos(),
                -q5.sin(),
                &rotate(&self.axis4, q4.cos(), -q4.sin(), reference),
            );
            let (c6, s6) = (
                dot(&self.reference, &rest),
                dot(&self.reference_turned, &rest),
            );
            branch[2] = Angle::from_cos_sin(c6, s6);
        }
        if self.orthogonal && count == 2 {
            out[1] = self.flipped(&out[0]);
        }
        count
    }

    /// The other branch of an orthogonal wrist at the same orientation: with ω4 ⟂ ω5 ⟂ ω6,
    /// R4(π) R5(θ) R4(π)⁻¹ = R5(−θ) and R4(π) R6(π) = R5(−2β) (ω6 = R5(β) ω4), so
    /// R4(q4 + π) R5(−q5 − 2β) R6(q6 + π) = R4(q4) R5(q5) R6(q6): two half turns and a
    /// reflection instead of the steps' rotations, dot products, square root and two `atan2`.
    #[inline(always)]
    fn flipped(&self, branch: &WristBranch) -> WristBranch {
        let [q4, q5, q6] = *branch;
        let [twice, c, s] = self.flip5;
        let (s5, c5) = q5.sin_cos;
        let q5 = Angle {
            value: wrap(-q5.value - twice),
            // sin(−q5 − 2β), cos(−q5 − 2β).
            sin_cos: (-(s5 * c + c5 * s), c5 * c - s5 * s),
        };
        [q4.half_turn(), q5, q6.half_turn()]
    }

    /// At or near the singularity (axis 6 turned onto ω4's line within
    /// [`WRIST_NEARLY_FREE_SINE`], `target` as for [`solve`](Self::solve)): the sign s with which
    /// joints 4 and 6 trade (the pose fixes q4 + s·q6, up to the sine of the angle of the axes
    /// times the trade) and that sine; `None` elsewhere.
    #[cold]
    pub fn free_sign(&self, target: &Vector3<f64>) -> Option<(f64, f64)> {
        let sine = perpendicular(&self.axis4, target).norm();
        (sine < WRIST_NEARLY_FREE_SINE).then(|| (dot(&self.axis4, target).signum(), sine))
    }

    /// ω5 · R4ᵀ t = 0 (subproblem 4 with D = 0: its two solutions half a turn apart, exact from
    /// the components of t ⟂ ω4), then q5 turns ω6 onto R4ᵀ t (subproblem 1).
    #[inline(always)]
    fn orthogonal_branches(
        &self,
        target: &Vector3<f64>,
        seed4: f64,
        out: &mut [WristBranch; 2],
    ) -> usize {
        let a = dot(&self.axis5, target);
        let b = dot(&self.cross45, target);
        let off = math::sqrt(a * a + b * b);
        let (first, count) = if off < WRIST_SINGULAR_SINE {
            (Angle::kept(seed4), 1)
        } else {
            (Angle::from_cos_sin(-b / off, a / off), 2)
        };
        // The first branch only: [`solve`](Self::solve) flips it into the second.
        let q4 = first;
        let y = rotate(&self.axis4, q4.cos(), -q4.sin(), target);
        let (rc, rs) = planar_rotation_from(&self.axis5, &self.axis6, &self.cross56, &y);
        let q5 = Angle::from_cos_sin(rc, rs);
        let norm = math::sqrt(rc * rc + rs * rs);
        let q5 = Angle {
            value: q5.value,
            sin_cos: (rs / norm, rc / norm),
        };
        out[0] = [q4, q5, q4];
        count
    }

    /// Subproblem 2 for axes meeting at any angles; `None` when the orientation is out of reach.
    #[inline(always)]
    fn general_branches(
        &self,
        target: &Vector3<f64>,
        seed4: f64,
        out: &mut [WristBranch; 2],
    ) -> Option<usize> {
        let (k45, c56) = (self.dot45, self.dot56);
        let tau = dot(&self.axis4, target);
        let den = 1.0 - k45 * k45;
        let a = (tau - k45 * c56) / den;
        let b = (c56 - k45 * tau) / den;
        let off = perpendicular(&self.axis4, target).norm();
        let singular = off < WRIST_SINGULAR_SINE;
        let g2 = (1.0 - a * a - b * b - 2.0 * a * b * k45) / den;
        if g2 < -super::super::subproblems::CLAMP_TOLERANCE {
            return None;
        }
        let g = math::sqrt(g2.max(0.0));
        let flips = if singular || g == 0.0 { 1 } else { 2 };
        let norm5 = 1.0 - c56 * c56;
        for (flip, slot) in out.iter_mut().enumerate().take(flips) {
            let sign = if flip == 0 { 1.0 } else { -1.0 };
            let z = times(&self.axis4, a) + times(&self.axis5, b) + times(&self.cross45, sign * g);
            let c5 = dot(&self.axis6_perpendicular, &z) / norm5;
            let s5 = dot(&self.cross56, &z) / norm5;
            let q4 = if singular {
                Angle::kept(seed4)
            } else {
                match angle_of(planar_rotation(&self.axis4, &z, target)) {
                    Some((value, c, s)) => Angle {
                        value,
                        sin_cos: (s, c),
                    },
                    None => Angle::kept(seed4),
                }
            };
            *slot = [q4, Angle::from_cos_sin(c5, s5), q4];
        }
        Some(flips)
    }
}

/// The wrist of an arm whose axes 2, 3, 4 are parallel and whose axes 5 and 6 meet (the
/// Universal Robots arms): q5 by subproblem 4 (the component of axis 6 along the parallel axes is
/// what joint 5 alone sets), q6 by subproblem 1, and the sum angle of joints 2–4 by subproblem 1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParallelWrist {
    /// n = ω2 (ω3 and ω4 are ±n).
    pub normal: [f64; 3],
    /// ω5.
    pub axis5: [f64; 3],
    /// ω6.
    pub axis6: [f64; 3],
    /// A of `A cos q5 + B sin q5 = n · t − k`: n · (ω6 − (ω5 · ω6) ω5).
    pub cos_coefficient: f64,
    /// B: n · (ω5 × ω6).
    pub sin_coefficient: f64,
    /// k = (n · ω5)(ω5 · ω6).
    pub offset: f64,
    /// A² + B².
    pub r2: f64,
    /// n ⟂ ω5 and ω5 ⟂ ω6: then A² + B² = 1 and √(r² − D²) is |t ⟂ n|, exact near q5's
    /// singularity.
    pub orthogonal: bool,
    /// A unit vector v ⟂ n whose turn about n measures q2 + q3 + q4.
    pub spin: [f64; 3],
    /// n × v.
    pub spin_turned: [f64; 3],
    /// 2 atan2(B, A): the joint-5 pair is φ ± β, so the second is 2φ − the first.
    pub twice_phase: f64,
}

impl ParallelWrist {
    /// The joint-5 solutions for axis 6 at `target` (joint 1 undone).
    #[inline(always)]
    pub fn fifth(
        &self,
        target: &Vector3<f64>,
        failures: &mut Failures,
        out: &mut [Angle; 2],
    ) -> usize {
        let d = dot(&self.normal, target) - self.offset;
        let solutions = if self.orthogonal {
            let sigma = perpendicular(&self.normal, target).norm();
            harmonic_with_sigma(self.cos_coefficient, self.sin_coefficient, d, sigma, 1.0)
        } else {
            harmonic(self.cos_coefficient, self.sin_coefficient, d, self.r2, 0.0)
        };
        match solutions {
            Harmonic::Two([(c0, s0), (c1, s1)]) => {
                out[0] = Angle::from_cos_sin(c0, s0);
                // 2φ ∈ [−2π, 2π] and q5 ∈ [−π, π]: at most two exact steps of 2π wrap it.
                out[1] = Angle {
                    value: wrap_three(self.twice_phase - out[0].value),
                    sin_cos: (s1, c1),
                };
                2
            }
            Harmonic::One((c, s)) => {
                out[0] = Angle::from_cos_sin(c, s);
                1
            }
            Harmonic::Degenerate => 0,
            Harmonic::None { excess } => {
                failures.record_orientation(excess);
                0
            }
        }
    }

    /// Joint 6: turn `m = R_allᵀ R1 n` about ω6 onto R5ᵀ n (the seed where joint 6 is free, see
    /// [`WRIST_FREE_SINE`]).
    #[inline(always)]
    pub fn sixth(&self, m: &Vector3<f64>, q5: &Angle, seed6: f64) -> Angle {
        self.solved_sixth(m, q5)
            .unwrap_or_else(|| Angle::kept(seed6))
    }

    /// [`sixth`](Self::sixth) where joint 6 is determined; `None` where it keeps its seed.
    #[inline(always)]
    pub fn solved_sixth(&self, m: &Vector3<f64>, q5: &Angle) -> Option<Angle> {
        let goal = self.goal(q5);
        if perpendicular(&self.axis6, &goal).norm_squared() < WRIST_FREE_SINE * WRIST_FREE_SINE {
            return None;
        }
        angle_of(planar_rotation(&self.axis6, m, &goal)).map(|(value, c, s)| Angle {
            value,
            sin_cos: (s, c),
        })
    }

    /// R5ᵀ n: where axis 6 must point for the parallel axes to be straight.
    #[inline(always)]
    fn goal(&self, q5: &Angle) -> Vector3<f64> {
        rotate(&self.axis5, q5.cos(), -q5.sin(), &vector(&self.normal))
    }

    /// At `q5` where joint 6 is free or nearly so (axes 4 and 6 in line within
    /// [`WRIST_NEARLY_FREE_SINE`]): the sign s with which it trades against the spin (the pose
    /// fixes spin + s·q6, up to the sine of the angle of the axes times the trade) and that sine;
    /// `None` elsewhere.
    #[cold]
    pub fn free_sign(&self, q5: &Angle) -> Option<(f64, f64)> {
        let goal = self.goal(q5);
        let sine = perpendicular(&self.axis6, &goal).norm();
        (sine < WRIST_NEARLY_FREE_SINE).then(|| (dot(&self.axis6, &goal).signum(), sine))
    }

    /// (angle, cos, sin) of q2 + q3 + q4 (with the parallel signs) from `y = R234 v`.
    #[inline(always)]
    pub fn spin_of(&self, y: &Vector3<f64>) -> Angle {
        let (rc, rs) = planar_rotation_from(&self.normal, &self.spin, &self.spin_turned, y);
        let norm = math::sqrt(rc * rc + rs * rs);
        Angle {
            value: arctan::atan2(rs, rc),
            sin_cos: (rs / norm, rc / norm),
        }
    }
}
