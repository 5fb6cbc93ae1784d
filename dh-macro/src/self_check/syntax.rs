//! The emitted straight-line subset of Rust, read straight from the token trees the macro emits:
//! the self-check's front end. syn's full parser, at the opt-level 0 proc-macros are built with,
//! spent most of the derive's time on these long arithmetic bodies; this reader knows only the
//! subset and refuses anything else.
//!
//! Grammar (Rust's own precedence: postfix `.0`, `[i]`, `.m()`, then unary `-`, then `*`, then
//! `+ -`, left to right):
//! - block: `let PATTERN = EXPR;` … then the result `EXPR`;
//! - pattern: a name, `_`, `(PATTERN, ..)` or `[PATTERN, ..]`;
//! - expression: a number literal, a name, a path call `::a::b(EXPR, ..)` / `Self::f(..)`,
//!   `(EXPR)`, a tuple `(EXPR, EXPR, ..)`, an array `[EXPR, ..]`, postfix indexing by an integer
//!   literal, a tuple field `.0` / `.1`, a method call without arguments, unary `-`, binary
//!   `+ - *`.

use proc_macro2::{Delimiter, Spacing, TokenStream, TokenTree};

/// An expression of the subset.
#[derive(Debug, Clone, PartialEq)]
pub enum Expr {
    Number(f64),
    Name(String),
    /// `path(arguments)`: the path's segments, and whether it starts with `::`.
    Call {
        rooted: bool,
        path: Vec<String>,
        arguments: Vec<Expr>,
    },
    /// `receiver.method()`.
    Method(Box<Expr>, String),
    /// `base[index]`.
    Index(Box<Expr>, usize),
    /// `base.0`, `base.1`, ….
    Field(Box<Expr>, usize),
    Tuple(Vec<Expr>),
    Array(Vec<Expr>),
    Neg(Box<Expr>),
    /// `left op right`, `op` one of `+ - *`.
    Binary(char, Box<Expr>, Box<Expr>),
}

/// A `let` pattern of the subset.
#[derive(Debug, Clone, PartialEq)]
pub enum Pattern {
    Name(String),
    Wild,
    Tuple(Vec<Pattern>),
    Array(Vec<Pattern>),
}

/// A function body: its `let` statements, then its result.
#[derive(Debug, Clone, PartialEq)]
pub struct Block {
    pub statements: Vec<(Pattern, Expr)>,
    pub result: Expr,
}

/// The body of every `fn` inside the `impl` blocks of `items`, by name, unparsed.
pub fn functions(items: &TokenStream) -> Vec<(String, TokenStream)> {
    let mut found = Vec::new();
    let mut in_impl = false;
    for token in items.clone() {
        match &token {
            TokenTree::Ident(ident) if ident == "impl" => in_impl = true,
            TokenTree::Group(group) if in_impl && group.delimiter() == Delimiter::Brace => {
                in_impl = false;
                let mut name: Option<String> = None;
                let mut after_fn = false;
                for inner in group.stream() {
                    match &inner {
                        TokenTree::Ident(ident) if ident == "fn" => after_fn = true,
                        TokenTree::Ident(ident) if after_fn => {
                            name = Some(ident.to_string());
                            after_fn = false;
                        }
                        TokenTree::Group(body) if body.delimiter() == Delimiter::Brace => {
                            if let Some(name) = name.take() {
                                found.push((name, body.stream()));
                            }
                        }
                        _ => {}
                    }
                }
            }
            _ => {}
        }
    }
    found
}

/// Parses a function body (the tokens inside its braces).
pub fn block(body: TokenStream) -> Result<Block, String> {
    let mut pieces = split(body, ';');
    let result = pieces
        .pop()
        .filter(|last| !last.is_empty())
        .ok_or_else(|| unsupported("a function body without a result expression"))?;
    let statements = pieces
        .into_iter()
        .map(statement)
        .collect::<Result<Vec<_>, _>>()?;
    Ok(Block {
        statements,
        result: expression(result)?,
    })
}

/// Parses a run of `let` statements (tests of the parts of a body).
#[cfg(test)]
pub fn statements(tokens: TokenStream) -> Result<Vec<(Pattern, Expr)>, String> {
    let mut pieces = split(tokens, ';');
    if pieces.last().is_some_and(Vec::is_empty) {
        pieces.pop();
    }
    pieces.into_iter().map(statement).collect()
}

