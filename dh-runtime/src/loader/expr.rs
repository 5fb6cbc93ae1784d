//! The constant expressions of a description: numbers, `pi`, a `deg` suffix, unary minus, `+ - * /`,
//! parentheses, and at most one joint variable `q<i>` entering linearly.
//!
//! An expression evaluates to `coefficient * q<i> + constant` (an [`Affine`]); whether a variable
//! may appear at all, and with which index, is the caller's business. Errors carry the character
//! offset and width of the offending token so that the caret can point inside the YAML value.

use std::f64::consts::PI;
use std::fmt;

/// Parentheses and unary signs nest at most this deep, so that a hostile value cannot overflow the
/// stack of the recursive-descent parser.
const MAX_DEPTH: usize = 64;

/// The value of an expression: `coefficient * q<index> + constant`, or just `constant`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Affine {
    /// The constant part (radians or metres).
    pub constant: f64,
    /// The joint variable, if the expression mentions one.
    pub variable: Option<Variable>,
    /// Whether a `deg` suffix occurs anywhere (a unit error in a length).
    pub uses_deg: bool,
}

impl Affine {
    /// A plain number: no joint variable, no `deg`.
    fn number(value: f64) -> Self {
        Affine {
            constant: value,
            variable: None,
            uses_deg: false,
        }
    }
}

/// A joint variable `q<index>` with its coefficient and where it was written.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Variable {
    /// The `i` of `q<i>`, as written (1-based by convention; 0 is possible and is the caller's error).
    pub index: u64,
    /// What multiplies the variable; a valid DH row needs exactly `1` or `-1`.
    pub coefficient: f64,
    /// Character offset of `q<i>` in the expression text.
    pub offset: usize,
    /// Width of `q<i>` in characters.
    pub width: usize,
}

/// Why an expression could not be evaluated, and where.
#[derive(Debug, Clone, PartialEq)]
pub struct ExprError {
    /// Character offset of the offending token in the expression text.
    pub offset: usize,
    /// Width of the offending token in characters (at least 1).
    pub width: usize,
    /// What is wrong there, phrased to stand under a caret.
    pub message: String,
}

impl fmt::Display for ExprError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} (at character {})", self.message, self.offset + 1)
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum TokenKind {
    Number(f64),
    Name,
    Plus,
    Minus,
    Star,
    Slash,
    Open,
    Close,
    Unexpected(char),
    End,
}

#[derive(Debug, Clone, Copy)]
struct Token<'a> {
    kind: TokenKind,
    text: &'a str,
    /// Character offset of the token's first character.
    offset: usize,
    /// Width in characters.
    width: usize,
}

/// Splits an expression into tokens; a malformed number is reported here.
fn tokenize(text: &str) -> Result<Vec<Token<'_>>, ExprError> {
    let mut tokens = Vec::new();
    let chars: Vec<(usize, char)> = text.char_indices().collect();
    let mut i = 0;
    while i < chars.len() {
        let (byte, c) = chars[i];
        if c.is_whitespace() {
            i += 1;
            continue;
        }
        let start = i;
        let kind = if c.is_ascii_digit() || (c == '.' && next_is_digit(&chars, i + 1)) {
            i = scan_number(&chars, i);
            let end = chars.get(i).map_or(text.len(), |&(b, _)| b);
            let lexeme = &text[byte..end];
            let value: f64 = lexeme.parse().map_err(|_| ExprError {
                offset: start,
                width: i - start,
                message: format!("malformed number `{lexeme}`"),
            })?;
            if !value.is_finite() {
                return Err(ExprError {
                    offset: start,
                    width: i - start,
                    message: format!("`{lexeme}` is too large to be a finite number"),
                });
            }
            TokenKind::Number(value)
        } else if c.is_alphabetic() || c == '_' {
            while i < chars.len() && (chars[i].1.is_alphanumeric() || chars[i].1 == '_') {
                i += 1;
            }
            TokenKind::Name
        } else {
            i += 1;
            match c {
                '+' => TokenKind::Plus,
                '-' => TokenKind::Minus,
                '*' => TokenKind::Star,
                '/' => TokenKind::Slash,
                '(' => TokenKind::Open,
                ')' => TokenKind::Close,
                other => TokenKind::Unexpected(other),
            }
        };
        let end = chars.get(i).map_or(text.len(), |&(b, _)| b);
        tokens.push(Token {
            kind,
            text: &text[byte..end],
            offset: start,
            width: i - start,
        });
    }
    tokens.push(Token {
        kind: TokenKind::End,
        text: "",
        offset: chars.len(),
        width: 1,
    });
    Ok(tokens)
}

