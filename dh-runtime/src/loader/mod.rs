//! Loading a [`Description`] from YAML, with located errors.
//!
//! Compile-time work, behind the `loader` feature: `dh-macro` reads a robot's file with it while it
//! expands `#[derive(Kinematics)]` (and renders its errors as the compile errors users see), the
//! `dh` tool and the tests read files with it. Generated code never calls it: a crate that derives a
//! robot links the loader only if it enables the feature itself.
//!
//! The format (see `robots/kr210.yaml`): `name`, `convention` (`modified`, the default, or
//! `standard`), `ik` (`closed`, the default, `numeric` or `none`), `joints` (base to tip, at most
//! [`MAX_JOINTS`]; each a mapping of `alpha`, `a`, `d`, `theta` and optional `name`, `type`,
//! `limits: [lower, upper]` and `velocity`), and optional `base` and `tool` lists of single-key
//! transforms `tx ty tz rx ry rz`. Values are numbers or constant expressions with `pi`, a `deg`
//! suffix, unary minus, `+ - * /` and parentheses, in metres and radians. Row i's joint variable
//! `q<i>` appears once, as `±q<i>` plus or minus a constant, in `theta` (revolute) or `d`
//! (prismatic).
//!
//! Inside, yaml-rust2's events become a tree of located nodes (`yaml.rs`), values are evaluated
//! as constant expressions (`expr.rs`) and checked against the format (`validate/`). Every
//! independent problem becomes a [`Diagnostic`]; a [`LoadError`] holds them all, in file order,
//! and renders them like rustc does (`render.rs`). serde_yaml is used only in `libyaml.rs`.

pub mod expr;
mod libyaml;
mod render;
pub mod suggest;
mod validate;
mod yaml;

use std::path::Path;

use crate::Description;

pub use validate::{MAX_JOINTS, MAX_MAGNITUDE};

/// Everything wrong with one description file, each problem located by line and column.
///
/// Its `Display` renders one rustc-style block per diagnostic: the message, `--> origin:line:column`,
/// the offending source line and a caret under the problem.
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
    /// 1-based column, counted in characters.
    pub column: usize,
    /// The key the problem is about (`alpha`, `joints[2].theta`; joints and transforms are
    /// numbered from 1, like the joint variables), if any.
    pub key: Option<String>,
    /// What is wrong and what is expected.
    pub message: String,
    /// How many characters the caret underlines (at least 1).
    pub width: usize,
    /// A short remark printed after the caret (`did you mean `alpha`?`), if any.
    pub label: Option<String>,
    /// How to fix it, printed as `= help: ...`, if there is more to say.
    pub help: Option<String>,
    /// The text of line `line`, for the rendering; filled in by the loader.
    pub source_line: Option<String>,
}

impl Diagnostic {
    /// A diagnostic at `line:column` with a one-character caret and nothing else attached.
    pub fn new(line: usize, column: usize, message: impl Into<String>) -> Self {
        Diagnostic {
            line,
            column,
            key: None,
            message: message.into(),
            width: 1,
            label: None,
            help: None,
            source_line: None,
        }
    }

    /// Names the key the problem is about; an empty key means the document as a whole.
    pub fn with_key(mut self, key: impl Into<String>) -> Self {
        let key = key.into();
        self.key = (!key.is_empty()).then_some(key);
        self
    }

    /// Sets how many characters the caret underlines.
    pub fn with_width(mut self, width: usize) -> Self {
        self.width = width.max(1);
        self
    }

    /// Sets the remark printed after the caret.
    pub fn with_label(mut self, label: impl Into<String>) -> Self {
        self.label = Some(label.into());
        self
    }

    /// Sets the `= help:` line.
    pub fn with_help(mut self, help: impl Into<String>) -> Self {
        self.help = Some(help.into());
        self
    }
}

impl std::error::Error for LoadError {}

impl LoadError {
    /// A problem with no place in any text, such as a file that cannot be read.
    pub fn unlocated(origin: impl Into<String>, message: impl Into<String>) -> Self {
        LoadError {
            origin: origin.into(),
            diagnostics: vec![Diagnostic::new(0, 0, message)],
        }
    }
}

