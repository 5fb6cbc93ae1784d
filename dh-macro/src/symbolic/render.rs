//! Rendering polynomials and transforms as plain text (`cos(q2 + q3)`) and LaTeX (`\cos(q_{2} + q_{3})`).

use super::angle::Angle;
use super::matrix::Transform;
use super::model::Named;
use super::poly::{Atom, Poly};

/// The notation to render in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Style {
    /// `-1.25*sin(q2)*cos(q1 + q3)`.
    Text,
    /// `-1.25 \sin(q_{2}) \cos(q_{1} + q_{3})`.
    Latex,
}

fn variable(joint: usize, style: Style) -> String {
    match style {
        Style::Text => format!("q{}", joint + 1),
        Style::Latex => format!("q_{{{}}}", joint + 1),
    }
}

fn angle(a: &Angle, style: Style) -> String {
    let mut out = String::new();
    for (n, &(joint, coefficient)) in a.terms.iter().enumerate() {
        let sign = if coefficient < 0 { "-" } else { "+" };
        match (n, coefficient < 0) {
            (0, false) => {}
            (0, true) => out.push('-'),
            _ => out.push_str(&format!(" {sign} ")),
        }
        let magnitude = coefficient.unsigned_abs();
        if magnitude != 1 {
            out.push_str(&magnitude.to_string());
            out.push_str(if style == Style::Text { "*" } else { " " });
        }
        out.push_str(&variable(joint, style));
    }
    if a.offset != 0.0 {
        let sign = if a.offset < 0.0 { '-' } else { '+' };
        out.push_str(&format!(" {sign} {}", a.offset.abs()));
    }
    out
}

fn atom(a: &Atom, style: Style) -> String {
    let (function, argument) = match (a, style) {
        (Atom::Var(j), _) => return variable(*j, style),
        (Atom::Cos(x), Style::Text) => ("cos", x),
        (Atom::Sin(x), Style::Text) => ("sin", x),
        (Atom::Cos(x), Style::Latex) => ("\\cos", x),
        (Atom::Sin(x), Style::Latex) => ("\\sin", x),
    };
    format!("{function}({})", angle(argument, style))
}

/// One polynomial: terms in canonical order, the constant last.
pub fn poly(p: &Poly, style: Style) -> String {
    let times = if style == Style::Text { "*" } else { " " };
    let mut terms: Vec<_> = p.terms().filter(|(m, _)| !m.is_empty()).collect();
    terms.extend(p.terms().filter(|(m, _)| m.is_empty()));
    if terms.is_empty() {
        return "0".into();
    }
    let mut out = String::new();
    for (n, (monomial, coefficient)) in terms.into_iter().enumerate() {
        let negative = coefficient < 0.0;
        match (n, negative) {
            (0, false) => {}
            (0, true) => out.push('-'),
            (_, false) => out.push_str(" + "),
            (_, true) => out.push_str(" - "),
        }
        let magnitude = coefficient.abs();
        let factors: Vec<String> = monomial.iter().map(|a| atom(a, style)).collect();
        if factors.is_empty() || magnitude != 1.0 {
            out.push_str(&magnitude.to_string());
            if !factors.is_empty() {
                out.push_str(times);
            }
        }
        out.push_str(&factors.join(times));
    }
    out
}

/// The 4×4 matrix of `t` as rendered entries, bottom row included.
pub fn cells(t: &Transform, style: Style) -> [[String; 4]; 4] {
    let entries = t.entries();
    std::array::from_fn(|i| {
        std::array::from_fn(|j| match i {
            3 => if j == 3 { "1" } else { "0" }.to_string(),
            _ => poly(entries[4 * i + j], style),
        })
    })
}

/// `T_1_2 =` followed by one bracketed, comma-separated, column-aligned row per line.
pub fn text_matrix(named: &Named) -> String {
    let cells = cells(&named.transform, Style::Text);
    let widths: [usize; 4] =
        std::array::from_fn(|j| cells.iter().map(|row| row[j].len()).max().unwrap_or(0));
    let mut out = format!("{} =\n", named.name);
    for row in &cells {
        let padded: Vec<String> = row
            .iter()
            .enumerate()
            .map(|(j, cell)| {
                if j == 3 {
                    cell.clone()
                } else {
                    format!("{:width$}", format!("{cell},"), width = widths[j] + 1)
                }
            })
            .collect();
        out.push_str(&format!("  [{}]\n", padded.join(" ")));
    }
    out
}

/// `T_{1,2} &= \begin{bmatrix} ... \end{bmatrix}`.
pub fn latex_matrix(named: &Named) -> String {
    let parts: Vec<String> = named
        .name
        .trim_start_matches("T_")
        .split('_')
        .map(|p| match p.parse::<usize>() {
            Ok(_) => p.to_string(),
            Err(_) if p.len() == 1 => p.to_string(),
            Err(_) => format!("\\mathrm{{{p}}}"),
        })
        .collect();
    let rows: Vec<String> = cells(&named.transform, Style::Latex)
        .iter()
        .map(|row| row.join(" & "))
        .collect();
    format!(
        "T_{{{}}} &= \\begin{{bmatrix}} {} \\end{{bmatrix}}",
        parts.join(","),
        rows.join(" \\\\ ")
    )
}

/// Every shown transform in one LaTeX `aligned` environment.
pub fn latex_document(shown: &[Named]) -> String {
    let lines: Vec<String> = shown.iter().map(latex_matrix).collect();
    format!(
        "\\begin{{aligned}}\n{}\n\\end{{aligned}}\n",
        lines.join(" \\\\\n")
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sums_products_and_constants_read_naturally() {
        let q23 = Angle::joint(1).combine(&Angle::joint(2), 1);
        let p = Poly::sin(&q23)
            .scaled(-0.054)
            .add(&Poly::cos(&Angle::joint(0)).mul(&Poly::sin(&Angle::joint(1))))
            .add(&Poly::constant(0.35));
        assert_eq!(
            poly(&p, Style::Text),
            "cos(q1)*sin(q2) - 0.054*sin(q2 + q3) + 0.35"
        );
        assert_eq!(
            poly(&p, Style::Latex),
            "\\cos(q_{1}) \\sin(q_{2}) - 0.054 \\sin(q_{2} + q_{3}) + 0.35"
        );
        assert_eq!(poly(&Poly::zero(), Style::Text), "0");
        assert_eq!(poly(&Poly::var(2).scaled(-1.0), Style::Text), "-q3");
    }
}
