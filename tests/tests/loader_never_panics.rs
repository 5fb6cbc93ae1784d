//! The loader never panics and never hangs: random and mutated documents each give `Ok` with a
//! sound description, or an error whose every diagnostic is placed in the text.
//!
//! Bounded to a few hundred cases per property so that it runs in seconds inside `cargo test`.

use std::time::{Duration, Instant};

use dh_runtime::{Description, LoadError};
use proptest::prelude::*;

const KR210: &str = include_str!("../../robots/kr210.yaml");

/// Values and fragments that have broken YAML loaders or expression parsers before.
const TOKENS: &[&str] = &[
    "0",
    "-0",
    "1e999",
    "-1e999",
    "1e-999",
    "1e308 * 10",
    ".nan",
    ".NaN",
    ".inf",
    "-.inf",
    "~",
    "null",
    "true",
    "pi//2",
    "(45/2)deg",
    "-45deg",
    "90degdeg",
    "q1",
    "q0",
    "q7",
    "q99999999999999999999999",
    "2*q2",
    "q2*q2",
    "q2 + q2",
    "1/q1",
    "1/0",
    "((((",
    "))",
    "-",
    "--",
    "deg",
    "π",
    "'q1'",
    "\"pi\"",
    "[",
    "]",
    "{",
    "}",
    ",",
    ":",
    ": ",
    "- ",
    "-",
    "?",
    "&a",
    "*a",
    "!!int",
    "!tag",
    "---",
    "...",
    "|",
    ">",
    "#",
    "\t",
    "\n",
    "\r\n",
    "\u{0}",
    "\u{feff}",
    "\"",
    "'",
    "%YAML 1.2",
    "@",
    "`",
    "{ a: 1 }",
    "[1, 2]",
    "[-185deg, 185deg]",
    "[1]",
    "[2, 1]",
    "revolute",
    "prismatic",
    "standard",
    "|\n  1\n  2\n",
    ">-\n  q1\n",
    "\"a\\nb\"",
    "joints:",
    "tool:",
    "base:",
    "name:",
    "alpha:",
    "theta:",
    "limits:",
    "type:",
    "tz:",
    "{}",
    "[]",
];

/// What every outcome must satisfy.
fn check(source: &str) -> Result<(), TestCaseError> {
    let started = Instant::now();
    let result = Description::from_yaml_str(source, "fuzz.yaml");
    prop_assert!(
        started.elapsed() < Duration::from_secs(2),
        "took {:?}",
        started.elapsed()
    );
    match result {
        Ok(description) => check_description(&description),
        Err(error) => check_error(&error),
    }
}

fn check_description(description: &Description) -> Result<(), TestCaseError> {
    prop_assert!(!description.joints.is_empty());
    prop_assert!(description.joints.len() <= dh_runtime::loader::MAX_JOINTS);
    for joint in description.joints.iter() {
        for value in [joint.alpha, joint.a, joint.d, joint.theta] {
            prop_assert!(value.is_finite(), "{joint:?}");
        }
        prop_assert!(joint.sign == 1.0 || joint.sign == -1.0, "{joint:?}");
        if let Some(limits) = joint.limits {
            prop_assert!(limits.lower.is_finite() && limits.upper.is_finite());
            prop_assert!(limits.lower < limits.upper, "{limits:?}");
        }
        if let Some(velocity) = joint.velocity {
            prop_assert!(velocity.is_finite() && velocity > 0.0);
        }
    }
    Ok(())
}

fn check_error(error: &LoadError) -> Result<(), TestCaseError> {
    prop_assert!(!error.diagnostics.is_empty());
    for diagnostic in &error.diagnostics {
        prop_assert!(diagnostic.line >= 1, "unplaced: {diagnostic:?}");
        prop_assert!(diagnostic.column >= 1, "unplaced: {diagnostic:?}");
        prop_assert!(diagnostic.width >= 1);
        prop_assert!(!diagnostic.message.is_empty());
        prop_assert!(!diagnostic.message.contains('\n'), "{diagnostic:?}");
        prop_assert!(diagnostic
            .label
            .as_ref()
            .is_none_or(|label| !label.contains('\n')));
        prop_assert!(
            diagnostic.source_line.is_some(),
            "no source line: {diagnostic:?}"
        );
    }
    let places: Vec<(usize, usize)> = error
        .diagnostics
        .iter()
        .map(|d| (d.line, d.column))
        .collect();
    let mut sorted = places.clone();
    sorted.sort();
    prop_assert_eq!(places, sorted, "not in file order");
    let rendered = error.to_string();
    prop_assert!(rendered.starts_with("error: "));
    prop_assert_eq!(
        rendered.matches("--> fuzz.yaml:").count(),
        error.diagnostics.len(),
        "{}",
        rendered
    );
    Ok(())
}

