//! The families of plans and how each one's steps are chained: which step feeds which, and how
//! the branches are enumerated.

use nalgebra::{Matrix3, Vector3};

use super::super::angles::{trade_into, wrap};
use super::super::subproblems::{harmonic, mat_vec, perpendicular, rotate, vector, Harmonic};
use super::sink::Sink;
use super::steps::{Angle, ArmBranch, ElbowBranch, ParallelWrist, Position, Shoulder, Wrist};
use super::Verify;
use crate::IkError;

/// The family of a plan, with its steps.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Family {
    /// Axes 4, 5, 6 meet in one point: position (joints 1–3), then orientation (4–6).
    Spherical(Spherical),
    /// Axes 2, 3, 4 parallel, axes 5 and 6 meeting (the Universal Robots arms).
    Parallel(Parallel),
}

/// A 6-joint arm with a spherical wrist: the wrist centre is placed by joints 1–3, the
/// orientation by joints 4–6.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spherical {
    /// The wrist centre in tool coordinates: `M⁻¹ · W0`.
    pub wrist_in_tool: [f64; 3],
    /// Axis 6 in tool coordinates: `R_Mᵀ ω6`.
    pub tool_axis6: [f64; 3],
    /// The wrist's reference vector in tool coordinates: `R_Mᵀ e`.
    pub tool_reference: [f64; 3],
    /// Joints 1–3.
    pub position: Position,
    /// Joints 4–6.
    pub wrist: Wrist,
}

impl Spherical {
    #[inline(always)]
    pub(super) fn solve<const C: usize, F: Verify>(
        &self,
        rotation: &Matrix3<f64>,
        translation: &Vector3<f64>,
        seed: &[f64; 6],
        sink: &mut Sink<'_, C, F>,
    ) -> Result<(), IkError> {
        let wrist = turn(rotation, &self.wrist_in_tool) + translation;
        let axis6 = turn(rotation, &self.tool_axis6);
        let reference = turn(rotation, &self.tool_reference);
        let mut arms = [ArmBranch {
            q: [Angle {
                value: 0.0,
                sin_cos: (0.0, 1.0),
            }; 3],
            sum: (1.0, 0.0),
            index: [0, 0],
        }; 4];
        let count = self.position.solve(
            &wrist,
            &[seed[0], seed[1], seed[2]],
            &mut sink.failures,
            &mut arms,
        )?;
        let mut blocked = false;
        for arm in &arms[..count] {
            // An arm branch outside the limits of joints 1–3 needs no wrist.
            if !sink.within(&arm.q) {
                blocked = true;
                continue;
            }
            let mut wrists = [arm.q; 2];
            let n = self.wrists(arm, &axis6, &reference, seed[3], sink, &mut wrists);
            if n == 1 {
                // One wrist branch: perhaps the singularity, where joints 4 and 6 trade.
                self.free_within_limits(arm, &axis6, sink, &mut wrists[0]);
            }
            for w in &wrists[..n] {
                sink.push(&joined(arm, w));
            }
        }
        if sink.out.is_empty() && blocked {
            // Only on failure: score every branch over all six joints to name the joint.
            for arm in &arms[..count] {
                let mut wrists = [arm.q; 2];
                let n = self.wrists(arm, &axis6, &reference, seed[3], sink, &mut wrists);
                for w in &wrists[..n] {
                    sink.record_blocked(&joined(arm, w));
                }
            }
        }
        Ok(())
    }

    /// At the wrist singularity (only q4 + s·q6 determined; joint 4 kept its seed), the
    /// least shift of joints 4 and 6 along it that puts both within their limits.
    #[cold]
    fn free_within_limits<const C: usize, F: Verify>(
        &self,
        arm: &ArmBranch,
        axis6: &Vector3<f64>,
        sink: &Sink<'_, C, F>,
        wrist: &mut [Angle; 3],
    ) {
        let [q4, _, q6] = *wrist;
        if sink.allows(3, q4.value) && sink.allows(5, q6.value) {
            return;
        }
        let Some(sign) = self.wrist.free_sign(&self.position.undo(arm, axis6)) else {
            return;
        };
        let (limits4, limits6) = (sink.plan_limits(3), sink.plan_limits(5));
        if let Some(shift) = trade_into(q4.value, limits4, q6.value, limits6, sign) {
            wrist[0] = Angle::kept(q4.value + shift);
            wrist[2] = Angle::kept(q6.value - sign * shift);
        }
    }

    /// The wrist branches of `arm` into `out`; how many.
    #[inline(always)]
    fn wrists<const C: usize, F: Verify>(
        &self,
        arm: &ArmBranch,
        axis6: &Vector3<f64>,
        reference: &Vector3<f64>,
        seed4: f64,
        sink: &mut Sink<'_, C, F>,
        out: &mut [[Angle; 3]; 2],
    ) -> usize {
        let target = self.position.undo(arm, axis6);
        let turned = self.position.undo(arm, reference);
        self.wrist
            .solve(&target, &turned, seed4, &mut sink.failures, out)
    }
}

