//! `dh show ROBOT`: the DH table and the simplified transforms (the write-up's Figures 1–2 as text),
//! or the generated Rust.

use std::f64::consts::PI;
use std::process::ExitCode;

use clap::ValueEnum;
use dh_runtime::nalgebra::Isometry3;
use dh_runtime::{Convention, Description, Elementary, Joint, JointKind};
use robots::registry::Robot;

use crate::error::CliError;
use crate::output::{out, outln};

/// What `dh show` prints.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum Format {
    /// The DH table and the simplified transforms as plain text.
    Text,
    /// The same as Markdown.
    Markdown,
    /// The simplified transforms in LaTeX.
    Latex,
    /// The generated Rust source.
    Rust,
}

/// For a 7-joint closed-form robot: which joint its inverse kinematics holds at the free parameter,
/// or that the parameter is the arm angle.
fn free_parameter(robot: &dyn Robot) -> Option<String> {
    let redundancy = robot.redundancy()?;
    let (lower, upper) = redundancy.range;
    Some(match redundancy.joint {
        Some(joint) => format!(
            "Closed-form IK with joint {} (`{}`) free: `inverse_at(pose, value)` solves the other \
             six joints at any value in [{lower:.4}, {upper:.4}] rad; `inverse` uses {} rad",
            joint + 1,
            robot.joint_names()[joint],
            redundancy.reference
        ),
        None => format!(
            "Closed-form IK with the arm angle free (S-R-S): `inverse_at(pose, psi)` solves every \
             joint at the arm angle psi in [{lower:.4}, {upper:.4}] rad, the elbow's turn about \
             the shoulder-wrist line from the plane of the solution with joint 3 at 0; `inverse` \
             uses {} rad",
            redundancy.reference
        ),
    })
}

/// Prints `robot` in `format`.
pub fn run(robot: &dyn Robot, format: Format) -> Result<ExitCode, CliError> {
    match (format, robot.symbolic_text()) {
        (Format::Text, Some(symbolic)) => {
            out!("{}", text_table(robot.description()));
            if let Some(line) = free_parameter(robot) {
                outln!("{line}");
            }
            outln!("\n{}", symbolic.trim_end());
            if let Some((jacobian, _)) = robot.symbolic_jacobian() {
                outln!("\n{}", jacobian.trim_end());
            }
        }
        (Format::Markdown, Some(symbolic)) => {
            out!("{}", markdown_table(robot.description()));
            if let Some(line) = free_parameter(robot) {
                outln!("\n{line}");
            }
            outln!("\n```text\n{}\n```", symbolic.trim_end());
            if let Some((jacobian, _)) = robot.symbolic_jacobian() {
                outln!("\n```text\n{}\n```", jacobian.trim_end());
            }
        }
        (Format::Text, None) => {
            out!("{}", text_table(robot.description()));
            out!("\n{}", numeric_transforms(robot)?);
        }
        (Format::Markdown, None) => {
            out!("{}", markdown_table(robot.description()));
            outln!("\n```text\n{}```", numeric_transforms(robot)?);
        }
        (Format::Latex, _) | (Format::Rust, _) => {
            let text = match format {
                Format::Latex => robot.symbolic_latex(),
                _ => robot.generated_source(),
            };
            match text {
                Some(text) => {
                    outln!("{}", text.trim_end());
                    if let (Format::Latex, Some((_, jacobian))) =
                        (format, robot.symbolic_jacobian())
                    {
                        outln!("{}", jacobian.trim_end());
                    }
                }
                None => {
                    return Err(CliError::Usage(format!(
                        "`{}` is a description given at run time: the symbolic transforms and the \
                         generated code come from the derive (`#[dh(file = \"...\")]`); \
                         `--format text` shows its table and its transforms at q = 0",
                        robot.name()
                    )))
                }
            }
        }
    }
    Ok(ExitCode::SUCCESS)
}

/// Without generated code (a description given at run time) the symbolic engine, which lives in the
/// derive, is not there: the base and tool transforms and each link's transform at q = 0, numerically.
fn numeric_transforms(robot: &dyn Robot) -> Result<String, CliError> {
    let chain = robot.chain();
    let mut text = String::from(
        "(a description given at run time: the symbolic transforms come from the derive; these are \
         the numeric transforms at q = 0)\n\n",
    );
    let mut write = |label: String, pose: &Isometry3<f64>| {
        text.push_str(&format!("{label} =\n"));
        let m = pose.to_homogeneous();
        for r in 0..4 {
            let row: Vec<String> = (0..4)
                .map(|c| format!("{:>10.6}", crate::output::clean(m[(r, c)])))
                .collect();
            text.push_str(&format!("  [{}]\n", row.join(", ")));
        }
        text.push('\n');
    };
    write("base".into(), chain.base());
    for i in 0..robot.dof() {
        if let Some(link) = chain.link_transform(i, 0.0) {
            write(format!("T_{}_{}(0)", i, i + 1), &link);
        }
    }
    write("tool".into(), chain.tool());
    let end = robot.forward(&vec![0.0; robot.dof()])?;
    write("T_0_tool(0), base to tool".into(), &end);
    Ok(text)
}

/// The column titles of the DH table in `convention`.
fn titles(convention: Convention) -> [&'static str; 7] {
    match convention {
        Convention::Modified => [
            "i",
            "name",
            "alpha_{i-1}",
            "a_{i-1}",
            "d_i",
            "theta_i",
            "limits",
        ],
        Convention::Standard => ["i", "name", "alpha_i", "a_i", "d_i", "theta_i", "limits"],
    }
}

