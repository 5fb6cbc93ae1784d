//! `dh jacobian ROBOT Q1 … QN [--tool] [--json]`: the geometric Jacobian, its singular values and
//! the manipulability.

use std::process::ExitCode;

use robots::registry::Robot;
use serde_json::json;

use crate::error::CliError;
use crate::output::{self, outln, AngleUnit};

/// Prints the Jacobian of `robot` at `q` (revolute values in `unit`), in the base frame or, with
/// `tool`, in the tool frame.
pub fn run(
    robot: &dyn Robot,
    q: &[f64],
    unit: AngleUnit,
    tool: bool,
    json: bool,
) -> Result<ExitCode, CliError> {
    let q = output::joints_from_unit(robot, q, unit);
    let velocity = robot.velocity(&q, tool)?;
    let frame = if tool { "tool" } else { "base" };
    let condition = match velocity.singular_values.last() {
        Some(&smallest) if smallest > 0.0 => velocity.singular_values[0] / smallest,
        _ => f64::INFINITY,
    };
    if json {
        let rows: Vec<Vec<f64>> = velocity
            .jacobian
            .row_iter()
            .map(|row| row.iter().copied().collect())
            .collect();
        output::print_json(&json!({
            "robot": robot.name(),
            "joints": q,
            "frame": frame,
            "jacobian": rows,
            "singular_values": velocity.singular_values,
            "manipulability": velocity.manipulability,
            // JSON has no infinity: a singular Jacobian's condition number is null
            "condition_number": condition.is_finite().then_some(condition),
        }));
        return Ok(ExitCode::SUCCESS);
    }
    outln!(
        "{} ({}), geometric Jacobian in the {frame} frame (rows vx vy vz wx wy wz, one column per joint):",
        robot.description().name,
        robot.name()
    );
    for (row, name) in velocity
        .jacobian
        .row_iter()
        .zip(["vx", "vy", "vz", "wx", "wy", "wz"])
    {
        let entries: Vec<String> = row.iter().map(|v| format!("{v:10.6}")).collect();
        outln!("{name}  {}", entries.join(" "));
    }
    let singular: Vec<String> = velocity
        .singular_values
        .iter()
        .map(|s| format!("{s:.6}"))
        .collect();
    outln!("singular values  {}", singular.join(" "));
    outln!("manipulability   {:.6e}", velocity.manipulability);
    outln!("condition number {condition:.6}");
    Ok(ExitCode::SUCCESS)
}
