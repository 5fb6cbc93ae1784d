//! Which robot a command works on: a built-in one by name, or a description file (`--file`).

use std::path::PathBuf;

use clap::Args;
use robots::registry::{self, runtime, Robot};

use crate::error::CliError;

/// `--file ROBOT.yaml` (or `ROBOT.urdf` with `--base`/`--tip`) instead of a built-in robot's name.
#[derive(Debug, Clone, Args)]
pub struct FileArgs {
    /// A description file instead of a built-in robot: YAML, or URDF (.urdf) imported as with
    /// `dh import`. FK then comes from the numeric chain, IK from the closed-form plan when the
    /// file asks for `ik: closed` and the arm is in a solved family, else from the numeric solver.
    #[arg(long, value_name = "ROBOT.yaml|ROBOT.urdf")]
    pub file: Option<PathBuf>,
    /// With a URDF --file: the chain's base link (default: the root link).
    #[arg(long, requires = "file", value_name = "LINK")]
    pub base: Option<String>,
    /// With a URDF --file: the chain's tip link (default: the only leaf below the base).
    #[arg(long, requires = "file", value_name = "LINK")]
    pub tip: Option<String>,
}

/// The robot named by `name` or by `--file`, exactly one of them.
pub fn select(name: Option<&str>, file: &FileArgs) -> Result<Box<dyn Robot>, CliError> {
    match (name, &file.file) {
        (Some(name), None) => Ok(registry::find(name)?),
        (None, Some(path)) => Ok(runtime::from_file(
            path,
            file.base.as_deref(),
            file.tip.as_deref(),
        )?),
        (Some(name), Some(path)) => Err(CliError::Usage(format!(
            "give a built-in robot or --file, not both (found `{name}` and --file {})",
            path.display()
        ))),
        (None, None) => Err(CliError::Usage(
            "name a built-in robot (`dh robots` lists them) or give --file ROBOT.yaml".into(),
        )),
    }
}

/// With `--file` there is no robot name, so clap's first positional word is the command's next
/// positional value: `dh fk --file r.yaml 0 0` reads `0` as the robot. This hands it back.
pub fn first_positional(name: Option<String>, file: &FileArgs) -> (Option<String>, Option<String>) {
    match (name, &file.file) {
        (Some(word), Some(_)) => (None, Some(word)),
        (name, _) => (name, None),
    }
}
