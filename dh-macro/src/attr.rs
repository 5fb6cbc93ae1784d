//! Reading `#[dh(file = "...")]` (or `#[dh(urdf = "...", base = "...", tip = "...")]`) and checking
//! the item the derive is on.
//!
//! Every independent problem is collected (as serde_derive's `Ctxt` does) and reported together, each
//! on the span of the part that is wrong: the `enum` keyword, the fields, the generics, the attribute,
//! the key or the value.

use dh_runtime::loader::suggest::closest;
use syn::punctuated::Punctuated;
use syn::spanned::Spanned;
use syn::{Data, DeriveInput, Expr, Fields, Lit, Meta, Token};

/// The keys `#[dh(...)]` accepts, each with a string value.
const KEYS: &[&str] = &["file", "urdf", "base", "tip"];

/// The flag that asks for the `GENERATED_SOURCE` constant: printing the generated code readably
/// parses all of it with syn, which at the opt-level 0 proc-macros are built with costs more than
/// the rest of the derive, so only robots that show their code pay for it.
const GENERATED_SOURCE_FLAG: &str = "generated_source";

/// What the attribute should look like, quoted in messages.
const EXPECTED_ATTRIBUTE: &str = "expected `#[dh(file = \"robot.yaml\")]` or `#[dh(urdf = \"robot.urdf\", base = \"base_link\", tip = \"tool0\")]`";

/// Which kind of file describes the robot.
pub enum Source {
    /// `file = "robot.yaml"`: the project's YAML format.
    Yaml,
    /// `urdf = "robot.urdf"`: a chain of a URDF, from `base` (default: the root link) to `tip`
    /// (default: the only leaf).
    Urdf {
        /// The `base = "..."` literal.
        base: Option<syn::LitStr>,
        /// The `tip = "..."` literal.
        tip: Option<syn::LitStr>,
    },
}

/// The parsed `#[dh(...)]` attribute.
pub struct DhAttr {
    /// The `file = "..."` or `urdf = "..."` literal; errors about the file are attached to its span.
    pub file: syn::LitStr,
    /// What the file is.
    pub source: Source,
    /// Whether the `generated_source` flag asks for the `GENERATED_SOURCE` constant.
    pub generated_source: bool,
}

/// Checks that `input` is a plain unit struct and reads its `#[dh(...)]` attribute.
///
/// All problems found are returned together, combined into one [`syn::Error`].
pub fn parse(input: &DeriveInput) -> Result<DhAttr, syn::Error> {
    let mut errors = Errors::default();
    check_shape(input, &mut errors);
    let keys = read_attributes(input, &mut errors);
    let attr = combine(keys, &mut errors);
    errors.finish()?;
    // `read_attributes` and `combine` report a missing file, so this is unreachable in practice;
    // a typed error keeps it a compile error rather than a panic.
    attr.ok_or_else(|| syn::Error::new_spanned(&input.ident, EXPECTED_ATTRIBUTE))
}

/// The keys given, each at most once.
#[derive(Default)]
struct Keys {
    file: Option<(syn::Path, syn::LitStr)>,
    urdf: Option<(syn::Path, syn::LitStr)>,
    base: Option<(syn::Path, syn::LitStr)>,
    tip: Option<(syn::Path, syn::LitStr)>,
    generated_source: bool,
}

