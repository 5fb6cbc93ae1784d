//! [`CliError`]: everything that ends a `dh` run with a message and a non-zero exit code.

use std::fmt;
use std::path::PathBuf;

use dh_runtime::IkError;
use robots::registry::RobotError;

/// Why a `dh` command failed.
#[derive(Debug)]
pub enum CliError {
    /// A robot-level failure (unknown robot, wrong joint count, IK failure).
    Robot(RobotError),
    /// A malformed pose given on the command line.
    Pose(IkError),
    /// A file could not be read or written.
    Io {
        /// The file.
        path: PathBuf,
        /// What went wrong.
        source: std::io::Error,
    },
    /// A plot could not be drawn.
    Plot {
        /// The file being drawn.
        path: PathBuf,
        /// The backend's message.
        message: String,
    },
    /// Arguments that parse but do not fit together.
    Usage(String),
    /// The command ran, but some of its work failed (already reported line by line).
    Failed(String),
}

impl fmt::Display for CliError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CliError::Robot(e) => e.fmt(f),
            CliError::Pose(e) => e.fmt(f),
            CliError::Io { path, source } => write!(f, "{}: {source}", path.display()),
            CliError::Plot { path, message } => {
                write!(f, "{}: could not draw the plot: {message}", path.display())
            }
            CliError::Usage(message) | CliError::Failed(message) => f.write_str(message),
        }
    }
}

impl std::error::Error for CliError {}

impl From<RobotError> for CliError {
    fn from(e: RobotError) -> Self {
        CliError::Robot(e)
    }
}

impl CliError {
    /// An I/O error on `path`.
    pub fn io(path: impl Into<PathBuf>, source: std::io::Error) -> Self {
        CliError::Io {
            path: path.into(),
            source,
        }
    }
}
