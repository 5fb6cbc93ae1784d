//! `dh demo`: the write-up's KR210 pick-and-place (Figure 5, stages A–D), reproduced and measured.
//!
//! Every pose of the planner's trajectory is solved with `inverse_nearest` from the previous joints,
//! checked by forward kinematics (end effector and wrist centre), timed, and compared with the naive
//! service that takes the first solution of each pose — the write-up's observation that "all joints
//! (including wrist joints) were exercised throughout the trajectory".

//! `dh demo` with one run: the write-up's pick and place (Figure 5, stages A–D) for the shelf's
//! middle slot, reproduced and measured pose by pose.
//!
//! Every pose of the planner's trajectory is solved with `inverse_nearest` from the previous joints,
//! checked by forward kinematics (end effector and wrist centre), timed, and compared with the naive
//! service that takes the first solution of each pose — the write-up's observation that "all joints
//! (including wrist joints) were exercised throughout the trajectory".

use std::fmt::Write as _;
use std::path::Path;
use std::process::ExitCode;

use dh_runtime::nalgebra::{Point3, Vector3};
use robots::registry::Robot;

use super::solve::{self, Strategy, Trace};
use super::trajectory::{self, Stage, Waypoint};
use super::Wrist;
use crate::error::CliError;
use crate::output::{self, out, outln};
use crate::plot::{self, ArmSnapshot, JointPanel};