/// Parses one expression.
#[cfg(test)]
pub fn expression_of(tokens: TokenStream) -> Result<Expr, String> {
    expression(tokens.into_iter().collect())
}

fn statement(tokens: Vec<TokenTree>) -> Result<(Pattern, Expr), String> {
    let mut tokens = tokens.into_iter();
    if !matches!(tokens.next(), Some(TokenTree::Ident(ident)) if ident == "let") {
        return Err(unsupported("a statement that is not `let`"));
    }
    let rest: Vec<TokenTree> = tokens.collect();
    let equals = rest
        .iter()
        .position(|t| matches!(t, TokenTree::Punct(p) if p.as_char() == '='))
        .ok_or_else(|| unsupported("a `let` without a value"))?;
    let pattern = pattern(&rest[..equals])?;
    Ok((pattern, expression(rest[equals + 1..].to_vec())?))
}

fn pattern(tokens: &[TokenTree]) -> Result<Pattern, String> {
    match tokens {
        [TokenTree::Ident(ident)] if ident == "_" => Ok(Pattern::Wild),
        [TokenTree::Punct(p)] if p.as_char() == '_' => Ok(Pattern::Wild),
        [TokenTree::Ident(ident)] => Ok(Pattern::Name(ident.to_string())),
        [TokenTree::Group(group)] => {
            let parts = split(group.stream(), ',');
            let parts = parts
                .iter()
                .filter(|part| !part.is_empty())
                .map(|part| pattern(part))
                .collect::<Result<Vec<_>, _>>()?;
            match group.delimiter() {
                Delimiter::Parenthesis => Ok(Pattern::Tuple(parts)),
                Delimiter::Bracket => Ok(Pattern::Array(parts)),
                _ => Err(unsupported("an unexpected `let` pattern")),
            }
        }
        _ => Err(unsupported("an unexpected `let` pattern")),
    }
}

/// Splits `tokens` at the top-level punctuation `separator`.
fn split(tokens: TokenStream, separator: char) -> Vec<Vec<TokenTree>> {
    let mut pieces = vec![Vec::new()];
    for token in tokens {
        match &token {
            TokenTree::Punct(p) if p.as_char() == separator => pieces.push(Vec::new()),
            _ => pieces
                .last_mut()
                .expect("starts with one piece")
                .push(token),
        }
    }
    pieces
}

fn expression(tokens: Vec<TokenTree>) -> Result<Expr, String> {
    let mut parser = Parser { tokens, at: 0 };
    let expression = parser.sum()?;
    match parser.tokens.get(parser.at) {
        None => {}
        Some(TokenTree::Punct(_)) => return Err(unsupported("an operator other than + - *")),
        Some(_) => return Err(unsupported("tokens after an expression")),
    }
    Ok(expression)
}

/// Comma-separated expressions (a trailing comma allowed).
fn list(tokens: TokenStream) -> Result<Vec<Expr>, String> {
    split(tokens, ',')
        .into_iter()
        .filter(|part| !part.is_empty())
        .map(expression)
        .collect()
}

struct Parser {
    tokens: Vec<TokenTree>,
    at: usize,
}

impl Parser {
    fn peek_punct(&self) -> Option<char> {
        match self.tokens.get(self.at) {
            Some(TokenTree::Punct(p)) => Some(p.as_char()),
            _ => None,
        }
    }

    /// `product (('+' | '-') product)*`
    fn sum(&mut self) -> Result<Expr, String> {
        let mut left = self.product()?;
        while let Some(op @ ('+' | '-')) = self.peek_punct() {
            self.at += 1;
            let right = self.product()?;
            left = Expr::Binary(op, Box::new(left), Box::new(right));
        }
        Ok(left)
    }

    /// `unary ('*' unary)*`
    fn product(&mut self) -> Result<Expr, String> {
        let mut left = self.unary()?;
        while self.peek_punct() == Some('*') {
            self.at += 1;
            let right = self.unary()?;
            left = Expr::Binary('*', Box::new(left), Box::new(right));
        }
        Ok(left)
    }

    /// `'-' unary | postfix`
    fn unary(&mut self) -> Result<Expr, String> {
        if self.peek_punct() == Some('-') {
            self.at += 1;
            return Ok(Expr::Neg(Box::new(self.unary()?)));
        }
        let primary = self.primary()?;
        self.postfix(primary)
    }

