//! Rendering a [`LoadError`] the way rustc renders its errors:
//!
//! ```text
//! error: unknown key `alpah`, expected one of `alpha`, `a`, `d`, `theta`, `name`, `type`, `limits`, `velocity`
//!   --> robots/kr210.yaml:8:22
//!    |
//!  8 |   - { name: joint_1, alpah: 0, a: 0, d: 0.75, theta: q1 }
//!    |                      ^^^^^ did you mean `alpha`?
//!    |
//!    = note: at `joints[1].alpah`
//! ```

use std::fmt::{self, Write};

use super::{Diagnostic, LoadError};

/// Tabs in a source line are shown as this many spaces, in the line and under it alike.
const TAB_WIDTH: usize = 4;

impl fmt::Display for LoadError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        for (index, diagnostic) in self.diagnostics.iter().enumerate() {
            if index > 0 {
                f.write_char('\n')?;
            }
            f.write_str(&render(&self.origin, diagnostic))?;
        }
        Ok(())
    }
}

/// One diagnostic as a block of text ending in a newline.
pub(super) fn render(origin: &str, diagnostic: &Diagnostic) -> String {
    let mut out = format!("error: {}\n", diagnostic.message);
    let gutter = " ".repeat(digits(diagnostic.line) + 1);
    if diagnostic.line == 0 {
        let _ = writeln!(out, "{gutter}--> {origin}");
    } else {
        let _ = writeln!(
            out,
            "{gutter}--> {origin}:{}:{}",
            diagnostic.line, diagnostic.column
        );
    }
    let mut has_bar = false;
    if let Some(source) = diagnostic
        .source_line
        .as_deref()
        .filter(|_| diagnostic.line >= 1)
    {
        let (shown, caret_start, caret_width) = expand(source, diagnostic.column, diagnostic.width);
        let (shown, caret_start, caret_width) = window(&shown, caret_start, caret_width);
        let _ = writeln!(out, "{gutter} |");
        let _ = writeln!(out, " {} | {}", diagnostic.line, shown.trim_end());
        let carets = "^".repeat(caret_width);
        let _ = write!(out, "{gutter} | {}{carets}", " ".repeat(caret_start));
        if let Some(label) = &diagnostic.label {
            let _ = write!(out, " {label}");
        }
        out.push('\n');
        has_bar = true;
    }
    let notes: Vec<String> = diagnostic
        .key
        .iter()
        .map(|key| format!("note: at `{key}`"))
        .chain(diagnostic.help.iter().map(|help| format!("help: {help}")))
        .chain(
            // Without a source line the label would be lost; keep it as a note.
            diagnostic
                .label
                .iter()
                .filter(|_| !has_bar)
                .map(|label| format!("note: {label}")),
        )
        .collect();
    if !notes.is_empty() && has_bar {
        let _ = writeln!(out, "{gutter} |");
    }
    for note in notes {
        let _ = writeln!(out, "{gutter} = {note}");
    }
    out
}

/// Longest source line shown, in characters; longer lines are cut around the caret.
const MAX_SHOWN: usize = 120;
/// How much of a cut line is kept before the caret.
const CONTEXT_BEFORE: usize = 40;

/// Cuts an expanded line longer than [`MAX_SHOWN`] down to a window around the caret, marking
/// the cuts with `...`, and moves the caret with it.
fn window(shown: &str, caret_start: usize, caret_width: usize) -> (String, usize, usize) {
    let length = shown.chars().count();
    if length <= MAX_SHOWN {
        return (shown.to_string(), caret_start, caret_width);
    }
    let first = caret_start.saturating_sub(CONTEXT_BEFORE);
    let last = (first + MAX_SHOWN).min(length);
    let mut text: String = if first > 0 {
        "...".into()
    } else {
        String::new()
    };
    let prefix = text.len();
    text.extend(shown.chars().skip(first).take(last - first));
    if last < length {
        text.push_str("...");
    }
    let caret_width = caret_width.min(last.saturating_sub(caret_start)).max(1);
    (text, caret_start - first + prefix, caret_width)
}

