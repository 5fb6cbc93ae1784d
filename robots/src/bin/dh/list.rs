//! `dh robots`: the built-in robots.

use std::process::ExitCode;

use dh_runtime::IkMode;
use robots::registry;

use crate::error::CliError;
use crate::output::outln;

/// Prints one line per built-in robot: its name, joint count, kind of IK and full name.
pub fn run() -> Result<ExitCode, CliError> {
    outln!("{:<10} {:>3}  {:<8} description", "name", "dof", "ik");
    for robot in registry::builtin() {
        let ik = match robot.description().ik {
            IkMode::Closed => "closed",
            IkMode::Numeric => "numeric",
            IkMode::None => "none",
        };
        outln!(
            "{:<10} {:>3}  {:<8} {}",
            robot.name(),
            robot.dof(),
            ik,
            robot.description().name
        );
    }
    Ok(ExitCode::SUCCESS)
}