/// One row's cells, as text.
fn cells(index: usize, joint: &Joint) -> [String; 7] {
    let variable = format!("q{}", index + 1);
    let (d, theta) = match joint.kind {
        JointKind::Revolute => (
            length(joint.d),
            with_variable(&variable, joint.sign, joint.theta, angle),
        ),
        JointKind::Prismatic => (
            with_variable(&variable, joint.sign, joint.d, length),
            angle(joint.theta),
        ),
    };
    let limits = match (joint.limits, joint.kind) {
        (Some(l), JointKind::Revolute) => format!(
            "[{:.0}°, {:.0}°]",
            l.lower.to_degrees(),
            l.upper.to_degrees()
        ),
        (Some(l), JointKind::Prismatic) => format!("[{} m, {} m]", l.lower, l.upper),
        (None, _) => "-".into(),
    };
    [
        (index + 1).to_string(),
        joint.name.to_string(),
        angle(joint.alpha),
        length(joint.a),
        d,
        theta,
        limits,
    ]
}

fn heading(description: &Description) -> String {
    format!(
        "{}: {} joints, {} DH convention",
        description.name,
        description.dof(),
        match description.convention {
            Convention::Modified => "modified (Craig)",
            Convention::Standard => "standard (Paul)",
        }
    )
}

fn text_table(description: &Description) -> String {
    let rows: Vec<[String; 7]> = description
        .joints
        .iter()
        .enumerate()
        .map(|(i, j)| cells(i, j))
        .collect();
    let titles = titles(description.convention);
    let width = |c: usize| {
        rows.iter()
            .map(|r| r[c].chars().count())
            .chain([titles[c].len()])
            .max()
            .unwrap_or(0)
    };
    let widths: Vec<usize> = (0..7).map(width).collect();
    let render = |cells: &[String]| {
        let mut line = String::new();
        for (cell, w) in cells.iter().zip(&widths) {
            line.push_str(&format!("{cell:<w$}  "));
        }
        line.trim_end().to_string() + "\n"
    };
    let mut text = heading(description) + "\n\n";
    text.push_str(&render(&titles.map(String::from)));
    for row in &rows {
        text.push_str(&render(row));
    }
    text.push_str(&transforms("base", &description.base));
    text.push_str(&transforms("tool", &description.tool));
    text
}

fn markdown_table(description: &Description) -> String {
    let titles = titles(description.convention);
    let mut text = format!("**{}**\n\n", heading(description));
    text.push_str(&format!("| {} |\n", titles.join(" | ")));
    text.push_str(&format!("|{}\n", "---|".repeat(titles.len())));
    for (i, joint) in description.joints.iter().enumerate() {
        text.push_str(&format!("| {} |\n", cells(i, joint).join(" | ")));
    }
    text.push('\n');
    text.push_str(&transforms("base", &description.base));
    text.push_str(&transforms("tool", &description.tool));
    text
}

fn transforms(label: &str, list: &[Elementary]) -> String {
    if list.is_empty() {
        return String::new();
    }
    let parts: Vec<String> = list
        .iter()
        .map(|e| match *e {
            Elementary::Tx(v) => format!("tx {}", length(v)),
            Elementary::Ty(v) => format!("ty {}", length(v)),
            Elementary::Tz(v) => format!("tz {}", length(v)),
            Elementary::Rx(v) => format!("rx {}", angle(v)),
            Elementary::Ry(v) => format!("ry {}", angle(v)),
            Elementary::Rz(v) => format!("rz {}", angle(v)),
        })
        .collect();
    format!("{label}: {}\n", parts.join(", "))
}

/// `±q + constant`, the constant rendered by `render` and left out when zero.
fn with_variable(variable: &str, sign: f64, constant: f64, render: fn(f64) -> String) -> String {
    let q = if sign < 0.0 {
        format!("-{variable}")
    } else {
        variable.to_string()
    };
    if constant == 0.0 {
        q
    } else if constant < 0.0 {
        format!("{q} - {}", render(-constant))
    } else {
        format!("{q} + {}", render(constant))
    }
}

fn length(v: f64) -> String {
    format!("{}", (v * 1e9).round() / 1e9)
}

/// An angle as a multiple of π when it is one (with a denominator up to 12), else in radians.
fn angle(v: f64) -> String {
    if v == 0.0 {
        return "0".into();
    }
    for denominator in [1i64, 2, 3, 4, 6, 12] {
        let numerator = v / PI * denominator as f64;
        if (numerator - numerator.round()).abs() < 1e-12 {
            let numerator = numerator.round() as i64;
            let sign = if numerator < 0 { "-" } else { "" };
            let magnitude = match numerator.abs() {
                1 => "pi".to_string(),
                n => format!("{n}*pi"),
            };
            return match denominator {
                1 => format!("{sign}{magnitude}"),
                d => format!("{sign}{magnitude}/{d}"),
            };
        }
    }
    format!("{v}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn angles_print_as_multiples_of_pi() {
        assert_eq!(angle(-PI / 2.0), "-pi/2");
        assert_eq!(angle(PI), "pi");
        assert_eq!(angle(2.0 * PI / 3.0), "2*pi/3");
        assert_eq!(angle(0.25), "0.25");
        assert_eq!(with_variable("q2", 1.0, -PI / 2.0, angle), "q2 - pi/2");
        assert_eq!(with_variable("q3", -1.0, 0.0, angle), "-q3");
    }
}
