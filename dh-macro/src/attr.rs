//! Reading `#[dh(file = "...")]` and checking the item the derive is on.
//!
//! Every independent problem is collected (as serde_derive's `Ctxt` does) and reported together, each
//! on the span of the part that is wrong: the `enum` keyword, the fields, the generics, the attribute,
//! the key or the value.

use syn::punctuated::Punctuated;
use syn::spanned::Spanned;
use syn::{Data, DeriveInput, Expr, Fields, Lit, Meta, Token};

/// The keys `#[dh(...)]` accepts.
const KEYS: &[&str] = &["file"];

/// What the attribute should look like, quoted in messages.
const EXPECTED_ATTRIBUTE: &str = "expected `#[dh(file = \"robot.yaml\")]`";

/// The parsed `#[dh(...)]` attribute.
pub struct DhAttr {
    /// The `file = "..."` literal; errors about the file are attached to its span.
    pub file: syn::LitStr,
}

/// Checks that `input` is a plain unit struct and reads its single `#[dh(file = "...")]` attribute.
///
/// All problems found are returned together, combined into one [`syn::Error`].
pub fn parse(input: &DeriveInput) -> Result<DhAttr, syn::Error> {
    let mut errors = Errors::default();
    check_shape(input, &mut errors);
    let file = read_attributes(input, &mut errors);
    errors.finish()?;
    match file {
        Some(file) => Ok(DhAttr { file }),
        // `read_attributes` reports a missing `file`, so this is unreachable in practice; a typed
        // error keeps it a compile error rather than a panic.
        None => Err(syn::Error::new_spanned(&input.ident, EXPECTED_ATTRIBUTE)),
    }
}

/// Errors collected so far; empty means success.
#[derive(Default)]
struct Errors(Option<syn::Error>);

impl Errors {
    fn push(&mut self, error: syn::Error) {
        match &mut self.0 {
            Some(first) => first.combine(error),
            None => self.0 = Some(error),
        }
    }

    fn finish(self) -> Result<(), syn::Error> {
        self.0.map_or(Ok(()), Err)
    }
}

/// The derive needs a unit struct without generics: the kinematics are a property of the type alone.
fn check_shape(input: &DeriveInput, errors: &mut Errors) {
    let name = &input.ident;
    match &input.data {
        Data::Struct(data) => match &data.fields {
            Fields::Unit => {}
            fields => errors.push(syn::Error::new(
                fields.span(),
                format!(
                    "`#[derive(Kinematics)]` needs a unit struct, but `{name}` has fields; \
                     write `pub struct {name};` (the robot's data comes from the YAML file)"
                ),
            )),
        },
        Data::Enum(data) => errors.push(syn::Error::new(
            data.enum_token.span,
            format!(
                "`#[derive(Kinematics)]` needs a unit struct, found an enum; \
                 write `pub struct {name};`"
            ),
        )),
        Data::Union(data) => errors.push(syn::Error::new(
            data.union_token.span,
            format!(
                "`#[derive(Kinematics)]` needs a unit struct, found a union; \
                 write `pub struct {name};`"
            ),
        )),
    }
    if !input.generics.params.is_empty() || input.generics.where_clause.is_some() {
        errors.push(syn::Error::new_spanned(
            &input.generics,
            format!(
                "`#[derive(Kinematics)]` does not support generics: one YAML file describes one \
                 robot; remove the generics and write `pub struct {name};`"
            ),
        ));
    }
}

