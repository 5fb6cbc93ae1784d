//! Writing an imported table as a commented YAML description in the project's format.

use std::fmt::Write;

use super::check::ImportCheck;
use super::dh::{Relation, Row, Step};
use super::literal::Literal;
use crate::{Convention, IkMode, JointKind};

/// What the YAML says about one row besides the table: its name, limits and remarks.
pub(crate) struct RowText<'a> {
    pub row: &'a Row,
    pub name: &'a str,
    pub limits: Option<(Literal, Literal)>,
    pub velocity: Option<Literal>,
    /// Remarks for the row's comment (`continuous: no limits`).
    pub remarks: Vec<String>,
}

/// Everything the YAML file shows.
pub(crate) struct Document<'a> {
    pub origin: &'a str,
    pub name: &'a str,
    pub urdf_name: &'a str,
    pub base_link: &'a str,
    pub tip_link: &'a str,
    pub convention: Convention,
    pub ik: IkMode,
    /// Why the closed form does not apply, when `ik` is numeric.
    pub ik_reason: Option<&'a str>,
    pub rows: Vec<RowText<'a>>,
    pub base: &'a [Step],
    pub tool: &'a [Step],
    /// Fixed joints of the chain with the number of moving joints before each.
    pub fixed: Vec<(usize, &'a str)>,
    pub check: &'a ImportCheck,
}

/// The YAML text of `document`.
pub(crate) fn write(document: &Document) -> String {
    let mut out = String::new();
    let n = document.rows.len();
    let _ = writeln!(
        out,
        "# {} (URDF robot `{}`), imported by `dh import` from {}:",
        document.name, document.urdf_name, document.origin
    );
    let _ = writeln!(
        out,
        "# the chain from link `{}` to link `{}`, {n} moving joint{}.",
        document.base_link,
        document.tip_link,
        if n == 1 { "" } else { "s" }
    );
    let _ = writeln!(
        out,
        "# Checked: its forward kinematics equals the URDF chain's within {:.1e} m and {:.1e} rad over",
        document.check.worst_position, document.check.worst_orientation
    );
    let _ = writeln!(
        out,
        "# {} random joint vectors within limits.",
        document.check.samples
    );
    for line in HOW {
        let _ = writeln!(out, "# {line}");
    }
    for line in fixed_lines(&document.fixed, n) {
        let _ = writeln!(out, "# {line}");
    }
    let _ = writeln!(out, "name: {}", scalar(document.name));
    let _ = writeln!(
        out,
        "convention: {}",
        match document.convention {
            Convention::Modified => "modified",
            Convention::Standard => "standard",
        }
    );
    match (document.ik, document.ik_reason) {
        (IkMode::Closed, _) => {
            let _ = writeln!(
                out,
                "ik: closed        # the closed-form structure analysis accepts this arm"
            );
        }
        (_, reason) => {
            let _ = writeln!(
                out,
                "ik: numeric       # {}",
                reason.map_or("no closed form".into(), first_sentence)
            );
        }
    }
    let _ = writeln!(
        out,
        "joints:           # base to tip; {}",
        match document.convention {
            Convention::Modified => "alpha/a are alpha_{i-1}/a_{i-1} (modified, Craig)",
            Convention::Standard => "alpha/a are alpha_i/a_i (standard, Denavit-Hartenberg/Paul)",
        }
    );
    let cells: Vec<Vec<String>> = document
        .rows
        .iter()
        .enumerate()
        .map(|(i, r)| row_cells(i, r))
        .collect();
    let columns = cells.iter().map(Vec::len).max().unwrap_or(0);
    let widths: Vec<usize> = (0..columns)
        .map(|c| {
            cells
                .iter()
                .filter(|r| c + 1 < r.len())
                .map(|r| r[c].chars().count())
                .max()
                .unwrap_or(0)
        })
        .collect();
    for (i, (row, text)) in cells.iter().zip(&document.rows).enumerate() {
        let mut line = String::from("  - { ");
        for (c, cell) in row.iter().enumerate() {
            if c + 1 < row.len() {
                let _ = write!(
                    line,
                    "{:<width$} ",
                    format!("{cell},"),
                    width = widths[c] + 1
                );
            } else {
                let _ = write!(line, "{cell} }}");
            }
        }
        let remarks = remarks(i, text, n);
        if !remarks.is_empty() {
            let _ = write!(line, "   # {}", remarks.join("; "));
        }
        let _ = writeln!(out, "{}", line.trim_end());
    }
    write_steps(
        &mut out,
        "base",
        document.base,
        "fixed transforms before joint 1, applied left to right",
    );
    write_steps(
        &mut out,
        "tool",
        document.tool,
        &format!(
            "fixed transforms after joint {n} to link `{}`, left to right",
            document.tip_link
        ),
    );
    out
}

/// How the table was made, in the file's header.
const HOW: [&str; 8] = [
    "How: the joint axes as lines in the base link's frame at q = 0; z_i along axis i, pointing to the",
    "positive side of the base axis it is most along (an axis the URDF points the other way gets -q_i);",
    "x_i along the common normal of axes i and i+1, the direction that keeps theta's offset within",
    "+-90 deg; parallel axes: the normal through the foot of the previous one, so d_i = 0; intersecting",
    "axes: a = 0. Frame 0 lies on axis 1 nearest the base link's origin (base: turns and moves it there),",
    "frame N is frame N-1's normal carried onto axis N (d_N = 0, theta_N offset 0), and tool: goes on to",
    "the tip link. Angles within 1e-12 of a multiple of pi/4 are written as one; the other numbers are",
    "the shortest decimals that read back to the computed values.",
];

