//! `dh solve ROBOT POSES.csv`: the IK-service job over a file, pose after pose, each solution the one
//! nearest to the previous.

use std::path::Path;
use std::process::ExitCode;
use std::time::Instant;

use dh_runtime::pose::from_position_quaternion;
use indicatif::{ProgressBar, ProgressStyle};
use robots::registry::Robot;

use crate::error::CliError;
use crate::output::{self, out};
use crate::poses;

/// Files with at least this many poses get a progress bar (on a terminal).
const PROGRESS_THRESHOLD: usize = 1_000;

/// Solves every pose of `poses`, the first nearest to `start` (default all zero), each next one
/// nearest to the last solution; writes one CSV row per pose line to `out` (or standard output).
///
/// Malformed and unsolvable lines are reported on standard error with their line number, and the
/// run goes on; the exit code is non-zero if any line failed.
pub fn run(
    robot: &dyn Robot,
    poses: &Path,
    out: Option<&Path>,
    start: Option<&[f64]>,
) -> Result<ExitCode, CliError> {
    let mut current = vec![0.0; robot.dof()];
    if let Some(start) = start {
        // The registry checks the length and finiteness; forward kinematics is the cheapest call.
        robot.forward(start)?;
        current.copy_from_slice(start);
    }
    let text = std::fs::read_to_string(poses).map_err(|e| CliError::io(poses, e))?;
    let lines = poses::parse(&text);

    let bar = if lines.len() >= PROGRESS_THRESHOLD {
        let bar = ProgressBar::new(lines.len() as u64);
        bar.set_style(
            ProgressStyle::with_template("{bar:40} {pos}/{len} poses {elapsed_precise}")
                .unwrap_or_else(|_| ProgressStyle::default_bar()),
        );
        bar
    } else {
        ProgressBar::hidden()
    };

    let mut table = output::CsvTable::new();
    let header = ["line"]
        .into_iter()
        .chain(robot.joint_names())
        .chain(["error"]);
    table.row(header);

    let mut solution = vec![0.0; robot.dof()];
    let (mut solved, mut failed) = (0usize, 0usize);
    let (mut worst_position, mut worst_orientation) = (0.0f64, 0.0f64);
    let mut solve_time = std::time::Duration::ZERO;
    for (number, values) in &lines {
        bar.inc(1);
        let result = values
            .as_ref()
            .map_err(|e| e.to_string())
            .and_then(|v| {
                from_position_quaternion(v[0], v[1], v[2], v[3], v[4], v[5], v[6])
                    .map_err(|e| e.to_string())
            })
            .and_then(|pose| {
                let start = Instant::now();
                let result = robot.inverse_nearest(&pose, &current, &mut solution);
                solve_time += start.elapsed();
                result.map_err(|e| e.to_string())?;
                let reached = robot.forward(&solution).map_err(|e| e.to_string())?;
                Ok(dh_runtime::pose::pose_error(&reached, &pose))
            });
        let mut row = vec![number.to_string()];
        match result {
            Ok((position, orientation)) => {
                solved += 1;
                worst_position = worst_position.max(position);
                worst_orientation = worst_orientation.max(orientation);
                current.copy_from_slice(&solution);
                row.extend(solution.iter().map(|v| output::csv_number(*v)));
                row.push(String::new());
            }
            Err(message) => {
                failed += 1;
                bar.suspend(|| eprintln!("{}:{number}: {message}", poses.display()));
                row.extend(std::iter::repeat_n(String::new(), robot.dof()));
                row.push(message);
            }
        }
        table.row(&row);
    }
    bar.finish_and_clear();

    let csv = table.into_string();
    match out {
        Some(path) => std::fs::write(path, &csv).map_err(|e| CliError::io(path, e))?,
        None => out!("{csv}"),
    }
    let per_pose = if solved + failed > 0 {
        solve_time.as_secs_f64() * 1e6 / (solved + failed) as f64
    } else {
        0.0
    };
    eprintln!(
        "{}: {solved} of {} poses solved, {failed} failed; worst FK error {} m, {} rad; \
         {per_pose:.2} µs per pose{}",
        robot.name(),
        lines.len(),
        output::sci(worst_position),
        output::sci(worst_orientation),
        out.map(|p| format!("; joints written to {}", p.display()))
            .unwrap_or_default()
    );
    if failed > 0 {
        return Err(CliError::Failed(format!(
            "{failed} of {} lines failed (see above)",
            lines.len()
        )));
    }
    Ok(ExitCode::SUCCESS)
}