fn digits(mut number: usize) -> usize {
    let mut count = 1;
    while number >= 10 {
        number /= 10;
        count += 1;
    }
    count
}

/// The line with tabs expanded, and where the caret starts and how wide it is in the expanded
/// line, given a 1-based character column and width in the original. Control characters are
/// shown as `?` so that a hostile line cannot garble the terminal.
fn expand(line: &str, column: usize, width: usize) -> (String, usize, usize) {
    let mut shown = String::new();
    let mut shown_width = 0usize;
    let mut caret_start = None;
    let mut caret_end = None;
    let first = column.saturating_sub(1);
    for (index, c) in line.chars().enumerate() {
        if index == first {
            caret_start = Some(shown_width);
        }
        if index == first + width {
            caret_end = Some(shown_width);
        }
        match c {
            '\t' => {
                shown.push_str(&" ".repeat(TAB_WIDTH));
                shown_width += TAB_WIDTH;
            }
            c if c.is_control() => {
                shown.push('?');
                shown_width += 1;
            }
            c => {
                shown.push(c);
                shown_width += 1;
            }
        }
    }
    // A caret past the end of the line (e.g. "unexpected end of line") sits just after it.
    let start = caret_start.unwrap_or(shown_width);
    let end = caret_end.unwrap_or(shown_width).max(start + 1);
    (shown, start, end - start)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn diagnostic() -> Diagnostic {
        Diagnostic::new(8, 22, "unknown key `alpah`")
            .with_width(5)
            .with_key("joints[1].alpah")
            .with_label("did you mean `alpha`?")
    }

    #[test]
    fn renders_like_rustc() {
        let mut d = diagnostic();
        d.source_line = Some("  - { name: joint_1, alpah: 0, a: 0, d: 0.75, theta: q1 }".into());
        let expected = "\
error: unknown key `alpah`
  --> robots/kr210.yaml:8:22
   |
 8 |   - { name: joint_1, alpah: 0, a: 0, d: 0.75, theta: q1 }
   |                      ^^^^^ did you mean `alpha`?
   |
   = note: at `joints[1].alpah`
";
        assert_eq!(render("robots/kr210.yaml", &d), expected);
    }

    #[test]
    fn gutter_grows_with_the_line_number() {
        let mut d = Diagnostic::new(120, 1, "oops");
        d.source_line = Some("x".into());
        assert_eq!(
            render("f", &d),
            "error: oops\n    --> f:120:1\n     |\n 120 | x\n     | ^\n"
        );
    }

    #[test]
    fn long_lines_are_cut_around_the_caret() {
        let line = "x".repeat(1000);
        let (text, start, width) = window(&line, 500, 3);
        assert_eq!(text.chars().count(), 3 + MAX_SHOWN + 3);
        assert!(text.starts_with("...x") && text.ends_with("x..."));
        assert_eq!((start, width), (3 + CONTEXT_BEFORE, 3));
        let (text, start, _) = window(&line, 2, 1);
        assert!(!text.starts_with("...") && text.ends_with("..."));
        assert_eq!(start, 2);
        let (_, _, width) = window(&line, 990, 500);
        assert_eq!(width, 10);
        assert_eq!(window("short", 1, 2), ("short".into(), 1, 2));
    }

    #[test]
    fn tabs_and_line_ends() {
        assert_eq!(expand("\tab", 2, 1), ("    ab".into(), 4, 1));
        assert_eq!(expand("ab", 3, 1), ("ab".into(), 2, 1));
        assert_eq!(expand("ab", 9, 4), ("ab".into(), 2, 1));
        assert_eq!(expand("a\u{1b}b", 3, 1), ("a?b".into(), 2, 1));
    }

    #[test]
    fn unlocated_errors_show_the_origin_and_keep_the_label() {
        let error = LoadError::unlocated("robots/missing.yaml", "cannot read it");
        assert_eq!(
            error.to_string(),
            "error: cannot read it\n  --> robots/missing.yaml\n"
        );
        let d = Diagnostic::new(0, 0, "m").with_label("l");
        assert_eq!(render("o", &d), "error: m\n  --> o\n   = note: l\n");
    }
}