impl Description {
    /// Parses and validates a description; `origin` names the text in error messages.
    ///
    /// Every problem of the text is reported, each with its line, column and key.
    ///
    /// ```
    /// use dh_runtime::{Description, JointKind};
    ///
    /// let yaml = "
    /// name: two links
    /// joints:
    ///   - { alpha: 0, a: 0,   d: 0.5, theta: q1 }
    ///   - { alpha: 0, a: 0.4, d: 0,   theta: q2 - pi/2, limits: [-90deg, 90deg] }
    /// tool:
    ///   - tx: 0.3
    /// ";
    /// let robot = Description::from_yaml_str(yaml, "two_links.yaml")?;
    /// assert_eq!(robot.dof(), 2);
    /// assert_eq!(robot.joints[1].name, "joint_2");
    /// assert_eq!(robot.joints[1].kind, JointKind::Revolute);
    /// assert_eq!(robot.joints[1].theta, -std::f64::consts::FRAC_PI_2);
    ///
    /// let error = Description::from_yaml_str("name: x\njoints:\n  - { alpah: 0 }\n", "bad.yaml")
    ///     .unwrap_err();
    /// assert!(error.to_string().contains("--> bad.yaml:3:7"));
    /// assert!(error.to_string().contains("did you mean `alpha`?"));
    /// # Ok::<(), dh_runtime::LoadError>(())
    /// ```
    pub fn from_yaml_str(source: &str, origin: &str) -> Result<Description, LoadError> {
        Located::from_yaml_str(source, origin).map(|located| located.description)
    }

    /// Reads and parses a description file; errors name the file by `path` as given.
    pub fn from_file(path: impl AsRef<Path>) -> Result<Description, LoadError> {
        let path = path.as_ref();
        Self::from_file_named(path, &path.display().to_string())
    }

    /// Reads and parses the file at `path`, naming it `origin` in errors (e.g. the path as the
    /// user wrote it, when `path` is resolved against a manifest directory).
    pub fn from_file_named(path: impl AsRef<Path>, origin: &str) -> Result<Description, LoadError> {
        let path = path.as_ref();
        let source = std::fs::read_to_string(path).map_err(|error| {
            LoadError::unlocated(
                origin,
                format!(
                    "cannot read the robot description `{}`: {error}",
                    path.display()
                ),
            )
        })?;
        Self::from_yaml_str(&source, origin)
    }
}

/// Where a part of a description is written: a line, a column, and the text of that line.
#[derive(Debug, Clone, PartialEq)]
pub struct Span {
    /// 1-based line.
    pub line: usize,
    /// 1-based column, in characters.
    pub column: usize,
    /// The text of the line.
    pub text: String,
}

impl Span {
    fn at(source: &str, line: usize, column: usize) -> Span {
        let text = source
            .split('\n')
            .nth(line.saturating_sub(1))
            .unwrap_or("")
            .trim_end_matches('\r')
            .to_string();
        Span { line, column, text }
    }

    /// A diagnostic underlining the rest of this span's line from its column.
    pub fn diagnostic(&self, message: impl Into<String>) -> Diagnostic {
        let width = self
            .text
            .chars()
            .count()
            .saturating_sub(self.column - 1)
            .max(1);
        let mut diagnostic = Diagnostic::new(self.line, self.column, message).with_width(width);
        diagnostic.source_line = Some(self.text.clone());
        diagnostic
    }
}

/// A validated description with where its rows are written, for errors found after loading (the
/// closed-form analysis points at the rows of the joints it is about).
#[derive(Debug, Clone, PartialEq)]
pub struct Located {
    /// The description.
    pub description: Description,
    /// The origin label errors name the text by.
    pub origin: String,
    /// Where each joint's row starts, base to tip.
    pub rows: Vec<Span>,
    /// Where the `ik:` value is written, if it is.
    pub ik: Option<Span>,
    /// Where the `free:` value is written, if it is.
    pub free: Option<Span>,
}

impl Located {
    /// [`Description::from_yaml_str`], keeping where each row is written.
    pub fn from_yaml_str(source: &str, origin: &str) -> Result<Located, LoadError> {
        // yaml-rust2 rejects a byte-order mark, which editors write and hide; columns then count
        // from the first visible character, as the user sees them.
        let source = source.strip_prefix('\u{feff}').unwrap_or(source);
        let tree = yaml::parse(source);
        let mut diagnostics: Vec<Diagnostic> = Vec::new();
        if tree.syntax_error {
            // libyaml, the reference implementation, often words the problem better.
            if let Some(better) = libyaml::syntax_error(source) {
                diagnostics.push(better);
            }
        }
        if diagnostics.is_empty() {
            diagnostics.extend(tree.problems.iter().map(|problem| {
                Diagnostic::new(
                    problem.mark.line,
                    problem.mark.column,
                    problem.message.clone(),
                )
                .with_width(problem.width)
                .with_label(problem.label.clone())
            }));
        }
        let mut validator = validate::Validator::default();
        let description = if tree.stopped {
            None
        } else {
            validator.description(tree.root.as_ref())
        };
        diagnostics.append(&mut validator.diagnostics);
        match description {
            Some(description) if diagnostics.is_empty() => Ok(Located {
                description,
                origin: origin.to_string(),
                rows: validator
                    .rows
                    .iter()
                    .map(|mark| Span::at(source, mark.line, mark.column))
                    .collect(),
                ik: validator
                    .ik
                    .map(|mark| Span::at(source, mark.line, mark.column)),
                free: validator
                    .free
                    .map(|mark| Span::at(source, mark.line, mark.column)),
            }),
            _ => Err(LoadError {
                origin: origin.to_string(),
                diagnostics: attach_source_lines(source, diagnostics),
            }),
        }
    }
}

