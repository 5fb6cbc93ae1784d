//! The families of plans and how each one's steps are chained: which step feeds which, and how
//! the branches are enumerated.

use core::f64::consts::PI;

use nalgebra::{Matrix3, Vector3};

use super::super::angles::{trade_into, wrap, wrap_three};
use super::super::subproblems::{harmonic, mat_vec, perpendicular, rotate, vector, Harmonic};
use super::sink::{Bounds, Sink};
use super::steps::{
    Angle, ArmBranch, ElbowBranch, ParallelWrist, Position, Shoulder, Wrist, SHOULDER_NEARLY_FREE,
    WRIST_FREE_SINE,
};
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
        bounds: Bounds<'_>,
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
            if !bounds.within(&arm.q) {
                blocked = true;
                continue;
            }
            let mut wrists = [arm.q; 2];
            let n = self.wrists(arm, &axis6, &reference, seed[3], sink, &mut wrists);
            // At or near the singularity joints 4 and 6 trade: within the limits, if they can.
            let corrected = self.fit_wrists(arm, &axis6, bounds, &mut wrists, n);
            push_wrists(sink, bounds, arm, &wrists[..n], corrected);
        }
        if sink.out.is_empty() && count > 0 {
            // Joint 3 at its fold (the 7-joint arms' stretched elbow): along the family there.
            self.fold_within_limits(&wrist, &axis6, &reference, seed, sink);
        }
        if sink.out.is_empty() && count > 0 {
            // The wrist centre on axis 1, say: joint 1 free, and its seed blocks a wrist joint.
            self.free_first_within_limits(&wrist, &axis6, &reference, seed, sink);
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

    /// [`free_within_limits`](Self::free_within_limits) for each of the `n` wrist branches with
    /// joint 4 or 6 outside its limits; by how much the trade corrected each (see there).
    #[inline(always)]
    fn fit_wrists(
        &self,
        arm: &ArmBranch,
        axis6: &Vector3<f64>,
        bounds: Bounds<'_>,
        wrists: &mut [[Angle; 3]; 2],
        n: usize,
    ) -> [f64; 2] {
        let mut corrected = [0.0; 2];
        for (wrist, corrected) in wrists[..n].iter_mut().zip(&mut corrected) {
            if !(bounds.allows(3, wrist[0].value) && bounds.allows(5, wrist[2].value)) {
                *corrected = self.free_within_limits(arm, axis6, bounds, wrist);
            }
        }
        corrected
    }

    /// At or near the wrist singularity (only q4 + s·q6 determined, joint 4 kept its seed; or
    /// nearly so, see [`WRIST_NEARLY_FREE_SINE`](super::WRIST_NEARLY_FREE_SINE)), the least shift
    /// of joints 4 and 6 along it that puts both within their limits. How far (radians) the
    /// shift moves the orientation where that is more than π · [`WRIST_FREE_SINE`] (up to
    /// [`WRIST_TRADE_CORRECTION`]), else 0: a correction of the rounding / sine the solved pair
    /// carries near the singularity, after which the branch must be polished to
    /// [`SNAPPED_TOLERANCE`](super::SNAPPED_TOLERANCE) (a Stanford arm with q2 1e-8 off the
    /// shoulder singularity and q5 2.4e-5 off the wrist's put joint 4 5.6e-5 beyond its limit:
    /// the trade back moves the orientation by 1.3e-9).
    #[cold]
    fn free_within_limits(
        &self,
        arm: &ArmBranch,
        axis6: &Vector3<f64>,
        bounds: Bounds<'_>,
        wrist: &mut [Angle; 3],
    ) -> f64 {
        let [q4, _, q6] = *wrist;
        if bounds.allows(3, q4.value) && bounds.allows(5, q6.value) {
            return 0.0;
        }
        let Some((sign, sine)) = self.wrist.free_sign(&self.position.undo(arm, axis6)) else {
            return 0.0;
        };
        let (limits4, limits6) = (bounds.plan_limits(3), bounds.plan_limits(5));
        let shift = trade_into(q4.value, limits4, q6.value, limits6, sign);
        let Some(shift) = shift.filter(|s| s.abs() * sine <= WRIST_TRADE_CORRECTION) else {
            return 0.0;
        };
        wrist[0] = Angle::kept(q4.value + shift);
        wrist[2] = Angle::kept(q6.value - sign * shift);
        let correction = shift.abs() * sine;
        if correction > PI * WRIST_FREE_SINE {
            correction
        } else {
            0.0
        }
    }

    /// Where joint 3 is at its fold ([`Position::solve_along_fold`]: the 7-joint arms' stretched
    /// elbow, where joints 3 and 5 trade along a family of solutions that the pose fixes only to
    /// rounding, joints 2 and 6 moving with it by up to [`FOLD_MEMBERS`](super::steps::FOLD_MEMBERS))
    /// and every branch is blocked by a limit: the branches of the member nearest the plan's own
    /// (least offset) among [`FOLD_SCAN`] whose branches are within the limits (and need no
    /// trade of the wrist that moves the orientation, see [`least_gap`](Self::least_gap)), or else of the
    /// member that golden-section searches around the scan's least local minima of the limit gap
    /// find (whose last 1e-7 the sink's snap onto the limits closes). The members are scanned
    /// both on a geometric scale (the trade of joints 3 and 5 turns through most of its range
    /// while the offset is within a few times the least one, which can be anything down to 0)
    /// and a linear one (joints 2 and 6 move in proportion to the offset).
    #[cold]
    fn fold_within_limits<const C: usize, F: Verify>(
        &self,
        wrist: &Vector3<f64>,
        axis6: &Vector3<f64>,
        reference: &Vector3<f64>,
        seed: &[f64; 6],
        sink: &mut Sink<'_, C, F>,
    ) {
        let member_at = |member: f64, sink: &mut Sink<'_, C, F>| {
            let mut arms = [ArmBranch {
                q: [Angle::kept(0.0); 3],
                sum: (1.0, 0.0),
                index: [0, 0],
            }; 4];
            let count = self.position.solve_along_fold(
                wrist,
                &[seed[0], seed[1], seed[2]],
                member,
                &mut sink.failures,
                &mut arms,
            );
            (arms, count)
        };
        // Not at the fold: no member has a branch.
        if member_at(1.0, sink).1 == 0 {
            return;
        }
        let gap_at = |member: f64, sink: &mut Sink<'_, C, F>| {
            let (arms, count) = member_at(member, sink);
            self.least_gap(&arms[..count], axis6, reference, seed[3], sink)
        };
        let push_at = |member: f64, sink: &mut Sink<'_, C, F>| {
            let (arms, count) = member_at(member, sink);
            self.push_within(&arms[..count], axis6, reference, seed[3], sink);
        };
        // Geometric from 1e-12 up (by FOLD_RATIO), and linear to 1: sorted, ascending.
        let mut members = [0.0; FOLD_SCAN];
        let mut geometric = 1.0;
        for k in (0..FOLD_GEOMETRIC).rev() {
            geometric *= FOLD_RATIO;
            members[k] = geometric;
        }
        for (k, member) in members[FOLD_GEOMETRIC..].iter_mut().enumerate() {
            *member = (k + 1) as f64 / (FOLD_SCAN - FOLD_GEOMETRIC) as f64;
        }
        members.sort_unstable_by(f64::total_cmp);
        let mut gaps = [0.0; FOLD_SCAN];
        for (gap, &member) in gaps.iter_mut().zip(&members) {
            *gap = gap_at(member, sink);
        }
        // The least member within the limits, least first (nearest the plan's own).
        for k in (0..FOLD_SCAN).filter(|&k| gaps[k] == 0.0).take(FREE_MINIMA) {
            push_at(members[k], sink);
            if !sink.out.is_empty() {
                return;
            }
        }
        refine_gap_minima(&members, &gaps, sink, gap_at, push_at);
    }

    /// The least limit gap (0: within the limits) over the wrist branches of `arms`, each wrist
    /// fitted to the limits where joints 4 and 6 trade, plus what that trade corrected (radians,
    /// see [`free_within_limits`](Self::free_within_limits)): such a branch is kept only where
    /// the polish closes the correction, which it need not (at the iiwa's fold with q2 3e-5 off
    /// the shoulder singularity, joints 1 and 3 traded by 0.012 moved the orientation by 3.9e-7
    /// that no polish closed), so it must not hide the members the snap reaches exactly.
    #[inline]
    fn least_gap<const C: usize, F: Verify>(
        &self,
        arms: &[ArmBranch],
        axis6: &Vector3<f64>,
        reference: &Vector3<f64>,
        seed4: f64,
        sink: &mut Sink<'_, C, F>,
    ) -> f64 {
        let mut least = f64::INFINITY;
        for arm in arms {
            let mut wrists = [arm.q; 2];
            let n = self.wrists(arm, axis6, reference, seed4, sink, &mut wrists);
            let corrected = self.fit_wrists(arm, axis6, sink.bounds, &mut wrists, n);
            for (w, correction) in wrists[..n].iter().zip(corrected) {
                least = least.min(sink.limit_gap(&joined(arm, w)) + correction);
            }
        }
        least
    }

    /// Every wrist branch of those of `arms` within the limits (or within the snap of them) into
    /// the sink, each wrist fitted to the limits where joints 4 and 6 trade.
    #[inline]
    fn push_within<const C: usize, F: Verify>(
        &self,
        arms: &[ArmBranch],
        axis6: &Vector3<f64>,
        reference: &Vector3<f64>,
        seed4: f64,
        sink: &mut Sink<'_, C, F>,
    ) {
        for arm in arms {
            let bounds = sink.bounds;
            if !bounds.within(&arm.q) {
                continue;
            }
            let mut wrists = [arm.q; 2];
            let n = self.wrists(arm, axis6, reference, seed4, sink, &mut wrists);
            let corrected = self.fit_wrists(arm, axis6, bounds, &mut wrists, n);
            push_wrists(sink, bounds, arm, &wrists[..n], corrected);
        }
    }

    /// Where the position leaves joint 1 free (its value follows the seed: the wrist centre on
    /// axis 1) or nearly free ([`Position::nearly_free_first`]) and every branch at the seed's value is blocked by a limit: the branches at the
    /// value of joint 1 nearest the seed among [`FREE_SCAN`] across its range whose branches are
    /// within the limits, or else at the value that golden-section searches around the scan's
    /// least local minima of the limit gap find (whose last 1e-7 the sink's snap onto the limits
    /// closes). The wrist joints
    /// follow joint 1, so its choice decides whether they fit in their limits.
    #[cold]
    fn free_first_within_limits<const C: usize, F: Verify>(
        &self,
        wrist: &Vector3<f64>,
        axis6: &Vector3<f64>,
        reference: &Vector3<f64>,
        seed: &[f64; 6],
        sink: &mut Sink<'_, C, F>,
    ) {
        let nearly_free = self.position.nearly_free_first(wrist);
        let first_at = |value: f64, sink: &mut Sink<'_, C, F>| {
            let mut arms = [ArmBranch {
                q: [Angle::kept(0.0); 3],
                sum: (1.0, 0.0),
                index: [0, 0],
            }; 4];
            let count = if nearly_free.is_some() {
                self.position
                    .solve_with_first(wrist, value, seed[1], &mut sink.failures, &mut arms)
            } else {
                let rest = [value, seed[1], seed[2]];
                self.position
                    .solve(wrist, &rest, &mut sink.failures, &mut arms)
                    .unwrap_or(0)
            };
            (arms, count)
        };
        let whole = sink.bounds.plan_limits(0).unwrap_or((-PI, PI));
        // Where to look: the whole range of a free joint 1; for a nearly free one, about each
        // computed value as far as the point stays within SHOULDER_NEARLY_FREE.
        let mut windows = [whole; 2];
        let mut count = 1;
        let mut solved = [ArmBranch {
            q: [Angle::kept(0.0); 3],
            sum: (1.0, 0.0),
            index: [0, 0],
        }; 4];
        let arms = self
            .position
            .solve(
                wrist,
                &[seed[0], seed[1], seed[2]],
                &mut sink.failures,
                &mut solved,
            )
            .unwrap_or(0);
        if arms == 0 {
            return;
        }
        match nearly_free {
            Some(r) if r * PI > SHOULDER_NEARLY_FREE => {
                let half = SHOULDER_NEARLY_FREE / r;
                count = 0;
                for arm in &solved[..arms] {
                    let centre = arm.q[0].value;
                    if arm.index[1] == 0 && count < 2 {
                        windows[count] = (centre - half, centre + half);
                        count += 1;
                    }
                }
            }
            Some(_) => {}
            None => {
                // Free only if another seed moves joint 1.
                let (at_turned, _) = first_at(wrap(seed[0] + 1.0), sink);
                if (at_turned[0].q[0].value - solved[0].q[0].value).abs() < 0.5 {
                    return;
                }
            }
        }
        // The least total gap over the branches at joint 1 = `value`.
        let gap_at = |value: f64, sink: &mut Sink<'_, C, F>| {
            let (arms, count) = first_at(value, sink);
            self.least_gap(&arms[..count], axis6, reference, seed[3], sink)
        };
        let push_at = |value: f64, sink: &mut Sink<'_, C, F>| {
            let (arms, count) = first_at(value, sink);
            self.push_within(&arms[..count], axis6, reference, seed[3], sink);
        };
        for &(lower, upper) in &windows[..count] {
            let values: [f64; FREE_SCAN + 1] =
                core::array::from_fn(|k| lower + (upper - lower) * k as f64 / FREE_SCAN as f64);
            let mut gaps = [0.0; FREE_SCAN + 1];
            for (gap, &value) in gaps.iter_mut().zip(&values) {
                *gap = gap_at(value, sink);
            }
            let distance = |k: usize| (values[k] - seed[0]).abs();
            if let Some(k) = (0..=FREE_SCAN)
                .filter(|&k| gaps[k] == 0.0)
                .min_by(|&a, &b| distance(a).total_cmp(&distance(b)))
            {
                push_at(values[k], sink);
                if !sink.out.is_empty() {
                    return;
                }
                continue;
            }
            // (No gap is 0 here: one was pushed above.)
            if refine_gap_minima(&values, &gaps, sink, gap_at, push_at) {
                return;
            }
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

/// The most (radians) a trade of the nearly free wrist joints 4 and 6 may turn the orientation
/// as a correction ([`Spherical::free_within_limits`]); the branch is then polished.
const WRIST_TRADE_CORRECTION: f64 = 1e-6;

/// Pushes the wrist branches `wrists` of `arm`: those a trade `corrected` as ones that must be
/// polished to [`SNAPPED_TOLERANCE`](super::SNAPPED_TOLERANCE) or dropped
/// ([`Sink::push_clamped`]).
#[inline(always)]
fn push_wrists<const C: usize, F: Verify>(
    sink: &mut Sink<'_, C, F>,
    bounds: Bounds<'_>,
    arm: &ArmBranch,
    wrists: &[[Angle; 3]],
    corrected: [f64; 2],
) {
    for (w, &corrected) in wrists.iter().zip(&corrected) {
        if corrected > 0.0 {
            sink.push_clamped(&joined(arm, w));
        } else {
            sink.push(bounds, &joined(arm, w));
        }
    }
}

/// How many intervals across joint 1's range a free joint 1 is scanned at for a value whose
/// branches are within the limits.
const FREE_SCAN: usize = 48;

/// Golden-section steps refining the scan's best value of a free joint 1 when none fits: 0.618⁸⁰
/// of two scan intervals is below the rounding of an angle.
const FREE_REFINE: usize = 80;

/// How many of the scan's local minima of the limit gap are refined at most.
const FREE_MINIMA: usize = 4;

/// How many members of the family at joint 3's fold are scanned for one whose branches are
/// within the limits: [`FOLD_GEOMETRIC`] on a geometric scale, the rest on a linear one.
const FOLD_SCAN: usize = 48;

/// How many of [`FOLD_SCAN`] are on the geometric scale, each [`FOLD_RATIO`] times the next.
const FOLD_GEOMETRIC: usize = 32;

/// 10^(−12/32): the geometric scale covers 12 decades of offsets below the largest, down to
/// 1e-12 of [`FOLD_MEMBERS`](super::steps::FOLD_MEMBERS) ρ, about the rounding of the distance.
const FOLD_RATIO: f64 = 0.421_696_503_428_582_2;

/// Where a scan of a one-parameter family of branches (`points`, ascending, with their limit
/// `gaps`) found no member within the limits: refines the scan's local minima of the gap (the
/// positive ones, least first, at most [`FREE_MINIMA`]) by golden section between their
/// neighbours, pushing each member found until one gives a solution; whether one did.
#[cold]
fn refine_gap_minima<'s, const N: usize, const C: usize, F: Verify>(
    points: &[f64; N],
    gaps: &[f64; N],
    sink: &mut Sink<'s, C, F>,
    gap_at: impl Fn(f64, &mut Sink<'s, C, F>) -> f64,
    push_at: impl Fn(f64, &mut Sink<'s, C, F>),
) -> bool {
    let last = N - 1;
    let local = |k: usize| {
        gaps[k].is_finite()
            && gaps[k] > 0.0
            && (k == 0 || gaps[k] <= gaps[k - 1])
            && (k == last || gaps[k] <= gaps[k + 1])
    };
    let mut minima: [usize; N] = core::array::from_fn(|k| k);
    minima.sort_unstable_by(|&a, &b| local(b).cmp(&local(a)).then(gaps[a].total_cmp(&gaps[b])));
    for &best in minima.iter().take(FREE_MINIMA) {
        if !local(best) {
            break;
        }
        let (a, b) = (points[best.saturating_sub(1)], points[(best + 1).min(last)]);
        let found = golden_section(a, b, |point| gap_at(point, sink));
        push_at(found, sink);
        if !sink.out.is_empty() {
            return true;
        }
    }
    false
}

/// The point of [a, b] where `gap` is least by golden-section search ([`FREE_REFINE`] steps,
/// stopping at a gap of 0).
#[inline]
fn golden_section(mut a: f64, mut b: f64, mut gap: impl FnMut(f64) -> f64) -> f64 {
    let ratio = 0.5 * (crate::math::sqrt(5.0) - 1.0);
    let (mut c, mut d) = (b - ratio * (b - a), a + ratio * (b - a));
    let (mut gc, mut gd) = (gap(c), gap(d));
    for _ in 0..FREE_REFINE {
        if gc == 0.0 || gd == 0.0 {
            break;
        }
        if gc < gd {
            (b, d, gd) = (d, c, gc);
            c = b - ratio * (b - a);
            gc = gap(c);
        } else {
            (a, c, gc) = (c, d, gd);
            d = a + ratio * (b - a);
            gd = gap(d);
        }
    }
    if gc <= gd {
        c
    } else {
        d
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
        bounds: Bounds<'_>,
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
                // Joint 6 and the spin of the first joint-5 solution, where joint 6 is determined.
                let mut first = None;
                for (i5, q5) in fifths[..n5].iter().enumerate() {
                    let (mut q6, mut spin, mut x) = match first {
                        // An orthogonal wrist's second joint-5 solution is the first flipped
                        // (2φ − q5): joint 6 and the spin half a turn on, no second solve.
                        Some((q6, spin)) if wrist.orthogonal => {
                            let spin = Angle::half_turn(spin);
                            (Angle::half_turn(q6), spin, self.point_for(&u1, &spin))
                        }
                        _ => {
                            let solved = wrist.solved_sixth(&m, q5);
                            let q6 = solved.unwrap_or_else(|| Angle::kept(seed[5]));
                            let (spin, x) = self.placed(rotation, &u1, q1, q5, &q6);
                            if i5 == 0 && solved.is_some() {
                                first = Some((q6, spin));
                            }
                            (q6, spin, x)
                        }
                    };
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
                        if let Some(free) = self.free_sixth(&u1, q5, &q6, &spin, bounds) {
                            q6 = free;
                            (spin, x) = self.placed(rotation, &u1, q1, q5, &q6);
                            n = self
                                .elbow
                                .solve(&x, seed[1], &mut sink.failures, &mut elbows);
                        }
                    }
                    let mut clamped = false;
                    if n == 0 {
                        // Out of reach by little: perhaps the rounding of joint 1 (polished),
                        // which a nearly free joint 6 amplifies.
                        let nearly_free = (super::NEARLY_FREE_WRIST_ELBOW_CLAMP, || {
                            wrist.free_sign(q5).is_some()
                        });
                        n = self.elbow.solve_clamped(
                            &x,
                            seed[1],
                            super::ELBOW_CLAMP,
                            nearly_free,
                            &mut elbows,
                        );
                        clamped = n > 0;
                    }
                    let (st, ct) = spin.sin_cos;
                    for e in &elbows[..n] {
                        // q4 = ±(q2 + q3 + q4 − (q2 ± q3)); its value from the others' (no
                        // atan2: the three are in (−π, π], so one or two turns wrap it).
                        let (cs, ss) = e.sum;
                        let c4 = ct * cs + st * ss;
                        let s4 = self.sign4 * (st * cs - ct * ss);
                        let difference = spin.value - e.q2.value - self.sign3 * e.q3.value;
                        let q4 = Angle {
                            value: wrap_three(self.sign4 * difference),
                            sin_cos: (s4, c4),
                        };
                        let q = [*q1, e.q2, e.q3, q4, *q5, q6];
                        if pass == 0 {
                            let within = bounds.within(&q[..3]);
                            if within && clamped {
                                sink.push_clamped(&q);
                            } else if within {
                                sink.push(bounds, &q);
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
        (spin, self.point_for(u1, &spin))
    }

    /// The point Q of axis 4 the elbow must place at `spin` (as for [`placed`](Self::placed)).
    #[inline(always)]
    fn point_for(&self, u1: &Vector3<f64>, spin: &Angle) -> Vector3<f64> {
        let (st, ct) = spin.sin_cos;
        // Q = W − R1 R234 (W0 − Q0), with joint 1 undone, relative to p2.
        u1 + (vector(&self.shoulder.point) - vector(&self.point2))
            - rotate(&self.wrist.normal, ct, st, &vector(&self.offset))
    }

    /// Where joint 6 is free or nearly free at `q5` (see [`WRIST_NEARLY_FREE_SINE`]) and `q6`
    /// (its seed, or its value from the rounding) leaves Q out of the elbow's reach: the
    /// q6 within its limits nearest to `q6` that puts Q on the edge of the reach (Q turns about
    /// W with the spin, so its distance from axis 2 is `K − 2 (A cos spin + B sin spin)`); `None`
    /// when joint 6 is not free or no q6 within the limits reaches.
    #[cold]
    fn free_sixth(
        &self,
        u1: &Vector3<f64>,
        q5: &Angle,
        q6: &Angle,
        spin: &Angle,
        bounds: Bounds<'_>,
    ) -> Option<Angle> {
        let (sign, sine) = self.wrist.free_sign(q5)?;
        let most_turn = core::f64::consts::PI * WRIST_FREE_SINE / sine;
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
                if turn.abs() <= most_turn
                    && bounds.allows(5, value)
                    && best.is_none_or(|(t, _)| turn.abs() < t.abs())
                {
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
