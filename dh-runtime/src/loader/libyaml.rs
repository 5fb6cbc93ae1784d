//! The one module that uses serde_yaml (libyaml, the reference YAML implementation).
//!
//! serde_yaml keeps no positions on values, so the located tree comes from yaml-rust2; but when
//! a file is not valid YAML at all, libyaml's message says what it was parsing and where that
//! construct started ("did not find expected ',' or ']' ... while parsing a flow sequence started
//! at line 7 column 5"), which yaml-rust2's does not. Keeping serde_yaml here, behind one function,
//! lets it be swapped out in one place.

use super::Diagnostic;

/// libyaml slows down quadratically with nesting depth and with size; past these it is not asked.
const MAX_FLOW_DEPTH: usize = 64;
const MAX_SOURCE_BYTES: usize = 1 << 20;

/// libyaml's account of a syntax error in `source`, if it finds one and can place it.
pub(super) fn syntax_error(source: &str) -> Option<Diagnostic> {
    if source.len() > MAX_SOURCE_BYTES || flow_depth(source) > MAX_FLOW_DEPTH {
        return None;
    }
    let error = serde_yaml::from_str::<serde_yaml::Value>(source).err()?;
    let location = error.location()?;
    let (problem, context) = split_message(&error.to_string());
    let mut diagnostic = Diagnostic::new(
        location.line(),
        location.column(),
        format!("invalid YAML: {}", problem.text),
    )
    .with_label("the YAML parser stopped here");
    if let Some(context) = context {
        let place = match context.place {
            Some((line, column)) => format!(" that starts at line {line}, column {column}"),
            None => String::new(),
        };
        diagnostic = diagnostic.with_label(format!("{}{place}", context.text));
    }
    Some(diagnostic)
}

/// The deepest nesting of `[` and `{`, counted roughly (brackets in quotes and comments count too,
/// which only makes the guard more cautious).
fn flow_depth(source: &str) -> usize {
    let (mut depth, mut deepest) = (0usize, 0usize);
    for byte in source.bytes() {
        match byte {
            b'[' | b'{' => {
                depth += 1;
                deepest = deepest.max(depth);
            }
            b']' | b'}' => depth = depth.saturating_sub(1),
            _ => {}
        }
    }
    deepest
}

/// One clause of libyaml's message, with its `at line L column C` taken out.
#[derive(Debug, PartialEq)]
struct Clause {
    text: String,
    place: Option<(usize, usize)>,
}

/// Splits "problem at line 3 column 1, while parsing X at line 2 column 9" into its two clauses.
fn split_message(message: &str) -> (Clause, Option<Clause>) {
    match message.split_once(", while ") {
        Some((problem, context)) => (clause(problem), Some(clause(&format!("while {context}")))),
        None => (clause(message), None),
    }
}

fn clause(text: &str) -> Clause {
    if let Some((head, tail)) = text.rsplit_once(" at line ") {
        if let Some((line, column)) = tail.split_once(" column ") {
            if let (Ok(line), Ok(column)) = (line.trim().parse(), column.trim().parse()) {
                return Clause {
                    text: head.to_string(),
                    place: Some((line, column)),
                };
            }
        }
    }
    Clause {
        text: text.to_string(),
        place: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_split_into_problem_and_context() {
        let (problem, context) = split_message(
            "did not find expected ',' or ']' at line 3 column 1, while parsing a flow sequence at line 2 column 9",
        );
        assert_eq!(problem.text, "did not find expected ',' or ']'");
        assert_eq!(problem.place, Some((3, 1)));
        let context = context.unwrap();
        assert_eq!(context.text, "while parsing a flow sequence");
        assert_eq!(context.place, Some((2, 9)));
    }

    #[test]
    fn unclosed_flow_sequence_is_located() {
        let diagnostic = syntax_error("name: x\njoints: [1, 2\n").unwrap();
        assert!(diagnostic.line >= 2, "{diagnostic:?}");
        assert!(diagnostic.message.starts_with("invalid YAML"));
        assert!(diagnostic.label.unwrap().contains("flow sequence"));
    }

    #[test]
    fn deep_nesting_is_not_handed_to_libyaml() {
        assert_eq!(flow_depth("a: [{b: [1]}, [2]]"), 3);
        let deep = "[".repeat(100_000);
        let started = std::time::Instant::now();
        assert_eq!(syntax_error(&deep), None);
        assert!(started.elapsed() < std::time::Duration::from_secs(1));
    }

    #[test]
    fn valid_yaml_has_no_syntax_error() {
        assert_eq!(syntax_error("a: [1, 2]\n"), None);
    }
}