fn next_is_digit(chars: &[(usize, char)], i: usize) -> bool {
    chars.get(i).is_some_and(|&(_, c)| c.is_ascii_digit())
}

/// Returns the index just past a decimal number starting at `i`: digits, an optional fraction and an
/// optional exponent (only when digits follow the `e`, so that `1deg` and `2e` stay a number and a name).
fn scan_number(chars: &[(usize, char)], mut i: usize) -> usize {
    let digits = |mut i: usize| {
        while next_is_digit(chars, i) {
            i += 1;
        }
        i
    };
    i = digits(i);
    if chars.get(i).is_some_and(|&(_, c)| c == '.') {
        i = digits(i + 1);
    }
    if chars.get(i).is_some_and(|&(_, c)| c == 'e' || c == 'E') {
        let sign = usize::from(chars.get(i + 1).is_some_and(|&(_, c)| c == '+' || c == '-'));
        if next_is_digit(chars, i + 1 + sign) {
            i = digits(i + 1 + sign);
        }
    }
    i
}

struct Parser<'a> {
    tokens: Vec<Token<'a>>,
    position: usize,
    depth: usize,
}

/// Parses and evaluates `text`.
///
/// ```
/// use dh_runtime::loader::expr::evaluate;
/// let value = evaluate("-q2 + (45/2)deg").unwrap();
/// assert_eq!(value.variable.map(|v| (v.index, v.coefficient)), Some((2, -1.0)));
/// assert!((value.constant - 22.5f64.to_radians()).abs() < 1e-15);
/// let error = evaluate("1 + * 2").unwrap_err();
/// assert_eq!((error.offset, error.width), (4, 1));
/// ```
pub fn evaluate(text: &str) -> Result<Affine, ExprError> {
    let tokens = tokenize(text)?;
    let mut parser = Parser {
        tokens,
        position: 0,
        depth: 0,
    };
    if parser.peek().kind == TokenKind::End {
        return Err(ExprError {
            offset: 0,
            width: 1,
            message: "expected a value, found nothing".into(),
        });
    }
    let value = parser.sum()?;
    let next = parser.peek();
    match next.kind {
        TokenKind::End => {}
        TokenKind::Close => return Err(parser.error_at(next, "unmatched `)`")),
        TokenKind::Name if unit_hint(next.text).is_some() => {
            return Err(parser.error_at(next, unit_hint(next.text).unwrap_or_default()))
        }
        TokenKind::Number(_) | TokenKind::Name | TokenKind::Open => {
            return Err(parser.error_at(
                next,
                &format!("expected an operator (`+ - * /`) before `{}`", next.text),
            ))
        }
        _ => return Err(parser.unexpected(next)),
    }
    if !value.constant.is_finite() || value.variable.is_some_and(|v| !v.coefficient.is_finite()) {
        return Err(ExprError {
            offset: 0,
            width: text.chars().count().max(1),
            message: "the value is not a finite number".into(),
        });
    }
    Ok(value)
}

