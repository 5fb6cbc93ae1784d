//! Reading a pose file: CSV with columns x, y, z, qx, qy, qz, qw.
//!
//! The file is read by the `csv` crate (RFC 4180: a field may be quoted, `""` inside quotes is a
//! quote; white space around an unquoted field is ignored, a quoted field starts at its quote). The header is optional. Without one, every line
//! holds exactly those seven numbers in that order; with one, the columns are found by name and any
//! other columns are ignored (so the demo's `trajectory.csv` can be solved again). Blank lines and
//! lines starting with `#` are skipped. Every pose keeps the number of the line it starts on, for
//! the messages.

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
    /// Text the CSV reader cannot read.
    Malformed(String),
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
            LineError::Malformed(reason) => write!(f, "not CSV: {reason}"),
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
    let mut reader = csv::ReaderBuilder::new()
        .has_headers(false)
        .flexible(true)
        .trim(csv::Trim::All)
        .comment(Some(b'#'))
        .from_reader(text.as_bytes());
    // csv's position of a record is where it started reading it, before the blank and comment
    // lines it skipped (and its line count leaves those out): number from the first line after
    // that which holds data.
    let text_lines: Vec<&str> = text.split('\n').collect();
    let line_starts: Vec<usize> = text.match_indices('\n').map(|(i, _)| i + 1).collect();
    let line_of = |position: Option<&csv::Position>| {
        position.map_or(0, |p| {
            let byte = usize::try_from(p.byte()).unwrap_or(usize::MAX);
            let mut index = line_starts.partition_point(|&start| start <= byte);
            while text_lines
                .get(index)
                .is_some_and(|line| line.trim().is_empty() || line.starts_with('#'))
            {
                index += 1;
            }
            index + 1
        })
    };
    let mut layout: Option<Layout> = None;
    let mut lines = Vec::new();
    for result in reader.records() {
        let record = match result {
            Ok(record) => record,
            Err(e) => {
                let number = line_of(e.position());
                lines.push((number, Err(LineError::Malformed(e.to_string()))));
                continue;
            }
        };
        let number = line_of(record.position());
        if record.iter().all(str::is_empty) {
            continue;
        }
        let layout = match &mut layout {
            Some(layout) => layout,
            None if is_header(&record) => {
                match Layout::from_header(&record) {
                    Ok(header) => layout = Some(header),
                    Err(e) => return vec![(number, Err(e))],
                }
                continue;
            }
            None => layout.insert(Layout::positional()),
        };
        lines.push((number, layout.read(&record)));
    }
    lines
}

/// A header is a first line whose first field is not a number.
fn is_header(record: &csv::StringRecord) -> bool {
    record
        .get(0)
        .is_some_and(|field| field.parse::<f64>().is_err())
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

    fn from_header(record: &csv::StringRecord) -> Result<Self, LineError> {
        let names: Vec<String> = record.iter().map(str::to_ascii_lowercase).collect();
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

    fn read(&self, record: &csv::StringRecord) -> Result<[f64; 7], LineError> {
        if record.len() != self.names.len() {
            return Err(LineError::FieldCount {
                expected: self.names.len(),
                found: record.len(),
            });
        }
        let mut values = [0.0; 7];
        for (value, &i) in values.iter_mut().zip(&self.index) {
            let field = &record[i];
            *value = field.parse().map_err(|_| LineError::NotANumber {
                column: self.names[i].clone(),
                text: field.to_string(),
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
    fn quoted_fields_may_hold_commas_and_quotes() {
        let text = "note,x,y,z,qx,qy,qz,qw\n\"shelf, \"\"top\"\"\",0.5,\"0.25\",2,0,0,0,1\n\
                    plain,1,\"1,5\",2,0,0,0,1\n";
        let lines = parse(text);
        assert_eq!(lines[0], (2, Ok([0.5, 0.25, 2.0, 0.0, 0.0, 0.0, 1.0])));
        assert_eq!(
            lines[1],
            (
                3,
                Err(LineError::NotANumber {
                    column: "y".into(),
                    text: "1,5".into()
                })
            )
        );
    }

    #[test]
    fn a_quoted_field_over_two_lines_is_numbered_by_its_first() {
        let lines = parse("x,y,z,qx,qy,qz,qw,note\n1,2,3,0,0,0,1,\"two\nlines\"\n4,5,6,0,0,0,1,\n");
        let numbers: Vec<usize> = lines.iter().map(|(n, _)| *n).collect();
        assert_eq!(numbers, [2, 4]);
        assert!(lines.iter().all(|(_, pose)| pose.is_ok()), "{lines:?}");
    }

    #[test]
    fn header_missing_a_column_is_reported() {
        let lines = parse("x,y,z,qx,qy,qz\n1,2,3,0,0,0\n");
        assert_eq!(lines, vec![(1, Err(LineError::MissingColumn("qw")))]);
    }
}