/// Checks that the keys fit together: `file` or `urdf`, not both; `base` and `tip` only with `urdf`.
fn combine(keys: Keys, errors: &mut Errors) -> Option<DhAttr> {
    if let (Some(_), Some((urdf_key, _))) = (&keys.file, &keys.urdf) {
        errors.push(syn::Error::new_spanned(
            urdf_key,
            "`file` and `urdf` are mutually exclusive: give the robot's YAML file (`file = \"...\"`) \
             or its URDF (`urdf = \"...\"`), not both",
        ));
        return None;
    }
    if keys.urdf.is_none() {
        for (key, _) in keys.base.iter().chain(&keys.tip) {
            let name = key.get_ident().map(ToString::to_string).unwrap_or_default();
            errors.push(syn::Error::new_spanned(
                key,
                format!(
                    "`{name}` names a link of a URDF and goes with `urdf = \"robot.urdf\"`; a YAML \
                     description (`file = \"...\"`) has no links"
                ),
            ));
        }
    }
    match (keys.file, keys.urdf) {
        (Some((_, file)), None) => Some(DhAttr {
            file,
            source: Source::Yaml,
            generated_source: keys.generated_source,
        }),
        (None, Some((_, file))) => Some(DhAttr {
            file,
            source: Source::Urdf {
                base: keys.base.map(|(_, literal)| literal),
                tip: keys.tip.map(|(_, literal)| literal),
            },
            generated_source: keys.generated_source,
        }),
        _ => None,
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

/// Reads every `#[dh(...)]` attribute and returns the keys it gives.
fn read_attributes(input: &DeriveInput, errors: &mut Errors) -> Keys {
    let mut keys = Keys::default();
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
            if item.path().is_ident(GENERATED_SOURCE_FLAG) {
                match item {
                    Meta::Path(_) if keys.generated_source => errors.push(syn::Error::new_spanned(
                        item,
                        "`generated_source` is given twice; keep one",
                    )),
                    Meta::Path(_) => keys.generated_source = true,
                    _ => errors.push(syn::Error::new_spanned(
                        item,
                        "`generated_source` is a flag without a value: write `generated_source`",
                    )),
                }
                continue;
            }
            match read_key(item) {
                Ok((name, literal)) => {
                    let slot = match name {
                        "file" => &mut keys.file,
                        "urdf" => &mut keys.urdf,
                        "base" => &mut keys.base,
                        _ => &mut keys.tip,
                    };
                    if slot.is_some() {
                        errors.push(syn::Error::new_spanned(
                            item,
                            format!("`{name}` is given twice; keep one `{name} = \"...\"`"),
                        ));
                    } else {
                        *slot = Some((item.path().clone(), literal));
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
    } else if keys.file.is_none() && keys.urdf.is_none() && errors.0.is_none() {
        errors.push(syn::Error::new_spanned(
            &input.ident,
            format!("missing the robot's description file: {EXPECTED_ATTRIBUTE}"),
        ));
    }
    keys
}

/// One item of `#[dh(...)]`: one of [`KEYS`] `= "literal"`.
fn read_key(item: &Meta) -> Result<(&'static str, syn::LitStr), syn::Error> {
    let key = item.path();
    let Some(name) = KEYS.iter().copied().find(|k| key.is_ident(k)) else {
        let found = key
            .get_ident()
            .map(ToString::to_string)
            .unwrap_or_else(|| render_tokens(key));
        let known: Vec<&str> = KEYS
            .iter()
            .copied()
            .chain([GENERATED_SOURCE_FLAG])
            .collect();
        let message = match closest(&found, &known) {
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
    };
    let example = match name {
        "file" => "file = \"robot.yaml\"",
        "urdf" => "urdf = \"robot.urdf\"",
        "base" => "base = \"base_link\"",
        _ => "tip = \"tool0\"",
    };
    match item {
        Meta::NameValue(name_value) => match &name_value.value {
            Expr::Lit(syn::ExprLit {
                lit: Lit::Str(literal),
                ..
            }) => Ok((name, literal.clone())),
            value => Err(syn::Error::new_spanned(
                value,
                format!(
                    "expected a string literal like `{example}`, found `{}`",
                    render_tokens(value)
                ),
            )),
        },
        Meta::Path(_) | Meta::List(_) => Err(syn::Error::new_spanned(
            item,
            match name {
                "file" | "urdf" => format!(
                    "`{name}` needs a value: write `{example}`, a path relative to the crate's Cargo.toml"
                ),
                _ => format!("`{name}` needs a value: write `{example}`, a link of the URDF"),
            },
        )),
    }
}

/// `` one of `a`, `b` or the flag `f` ``.
fn expected_keys() -> String {
    let quoted: Vec<String> = KEYS.iter().map(|key| format!("`{key}`")).collect();
    format!(
        "one of {} or the flag `{GENERATED_SOURCE_FLAG}`",
        quoted.join(", ")
    )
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
        assert!(
            message.ends_with(
                "expected one of `file`, `urdf`, `base`, `tip` or the flag `generated_source`"
            ),
            "{message}"
        );
    }

    #[test]
    fn reads_the_generated_source_flag() {
        let read = |source: &str| parse(&syn::parse_str(source).unwrap());
        assert!(
            !read("#[dh(file = \"a\")] struct A;")
                .ok()
                .unwrap()
                .generated_source
        );
        assert!(
            read("#[dh(file = \"a\", generated_source)] struct A;")
                .ok()
                .unwrap()
                .generated_source
        );
        for (source, expected) in [
            (
                "#[dh(file = \"a\", generated_source = true)] struct A;",
                "a flag without a value",
            ),
            (
                "#[dh(file = \"a\", generated_source, generated_source)] struct A;",
                "given twice",
            ),
            (
                "#[dh(file = \"a\", generated_sources)] struct A;",
                "did you mean `generated_source`?",
            ),
        ] {
            let message = parse_str(source).unwrap_err();
            assert!(message.contains(expected), "{source}: {message}");
        }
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
    fn accepts_a_urdf_with_base_and_tip() {
        let input: DeriveInput = syn::parse_str(
            "#[dh(urdf = \"kr210.urdf\", base = \"base_link\", tip = \"gripper_link\")] struct K;",
        )
        .unwrap();
        let attr = parse(&input).ok().unwrap();
        assert_eq!(attr.file.value(), "kr210.urdf");
        match attr.source {
            Source::Urdf { base, tip } => {
                assert_eq!(base.unwrap().value(), "base_link");
                assert_eq!(tip.unwrap().value(), "gripper_link");
            }
            Source::Yaml => panic!("a URDF source"),
        }
        assert_eq!(
            parse_str("#[dh(urdf = \"a.urdf\")] struct A;").unwrap(),
            "a.urdf"
        );
    }

    #[test]
    fn file_and_urdf_exclude_each_other_and_links_need_a_urdf() {
        let message =
            parse_str("#[dh(file = \"a.yaml\", urdf = \"a.urdf\")] struct A;").unwrap_err();
        assert!(message.contains("mutually exclusive"), "{message}");
        let message = parse_str("#[dh(file = \"a.yaml\", tip = \"tool0\")] struct A;").unwrap_err();
        assert!(
            message.contains("`tip` names a link of a URDF"),
            "{message}"
        );
        let message = parse_str("#[dh(base = \"b\")] struct A;").unwrap_err();
        assert!(message.contains("`base` names a link"), "{message}");
        assert!(
            message.contains("missing the robot's description file"),
            "{message}"
        );
        let message = parse_str("#[dh(urdf = \"a\", tip)] struct A;").unwrap_err();
        assert!(message.contains("`tip` needs a value"), "{message}");
    }
}
