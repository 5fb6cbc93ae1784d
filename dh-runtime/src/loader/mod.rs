//! Loading a [`Description`] from YAML, with located errors.
// PLACEHOLDER: being written (issue 2, loader). Signatures are fixed; bodies are not.

use std::path::Path;

use crate::Description;

/// Everything wrong with one description file, each problem located by line and column.
#[derive(Debug, Clone, PartialEq)]
pub struct LoadError {
    /// The file name or origin label the text came from, as given.
    pub origin: String,
    /// The problems, in file order.
    pub diagnostics: Vec<Diagnostic>,
}

/// One located problem.
#[derive(Debug, Clone, PartialEq)]
pub struct Diagnostic {
    /// 1-based line (0 when the problem has no place in the text, e.g. a missing file).
    pub line: usize,
    /// 1-based column.
    pub column: usize,
    /// The key the problem is about (`alpha`, `joints[2].theta`), if any.
    pub key: Option<String>,
    /// What is wrong and what is expected.
    pub message: String,
}

impl std::fmt::Display for LoadError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        for d in &self.diagnostics {
            writeln!(f, "{}:{}:{}: {}", self.origin, d.line, d.column, d.message)?;
        }
        Ok(())
    }
}

impl std::error::Error for LoadError {}

impl Description {
    /// Parses and validates a description; `origin` names the text in error messages.
    pub fn from_yaml_str(_source: &str, _origin: &str) -> Result<Description, LoadError> {
        todo!("loader")
    }

    /// Reads and parses a description file.
    pub fn from_file(_path: impl AsRef<Path>) -> Result<Description, LoadError> {
        todo!("loader")
    }
}