/// Joints 1–3 of `arm` and 4–6 of `wrist`.
#[inline(always)]
fn joined(arm: &ArmBranch, wrist: &[Angle; 3]) -> [Angle; 6] {
    let [q1, q2, q3] = arm.q;
    let [q4, q5, q6] = *wrist;
    [q1, q2, q3, q4, q5, q6]
}

/// `rotation · c` for the pose's rotation and a constant vector.
#[inline(always)]
fn turn(rotation: &Matrix3<f64>, c: &[f64; 3]) -> Vector3<f64> {
    let rows = [
        Vector3::new(rotation[(0, 0)], rotation[(0, 1)], rotation[(0, 2)]),
        Vector3::new(rotation[(1, 0)], rotation[(1, 1)], rotation[(1, 2)]),
        Vector3::new(rotation[(2, 0)], rotation[(2, 1)], rotation[(2, 2)]),
    ];
    Vector3::new(
        super::super::subproblems::dot(c, &rows[0]),
        super::super::subproblems::dot(c, &rows[1]),
        super::super::subproblems::dot(c, &rows[2]),
    )
}

/// A 6-joint arm whose axes 2, 3, 4 are parallel and whose axes 5 and 6 meet.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Parallel {
    /// Joint 1 (subproblem 4 on the component along the parallel axes of the point W where axes
    /// 5 and 6 meet).
    pub shoulder: Shoulder,
    /// A point p2 on axis 2.
    pub point2: [f64; 3],
    /// Joints 2 and 3, placing the point Q of axis 4 nearest to W0.
    pub elbow: Elbow,
    /// Joints 5 and 6 and the sum angle.
    pub wrist: ParallelWrist,
    /// W in tool coordinates: `M⁻¹ · W0`.
    pub intersection_in_tool: [f64; 3],
    /// Axis 6 in tool coordinates: `R_Mᵀ ω6`.
    pub tool_axis6: [f64; 3],
    /// R_M, by rows.
    pub tool_rotation: [[f64; 3]; 3],
    /// R_Mᵀ, by rows.
    pub tool_rotation_transposed: [[f64; 3]; 3],
    /// W0 − Q0.
    pub offset: [f64; 3],
    /// ω3 · ω2 (±1).
    pub sign3: f64,
    /// ω4 · ω2 (±1).
    pub sign4: f64,
}

use super::steps::Elbow;

impl Parallel {
    #[inline(always)]
    pub(super) fn solve<const C: usize, F: Verify>(
        &self,
        rotation: &Matrix3<f64>,
        translation: &Vector3<f64>,
        seed: &[f64; 6],
        sink: &mut Sink<'_, C, F>,
    ) -> Result<(), IkError> {
        let shoulder = &self.shoulder;
        let wrist = &self.wrist;
        let w = turn(rotation, &self.intersection_in_tool) + translation;
        let axis6 = turn(rotation, &self.tool_axis6);
        let u = w - vector(&shoulder.point);
        let mut shoulders = [Angle {
            value: 0.0,
            sin_cos: (0.0, 1.0),
        }; 2];
        let count = shoulder.solve(&u, seed[0], &mut shoulders)?;
        let mut blocked = false;
        for pass in 0..2 {
            if pass == 1 && !(blocked && sink.out.is_empty()) {
                break;
            }
            for q1 in &shoulders[..count] {
                let (s1, c1) = q1.sin_cos;
                let u1 = rotate(&shoulder.axis, c1, -s1, &u);
                let t = rotate(&shoulder.axis, c1, -s1, &axis6);
                let mut fifths = [*q1; 2];
                let n5 = wrist.fifth(&t, &mut sink.failures, &mut fifths);
                // m = R_allᵀ R1 n with R_all = R · R_Mᵀ.
                let normal1 = rotate(&shoulder.axis, c1, s1, &vector(&wrist.normal));
                let m = mat_vec(&self.tool_rotation, &(rotation.transpose() * normal1));
                for q5 in &fifths[..n5] {
                    let mut q6 = wrist.sixth(&m, q5, seed[5]);
                    let (mut spin, mut x) = self.placed(rotation, &u1, q1, q5, &q6);
                    let mut elbows = [ElbowBranch {
                        q2: *q1,
                        q3: *q1,
                        sum: (1.0, 0.0),
                    }; 2];
                    let mut n = self
                        .elbow
                        .solve(&x, seed[1], &mut sink.failures, &mut elbows);
                    if n == 0 {
                        // Joint 6 free (axes 4 and 6 in line): another q6 may bring Q in reach.
                        if let Some(free) = self.free_sixth(&u1, q5, &q6, &spin, sink) {
                            q6 = free;
                            (spin, x) = self.placed(rotation, &u1, q1, q5, &q6);
                            n = self
                                .elbow
                                .solve(&x, seed[1], &mut sink.failures, &mut elbows);
                        }
                    }
                    let (st, ct) = spin.sin_cos;
                    for e in &elbows[..n] {
                        // q4 = ±(q2 + q3 + q4 − (q2 ± q3)).
                        let (cs, ss) = e.sum;
                        let c4 = ct * cs + st * ss;
                        let s4 = self.sign4 * (st * cs - ct * ss);
                        let q4 = Angle {
                            value: crate::arctan::atan2(s4, c4),
                            sin_cos: (s4, c4),
                        };
                        let q = [*q1, e.q2, e.q3, q4, *q5, q6];
                        if pass == 0 {
                            if sink.within(&q[..3]) {
                                sink.push(&q);
                            } else {
                                blocked = true;
                            }
                        } else {
                            sink.record_blocked(&q);
                        }
                    }
                }
            }
        }
        Ok(())
    }
}

