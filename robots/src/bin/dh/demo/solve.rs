//! Solving a trajectory pose by pose the way an IK service would, with one of the strategies the
//! demo compares, measuring every answer: forward kinematics of the joints against the commanded
//! pose (end effector) and against its wrist centre, and the time of each call.
//!
//! The wrist-hold strategy commands what the task needs: away from the [oriented
//! segments](super::trajectory::ORIENTED_SEGMENTS) the gripper's position only, solved by the
//! position-only IK with the wrist held (joints 1–3 move, 4–6 stay); on them the full pose, by
//! `inverse_nearest`. The final approach (the first oriented segment after free ones: "reach in",
//! "lower and tilt") blends the orientation from the one the held wrist left, at its first pose,
//! to the planner's at its end, with the segment's own minimum-jerk progress, so that the wrist
//! turns smoothly there and the planner's orientation is met exactly at the grasp and the drop.

use std::time::{Duration, Instant};

use dh_runtime::nalgebra::{Isometry3, Point3, UnitQuaternion};
use robots::registry::{Robot, RobotError};

use super::trajectory::Waypoint;

/// How the service picks one answer per pose.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Strategy {
    /// `inverse_nearest` from the previous joints.
    Nearest,
    /// The first solution of `inverse`: what a naive IK service returns.
    First,
    /// The position only away from the oriented segments, the wrist held (see the module docs).
    WristHold,
}

impl Strategy {
    /// The name in tables, CSV columns and JSON keys.
    pub fn name(self) -> &'static str {
        match self {
            Strategy::Nearest => "nearest",
            Strategy::First => "first",
            Strategy::WristHold => "wrist-hold",
        }
    }
}

/// What the service answered at one pose, and how well.
#[derive(Debug, Clone)]
pub struct Step {
    /// The joints after the pose (the previous ones if it failed).
    pub joints: Vec<f64>,
    /// Distance of the end effector from the commanded position, metres.
    pub position_error: f64,
    /// Angle between the reached and the commanded orientation, radians (NaN where only the
    /// position was commanded).
    pub orientation_error: f64,
    /// Distance of the reached wrist centre from the commanded pose's, metres (NaN for an arm
    /// without a spherical wrist, or where only the position was commanded).
    pub wrist_error: f64,
    /// Wall-clock time of the IK call.
    pub time: Duration,
}

/// One trajectory solved with one strategy.
#[derive(Debug, Clone)]
pub struct Trace {
    /// The strategy used.
    pub strategy: Strategy,
    /// One step per waypoint.
    pub steps: Vec<Step>,
    /// The poses that got no answer: waypoint index and why.
    pub failures: Vec<(usize, String)>,
}

impl Trace {
    /// The largest of `error` over the steps (NaN-free: NaN entries are skipped).
    pub fn worst(&self, error: impl Fn(&Step) -> f64) -> f64 {
        self.steps
            .iter()
            .map(error)
            .filter(|e| !e.is_nan())
            .fold(0.0, f64::max)
    }

    /// Total |Δq| per joint from `start`, and the largest single step per joint.
    pub fn travel(&self, start: &[f64]) -> (Vec<f64>, Vec<f64>) {
        let dof = start.len();
        let mut total = vec![0.0; dof];
        let mut largest = vec![0.0f64; dof];
        let mut previous = start;
        for step in &self.steps {
            for j in 0..dof {
                let delta = (step.joints[j] - previous[j]).abs();
                total[j] += delta;
                largest[j] = largest[j].max(delta);
            }
            previous = &step.joints;
        }
        (total, largest)
    }

    /// The IK call times in microseconds, sorted.
    pub fn sorted_micros(&self) -> Vec<f64> {
        let mut t: Vec<f64> = self
            .steps
            .iter()
            .map(|s| s.time.as_secs_f64() * 1e6)
            .collect();
        t.sort_by(f64::total_cmp);
        t
    }
}

/// Solves every waypoint with `strategy`, starting from the joints `start`.
pub fn solve(
    robot: &dyn Robot,
    waypoints: &[Waypoint],
    strategy: Strategy,
    start: &[f64],
) -> Result<Trace, RobotError> {
    let mut current = start.to_vec();
    let mut answer = vec![0.0; robot.dof()];
    let mut trace = Trace {
        strategy,
        steps: Vec::with_capacity(waypoints.len()),
        failures: Vec::new(),
    };
    // One untimed solve first, so that page faults and cold caches do not count as solver time.
    if let Some(first) = waypoints.first() {
        let _ = robot.inverse_nearest(&first.pose, &current, &mut answer);
        let _ = robot.inverse(&first.pose);
        let position = Point3::from(first.pose.translation.vector);
        let _ = robot.inverse_position_nearest(&position, &current, &mut answer);
    }
    // Wrist-hold: the orientation the final approach blends from, and the planner's at its end.
    let mut blend: Option<(&str, UnitQuaternion<f64>, UnitQuaternion<f64>)> = None;
    for (i, waypoint) in waypoints.iter().enumerate() {
        let commanded = match strategy {
            Strategy::WristHold if !waypoint.oriented => None,
            Strategy::WristHold => {
                let entering = i > 0 && !waypoints[i - 1].oriented;
                if entering {
                    let end = waypoints[i..]
                        .iter()
                        .take_while(|w| w.segment == waypoint.segment)
                        .last()
                        .map_or(waypoint.pose.rotation, |w| w.pose.rotation);
                    blend = Some((waypoint.segment, robot.forward(&current)?.rotation, end));
                }
                Some(match blend {
                    Some((segment, from, to))
                        if segment == waypoint.segment && waypoint.progress < 1.0 =>
                    {
                        let rotation = from.try_slerp(&to, waypoint.progress, 1e-12).unwrap_or(to);
                        Isometry3::from_parts(waypoint.pose.translation, rotation)
                    }
                    _ => waypoint.pose,
                })
            }
            _ => Some(waypoint.pose),
        };
        let started = Instant::now();
        let result = match (strategy, &commanded) {
            (Strategy::First, Some(pose)) => robot.inverse(pose).and_then(|all| {
                let first =
                    all.first()
                        .ok_or(RobotError::Ik(dh_runtime::IkError::Unreachable {
                            distance: 0.0,
                        }))?;
                answer.copy_from_slice(first);
                Ok(())
            }),
            (_, Some(pose)) => robot.inverse_nearest(pose, &current, &mut answer),
            (_, None) => robot.inverse_position_nearest(
                &Point3::from(waypoint.pose.translation.vector),
                &current,
                &mut answer,
            ),
        };
        let time = started.elapsed();
        match result {
            Ok(()) => current.copy_from_slice(&answer),
            Err(e) => trace
                .failures
                .push((i, format!("pose {i} ({}): {e}", waypoint.segment))),
        }
        let reached = robot.forward(&current)?;
        let (position_error, orientation_error, wrist_error) = match &commanded {
            Some(pose) => {
                let (position, orientation) = dh_runtime::pose::pose_error(&reached, pose);
                let wrist = match (robot.wrist_centre(&reached), robot.wrist_centre(pose)) {
                    (Some(reached), Some(wanted)) => (reached - wanted).norm(),
                    _ => f64::NAN,
                };
                (position, orientation, wrist)
            }
            None => (
                (reached.translation.vector - waypoint.pose.translation.vector).norm(),
                f64::NAN,
                f64::NAN,
            ),
        };
        trace.steps.push(Step {
            joints: current.clone(),
            position_error,
            orientation_error,
            wrist_error,
            time,
        });
    }
    Ok(trace)
}
