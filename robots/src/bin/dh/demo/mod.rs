//! `dh demo`: the write-up's KR210 pick and place, reproduced and measured — one run in detail
//! ([`single`]), or the simulator's whole task many times over the shelf's nine slots ([`runs`]).

mod runs;
mod single;
mod solve;
pub mod trajectory;

use std::path::Path;
use std::process::ExitCode;

use robots::registry;

use crate::error::CliError;
use solve::Strategy;

/// What the wrist does between the poses whose orientation matters.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Wrist {
    /// Every pose is commanded in full: the wrist follows the planner's orientation throughout.
    Follow,
    /// Also solve the task commanding only the gripper's position away from the grasp and the
    /// drop, the wrist held (a third strategy in every table).
    Hold,
}

impl Wrist {
    /// The strategies the demo compares.
    pub fn strategies(self) -> &'static [Strategy] {
        match self {
            Wrist::Follow => &[Strategy::Nearest, Strategy::First],
            Wrist::Hold => &[Strategy::Nearest, Strategy::First, Strategy::WristHold],
        }
    }
}

/// What `dh demo` was asked for.
pub struct Options<'a> {
    /// Where the CSV files and pictures go.
    pub out: &'a Path,
    /// `Some(n)`: the whole task `n` times, one random slot each; `None`: one run in detail.
    pub runs: Option<usize>,
    /// The seed of the slot schedule.
    pub seed: u64,
    /// Print the multi-run summary as JSON.
    pub json: bool,
    /// What the wrist does between the grasp and the drop.
    pub wrist: Wrist,
}

/// Runs the demo.
pub fn run(options: &Options<'_>) -> Result<ExitCode, CliError> {
    let robot = registry::find("kr210")?;
    match options.runs {
        None if options.json => Err(CliError::Usage(
            "`--json` prints the summary of several runs: give `--runs N` too".into(),
        )),
        None => single::run(
            robot.as_ref(),
            trajectory::SHELF_SLOTS[trajectory::MIDDLE_SLOT],
            options.out,
            options.wrist,
        ),
        Some(0) => Err(CliError::Usage("`--runs` must be at least 1".into())),
        Some(n) => runs::run(
            robot.as_ref(),
            n,
            options.seed,
            options.out,
            options.json,
            options.wrist.strategies(),
        ),
    }
}