impl Parallel {
    /// The spin (q2 + q3 + q4, with the parallel signs) that joints 5 and 6 at `q5`, `q6` leave
    /// to the parallel axes, and the point Q of axis 4 the elbow must then place, relative to p2
    /// (joint 1 undone: `u1` is W − p1 turned back by `q1`).
    #[inline(always)]
    pub fn placed(
        &self,
        rotation: &Matrix3<f64>,
        u1: &Vector3<f64>,
        q1: &Angle,
        q5: &Angle,
        q6: &Angle,
    ) -> (Angle, Vector3<f64>) {
        let (shoulder, wrist) = (&self.shoulder, &self.wrist);
        let (s1, c1) = q1.sin_cos;
        // y = R1ᵀ R_all R6ᵀ R5ᵀ v = R234 v.
        let y = rotate(
            &wrist.axis5,
            q5.sin_cos.1,
            -q5.sin_cos.0,
            &vector(&wrist.spin),
        );
        let y = rotate(&wrist.axis6, q6.sin_cos.1, -q6.sin_cos.0, &y);
        let y = rotation * mat_vec(&self.tool_rotation_transposed, &y);
        let y = rotate(&shoulder.axis, c1, -s1, &y);
        let spin = wrist.spin_of(&y);
        let (st, ct) = spin.sin_cos;
        // Q = W − R1 R234 (W0 − Q0), with joint 1 undone, relative to p2.
        let x = u1 + (vector(&shoulder.point) - vector(&self.point2))
            - rotate(&wrist.normal, ct, st, &vector(&self.offset));
        (spin, x)
    }

    /// Where joint 6 is free at `q5` and `q6` (its seed) leaves Q out of the elbow's reach: the
    /// q6 within its limits nearest to `q6` that puts Q on the edge of the reach (Q turns about
    /// W with the spin, so its distance from axis 2 is `K − 2 (A cos spin + B sin spin)`); `None`
    /// when joint 6 is not free or no q6 within the limits reaches.
    #[cold]
    fn free_sixth<const C: usize, F: Verify>(
        &self,
        u1: &Vector3<f64>,
        q5: &Angle,
        q6: &Angle,
        spin: &Angle,
        sink: &Sink<'_, C, F>,
    ) -> Option<Angle> {
        let sign = self.wrist.free_sign(q5)?;
        let normal = &self.wrist.normal;
        // Q = c − R_n(spin) o, with c and o ⟂ n.
        let c = perpendicular(
            normal,
            &(u1 + (vector(&self.shoulder.point) - vector(&self.point2))),
        );
        let o = vector(&self.offset);
        let o_turned = vector(normal).cross(&o);
        let (a, b) = (c.dot(&o), c.dot(&o_turned));
        let k = c.norm_squared() + o.norm_squared();
        let (near, far) = self.elbow.reach;
        let mut best: Option<(f64, f64)> = None;
        for edge in [far, near] {
            let solutions = match harmonic(a, b, 0.5 * (k - edge * edge), a * a + b * b, 0.0) {
                Harmonic::Two(two) => two,
                Harmonic::One(one) => [one, one],
                Harmonic::Degenerate | Harmonic::None { .. } => continue,
            };
            for (cs, ss) in solutions {
                let turn = wrap(crate::math::atan2(ss, cs) - spin.value);
                // spin + sign · q6 is fixed.
                let value = wrap(q6.value - sign * turn);
                if sink.allows(5, value) && best.is_none_or(|(t, _)| turn.abs() < t.abs()) {
                    best = Some((turn, value));
                }
            }
        }
        best.map(|(_, value)| Angle::kept(value))
    }
}

/// Which side of a two-way step a solution is on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BranchSide {
    /// The first side (`front`, `left`, `up`, `no-flip`).
    First,
    /// The second side.
    Second,
}

/// The configuration branch of a solution, as three labels (shoulder, elbow, wrist), named by the
/// family: `front`/`back`, `up`/`down`, `no-flip`/`flip` for a spherical wrist; `left`/`right`,
/// `up`/`down`, `up`/`down` for three parallel axes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Branch {
    /// Shoulder, elbow, wrist.
    pub labels: [&'static str; 3],
}
