//! Reading a pose file: CSV with columns x, y, z, qx, qy, qz, qw.
//!
//! The header is optional. Without one, every line holds exactly those seven numbers in that order;
//! with one, the columns are found by name and any other columns are ignored (so the demo's
//! `trajectory.csv` can be solved again). Blank lines and lines starting with `#` are skipped.

use std::fmt;

/// The seven columns, in the order a pose takes them.
pub const COLUMNS: [&str; 7] = ["x", "y", "z", "qx", "qy", "qz", "qw"];

/// Why one line is not a pose.
#[derive(Debug, Clone, PartialEq)]
pub enum LineError {
    /// The header lacks a column.
    MissingColumn(&'static str),
    /// The header names a column twice.
    DuplicateColumn(String),
    /// Too few or too many fields.
    FieldCount {
        /// How many were expected.
        expected: usize,
        /// How many the line has.
        found: usize,
    },
    /// A field that is not a number.
    NotANumber {
        /// The column.
        column: String,
        /// The field's text.
        text: String,
    },
}

impl fmt::Display for LineError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            LineError::MissingColumn(name) => write!(
                f,
                "the header has no column `{name}`; expected the columns {}",
                COLUMNS.join(", ")
            ),
            LineError::DuplicateColumn(name) => write!(f, "the header names `{name}` twice"),
            LineError::FieldCount { expected, found } => write!(
                f,
                "expected {expected} comma-separated fields ({}), found {found}",
                COLUMNS.join(", ")
            ),
            LineError::NotANumber { column, text } => {
                write!(f, "column `{column}`: `{text}` is not a number")
            }
        }
    }
}

/// One line of the file: its 1-based number and its pose values, or what is wrong with it.
pub type Line = (usize, Result<[f64; 7], LineError>);

/// The pose lines of `text`, skipping the header, blank lines and comments.
///
/// A malformed header is reported on its line and no pose is read after it.
pub fn parse(text: &str) -> Vec<Line> {
    let mut lines = text
        .lines()
        .enumerate()
        .map(|(i, line)| (i + 1, line.trim()))
        .filter(|(_, line)| !line.is_empty() && !line.starts_with('#'))
        .peekable();
    let mut layout = Layout::positional();
    if let Some(&(number, first)) = lines.peek() {
        if is_header(first) {
            lines.next();
            match Layout::from_header(first) {
                Ok(l) => layout = l,
                Err(e) => return vec![(number, Err(e))],
            }
        }
    }
    lines
        .map(|(number, line)| (number, layout.read(line)))
        .collect()
}

/// A header is a first line whose first field is not a number.
fn is_header(line: &str) -> bool {
    line.split(',')
        .next()
        .is_some_and(|field| field.trim().parse::<f64>().is_err())
}

/// Where each of the seven values sits in a line.
struct Layout {
    index: [usize; 7],
    names: Vec<String>,
}

impl Layout {
    fn positional() -> Self {
        Layout {
            index: [0, 1, 2, 3, 4, 5, 6],
            names: COLUMNS.iter().map(|s| s.to_string()).collect(),
        }
    }

    fn from_header(line: &str) -> Result<Self, LineError> {
        let names: Vec<String> = line
            .split(',')
            .map(|s| s.trim().to_ascii_lowercase())
            .collect();
        let mut index = [0; 7];
        for (slot, column) in index.iter_mut().zip(COLUMNS) {
            let mut found = names.iter().enumerate().filter(|(_, n)| *n == column);
            *slot = found.next().ok_or(LineError::MissingColumn(column))?.0;
            if found.next().is_some() {
                return Err(LineError::DuplicateColumn(column.to_string()));
            }
        }
        Ok(Layout { index, names })
    }

    fn read(&self, line: &str) -> Result<[f64; 7], LineError> {
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        if fields.len() != self.names.len() {
            return Err(LineError::FieldCount {
                expected: self.names.len(),
                found: fields.len(),
            });
        }
        let mut values = [0.0; 7];
        for (value, &i) in values.iter_mut().zip(&self.index) {
            *value = fields[i].parse().map_err(|_| LineError::NotANumber {
                column: self.names[i].clone(),
                text: fields[i].to_string(),
            })?;
        }
        Ok(values)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_positional_lines_and_reports_bad_ones() {
        let lines = parse("1,2,3,0,0,0,1\n\n# note\n1,2,3,0,0,0\n1,2,x,0,0,0,1\n");
        assert_eq!(lines[0], (1, Ok([1.0, 2.0, 3.0, 0.0, 0.0, 0.0, 1.0])));
        assert_eq!(
            lines[1],
            (
                4,
                Err(LineError::FieldCount {
                    expected: 7,
                    found: 6
                })
            )
        );
        assert!(
            matches!(&lines[2], (5, Err(LineError::NotANumber { column, .. })) if column == "z")
        );
    }

    #[test]
    fn header_columns_are_found_by_name() {
        let lines = parse("step,qw,x,y,z,qx,qy,qz\n7,1,0.5,0.25,2,0,0,0\n");
        assert_eq!(lines, vec![(2, Ok([0.5, 0.25, 2.0, 0.0, 0.0, 0.0, 1.0]))]);
    }

    #[test]
    fn header_missing_a_column_is_reported() {
        let lines = parse("x,y,z,qx,qy,qz\n1,2,3,0,0,0\n");
        assert_eq!(lines, vec![(1, Err(LineError::MissingColumn("qw")))]);
    }
}