/// Runs the demo for the target at `slot` and writes its files into `out`.
pub fn run(
    robot: &dyn Robot,
    slot: [f64; 3],
    out: &Path,
    wrist: Wrist,
) -> Result<ExitCode, CliError> {
    let waypoints = trajectory::pick_and_place(slot);
    let start = vec![0.0; robot.dof()];
    let nearest = solve::solve(robot, &waypoints, Strategy::Nearest, &start)?;
    let first = solve::solve(robot, &waypoints, Strategy::First, &start)?;
    let hold = match wrist {
        Wrist::Hold => Some(solve::solve(
            robot,
            &waypoints,
            Strategy::WristHold,
            &start,
        )?),
        Wrist::Follow => None,
    };

    std::fs::create_dir_all(out).map_err(|e| CliError::io(out, e))?;
    let csv_path = out.join("trajectory.csv");
    let joints_path = out.join("joints.svg");
    let arm_path = out.join("arm.svg");
    std::fs::write(
        &csv_path,
        trajectory_csv(robot, &waypoints, &nearest, &first, hold.as_ref()),
    )
    .map_err(|e| CliError::io(&csv_path, e))?;
    draw_joints(
        robot,
        &waypoints,
        &nearest,
        &first,
        hold.as_ref(),
        &joints_path,
    )?;
    draw_arm(robot, &waypoints, &nearest, slot, &arm_path)?;

    out!(
        "{}",
        summary(robot, &waypoints, &nearest, &first, hold.as_ref())
    );
    outln!(
        "wrote {}, {} and {}",
        csv_path.display(),
        joints_path.display(),
        arm_path.display()
    );
    let failures: Vec<&String> = nearest
        .failures
        .iter()
        .chain(&first.failures)
        .chain(hold.iter().flat_map(|h| &h.failures))
        .map(|(_, why)| why)
        .collect();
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

fn summary(
    robot: &dyn Robot,
    waypoints: &[Waypoint],
    nearest: &Trace,
    first: &Trace,
    hold: Option<&Trace>,
) -> String {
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
        let of_stage: Vec<&solve::Step> = waypoints
            .iter()
            .zip(&nearest.steps)
            .filter(|(w, _)| w.stage == stage)
            .map(|(_, s)| s)
            .collect();
        let worst = |f: fn(&solve::Step) -> f64| of_stage.iter().map(|s| f(s)).fold(0.0, f64::max);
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
    let _ = writeln!(
        text,
        "worst: end effector {} m, {} rad; wrist centre {} m",
        output::sci(nearest.worst(|s| s.position_error)),
        output::sci(nearest.worst(|s| s.orientation_error)),
        output::sci(nearest.worst(|s| s.wrist_error)),
    );

    let micros = |trace: &Trace| {
        let t = trace.sorted_micros();
        let mean = t.iter().sum::<f64>() / t.len().max(1) as f64;
        let median = t.get(t.len() / 2).copied().unwrap_or(0.0);
        let max = t.last().copied().unwrap_or(0.0);
        format!("mean {mean:.2} µs, median {median:.2} µs, max {max:.2} µs")
    };
    let _ = writeln!(
        text,
        "\ntime per pose: inverse_nearest {}\n               inverse (all solutions) {}",
        micros(nearest),
        micros(first)
    );

    let start = vec![0.0; dof];
    let (nearest_travel, nearest_step) = nearest.travel(&start);
    let (first_travel, first_step) = first.travel(&start);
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
            nearest_travel[j],
            first_travel[j],
            ratio(first_travel[j], nearest_travel[j]),
            nearest_step[j],
            first_step[j]
        );
    }
    let sum = |v: &[f64], range: std::ops::Range<usize>| v[range].iter().sum::<f64>();
    let (n_all, f_all) = (sum(&nearest_travel, 0..dof), sum(&first_travel, 0..dof));
    let _ = writeln!(
        text,
        "{:<10} {:>10.3} {:>12.3} {:>8}",
        "all",
        n_all,
        f_all,
        ratio(f_all, n_all)
    );
    if dof == 6 {
        let (n_wrist, f_wrist) = (sum(&nearest_travel, 3..6), sum(&first_travel, 3..6));
        let _ = writeln!(
            text,
            "{:<10} {:>10.3} {:>12.3} {:>8}",
            "wrist 4-6",
            n_wrist,
            f_wrist,
            ratio(f_wrist, n_wrist)
        );
    }
    let switches = first
        .steps
        .windows(2)
        .filter(|w| {
            w[0].joints
                .iter()
                .zip(&w[1].joints)
                .any(|(a, b)| (a - b).abs() > BRANCH_JUMP)
        })
        .count();
    let _ = writeln!(
        text,
        "the first solution jumps by more than {BRANCH_JUMP} rad between consecutive poses {switches} \
         times"
    );
    if let Some((k, step)) = largest_step(nearest) {
        let _ = writeln!(
            text,
            "inverse_nearest's largest step is {step:.3} rad, at pose {k} ({}): {}",
            waypoints[k].segment,
            if nearest.steps[k - 1]
                .joints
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
    if let Some(hold) = hold {
        three_way(&mut text, robot, waypoints, nearest, first, hold);
    }
    text
}

/// The travel table of the three strategies and the wrist-hold goals.
fn three_way(
    text: &mut String,
    robot: &dyn Robot,
    waypoints: &[Waypoint],
    nearest: &Trace,
    first: &Trace,
    hold: &Trace,
) {
    let dof = robot.dof();
    let start = vec![0.0; dof];
    let travel = [first, nearest, hold].map(|t| t.travel(&start).0);
    let _ = writeln!(
        text,
        "\njoint travel (rad): the first solution, inverse_nearest, and wrist-hold (position only \
         between the grasp and the drop, the wrist held)"
    );
    let _ = writeln!(
        text,
        "{:<10} {:>10} {:>10} {:>11} {:>18}",
        "joint", "first", "nearest", "wrist-hold", "wrist-hold/nearest"
    );
    let mut row = |label: &str, pick: &dyn Fn(&[f64]) -> f64| {
        let [f, n, h] = [&travel[0], &travel[1], &travel[2]].map(|t| pick(t));
        let _ = writeln!(
            text,
            "{label:<10} {f:>10.3} {n:>10.3} {h:>11.3} {:>18}",
            ratio(h, n)
        );
    };
    for (j, name) in robot.joint_names().iter().enumerate() {
        row(name, &|t| t[j]);
    }
    row("all", &|t| t.iter().sum());
    if dof == 6 {
        row("wrist 4-6", &|t| t[3..6].iter().sum());
    }
    let [_, (_, grasp), _, (_, drop)] = trajectory::snapshots(waypoints);
    let _ = writeln!(
        text,
        "wrist-hold: gripper within {} m of its commanded path; orientation error at the grasp {} \
         rad, at the drop {} rad",
        output::sci(hold.worst(|s| s.position_error)),
        output::sci(hold.steps[grasp].orientation_error),
        output::sci(hold.steps[drop].orientation_error)
    );
}

/// The pose (index ≥ 1) where the trace moved one joint furthest, and that step.
fn largest_step(trace: &Trace) -> Option<(usize, f64)> {
    let steps = &trace.steps;
    (1..steps.len())
        .map(|k| {
            let step = steps[k]
                .joints
                .iter()
                .zip(&steps[k - 1].joints)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max);
            (k, step)
        })
        .max_by(|a, b| a.1.total_cmp(&b.1))
}