impl<'a> Parser<'a> {
    fn peek(&self) -> Token<'a> {
        self.tokens[self.position.min(self.tokens.len() - 1)]
    }

    fn advance(&mut self) -> Token<'a> {
        let token = self.peek();
        if self.position < self.tokens.len() - 1 {
            self.position += 1;
        }
        token
    }

    fn error_at(&self, token: Token<'_>, message: &str) -> ExprError {
        ExprError {
            offset: token.offset,
            width: token.width.max(1),
            message: message.to_string(),
        }
    }

    fn unexpected(&self, token: Token<'_>) -> ExprError {
        let message = match token.kind {
            TokenKind::End => {
                "expected a number, `pi`, or `(`, found the end of the value".to_string()
            }
            TokenKind::Unexpected(c) => format!("unexpected character `{c}`"),
            _ => format!("expected a number, `pi`, or `(`, found `{}`", token.text),
        };
        self.error_at(token, &message)
    }

    /// sum := product (('+' | '-') product)*
    fn sum(&mut self) -> Result<Affine, ExprError> {
        let mut value = self.product()?;
        loop {
            let operator = self.peek();
            let negate = match operator.kind {
                TokenKind::Plus => false,
                TokenKind::Minus => true,
                _ => return Ok(value),
            };
            self.advance();
            let mut right = self.product()?;
            if negate {
                right = negated(right);
            }
            value = add(value, right)?;
        }
    }

    /// product := signed (('*' | '/') signed)*
    fn product(&mut self) -> Result<Affine, ExprError> {
        let mut value = self.signed()?;
        loop {
            let operator = self.peek();
            let divide = match operator.kind {
                TokenKind::Star => false,
                TokenKind::Slash => true,
                _ => return Ok(value),
            };
            self.advance();
            let start = self.peek();
            let right = self.signed()?;
            value = if divide {
                divide_by(value, right, start)?
            } else {
                multiply(value, right, operator)?
            };
        }
    }

    /// signed := ('-' | '+') signed | suffixed
    fn signed(&mut self) -> Result<Affine, ExprError> {
        let token = self.peek();
        match token.kind {
            TokenKind::Minus | TokenKind::Plus => {
                self.advance();
                let inner = self.nested(token, Self::signed)?;
                Ok(if token.kind == TokenKind::Minus {
                    negated(inner)
                } else {
                    inner
                })
            }
            _ => self.suffixed(),
        }
    }

    /// suffixed := atom ('deg')?
    fn suffixed(&mut self) -> Result<Affine, ExprError> {
        let value = self.atom()?;
        let next = self.peek();
        if next.kind == TokenKind::Name && next.text == "deg" {
            self.advance();
            if value.variable.is_some() {
                return Err(self.error_at(
                    next,
                    "`deg` applies to constants only; the joint variable is already in radians",
                ));
            }
            if value.uses_deg {
                return Err(self.error_at(next, "`deg` is applied twice"));
            }
            return Ok(Affine {
                constant: value.constant.to_radians(),
                variable: None,
                uses_deg: true,
            });
        }
        Ok(value)
    }

    /// atom := number | 'pi' | 'q' digits | '(' sum ')'
    fn atom(&mut self) -> Result<Affine, ExprError> {
        let token = self.advance();
        match token.kind {
            TokenKind::Number(value) => Ok(Affine::number(value)),
            TokenKind::Name => name_value(token),
            TokenKind::Open => {
                let inner = self.nested(token, Self::sum)?;
                let close = self.peek();
                if close.kind != TokenKind::Close {
                    let message = match close.kind {
                        TokenKind::End => "expected `)` to close the `(`".to_string(),
                        _ => format!("expected `)` or an operator, found `{}`", close.text),
                    };
                    return Err(self.error_at(close, &message));
                }
                self.advance();
                Ok(inner)
            }
            _ => Err(self.unexpected(token)),
        }
    }

    /// Runs `inner` one nesting level deeper, refusing to go past [`MAX_DEPTH`].
    fn nested(
        &mut self,
        token: Token<'_>,
        inner: fn(&mut Self) -> Result<Affine, ExprError>,
    ) -> Result<Affine, ExprError> {
        if self.depth >= MAX_DEPTH {
            return Err(self.error_at(
                token,
                &format!("expression nested more than {MAX_DEPTH} levels deep"),
            ));
        }
        self.depth += 1;
        let result = inner(self);
        self.depth -= 1;
        result
    }
}

