//! `dh ik ROBOT --pose … | --rpy …`: every inverse-kinematics solution of one pose.

use std::process::ExitCode;

use dh_runtime::nalgebra::Isometry3;
use dh_runtime::pose::{from_position_quaternion, from_position_rpy};
use robots::registry::{self, Robot};
use serde_json::{json, Value};

use crate::error::CliError;
use crate::output::{self, outln, AngleUnit};

/// How the pose was given on the command line (clap has checked the counts).
pub enum PoseRequest {
    /// x, y, z, qx, qy, qz, qw.
    Quaternion(Vec<f64>),
    /// x, y, z, roll, pitch, yaw.
    Rpy(Vec<f64>),
}

impl PoseRequest {
    fn pose(&self, unit: AngleUnit) -> Result<Isometry3<f64>, CliError> {
        let pose = match self {
            PoseRequest::Quaternion(v) if v.len() == 7 => {
                from_position_quaternion(v[0], v[1], v[2], v[3], v[4], v[5], v[6])
            }
            PoseRequest::Rpy(v) if v.len() == 6 => from_position_rpy(
                v[0],
                v[1],
                v[2],
                unit.to_radians(v[3]),
                unit.to_radians(v[4]),
                unit.to_radians(v[5]),
            ),
            _ => {
                return Err(CliError::Usage(
                    "--pose takes 7 values (x y z qx qy qz qw), --rpy 6 (x y z roll pitch yaw)"
                        .into(),
                ))
            }
        };
        pose.map_err(CliError::Pose)
    }
}

/// Which solutions to list.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Which {
    /// Every solution within the limits, 2π-equivalents included.
    Every,
    /// One per configuration branch, each joint nearest 0 within its limits.
    Branches,
    /// Every solution with a redundant arm's free parameter at this value (in the angle unit).
    At(f64),
}

/// One solution with what is printed about it.
struct Row {
    q: Vec<f64>,
    branch: Option<registry::Branch>,
    position_error: f64,
    orientation_error: f64,
}

fn row(robot: &dyn Robot, q: Vec<f64>, pose: &Isometry3<f64>) -> Result<Row, CliError> {
    let (position_error, orientation_error) =
        dh_runtime::pose::pose_error(&robot.forward(&q)?, pose);
    Ok(Row {
        branch: robot.branch(&q)?,
        q,
        position_error,
        orientation_error,
    })
}

/// Prints every solution of the requested pose, and the one nearest to `nearest` if given.
pub fn run(
    robot: &dyn Robot,
    request: &PoseRequest,
    nearest: Option<&[f64]>,
    which: Which,
    unit: AngleUnit,
    json: bool,
) -> Result<ExitCode, CliError> {
    let pose = request.pose(unit)?;
    // The free parameter the solutions are at, for a redundant arm.
    let free = robot.redundancy().map(|r| match which {
        Which::At(value) => (r.joint, unit.to_radians(value)),
        _ => (r.joint, r.reference),
    });
    let solutions = match which {
        Which::Every => robot.inverse(&pose)?,
        Which::Branches => robot.inverse_branches(&pose)?,
        Which::At(value) => robot.inverse_at(&pose, unit.to_radians(value))?,
    };
    let rows = solutions
        .into_iter()
        .map(|q| row(robot, q, &pose))
        .collect::<Result<Vec<_>, _>>()?;
    let nearest = match nearest {
        Some(current) => {
            let current = output::joints_from_unit(robot, current, unit);
            let mut q = vec![0.0; robot.dof()];
            robot.inverse_nearest(&pose, &current, &mut q)?;
            Some(row(robot, q, &pose)?)
        }
        None => None,
    };
    if json {
        print_json(robot, &rows, nearest.as_ref(), free);
    } else {
        print_table(robot, &rows, nearest.as_ref(), unit, free);
    }
    Ok(ExitCode::SUCCESS)
}

fn print_table(
    robot: &dyn Robot,
    rows: &[Row],
    nearest: Option<&Row>,
    unit: AngleUnit,
    free: Option<(Option<usize>, f64)>,
) {
    outln!(
        "{} ({}): {} solution{} within the joint limits (joint values in {})",
        robot.description().name,
        robot.name(),
        rows.len(),
        if rows.len() == 1 { "" } else { "s" },
        unit.label()
    );
    outln!("IK: {}", robot.backends().inverse);
    if let Some(reason) = robot.ik_fallback() {
        outln!("(the file asks for `ik: closed`, but {reason})");
    }
    if let Some(plan) = robot.plan() {
        outln!("closed form: {}", plan.family_name());
    }
    if let Some((joint, value)) = free {
        let shown = unit.in_unit(value);
        let parameter = match joint {
            Some(joint) => format!("joint {} (`{}`)", joint + 1, robot.joint_names()[joint]),
            None => "the arm angle (the elbow's turn about the shoulder-wrist line from the \
                     plane of the solution with joint 3 at 0)"
                .to_string(),
        };
        outln!(
            "free parameter: {parameter} at {} {}{}",
            output::clean(shown),
            unit.label(),
            if nearest.is_some() {
                " (--nearest searches the whole family)"
            } else {
                ""
            }
        );
    }
    let mut header = format!("{:>3}", "#");
    for name in robot.joint_names() {
        header.push_str(&format!(" {name:>10}"));
    }
    header.push_str("  shoulder elbow wrist     pos err   rot err");
    outln!("{header}");
    let line = |label: String, r: &Row| {
        let mut text = format!("{label:>3}");
        for v in output::joints_to_unit(robot, &r.q, unit) {
            text.push_str(&format!(" {:>10.5}", output::clean(v)));
        }
        match r.branch {
            Some(b) => text.push_str(&format!(
                "  {:<8} {:<5} {:<7}",
                b.shoulder(),
                b.elbow(),
                b.wrist()
            )),
            None => text.push_str(&format!("  {:<22}", "-")),
        }
        text.push_str(&format!(
            " {:>9} {:>9}",
            output::sci(r.position_error),
            output::sci(r.orientation_error)
        ));
        text
    };
    for (i, r) in rows.iter().enumerate() {
        let mark = if nearest.is_some_and(|n| n.q == r.q) {
            "*"
        } else {
            ""
        };
        outln!("{}", line(format!("{}{mark}", i + 1), r));
    }
    if let Some(n) = nearest {
        outln!("nearest to the given joints:");
        outln!("{}", line("->".into(), n));
    }
}

fn row_json(r: &Row) -> Value {
    json!({
        "joints": r.q,
        "branch": r.branch.map(|b| json!({
            "shoulder": b.shoulder(),
            "elbow": b.elbow(),
            "wrist": b.wrist(),
        })),
        "position_error": r.position_error,
        "orientation_error": r.orientation_error,
    })
}

fn print_json(
    robot: &dyn Robot,
    rows: &[Row],
    nearest: Option<&Row>,
    free: Option<(Option<usize>, f64)>,
) {
    output::print_json(&json!({
        "robot": robot.name(),
        "ik": robot.backends().inverse,
        "free": free.map(|(joint, value)| match joint {
            Some(joint) => json!({ "joint": joint + 1, "value": value }),
            None => json!({ "arm_angle": true, "value": value }),
        }),
        "solutions": rows.iter().map(row_json).collect::<Vec<_>>(),
        "nearest": nearest.map(row_json),
    }));
}