/// Reads every `#[dh(...)]` attribute and returns the one `file = "..."` literal, if there is exactly one.
fn read_attributes(input: &DeriveInput, errors: &mut Errors) -> Option<syn::LitStr> {
    let mut file: Option<syn::LitStr> = None;
    let mut seen_attribute = false;
    for attr in input.attrs.iter().filter(|attr| attr.path().is_ident("dh")) {
        seen_attribute = true;
        let list = match &attr.meta {
            Meta::List(list) => list,
            Meta::Path(_) | Meta::NameValue(_) => {
                errors.push(syn::Error::new_spanned(
                    attr,
                    format!("{EXPECTED_ATTRIBUTE}, found `{}`", render_attribute(attr)),
                ));
                continue;
            }
        };
        let items = match list.parse_args_with(Punctuated::<Meta, Token![,]>::parse_terminated) {
            Ok(items) => items,
            Err(error) => {
                errors.push(syn::Error::new(
                    error.span(),
                    format!("{error}; {EXPECTED_ATTRIBUTE}"),
                ));
                continue;
            }
        };
        if items.is_empty() {
            errors.push(syn::Error::new_spanned(
                attr,
                format!("{EXPECTED_ATTRIBUTE}, found an empty `#[dh()]`"),
            ));
        }
        for item in &items {
            match read_file_key(item) {
                Ok(literal) => {
                    if file.is_some() {
                        errors.push(syn::Error::new_spanned(
                            item,
                            "`file` is given twice; keep one `#[dh(file = \"...\")]`",
                        ));
                    } else {
                        file = Some(literal);
                    }
                }
                Err(error) => errors.push(error),
            }
        }
    }
    if !seen_attribute {
        errors.push(syn::Error::new_spanned(
            &input.ident,
            format!(
                "missing the robot's description file: {EXPECTED_ATTRIBUTE} on `{}`, \
                 with a path relative to the crate's Cargo.toml",
                input.ident
            ),
        ));
    }
    file
}

/// One item of `#[dh(...)]`: must be `file = "literal"`.
fn read_file_key(item: &Meta) -> Result<syn::LitStr, syn::Error> {
    let key = item.path();
    if !key.is_ident("file") {
        let found = key
            .get_ident()
            .map(ToString::to_string)
            .unwrap_or_else(|| render_tokens(key));
        // With a likely typo the suggestion says it all, unless there are other keys to list too.
        let message = match closest_key(&found) {
            Some(close) if KEYS.len() == 1 => {
                format!("unknown key `{found}` in `#[dh(...)]`; did you mean `{close}`?")
            }
            Some(close) => format!(
                "unknown key `{found}` in `#[dh(...)]`; did you mean `{close}`? expected {}",
                expected_keys()
            ),
            None => format!(
                "unknown key `{found}` in `#[dh(...)]`, expected {}",
                expected_keys()
            ),
        };
        return Err(syn::Error::new_spanned(key, message));
    }
    match item {
        Meta::NameValue(name_value) => match &name_value.value {
            Expr::Lit(syn::ExprLit {
                lit: Lit::Str(literal),
                ..
            }) => Ok(literal.clone()),
            value => Err(syn::Error::new_spanned(
                value,
                format!(
                    "expected a string literal path like `file = \"robot.yaml\"`, found `{}`",
                    render_tokens(value)
                ),
            )),
        },
        Meta::Path(_) | Meta::List(_) => Err(syn::Error::new_spanned(
            item,
            "`file` needs a value: write `file = \"robot.yaml\"`, a path relative to the crate's Cargo.toml",
        )),
    }
}

/// `` `file` `` or `` one of `a`, `b` ``.
fn expected_keys() -> String {
    let quoted: Vec<String> = KEYS.iter().map(|key| format!("`{key}`")).collect();
    match quoted.as_slice() {
        [one] => one.clone(),
        many => format!("one of {}", many.join(", ")),
    }
}

/// The accepted key nearest to `found`, if it is close enough to be a likely typo.
fn closest_key(found: &str) -> Option<&'static str> {
    KEYS.iter()
        .map(|key| (edit_distance(found, key), *key))
        .filter(|(distance, key)| *distance <= key.len().div_ceil(2).max(1))
        .min_by_key(|(distance, _)| *distance)
        .map(|(_, key)| key)
}

/// Levenshtein distance over chars, with adjacent transpositions counting one (optimal string alignment).
pub(crate) fn edit_distance(a: &str, b: &str) -> usize {
    let a: Vec<char> = a.chars().collect();
    let b: Vec<char> = b.chars().collect();
    // rows[i][j]: distance between a[..i] and b[..j]; only three rows are live.
    let mut before: Vec<usize> = vec![0; b.len() + 1];
    let mut previous: Vec<usize> = (0..=b.len()).collect();
    let mut current: Vec<usize> = vec![0; b.len() + 1];
    for i in 1..=a.len() {
        current[0] = i;
        for j in 1..=b.len() {
            let substitution = previous[j - 1] + usize::from(a[i - 1] != b[j - 1]);
            let mut best = substitution.min(previous[j] + 1).min(current[j - 1] + 1);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                best = best.min(before[j - 2] + 1);
            }
            current[j] = best;
        }
        std::mem::swap(&mut before, &mut previous);
        std::mem::swap(&mut previous, &mut current);
    }
    previous[b.len()]
}

