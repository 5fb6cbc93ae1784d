//! Solving a trajectory pose by pose the way an IK service would, with one of the strategies the
//! demo compares, measuring every answer: forward kinematics of the joints against the requested
//! pose (end effector) and against its wrist centre, and the time of each call.

use std::time::{Duration, Instant};

use robots::registry::{Robot, RobotError};

use super::trajectory::Waypoint;

/// How the service picks one answer per pose.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Strategy {
    /// `inverse_nearest` from the previous joints.
    Nearest,
    /// The first solution of `inverse`: what a naive IK service returns.
    First,
}

impl Strategy {
    /// The name in tables, CSV columns and JSON keys.
    pub fn name(self) -> &'static str {
        match self {
            Strategy::Nearest => "nearest",
            Strategy::First => "first",
        }
    }
}

/// What the service answered at one pose, and how well.
#[derive(Debug, Clone)]
pub struct Step {
    /// The joints after the pose (the previous ones if it failed).
    pub joints: Vec<f64>,
    /// Distance of the end effector from the requested position, metres.
    pub position_error: f64,
    /// Angle between the reached and the requested orientation, radians.
    pub orientation_error: f64,
    /// Distance of the reached wrist centre from the requested pose's, metres (NaN for an arm
    /// without a spherical wrist).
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
    }
    for (i, waypoint) in waypoints.iter().enumerate() {
        let started = Instant::now();
        let result = match strategy {
            Strategy::Nearest => robot.inverse_nearest(&waypoint.pose, &current, &mut answer),
            Strategy::First => robot.inverse(&waypoint.pose).and_then(|all| {
                let first =
                    all.first()
                        .ok_or(RobotError::Ik(dh_runtime::IkError::Unreachable {
                            distance: 0.0,
                        }))?;
                answer.copy_from_slice(first);
                Ok(())
            }),
        };
        let time = started.elapsed();
        match result {
            Ok(()) => current.copy_from_slice(&answer),
            Err(e) => trace
                .failures
                .push((i, format!("pose {i} ({}): {e}", waypoint.segment))),
        }
        let (position_error, orientation_error) =
            dh_runtime::pose::pose_error(&robot.forward(&current)?, &waypoint.pose);
        let wrist_error = match (
            robot.wrist_centre_at(&current)?,
            robot.wrist_centre(&waypoint.pose),
        ) {
            (Some(reached), Some(wanted)) => (reached - wanted).norm(),
            _ => f64::NAN,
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