/// At most this many diagnostics are kept; a file with more problems is hardly a description.
const MAX_DIAGNOSTICS: usize = 32;

/// Sorts the diagnostics into file order, moves any past the end of the text to its last line, keeps the first [`MAX_DIAGNOSTICS`] (saying how many
/// more there were) and gives each the text of its line.
pub(crate) fn attach_source_lines(
    source: &str,
    mut diagnostics: Vec<Diagnostic>,
) -> Vec<Diagnostic> {
    diagnostics.sort_by_key(|d| (d.line, d.column));
    diagnostics.dedup();
    if diagnostics.len() > MAX_DIAGNOSTICS {
        let more = diagnostics.len() - MAX_DIAGNOSTICS;
        let next = &diagnostics[MAX_DIAGNOSTICS];
        let summary = Diagnostic::new(
            next.line,
            next.column,
            format!("{more} more problems from here on are not shown"),
        )
        .with_label("fix the problems above first");
        diagnostics.truncate(MAX_DIAGNOSTICS);
        diagnostics.push(summary);
    }
    let lines = source_lines(source);
    for diagnostic in &mut diagnostics {
        // Parsers report "unexpected end" one line past a text without a final newline.
        if diagnostic.line > lines.len() {
            diagnostic.line = lines.len();
            diagnostic.column = lines.last().map_or(0, |line| line.chars().count()) + 1;
        }
        if diagnostic.line >= 1 {
            diagnostic.source_line = lines.get(diagnostic.line - 1).map(|line| line.to_string());
        }
    }
    diagnostics
}

/// The lines of `source` as YAML counts them (and so as every mark the parsers report does): a
/// line ends at `\r\n`, `\n` or a lone `\r` (old Mac line ends).
pub fn source_lines(source: &str) -> Vec<&str> {
    let mut lines = Vec::new();
    let mut rest = source;
    while let Some(end) = rest.find(['\r', '\n']) {
        lines.push(&rest[..end]);
        let skip = if rest[end..].starts_with("\r\n") {
            2
        } else {
            1
        };
        rest = &rest[end + skip..];
    }
    lines.push(rest);
    lines
}

/// The 1-based line and column (in characters) of byte `offset` of `source`, counting lines as
/// [`source_lines`] does (XML, too, reads a lone `\r` as a line end), so that a place found by
/// another parser renders on the line [`source_lines`] shows. An offset inside a `\r\n` or past
/// the end is placed at the end of its line.
pub fn line_column(source: &str, offset: usize) -> (usize, usize) {
    let mut offset = offset.min(source.len());
    while !source.is_char_boundary(offset) {
        offset -= 1;
    }
    let before = &source[..offset];
    let mut line = 1;
    let mut line_start = 0;
    let bytes = before.as_bytes();
    for (i, &b) in bytes.iter().enumerate() {
        let ends_line = b == b'\n' || (b == b'\r' && source.as_bytes().get(i + 1) != Some(&b'\n'));
        if ends_line {
            line += 1;
            line_start = i + 1;
        }
    }
    let column = before[line_start..].chars().filter(|&c| c != '\r').count() + 1;
    (line, column)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_and_columns_agree_with_the_source_lines() {
        let source = "ab\r\ncd\ref\ngé h";
        assert_eq!(source_lines(source), ["ab", "cd", "ef", "gé h"]);
        assert_eq!(line_column(source, 0), (1, 1));
        assert_eq!(line_column(source, 2), (1, 3)); // the `\r` of `\r\n`: end of line 1
        assert_eq!(line_column(source, 4), (2, 1));
        assert_eq!(line_column(source, 7), (3, 1)); // after a lone `\r`
        assert_eq!(line_column(source, source.find('h').unwrap()), (4, 4));
        assert_eq!(line_column(source, 1000), (4, 5));
    }
}