/// `#[dh = "x"]` as the user wrote it, for messages.
fn render_attribute(attr: &syn::Attribute) -> String {
    format!("#[{}]", render_tokens(&attr.meta))
}

/// Tokens as text with the spacing rustc prints (`dh = "x"`, not `dh = "x" ` or `dh="x"`).
fn render_tokens(tokens: &impl quote::ToTokens) -> String {
    tokens.to_token_stream().to_string()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The `file` value, or every error message joined by newlines.
    fn parse_str(source: &str) -> Result<String, String> {
        let input: DeriveInput = syn::parse_str(source).expect("test input is valid Rust");
        parse(&input)
            .map(|attr| attr.file.value())
            .map_err(|error| {
                error
                    .into_iter()
                    .map(|e| e.to_string())
                    .collect::<Vec<_>>()
                    .join("\n")
            })
    }

    #[test]
    fn accepts_unit_struct_with_file() {
        let attr = parse_str("#[dh(file = \"kr210.yaml\")] pub struct Kr210;").unwrap();
        assert_eq!(attr, "kr210.yaml");
    }

    #[test]
    fn accepts_trailing_comma_and_other_attributes() {
        let attr = parse_str("#[derive(Debug)] #[dh(file = \"a.yaml\",)] struct A;").unwrap();
        assert_eq!(attr, "a.yaml");
    }

    #[test]
    fn reports_shape_and_attribute_problems_together() {
        let message = parse_str("enum E { A }").unwrap_err();
        assert!(message.contains("found an enum"), "{message}");
        assert!(
            message.contains("missing the robot's description file"),
            "{message}"
        );
    }

    #[test]
    fn rejects_fields_and_generics() {
        let message = parse_str("#[dh(file = \"a\")] struct A<T>(T);").unwrap_err();
        assert!(message.contains("has fields"), "{message}");
        assert!(message.contains("does not support generics"), "{message}");
    }

    #[test]
    fn rejects_malformed_attributes() {
        for (source, expected) in [
            ("#[dh = \"x\"] struct A;", "found `#[dh = \"x\"]`"),
            ("#[dh] struct A;", "found `#[dh]`"),
            ("#[dh()] struct A;", "empty `#[dh()]`"),
            ("#[dh(file)] struct A;", "`file` needs a value"),
            ("#[dh(file = 3)] struct A;", "found `3`"),
            ("#[dh(file = \"a\" \"b\")] struct A;", "expected `#[dh(file"),
        ] {
            let message = parse_str(source).unwrap_err();
            assert!(message.contains(expected), "{source}: {message}");
        }
    }

    #[test]
    fn suggests_the_nearest_key() {
        let message = parse_str("#[dh(fiel = \"a\")] struct A;").unwrap_err();
        assert!(
            message.contains("unknown key `fiel` in `#[dh(...)]`; did you mean `file`?"),
            "{message}"
        );
        let message = parse_str("#[dh(robot = \"a\")] struct A;").unwrap_err();
        assert!(message.ends_with("expected `file`"), "{message}");
    }

    #[test]
    fn rejects_file_given_twice() {
        for source in [
            "#[dh(file = \"a\", file = \"b\")] struct A;",
            "#[dh(file = \"a\")] #[dh(file = \"b\")] struct A;",
        ] {
            let message = parse_str(source).unwrap_err();
            assert!(message.contains("given twice"), "{source}: {message}");
        }
    }

    #[test]
    fn edit_distance_counts_typos() {
        assert_eq!(edit_distance("file", "file"), 0);
        assert_eq!(edit_distance("fiel", "file"), 1);
        assert_eq!(edit_distance("fil", "file"), 1);
        assert_eq!(edit_distance("path", "file"), 4);
        assert_eq!(edit_distance("", "file"), 4);
    }
}