/// A joint step (radians) no planner at 100 Hz would ask for: a change of branch.
const BRANCH_JUMP: f64 = 0.5;

/// `a / b` as `2.9x`, or `-` when `b` is zero.
pub fn ratio(a: f64, b: f64) -> String {
    if b > 1e-12 {
        format!("{:.1}x", a / b)
    } else {
        "-".into()
    }
}

fn trajectory_csv(
    robot: &dyn Robot,
    waypoints: &[Waypoint],
    nearest: &Trace,
    first: &Trace,
    hold: Option<&Trace>,
) -> String {
    let names = robot.joint_names();
    let mut table = output::CsvTable::new();
    let mut header: Vec<String> = [
        "step", "time", "stage", "segment", "x", "y", "z", "qx", "qy", "qz", "qw",
    ]
    .map(String::from)
    .to_vec();
    header.extend(names.iter().map(|name| name.to_string()));
    header.extend(["position_error", "orientation_error", "wrist_centre_error"].map(String::from));
    header.extend(names.iter().map(|name| format!("first_{name}")));
    if hold.is_some() {
        header.extend(names.iter().map(|name| format!("wrist_hold_{name}")));
    }
    table.row(&header);
    for (i, ((w, s), f)) in waypoints
        .iter()
        .zip(&nearest.steps)
        .zip(&first.steps)
        .enumerate()
    {
        let p = w.pose.translation.vector;
        let q = w.pose.rotation.coords;
        let mut row = vec![
            i.to_string(),
            format!("{:.2}", w.time),
            w.stage.label().to_string(),
            w.segment.to_string(),
        ];
        row.extend([p.x, p.y, p.z, q.x, q.y, q.z, q.w].map(output::csv_number));
        row.extend(s.joints.iter().map(|v| output::csv_number(*v)));
        row.extend(
            [s.position_error, s.orientation_error, s.wrist_error].map(|e| format!("{e:e}")),
        );
        row.extend(f.joints.iter().map(|v| output::csv_number(*v)));
        if let Some(hold) = hold {
            row.extend(hold.steps[i].joints.iter().map(|v| output::csv_number(*v)));
        }
        table.row(&row);
    }
    table.into_string()
}

fn draw_joints(
    robot: &dyn Robot,
    waypoints: &[Waypoint],
    nearest: &Trace,
    first: &Trace,
    hold: Option<&Trace>,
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
    let joints =
        |trace: &Trace| -> Vec<Vec<f64>> { trace.steps.iter().map(|s| s.joints.clone()).collect() };
    let (nearest, first) = (joints(nearest), joints(first));
    let held = hold.map(joints);
    let mut panels = vec![
        JointPanel {
            title: "KR210 pick and place: inverse_nearest from the previous joints",
            joints: &nearest,
        },
        JointPanel {
            title: "the same poses, first solution of each (what a naive IK service returns)",
            joints: &first,
        },
    ];
    if let Some(held) = &held {
        panels.push(JointPanel {
            title: "wrist-hold: the position only between the grasp and the drop, the wrist held",
            joints: held,
        });
    }
    plot::joints_svg(path, &robot.joint_names(), &times, &stages, &panels)
}

fn draw_arm(
    robot: &dyn Robot,
    waypoints: &[Waypoint],
    nearest: &Trace,
    slot: [f64; 3],
    path: &Path,
) -> Result<(), CliError> {
    let mut snapshots = Vec::new();
    for (stage, index) in trajectory::snapshots(waypoints) {
        let frames = robot.frames(&nearest.steps[index].joints)?;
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
    let shelf = Point3::from(Vector3::from(slot));
    let bin = Point3::from(Vector3::from(trajectory::DROP));
    plot::arm_svg(
        path,
        &snapshots,
        &end_effector,
        &[("shelf slot", shelf), ("drop over the bin", bin)],
    )
}