fn fixed_lines(fixed: &[(usize, &str)], n: usize) -> Vec<String> {
    if fixed.is_empty() {
        return Vec::new();
    }
    let parts: Vec<String> = fixed
        .iter()
        .map(|(before, name)| match *before {
            0 => format!("`{name}` (into base:)"),
            b if b == n => format!("`{name}` (into tool:)"),
            b => format!("`{name}` (between joints {b} and {})", b + 1),
        })
        .collect();
    vec![format!("Fixed joints folded in: {}.", parts.join(", "))]
}

fn row_cells(index: usize, text: &RowText) -> Vec<String> {
    let row = text.row;
    let variable = format!("{}q{}", if row.sign < 0.0 { "-" } else { "" }, index + 1);
    let (d, theta) = match row.kind {
        JointKind::Revolute => (row.d.text.clone(), with_variable(&variable, &row.theta)),
        JointKind::Prismatic => (with_variable(&variable, &row.d), row.theta.text.clone()),
    };
    let mut cells = vec![
        format!("name: {}", scalar(text.name)),
        format!("alpha: {}", row.alpha.text),
        format!("a: {}", row.a.text),
        format!("d: {d}"),
        format!("theta: {theta}"),
    ];
    if row.kind == JointKind::Prismatic {
        cells.push("type: prismatic".into());
    }
    if let Some((lower, upper)) = &text.limits {
        cells.push(format!("limits: [{}, {}]", lower.text, upper.text));
    }
    if let Some(velocity) = &text.velocity {
        cells.push(format!("velocity: {}", velocity.text));
    }
    cells
}

/// `q3`, `-q3`, `q2 - pi/2`, `q1 + 0.25`.
fn with_variable(variable: &str, constant: &Literal) -> String {
    if constant.value == 0.0 {
        return variable.to_string();
    }
    match constant.text.strip_prefix('-') {
        Some(magnitude) => format!("{variable} - {magnitude}"),
        None => format!("{variable} + {}", constant.text),
    }
}

fn remarks(index: usize, text: &RowText, n: usize) -> Vec<String> {
    let i = index + 1;
    let mut remarks = Vec::new();
    if text.row.sign < 0.0 {
        remarks.push("the URDF axis points the other way".to_string());
    }
    if let Some(relation) = text.row.relation {
        remarks.push(match relation {
            Relation::Parallel { distance } if distance == 0.0 || distance < 1e-12 => {
                format!("axes {i}, {} coincide", i + 1)
            }
            Relation::Parallel { distance } => {
                format!("axes {i}, {} parallel, {} m apart", i + 1, short(distance))
            }
            Relation::Intersecting { angle } => {
                format!(
                    "axes {i}, {} intersect at {} deg",
                    i + 1,
                    short(angle.to_degrees())
                )
            }
            Relation::Skew { distance, angle } => format!(
                "axes {i}, {} skew at {} deg, {} m apart",
                i + 1,
                short(angle.to_degrees()),
                short(distance)
            ),
        });
    } else if n > 1 {
        remarks.push("last axis".into());
    }
    remarks.extend(text.remarks.iter().cloned());
    remarks
}

/// A number for a comment: at most 6 decimals, no trailing zeros.
fn short(x: f64) -> String {
    let text = format!("{x:.6}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    if text == "-0" {
        "0".into()
    } else {
        text.into()
    }
}

fn write_steps(out: &mut String, key: &str, steps: &[Step], comment: &str) {
    if steps.is_empty() {
        return;
    }
    let _ = writeln!(out, "{:<18}# {comment}", format!("{key}:"));
    for step in steps {
        let _ = writeln!(out, "  - {}: {}", step.key, step.literal.text);
    }
}

/// The first sentence of an explanation, for a one-line comment.
fn first_sentence(text: &str) -> String {
    let text = text.split(". ").next().unwrap_or(text);
    text.trim_end_matches('.').replace('\n', " ")
}

/// `text` as a YAML scalar: plain when it cannot be misread, else double-quoted.
pub(crate) fn scalar(text: &str) -> String {
    let plain = !text.is_empty()
        && text
            .chars()
            .all(|c| c.is_alphanumeric() || " _-.()/+".contains(c))
        && text
            .chars()
            .next()
            .is_some_and(|c| c.is_alphanumeric() || c == '_')
        && !text.ends_with(' ')
        && !matches!(
            text.to_ascii_lowercase().as_str(),
            "true" | "false" | "null" | "yes" | "no" | "on" | "off" | "y" | "n"
        )
        && text.parse::<f64>().is_err();
    if plain {
        return text.to_string();
    }
    let mut quoted = String::from("\"");
    for c in text.chars() {
        match c {
            '"' => quoted.push_str("\\\""),
            '\\' => quoted.push_str("\\\\"),
            c if c.is_control() => {
                let _ = write!(quoted, "\\u{:04x}", c as u32);
            }
            c => quoted.push(c),
        }
    }
    quoted.push('"');
    quoted
}
