//! `dh demo`: the write-up's KR210 pick-and-place (Figure 5, stages A–D), reproduced and measured.
//!
//! Every pose of the planner's trajectory is solved with `inverse_nearest` from the previous joints,
//! checked by forward kinematics (end effector and wrist centre), timed, and compared with the naive
//! service that takes the first solution of each pose — the write-up's observation that "all joints
//! (including wrist joints) were exercised throughout the trajectory".

use std::fmt::Write as _;
use std::path::Path;
use std::process::ExitCode;
use std::time::{Duration, Instant};

use dh_runtime::nalgebra::{Point3, Vector3};
use robots::registry::{self, Robot};

use crate::error::CliError;
use crate::output::{self, out, outln};
use crate::plot::{self, ArmSnapshot, JointPanel};
use crate::trajectory::{self, Stage, Waypoint};

/// What the demo measured at one pose.
struct Step {
    nearest: Vec<f64>,
    first: Vec<f64>,
    position_error: f64,
    orientation_error: f64,
    wrist_error: f64,
    nearest_time: Duration,
    all_time: Duration,
}

/// Runs the demo and writes its files into `out`.
pub fn run(out: &Path) -> Result<ExitCode, CliError> {
    let robot = registry::find("kr210")?;
    let robot = robot.as_ref();
    let waypoints = trajectory::pick_and_place();
    let dof = robot.dof();

    let mut steps = Vec::with_capacity(waypoints.len());
    let mut failures = Vec::new();
    let mut current = vec![0.0; dof];
    let mut first_previous = vec![0.0; dof];
    let mut solution = vec![0.0; dof];
    // One untimed solve first, so that page faults and cold caches do not count as solver time.
    if let Some(first) = waypoints.first() {
        let _ = robot.inverse_nearest(&first.pose, &current, &mut solution);
        let _ = robot.inverse(&first.pose);
    }
    for (i, waypoint) in waypoints.iter().enumerate() {
        let start = Instant::now();
        let nearest = robot.inverse_nearest(&waypoint.pose, &current, &mut solution);
        let nearest_time = start.elapsed();
        let start = Instant::now();
        let all = robot.inverse(&waypoint.pose);
        let all_time = start.elapsed();
        match nearest {
            Ok(()) => current.copy_from_slice(&solution),
            Err(e) => failures.push(format!("pose {i} ({}): {e}", waypoint.segment)),
        }
        match all {
            Ok(all) if !all.is_empty() => first_previous.clone_from(&all[0]),
            Ok(_) => failures.push(format!("pose {i}: no solution")),
            Err(e) => failures.push(format!("pose {i} (all solutions): {e}")),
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
        steps.push(Step {
            nearest: current.clone(),
            first: first_previous.clone(),
            position_error,
            orientation_error,
            wrist_error,
            nearest_time,
            all_time,
        });
    }

    std::fs::create_dir_all(out).map_err(|e| CliError::io(out, e))?;
    let csv_path = out.join("trajectory.csv");
    let joints_path = out.join("joints.svg");
    let arm_path = out.join("arm.svg");
    std::fs::write(&csv_path, trajectory_csv(robot, &waypoints, &steps))
        .map_err(|e| CliError::io(&csv_path, e))?;
    draw_joints(robot, &waypoints, &steps, &joints_path)?;
    draw_arm(robot, &waypoints, &steps, &arm_path)?;

    out!("{}", summary(robot, &waypoints, &steps));
    outln!(
        "wrote {}, {} and {}",
        csv_path.display(),
        joints_path.display(),
        arm_path.display()
    );
    if !failures.is_empty() {
        for f in &failures {
            eprintln!("{f}");
        }
        return Err(CliError::Failed(format!(
            "{} of {} poses failed",
            failures.len(),
            waypoints.len()
        )));
    }
    Ok(ExitCode::SUCCESS)
}

/// Total |Δq| per joint, starting from the arm's start configuration (all zero).
fn travel(solutions: impl Iterator<Item = Vec<f64>>, dof: usize) -> (Vec<f64>, Vec<f64>) {
    let mut total = vec![0.0; dof];
    let mut largest_step = vec![0.0f64; dof];
    let mut previous = vec![0.0; dof];
    for q in solutions {
        for j in 0..dof {
            let step = (q[j] - previous[j]).abs();
            total[j] += step;
            largest_step[j] = largest_step[j].max(step);
        }
        previous = q;
    }
    (total, largest_step)
}

fn summary(robot: &dyn Robot, waypoints: &[Waypoint], steps: &[Step]) -> String {
    let dof = robot.dof();
    let mut text = String::new();
    let _ = writeln!(
        text,
        "{}: pick and place, {} poses over {:.2} s, each solved with \
         inverse_nearest from the previous joints",
        robot.description().name,
        waypoints.len(),
        waypoints.last().map_or(0.0, |w| w.time)
    );
    let _ = writeln!(
        text,
        "\nstage  poses  end-effector error (m, rad)  wrist-centre error (m)"
    );
    for stage in [Stage::A, Stage::B, Stage::C, Stage::D] {
        let of_stage: Vec<&Step> = waypoints
            .iter()
            .zip(steps)
            .filter(|(w, _)| w.stage == stage)
            .map(|(_, s)| s)
            .collect();
        let worst = |f: fn(&Step) -> f64| of_stage.iter().map(|s| f(s)).fold(0.0, f64::max);
        let _ = writeln!(
            text,
            "{:<2} {:<19} {:>5}  {:>9} {:>9}            {:>9}",
            stage.label(),
            stage.caption(),
            of_stage.len(),
            output::sci(worst(|s| s.position_error)),
            output::sci(worst(|s| s.orientation_error)),
            output::sci(worst(|s| s.wrist_error)),
        );
    }
    let worst = |f: fn(&Step) -> f64| steps.iter().map(f).fold(0.0, f64::max);
    let _ = writeln!(
        text,
        "worst: end effector {} m, {} rad; wrist centre {} m",
        output::sci(worst(|s| s.position_error)),
        output::sci(worst(|s| s.orientation_error)),
        output::sci(worst(|s| s.wrist_error)),
    );

    let micros = |f: fn(&Step) -> Duration| {
        let mut t: Vec<f64> = steps.iter().map(|s| f(s).as_secs_f64() * 1e6).collect();
        t.sort_by(f64::total_cmp);
        let mean = t.iter().sum::<f64>() / t.len().max(1) as f64;
        let median = t.get(t.len() / 2).copied().unwrap_or(0.0);
        let max = t.last().copied().unwrap_or(0.0);
        format!("mean {mean:.2} µs, median {median:.2} µs, max {max:.2} µs")
    };
    let _ = writeln!(
        text,
        "\ntime per pose: inverse_nearest {}\n               inverse (all solutions) {}",
        micros(|s| s.nearest_time),
        micros(|s| s.all_time)
    );

    let (nearest, nearest_step) = travel(steps.iter().map(|s| s.nearest.clone()), dof);
    let (first, first_step) = travel(steps.iter().map(|s| s.first.clone()), dof);
    let _ = writeln!(
        text,
        "\njoint travel from the start configuration (rad): nearest vs the first solution of each pose"
    );
    let _ = writeln!(
        text,
        "{:<10} {:>10} {:>12} {:>8}   largest step: {:>8} {:>8}",
        "joint", "nearest", "first", "ratio", "nearest", "first"
    );
    for (j, name) in robot.joint_names().iter().enumerate() {
        let _ = writeln!(
            text,
            "{:<10} {:>10.3} {:>12.3} {:>8}                 {:>8.3} {:>8.3}",
            name,
            nearest[j],
            first[j],
            ratio(first[j], nearest[j]),
            nearest_step[j],
            first_step[j]
        );
    }
    let sum = |v: &[f64], range: std::ops::Range<usize>| v[range].iter().sum::<f64>();
    let (n_all, f_all) = (sum(&nearest, 0..dof), sum(&first, 0..dof));
    let _ = writeln!(
        text,
        "{:<10} {:>10.3} {:>12.3} {:>8}",
        "all",
        n_all,
        f_all,
        ratio(f_all, n_all)
    );
    if dof == 6 {
        let (n_wrist, f_wrist) = (sum(&nearest, 3..6), sum(&first, 3..6));
        let _ = writeln!(
            text,
            "{:<10} {:>10.3} {:>12.3} {:>8}",
            "wrist 4-6",
            n_wrist,
            f_wrist,
            ratio(f_wrist, n_wrist)
        );
    }
    let switches = steps
        .windows(2)
        .filter(|w| {
            w[0].first
                .iter()
                .zip(&w[1].first)
                .any(|(a, b)| (a - b).abs() > BRANCH_JUMP)
        })
        .count();
    let _ = writeln!(
        text,
        "the first solution jumps by more than {BRANCH_JUMP} rad between consecutive poses {switches} \
         times"
    );
    if let Some((k, step)) = largest_step(steps) {
        let _ = writeln!(
            text,
            "inverse_nearest's largest step is {step:.3} rad, at pose {k} ({}): {}",
            waypoints[k].segment,
            if steps[k - 1]
                .nearest
                .get(4)
                .is_some_and(|q5| q5.sin().abs() < 1e-3)
            {
                "leaving the wrist singularity (q5 = 0) the previous pose sat on, where only \
                 q4 + q6 is determined, so q4 and q6 must turn to the direction the wrist bends in"
            } else {
                "a fast part of the path"
            }
        );
    }
    text
}

/// The pose (index ≥ 1) where inverse_nearest moved one joint furthest, and that step.
fn largest_step(steps: &[Step]) -> Option<(usize, f64)> {
    (1..steps.len())
        .map(|k| {
            let step = steps[k]
                .nearest
                .iter()
                .zip(&steps[k - 1].nearest)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            (k, step)
        })
        .max_by(|a, b| a.1.total_cmp(&b.1))
}

/// A joint step (radians) no planner at 100 Hz would ask for: a change of branch.
const BRANCH_JUMP: f64 = 0.5;

fn ratio(a: f64, b: f64) -> String {
    if b > 1e-12 {
        format!("{:.1}x", a / b)
    } else {
        "-".into()
    }
}

fn trajectory_csv(robot: &dyn Robot, waypoints: &[Waypoint], steps: &[Step]) -> String {
    let names = robot.joint_names();
    let mut csv = String::from("step,time,stage,segment,x,y,z,qx,qy,qz,qw");
    for name in &names {
        let _ = write!(csv, ",{name}");
    }
    csv.push_str(",position_error,orientation_error,wrist_centre_error");
    for name in &names {
        let _ = write!(csv, ",first_{name}");
    }
    csv.push('\n');
    for (i, (w, s)) in waypoints.iter().zip(steps).enumerate() {
        let p = w.pose.translation.vector;
        let q = w.pose.rotation.coords;
        let _ = write!(csv, "{i},{:.2},{},{}", w.time, w.stage.label(), w.segment);
        for v in [p.x, p.y, p.z, q.x, q.y, q.z, q.w] {
            let _ = write!(csv, ",{}", output::csv_number(v));
        }
        for v in &s.nearest {
            let _ = write!(csv, ",{}", output::csv_number(*v));
        }
        let _ = write!(
            csv,
            ",{:e},{:e},{:e}",
            s.position_error, s.orientation_error, s.wrist_error
        );
        for v in &s.first {
            let _ = write!(csv, ",{}", output::csv_number(*v));
        }
        csv.push('\n');
    }
    csv
}

fn draw_joints(
    robot: &dyn Robot,
    waypoints: &[Waypoint],
    steps: &[Step],
    path: &Path,
) -> Result<(), CliError> {
    let times: Vec<f64> = waypoints.iter().map(|w| w.time).collect();
    let mut stages: Vec<(f64, &str)> = Vec::new();
    for w in waypoints {
        if stages
            .last()
            .is_none_or(|(_, label)| *label != w.stage.label())
        {
            stages.push((w.time, w.stage.label()));
        }
    }
    let nearest: Vec<Vec<f64>> = steps.iter().map(|s| s.nearest.clone()).collect();
    let first: Vec<Vec<f64>> = steps.iter().map(|s| s.first.clone()).collect();
    plot::joints_svg(
        path,
        &robot.joint_names(),
        &times,
        &stages,
        &[
            JointPanel {
                title: "KR210 pick and place: inverse_nearest from the previous joints",
                joints: &nearest,
            },
            JointPanel {
                title: "the same poses, first solution of each (what a naive IK service returns)",
                joints: &first,
            },
        ],
    )
}

fn draw_arm(
    robot: &dyn Robot,
    waypoints: &[Waypoint],
    steps: &[Step],
    path: &Path,
) -> Result<(), CliError> {
    let mut snapshots = Vec::new();
    for (stage, index) in trajectory::snapshots(waypoints) {
        let frames = robot.frames(&steps[index].nearest)?;
        snapshots.push(ArmSnapshot {
            label: format!("{} {}", stage.label(), stage.caption()),
            points: frames
                .iter()
                .map(|f| Point3::from(f.translation.vector))
                .collect(),
        });
    }
    let end_effector: Vec<Point3<f64>> = waypoints
        .iter()
        .map(|w| Point3::from(w.pose.translation.vector))
        .collect();
    let shelf = Point3::from(Vector3::from(trajectory::SHELF_SLOT));
    let bin = Point3::from(Vector3::from(trajectory::DROP));
    plot::arm_svg(
        path,
        &snapshots,
        &end_effector,
        &[("shelf slot", shelf), ("drop over the bin", bin)],
    )
}