    fn postfix(&mut self, mut base: Expr) -> Result<Expr, String> {
        loop {
            match self.tokens.get(self.at) {
                Some(TokenTree::Punct(p)) if p.as_char() == '.' => {
                    match self.tokens.get(self.at + 1) {
                        Some(TokenTree::Literal(literal)) => {
                            let index = integer(&literal.to_string())
                                .ok_or_else(|| unsupported("a field that is not `.0`, `.1`, …"))?;
                            base = Expr::Field(Box::new(base), index);
                            self.at += 2;
                        }
                        Some(TokenTree::Ident(method)) => {
                            let arguments = match self.tokens.get(self.at + 2) {
                                Some(TokenTree::Group(g))
                                    if g.delimiter() == Delimiter::Parenthesis =>
                                {
                                    g.stream()
                                }
                                _ => return Err(unsupported("a field that is not a tuple index")),
                            };
                            if !arguments.is_empty() {
                                return Err(unsupported("a method call with arguments"));
                            }
                            base = Expr::Method(Box::new(base), method.to_string());
                            self.at += 3;
                        }
                        _ => return Err(unsupported("a `.` not followed by a field or method")),
                    }
                }
                Some(TokenTree::Group(group)) if group.delimiter() == Delimiter::Bracket => {
                    let index = match &group.stream().into_iter().collect::<Vec<_>>()[..] {
                        [TokenTree::Literal(literal)] => integer(&literal.to_string()),
                        _ => None,
                    }
                    .ok_or_else(|| unsupported("an index that is not a literal"))?;
                    base = Expr::Index(Box::new(base), index);
                    self.at += 1;
                }
                _ => return Ok(base),
            }
        }
    }

    fn primary(&mut self) -> Result<Expr, String> {
        let token = self
            .tokens
            .get(self.at)
            .cloned()
            .ok_or_else(|| unsupported("a missing operand"))?;
        match token {
            TokenTree::Literal(literal) => {
                self.at += 1;
                number(&literal.to_string())
                    .map(Expr::Number)
                    .ok_or_else(|| unsupported("a literal that is not a number"))
            }
            TokenTree::Group(group) => {
                self.at += 1;
                match group.delimiter() {
                    Delimiter::Bracket => Ok(Expr::Array(list(group.stream())?)),
                    Delimiter::Parenthesis => {
                        let trailing_comma = matches!(
                            group.stream().into_iter().last(),
                            Some(TokenTree::Punct(p)) if p.as_char() == ','
                        );
                        let mut elements = list(group.stream())?;
                        if elements.len() == 1 && !trailing_comma {
                            Ok(elements.pop().expect("one element"))
                        } else {
                            Ok(Expr::Tuple(elements))
                        }
                    }
                    _ => Err(unsupported(
                        "a block or an invisible group in an expression",
                    )),
                }
            }
            TokenTree::Punct(_) | TokenTree::Ident(_) => self.path_or_name(),
        }
    }

    /// `::a::b(..)`, `Self::f(..)` or a name.
    fn path_or_name(&mut self) -> Result<Expr, String> {
        let rooted = self.path_separator();
        let mut path = Vec::new();
        loop {
            match self.tokens.get(self.at) {
                Some(TokenTree::Ident(ident)) => {
                    path.push(ident.to_string());
                    self.at += 1;
                }
                _ => return Err(unsupported("an unexpected token in an expression")),
            }
            if !self.path_separator() {
                break;
            }
        }
        match self.tokens.get(self.at) {
            Some(TokenTree::Group(group)) if group.delimiter() == Delimiter::Parenthesis => {
                let arguments = list(group.stream())?;
                self.at += 1;
                Ok(Expr::Call {
                    rooted,
                    path,
                    arguments,
                })
            }
            _ if !rooted && path.len() == 1 => Ok(Expr::Name(path.pop().expect("one segment"))),
            _ => Err(unsupported("a path that is not called")),
        }
    }

    /// Consumes `::` if it comes next.
    fn path_separator(&mut self) -> bool {
        match (self.tokens.get(self.at), self.tokens.get(self.at + 1)) {
            (Some(TokenTree::Punct(a)), Some(TokenTree::Punct(b)))
                if a.as_char() == ':' && a.spacing() == Spacing::Joint && b.as_char() == ':' =>
            {
                self.at += 2;
                true
            }
            _ => false,
        }
    }
}

/// The value of a float or integer literal as the macro prints them (`0.35`, `-1.5e-3`, `2`,
/// optionally suffixed `f64`).
fn number(text: &str) -> Option<f64> {
    let text = text.strip_suffix("f64").unwrap_or(text).replace('_', "");
    if text.is_empty()
        || !text
            .bytes()
            .all(|b| b.is_ascii_digit() || b".-+eE".contains(&b))
    {
        return None;
    }
    text.parse().ok()
}