/// The largest char boundary at or below `index`.
fn floor_boundary(text: &str, index: usize) -> usize {
    let mut index = index.min(text.len());
    while !text.is_char_boundary(index) {
        index -= 1;
    }
    index
}

#[derive(Debug, Clone)]
enum Mutation {
    /// Cut the file at a byte position.
    Truncate(usize),
    /// Replace one character with a token.
    Replace(usize, &'static str),
    /// Insert a token.
    Insert(usize, &'static str),
    /// Swap two whitespace-separated words.
    Swap(usize, usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    let position = 0..KR210.len();
    let token = proptest::sample::select(TOKENS);
    prop_oneof![
        position.clone().prop_map(Mutation::Truncate),
        (position.clone(), token.clone()).prop_map(|(at, t)| Mutation::Replace(at, t)),
        (position, token).prop_map(|(at, t)| Mutation::Insert(at, t)),
        (0..200usize, 0..200usize).prop_map(|(a, b)| Mutation::Swap(a, b)),
    ]
}

fn apply(text: &str, mutation: &Mutation) -> String {
    match *mutation {
        Mutation::Truncate(at) => text[..floor_boundary(text, at)].to_string(),
        Mutation::Replace(at, token) => {
            let start = floor_boundary(text, at);
            let end = text[start..]
                .chars()
                .next()
                .map_or(start, |c| start + c.len_utf8());
            format!("{}{token}{}", &text[..start], &text[end..])
        }
        Mutation::Insert(at, token) => {
            let at = floor_boundary(text, at);
            format!("{}{token}{}", &text[..at], &text[at..])
        }
        Mutation::Swap(a, b) => {
            let mut words: Vec<&str> = text.split(' ').collect();
            let (a, b) = (a % words.len(), b % words.len());
            words.swap(a, b);
            words.join(" ")
        }
    }
}

/// A description of `count` joints whose fields are drawn from `TOKENS` or are sound.
fn generated_document() -> impl Strategy<Value = String> {
    let field = prop_oneof![
        3 => Just("0".to_string()),
        1 => proptest::sample::select(TOKENS).prop_map(str::to_string),
        1 => any::<f64>().prop_map(|x| format!("{x:e}")),
    ];
    let row = (
        field.clone(),
        field.clone(),
        field.clone(),
        field,
        any::<bool>(),
    );
    proptest::collection::vec(row, 0..70).prop_map(|rows| {
        let mut text = String::from("name: generated\njoints:\n");
        for (i, (alpha, a, d, theta, prismatic)) in rows.iter().enumerate() {
            let q = format!("q{}", i + 1);
            let (d, theta) = if *prismatic {
                (format!("{q} + {d}"), theta.clone())
            } else {
                (d.clone(), format!("{theta} - {q}"))
            };
            text.push_str(&format!(
                "  - {{ alpha: {alpha}, a: {a}, d: {d}, theta: {theta} }}\n"
            ));
        }
        text
    })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn mutated_kr210(mutations in proptest::collection::vec(mutation(), 1..4)) {
        let text = mutations.iter().fold(KR210.to_string(), |text, m| apply(&text, m));
        check(&text)?;
    }

    #[test]
    fn random_token_soup(tokens in proptest::collection::vec(proptest::sample::select(TOKENS), 0..60)) {
        check(&tokens.concat())?;
        check(&tokens.join(" "))?;
    }

    #[test]
    fn random_text(text in "[ -~\n\t]{0,300}") {
        check(&text)?;
    }

    #[test]
    fn generated_descriptions(text in generated_document()) {
        check(&text)?;
    }
}

#[test]
fn deep_nesting_is_an_error_not_a_stack_overflow() {
    for opener in ["[", "{a: ", "- ", "a:\n", "(", "-"] {
        let deep = opener.repeat(100_000);
        for text in [
            deep.clone(),
            format!("name: x\njoints: {deep}"),
            format!("name: x\njoints:\n  - {{ alpha: {deep} }}"),
        ] {
            check(&text).unwrap_or_else(|e| panic!("{opener:?}: {e}"));
        }
    }
}

#[test]
fn edge_counts_of_joints() {
    let rows = |n: usize| -> String {
        (1..=n)
            .map(|i| format!("  - {{ alpha: 0, a: 0.1, d: 0, theta: q{i} }}\n"))
            .collect()
    };
    for n in [0, 1, 63, 64, 65, 1000] {
        let text = format!("name: x\njoints:\n{}", rows(n));
        check(&text).unwrap_or_else(|e| panic!("{n} joints: {e}"));
        assert_eq!(
            Description::from_yaml_str(&text, "x").is_ok(),
            (1..=64).contains(&n),
            "{n} joints"
        );
    }
}
