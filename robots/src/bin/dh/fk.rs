//! `dh fk ROBOT Q1 … QN`: forward kinematics.

use std::process::ExitCode;

use robots::registry::Robot;
use serde_json::json;

use crate::error::CliError;
use crate::output::{self, out, outln, AngleUnit};

/// Prints the tool pose of `robot` at `q` (revolute values in `unit`).
pub fn run(
    robot: &dyn Robot,
    q: &[f64],
    unit: AngleUnit,
    json: bool,
) -> Result<ExitCode, CliError> {
    let q = output::joints_from_unit(robot, q, unit);
    let pose = robot.forward(&q)?;
    for (i, (joint, &v)) in robot.description().joints.iter().zip(&q).enumerate() {
        if let Some(l) = joint.limits.filter(|l| !l.contains(v, 0.0)) {
            eprintln!(
                "note: joint {} (`{}`) = {v} is outside its limits [{}, {}]",
                i + 1,
                joint.name,
                l.lower,
                l.upper
            );
        }
    }
    if json {
        output::print_json(&json!({
            "robot": robot.name(),
            "joints": q,
            "pose": output::pose_json(&pose),
            "forward": robot.backends().forward,
        }));
    } else {
        outln!(
            "{} ({}), tool pose:",
            robot.description().name,
            robot.name()
        );
        if robot.generated_source().is_none() {
            outln!("FK: {}", robot.backends().forward);
        }
        out!("{}", output::pose_text(&pose, unit));
    }
    Ok(ExitCode::SUCCESS)
}