/// The value of a name: `pi`, or a joint variable `q<i>`.
fn name_value(token: Token<'_>) -> Result<Affine, ExprError> {
    if token.text == "pi" {
        return Ok(Affine::number(PI));
    }
    if let Some(digits) = token.text.strip_prefix('q') {
        if !digits.is_empty() && digits.bytes().all(|b| b.is_ascii_digit()) {
            // An index too long for u64 is certainly wrong; u64::MAX makes the caller say so.
            let index = digits.parse().unwrap_or(u64::MAX);
            return Ok(Affine {
                constant: 0.0,
                variable: Some(Variable {
                    index,
                    coefficient: 1.0,
                    offset: token.offset,
                    width: token.width,
                }),
                uses_deg: false,
            });
        }
    }
    let is_variable = |name: &str| {
        name.strip_prefix('q')
            .is_some_and(|digits| !digits.is_empty() && digits.bytes().all(|b| b.is_ascii_digit()))
    };
    let message = if token.text.strip_suffix("deg").is_some_and(is_variable) {
        "`deg` applies to constants only; the joint variable is already in radians".to_string()
    } else if token.text == "deg" {
        "`deg` must follow a number or `)`, as in `90deg` or `(45/2)deg`".to_string()
    } else if token.text.eq_ignore_ascii_case("pi") || token.text == "π" {
        format!("unknown name `{}`, did you mean `pi`?", token.text)
    } else {
        format!(
            "unknown name `{}`, expected `pi`, a joint variable like `q1`, or a number",
            token.text
        )
    };
    Err(ExprError {
        offset: token.offset,
        width: token.width,
        message,
    })
}

/// What to say about a unit written after a value: values carry no units but `deg`.
fn unit_hint(name: &str) -> Option<&'static str> {
    match name {
        "m" | "metre" | "metres" | "meter" | "meters" => {
            Some("lengths are plain numbers in metres; drop the unit")
        }
        "mm" | "cm" | "dm" => Some("lengths are plain numbers in metres; write 100 mm as `0.1`"),
        "rad" | "rads" | "radian" | "radians" => {
            Some("angles are radians unless marked `deg`; drop the unit")
        }
        "degree" | "degrees" | "degs" => Some("write degrees with the `deg` suffix, as in `90deg`"),
        _ => None,
    }
}

fn negated(value: Affine) -> Affine {
    Affine {
        constant: -value.constant,
        variable: value.variable.map(|v| Variable {
            coefficient: -v.coefficient,
            ..v
        }),
        uses_deg: value.uses_deg,
    }
}

fn add(left: Affine, right: Affine) -> Result<Affine, ExprError> {
    let variable = match (left.variable, right.variable) {
        (Some(first), Some(second)) => {
            return Err(ExprError {
                offset: second.offset,
                width: second.width,
                message: format!(
                    "the joint variable appears twice (first as `q{}`); write it once, as in `q{} - pi/2`",
                    first.index, first.index
                ),
            });
        }
        (one, None) | (None, one) => one,
    };
    Ok(Affine {
        constant: left.constant + right.constant,
        variable,
        uses_deg: left.uses_deg || right.uses_deg,
    })
}

fn scaled(value: Affine, factor: f64) -> Affine {
    Affine {
        constant: value.constant * factor,
        variable: value.variable.map(|v| Variable {
            coefficient: v.coefficient * factor,
            ..v
        }),
        uses_deg: value.uses_deg,
    }
}

