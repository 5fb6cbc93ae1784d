//! Which step of a plan loses a known solution: the plan re-run step by step on the pose of a
//! joint vector, checking that each step's outputs include that vector's joints. The macro's
//! compile-time self-check names the step in its error.

use nalgebra::{Isometry3, Matrix3, Vector3};

use super::super::angles::wrap;
use super::super::failures::Failures;
use super::super::subproblems::{mat_vec, rotate, vector};
use super::families::Family;
use super::steps::{Angle, ArmBranch, ElbowBranch};
use super::Plan;

/// Two angles equal modulo 2π (or two prismatic values equal), within `tolerance`.
fn same(a: f64, b: f64, tolerance: f64) -> bool {
    wrap(a - b).abs() <= tolerance
}

fn turn(rotation: &Matrix3<f64>, c: &[f64; 3]) -> Vector3<f64> {
    rotation * vector(c)
}

/// A `'static` step name, or the branch of each two-way step a solution is on.
type Trace = Result<[usize; 3], &'static str>;

impl Plan {
    /// The first step of the plan whose outputs, on the pose `pose` of the joint vector `q`
    /// (description order), do not include `q`'s joints within `tolerance`; `None` if every step
    /// does.
    pub fn missing_step(
        &self,
        pose: &Isometry3<f64>,
        q: &[f64; 6],
        tolerance: f64,
    ) -> Option<&'static str> {
        self.trace(pose, q, tolerance).err()
    }

    /// Which output of each two-way step (shoulder, elbow, wrist) the solution `q` of `pose` is:
    /// 0 for the first the step enumerates, 1 for the second; `None` if the plan does not
    /// produce `q` (a pose it does not reach, or a joint vector that is not a solution of it).
    /// Compare with the indices of a reference configuration to name the branch (see
    /// [`branch_labels`](Self::branch_labels)).
    pub fn branch_indices(&self, pose: &Isometry3<f64>, q: &[f64; 6]) -> Option<[usize; 3]> {
        self.trace(pose, q, 1e-6).ok()
    }

    /// The names of the two sides of each two-way step (shoulder, elbow, wrist), the first the
    /// side of the reference configuration.
    pub fn branch_labels(&self) -> [(&'static str, &'static str); 3] {
        match &self.family {
            Family::Spherical(_) => [("front", "back"), ("up", "down"), ("no-flip", "flip")],
            Family::Parallel(_) => [("left", "right"), ("up", "down"), ("up", "down")],
        }
    }

    fn trace(&self, pose: &Isometry3<f64>, q: &[f64; 6], tolerance: f64) -> Trace {
        let rotation = pose.rotation.to_rotation_matrix().into_inner();
        let translation = pose.translation.vector;
        let (rotation, translation, q) = if self.reversed {
            let inverse = rotation.transpose();
            let mut reversed = *q;
            reversed.reverse();
            (inverse, -(inverse * translation), reversed)
        } else {
            (rotation, translation, *q)
        };
        let mut failures = Failures::default();
        let zero = Angle {
            value: 0.0,
            sin_cos: (0.0, 1.0),
        };
        match &self.family {
            Family::Spherical(plan) => {
                let wrist = turn(&rotation, &plan.wrist_in_tool) + translation;
                let mut arms = [ArmBranch {
                    q: [zero; 3],
                    sum: (1.0, 0.0),
                    index: [0, 0],
                }; 4];
                let count = plan
                    .position
                    .solve(&wrist, &[q[0], q[1], q[2]], &mut failures, &mut arms)
                    .unwrap_or(0);
                let Some(index) = arms[..count]
                    .iter()
                    .position(|arm| (0..3).all(|j| same(arm.q[j].value, q[j], tolerance)))
                else {
                    return Err("position (joints 1–3 placing the wrist centre)");
                };
                let arm = &arms[index];
                let target = plan.position.undo(arm, &turn(&rotation, &plan.tool_axis6));
                let reference = plan
                    .position
                    .undo(arm, &turn(&rotation, &plan.tool_reference));
                let mut wrists = [[zero; 3]; 2];
                let n = plan
                    .wrist
                    .solve(&target, &reference, q[3], &mut failures, &mut wrists);
                let Some(wrist) = wrists[..n]
                    .iter()
                    .position(|w| (0..3).all(|j| same(w[j].value, q[3 + j], tolerance)))
                else {
                    return Err("wrist (joints 4–6 by subproblems 2 and 1)");
                };
                // Two arms per first step (shoulder, or joint 3 when axes 1 and 2 meet).
                Ok([usize::from(arm.index[0]), usize::from(arm.index[1]), wrist])
            }
            Family::Parallel(plan) => {
                let shoulder = &plan.shoulder;
                let w = turn(&rotation, &plan.intersection_in_tool) + translation;
                let u = w - vector(&shoulder.point);
                let mut shoulders = [zero; 2];
                let count = shoulder.solve(&u, q[0], &mut shoulders).unwrap_or(0);
                let Some(first) = shoulders[..count]
                    .iter()
                    .position(|a| same(a.value, q[0], tolerance))
                else {
                    return Err("shoulder (joint 1 by subproblem 4)");
                };
                let q1 = &shoulders[first];
                let (s1, c1) = q1.sin_cos;
                let t = rotate(&shoulder.axis, c1, -s1, &turn(&rotation, &plan.tool_axis6));
                let mut fifths = [zero; 2];
                let n5 = plan.wrist.fifth(&t, &mut failures, &mut fifths);
                let Some(fifth) = fifths[..n5]
                    .iter()
                    .position(|a| same(a.value, q[4], tolerance))
                else {
                    return Err("wrist (joint 5 by subproblem 4)");
                };
                let q5 = &fifths[fifth];
                let normal1 = rotate(&shoulder.axis, c1, s1, &vector(&plan.wrist.normal));
                let m = mat_vec(&plan.tool_rotation, &(rotation.transpose() * normal1));
                let q6 = plan.wrist.sixth(&m, q5, q[5]);
                if !same(q6.value, q[5], tolerance) {
                    return Err("wrist (joint 6 by subproblem 1)");
                }
                let u1 = rotate(&shoulder.axis, c1, -s1, &u);
                let (spin, x) = plan.placed(&rotation, &u1, q1, q5, &q6);
                let mut elbows = [ElbowBranch {
                    q2: zero,
                    q3: zero,
                    sum: (1.0, 0.0),
                }; 2];
                let n = plan.elbow.solve(&x, q[1], &mut failures, &mut elbows);
                let Some(elbow) = elbows[..n].iter().position(|e| {
                    same(e.q2.value, q[1], tolerance) && same(e.q3.value, q[2], tolerance)
                }) else {
                    return Err("elbow (joints 2 and 3 by subproblems 3 and 1)");
                };
                let spin_sum = q[1] + plan.sign3 * q[2] + plan.sign4 * q[3];
                if !same(spin.value, spin_sum, tolerance) {
                    return Err("wrist (the sum of joints 2–4 by subproblem 1)");
                }
                Ok([first, elbow, fifth])
            }
        }
    }
}
