//! `dh import ROBOT.urdf`: a URDF chain as a commented YAML description, checked against the URDF.

use std::path::Path;
use std::process::ExitCode;

use clap::ValueEnum;
use dh_runtime::urdf::{self, ImportOptions, CHECK_TOLERANCE};
use dh_runtime::{Convention, Description, IkMode};
use robots::registry::RobotError;

use crate::error::CliError;
use crate::output::{out, outln};

/// `--convention`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ConventionArg {
    /// Craig's modified convention (the default, the write-up's).
    Modified,
    /// The classic Denavit–Hartenberg (Paul) convention.
    Standard,
}

/// What `dh import` was asked.
pub struct Request<'a> {
    pub urdf: &'a Path,
    pub base: Option<String>,
    pub tip: Option<String>,
    pub convention: ConventionArg,
    pub name: Option<String>,
    pub out: Option<&'a Path>,
}

/// Imports the chain, writes the YAML (to `out`, or standard output) and prints the check.
pub fn run(request: Request) -> Result<ExitCode, CliError> {
    let options = ImportOptions {
        base: request.base,
        tip: request.tip,
        convention: match request.convention {
            ConventionArg::Modified => Convention::Modified,
            ConventionArg::Standard => Convention::Standard,
        },
        name: request.name,
    };
    let imported = urdf::import_file(request.urdf, &options).map_err(RobotError::Description)?;
    // The file must say what the check checked: read it back like any description.
    let reread = Description::from_yaml_str(&imported.yaml, "the written YAML")
        .map_err(RobotError::Description)?;
    if reread != imported.description {
        return Err(CliError::Failed(
            "internal error: the written YAML reads back to another description; please report \
             this with the URDF file"
                .into(),
        ));
    }
    let check = &imported.check;
    let d = &imported.description;
    let summary = format!(
        "{}: {} joints from `{}` to `{}`, {} convention, ik: {}{}\n\
         check: worst FK difference between the YAML and the URDF chain over {} random joint vectors \
         within limits: {:.1e} m, {:.1e} rad (at most {CHECK_TOLERANCE:e})",
        d.name,
        d.dof(),
        imported.base,
        imported.tip,
        match d.convention {
            Convention::Modified => "modified",
            Convention::Standard => "standard",
        },
        match d.ik {
            IkMode::Closed => "closed",
            _ => "numeric",
        },
        imported
            .ik_reason
            .as_deref()
            .map(|r| format!(" ({})", r.split(". ").next().unwrap_or(r)))
            .unwrap_or_default(),
        check.samples,
        check.worst_position,
        check.worst_orientation,
    );
    match request.out {
        Some(path) => {
            std::fs::write(path, &imported.yaml).map_err(|e| CliError::io(path, e))?;
            outln!("wrote {}", path.display());
            outln!("{summary}");
        }
        None => {
            out!("{}", imported.yaml);
            eprintln!("{summary}");
        }
    }
    Ok(ExitCode::SUCCESS)
}