fn multiply(left: Affine, right: Affine, operator: Token<'_>) -> Result<Affine, ExprError> {
    let uses_deg = left.uses_deg || right.uses_deg;
    let product = match (left.variable, right.variable) {
        (Some(first), Some(_)) => {
            return Err(ExprError {
                offset: operator.offset,
                width: 1,
                message: format!(
                    "the joint variable cannot multiply itself; write it once, as `q{}` or `-q{}`",
                    first.index, first.index
                ),
            })
        }
        (Some(_), None) => scaled(left, right.constant),
        (None, _) => scaled(right, left.constant),
    };
    Ok(Affine {
        uses_deg,
        ..product
    })
}

fn divide_by(left: Affine, right: Affine, right_start: Token<'_>) -> Result<Affine, ExprError> {
    if let Some(variable) = right.variable {
        return Err(ExprError {
            offset: variable.offset,
            width: variable.width,
            message: "the joint variable cannot be in a denominator".into(),
        });
    }
    if right.constant == 0.0 {
        return Err(ExprError {
            offset: right_start.offset,
            width: right_start.width.max(1),
            message: "division by zero".into(),
        });
    }
    // Divide each part rather than multiply by 1/x, which would lose the exact quotient of pi/3.
    Ok(Affine {
        constant: left.constant / right.constant,
        variable: left.variable.map(|v| Variable {
            coefficient: v.coefficient / right.constant,
            ..v
        }),
        uses_deg: left.uses_deg || right.uses_deg,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn constant(text: &str) -> f64 {
        let value = evaluate(text).unwrap_or_else(|e| panic!("`{text}`: {e}"));
        assert!(value.variable.is_none(), "`{text}` has a variable");
        value.constant
    }

    fn error(text: &str) -> ExprError {
        evaluate(text).expect_err(text)
    }

    #[test]
    fn numbers_and_constants() {
        assert_eq!(constant("0"), 0.0);
        assert_eq!(constant("0.75"), 0.75);
        assert_eq!(constant("-0.054"), -0.054);
        assert_eq!(constant(".5"), 0.5);
        assert_eq!(constant("1e-3"), 1e-3);
        assert_eq!(constant("2.5E+2"), 250.0);
        assert_eq!(constant("pi"), PI);
        assert_eq!(constant("-pi/2"), -PI / 2.0);
        assert_eq!(constant("pi / 3"), PI / 3.0);
    }

    #[test]
    fn degrees() {
        assert_eq!(constant("90deg"), PI / 2.0);
        assert_eq!(constant("-45deg"), -PI / 4.0);
        assert_eq!(constant("(45/2)deg"), 22.5_f64.to_radians());
        assert_eq!(constant("180 deg"), PI);
        assert!(evaluate("90deg").unwrap().uses_deg);
        assert!(!evaluate("pi/2").unwrap().uses_deg);
    }

    #[test]
    fn precedence_and_parentheses() {
        assert_eq!(constant("1 + 2 * 3"), 7.0);
        assert_eq!(constant("(1 + 2) * 3"), 9.0);
        assert_eq!(constant("8 / 4 / 2"), 1.0);
        assert_eq!(constant("1 - 2 - 3"), -4.0);
        assert_eq!(constant("--1"), 1.0);
        assert_eq!(constant("2 * -3"), -6.0);
        assert_eq!(constant("((((1))))"), 1.0);
    }

    #[test]
    fn joint_variable_forms() {
        let v = evaluate("q2 - pi/2").unwrap();
        let q = v.variable.unwrap();
        assert_eq!((q.index, q.coefficient, q.offset, q.width), (2, 1.0, 0, 2));
        assert_eq!(v.constant, -PI / 2.0);

        let v = evaluate("pi/2 + q1").unwrap();
        assert_eq!(v.variable.unwrap().offset, 7);
        assert_eq!(v.constant, PI / 2.0);

        let v = evaluate("-q3").unwrap();
        assert_eq!(v.variable.unwrap().coefficient, -1.0);

        let v = evaluate("10deg - q4").unwrap();
        assert_eq!(v.variable.unwrap().coefficient, -1.0);
        assert_eq!(v.constant, 10f64.to_radians());

        let v = evaluate("2*q2").unwrap();
        assert_eq!(v.variable.unwrap().coefficient, 2.0);

        assert_eq!(evaluate("q0").unwrap().variable.unwrap().index, 0);
        let huge = evaluate("q99999999999999999999999").unwrap();
        assert_eq!(huge.variable.unwrap().index, u64::MAX);
    }

    #[test]
    fn malformed_expressions_point_at_the_bad_token() {
        let e = error("pi//2");
        assert_eq!((e.offset, e.width), (3, 1));
        assert!(e.message.contains("expected a number"), "{}", e.message);

        let e = error("pi/");
        assert_eq!(e.offset, 3);
        assert!(e.message.contains("end of the value"), "{}", e.message);

        let e = error("(1 + 2");
        assert_eq!(e.offset, 6);
        assert!(e.message.contains("`)`"));

        let e = error("1 + 2)");
        assert_eq!(e.offset, 5);
        assert!(e.message.contains("unmatched"));

        assert!(error("0.1m").message.contains("drop the unit"));
        assert!(error("100 mm").message.contains("write 100 mm as `0.1`"));
        assert!(error("1.5rad").message.contains("radians"));
        assert!(error("90 degrees").message.contains("`90deg`"));

        let e = error("2pi");
        assert_eq!((e.offset, e.width), (1, 2));
        assert!(e.message.contains("operator"));

        let e = error("1 $ 2");
        assert_eq!(e.offset, 2);
        assert!(e.message.contains("`$`"));

        let e = error("foo + 1");
        assert_eq!((e.offset, e.width), (0, 3));
        assert!(e.message.contains("unknown name `foo`"));

        let e = error("PI");
        assert!(e.message.contains("did you mean `pi`"));

        let e = error("deg");
        assert!(e.message.contains("must follow a number"));

        let e = error("90degdeg");
        assert_eq!(e.offset, 2);

        assert!(error("").message.contains("found nothing"));
        assert!(error("   ").message.contains("found nothing"));
        assert!(error("1 / 0").message.contains("division by zero"));
        assert!(error("1 / (1 - 1)").message.contains("division by zero"));
    }

    #[test]
    fn misuse_of_the_joint_variable() {
        assert!(error("q2*q2").message.contains("cannot multiply itself"));
        let e = error("q2 + q2");
        assert_eq!(e.offset, 5);
        assert!(e.message.contains("appears twice"));
        assert!(error("1/q1").message.contains("denominator"));
        assert!(error("q1deg").message.contains("constants only"));
        assert!(error("q1 deg").message.contains("constants only"));
    }

    #[test]
    fn non_finite_values_are_rejected() {
        let e = error("1e999");
        assert_eq!((e.offset, e.width), (0, 5));
        assert!(e.message.contains("too large"));
        assert!(error("1e308 * 10").message.contains("not a finite"));
        assert!(error("1e308 * 10 * q1").message.contains("not a finite"));
        assert_eq!(constant("1e-999"), 0.0);
    }

    #[test]
    fn deep_nesting_is_an_error_not_a_stack_overflow() {
        let deep = "(".repeat(100_000) + "1" + &")".repeat(100_000);
        assert!(error(&deep).message.contains("nested more than"));
        let minus = "-".repeat(100_000) + "1";
        assert!(error(&minus).message.contains("nested more than"));
        let fine = "(".repeat(MAX_DEPTH) + "1" + &")".repeat(MAX_DEPTH);
        assert_eq!(constant(&fine), 1.0);
    }

    #[test]
    fn offsets_count_characters_not_bytes() {
        let e = error("π + 1");
        assert_eq!((e.offset, e.width), (0, 1));
        let e = error("1 + ° ");
        assert_eq!(e.offset, 4);
    }
}