fn integer(text: &str) -> Option<usize> {
    let text = text.strip_suffix("usize").unwrap_or(text);
    if text.is_empty() || !text.bytes().all(|b| b.is_ascii_digit()) {
        return None;
    }
    text.parse().ok()
}

pub fn unsupported(what: &str) -> String {
    format!("dh-macro's self-check met {what} in the generated code; this is a bug in dh-macro")
}

#[cfg(test)]
mod tests {
    use super::*;
    use quote::quote;

    fn parse(tokens: TokenStream) -> Expr {
        expression_of(tokens).unwrap()
    }

    fn name(n: &str) -> Box<Expr> {
        Box::new(Expr::Name(n.into()))
    }

    #[test]
    fn groups_as_rust_does() {
        // unary minus binds tighter than `*`, which binds tighter than `+ -`, left to right
        assert_eq!(
            parse(quote! { -a * b - c + d }),
            Expr::Binary(
                '+',
                Box::new(Expr::Binary(
                    '-',
                    Box::new(Expr::Binary('*', Box::new(Expr::Neg(name("a"))), name("b"))),
                    name("c")
                )),
                name("d")
            )
        );
        // a method or field binds tighter than unary minus
        assert_eq!(
            parse(quote! { -x.sin() }),
            Expr::Neg(Box::new(Expr::Method(name("x"), "sin".into())))
        );
        assert_eq!(
            parse(quote! { f(x).1 }),
            Expr::Field(
                Box::new(Expr::Call {
                    rooted: false,
                    path: vec!["f".into()],
                    arguments: vec![Expr::Name("x".into())]
                }),
                1
            )
        );
        assert_eq!(parse(quote! { (a) }), Expr::Name("a".into()));
        assert_eq!(
            parse(quote! { (a,) }),
            Expr::Tuple(vec![Expr::Name("a".into())])
        );
        assert_eq!(parse(quote! { q[2] }), Expr::Index(name("q"), 2));
    }

    #[test]
    fn reads_rooted_paths_numbers_and_blocks() {
        let call = parse(quote! { ::dh_runtime::nalgebra::Vector3::new(0.5, -1.5e-3, 2,) });
        let Expr::Call {
            rooted,
            path,
            arguments,
        } = call
        else {
            panic!("a call");
        };
        assert!(rooted);
        assert_eq!(path, ["dh_runtime", "nalgebra", "Vector3", "new"]);
        assert_eq!(
            arguments,
            [
                Expr::Number(0.5),
                Expr::Neg(Box::new(Expr::Number(1.5e-3))),
                Expr::Number(2.0)
            ]
        );
        let body =
            block(quote! { let [(s, _), (_, c)] = f([a, b]); let t = s * c; (t, t) }).unwrap();
        assert_eq!(body.statements.len(), 2);
        assert_eq!(
            body.statements[0].0,
            Pattern::Array(vec![
                Pattern::Tuple(vec![Pattern::Name("s".into()), Pattern::Wild]),
                Pattern::Tuple(vec![Pattern::Wild, Pattern::Name("c".into())]),
            ])
        );
        assert_eq!(body.result, Expr::Tuple(vec![Expr::Name("t".into()); 2]));
    }

    #[test]
    fn refuses_what_is_not_emitted() {
        for tokens in [
            quote! { a / b },
            quote! { if a { b } else { c } },
            quote! { x.powi(2) },
            quote! { a b },
            quote! { "text" },
            quote! { q[i] },
        ] {
            assert!(expression_of(tokens.clone()).is_err(), "{tokens}");
        }
        assert!(block(quote! { let a = 1.0; }).is_err(), "no result");
        assert!(block(quote! { a = 1.0; a }).is_err(), "not a let");
    }

    #[test]
    fn finds_the_functions_of_impl_blocks() {
        let items = quote! {
            const _: &str = "x";
            impl Robot {
                /// docs
                #[inline]
                pub fn forward_parts(q: &[f64; 6]) -> (A, B) { (q[0], q[1]) }
                pub const N: usize = 6;
                fn inverse_into<const C: usize>(x: &X) -> Result<(), E> { body() }
            }
        };
        let found: Vec<String> = functions(&items).into_iter().map(|(n, _)| n).collect();
        assert_eq!(found, ["forward_parts", "inverse_into"]);
    }
}
