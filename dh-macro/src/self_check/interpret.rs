//! A tiny interpreter for the straight-line code the macro emits, so that the self-check runs the
//! emitted tokens themselves, not only the graph they were printed from.
//!
//! It understands exactly the emitted subset ([`super::syntax`] reads it from the tokens) — `let`
//! of a value or of a `(sin, cos)` pair (from `::dh_runtime::__private::sin_cos(x)`, std's
//! `.sin_cos()`, or the input `sin_cos[i]`), `f64` literals, names, `q[i]`, `+ - *`,
//! unary `-`, parentheses, the `.0` / `.1` of a `sin_cos`, std's `.sin()`, `.cos()` — and the
//! assembly of a function's result: `(Matrix3::new(..), Vector3::new(..))` or an array of
//! `Self::isometry(Matrix3::new(..), Vector3::new(..))`, all paths in full. A body is read once and
//! compiled to a flat list of operations on registers (names resolved, literals read), which then
//! runs at every sample joint vector: Rust's own operator grouping, f64 arithmetic and the same
//! trigonometry. Anything outside the subset is refused when the body is compiled.

use std::collections::HashMap;

use foldhash::fast::FixedState;

#[cfg(test)]
use super::syntax;
use super::syntax::{unsupported, Block, Expr, Pattern};

/// One generated function body, parsed and compiled to a flat list of operations: its statements,
/// then the expression of every output entry.
pub struct Compiled {
    code: Vec<Op>,
    /// How many registers running `code` fills.
    registers: usize,
    /// For each output, the registers of its entries.
    entries: Vec<Vec<usize>>,
}

impl Compiled {
    /// Compiles a whole emitted function body, as read: its statements, then the result
    /// expression that assembles the outputs (see the module docs).
    pub fn function(body: &Block) -> Result<Self, String> {
        let entries = match &body.result {
            // `forward_with_jacobian`: `(Self::isometry(..), SMatrix::from_array_storage(..))`
            Expr::Tuple(elements)
                if elements
                    .first()
                    .is_some_and(|first| is_path(first, &["Self", "isometry"], false)) =>
            {
                let [pose, jacobian] = &elements[..] else {
                    return Err(unsupported("a pose and Jacobian tuple of more than two"));
                };
                vec![
                    pose_entries(arguments(pose).iter())?,
                    jacobian_entries(Some(jacobian))?,
                ]
            }
            Expr::Tuple(elements) => vec![pose_entries(elements.iter())?],
            Expr::Call { .. } => vec![jacobian_entries(Some(&body.result))?],
            Expr::Array(elements) => elements
                .iter()
                .map(|element| {
                    if is_path(element, &["Self", "isometry"], false) {
                        pose_entries(arguments(element).iter())
                    } else {
                        Err(unsupported(
                            "an array element that is not `Self::isometry(..)`",
                        ))
                    }
                })
                .collect::<Result<Vec<_>, _>>()?,
            _ => {
                return Err(unsupported(
                    "a result that is not a pose, an array of poses or a Jacobian",
                ))
            }
        };
        Compiled::compile(&body.statements, &entries)
    }

    /// Compiles `statements` and each output's entry expressions.
    fn compile(statements: &[(Pattern, Expr)], entries: &[Vec<Expr>]) -> Result<Self, String> {
        let mut compiler = Compiler::default();
        for (pattern, value) in statements {
            compiler.statement(pattern, value)?;
        }
        let entries = entries
            .iter()
            .map(|output| output.iter().map(|e| compiler.expression(e)).collect())
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Compiled {
            code: compiler.code,
            registers: compiler.registers,
            entries,
        })
    }

    /// Runs a body over the joints' `(sin, cos)` pairs (`forward_parts_sin_cos`).
    pub fn run_sin_cos(&self, sin_cos: &[(f64, f64)]) -> Result<Vec<[[f64; 4]; 3]>, String> {
        self.execute(&[], sin_cos)
    }

    /// Reads `statements` and each output's entry expressions (tests of the parts of a body).
    #[cfg(test)]
    pub fn new(
        statements: &proc_macro2::TokenStream,
        entries: &[[proc_macro2::TokenStream; 12]],
    ) -> Result<Self, String> {
        let statements = syntax::statements(statements.clone())?;
        let entries = entries
            .iter()
            .map(|output| {
                output
                    .iter()
                    .map(|e| syntax::expression_of(e.clone()))
                    .collect::<Result<Vec<_>, _>>()
            })
            .collect::<Result<Vec<_>, _>>()?;
        Compiled::compile(&statements, &entries)
    }

    /// Runs the body at joint values `q`: the twelve entries of every output.
    pub fn run(&self, q: &[f64]) -> Result<Vec<[[f64; 4]; 3]>, String> {
        self.execute(q, &[])
    }

    /// Runs the body at joint values `q`: every output's entries in the order the result lists them
    /// (a pose row-major, translation last in each row; a Jacobian column-major).
    pub fn run_values(&self, q: &[f64]) -> Result<Vec<Vec<f64>>, String> {
        self.values(q, &[])
    }

    fn execute(&self, q: &[f64], sin_cos: &[(f64, f64)]) -> Result<Vec<[[f64; 4]; 3]>, String> {
        self.values(q, sin_cos)?
            .into_iter()
            .map(|output| {
                let mut matrix = [[0.0; 4]; 3];
                if output.len() != 12 {
                    return Err(unsupported(
                        "a result that is not a pose where one was expected",
                    ));
                }
                for (n, value) in output.into_iter().enumerate() {
                    matrix[n / 4][n % 4] = value;
                }
                Ok(matrix)
            })
            .collect()
    }

    fn values(&self, q: &[f64], sin_cos: &[(f64, f64)]) -> Result<Vec<Vec<f64>>, String> {
        let mut r: Vec<f64> = Vec::with_capacity(self.registers);
        for &op in &self.code {
            match op {
                Op::Const(x) => r.push(x),
                Op::Joint(i) => r.push(
                    *q.get(i)
                        .ok_or_else(|| unsupported("an index outside `q`"))?,
                ),
                Op::Given(i) => {
                    let (s, c) = *sin_cos
                        .get(i)
                        .ok_or_else(|| unsupported("an index outside `sin_cos`"))?;
                    r.extend([s, c]);
                }
                Op::RuntimeSinCos(x) => {
                    let (s, c) = dh_runtime::trig::sin_cos(r[x]);
                    r.extend([s, c]);
                }
                Op::StdSinCos(x) => {
                    let (s, c) = r[x].sin_cos();
                    r.extend([s, c]);
                }
                Op::Sin(x) => r.push(r[x].sin()),
                Op::Cos(x) => r.push(r[x].cos()),
                Op::Add(a, b) => r.push(r[a] + r[b]),
                Op::Sub(a, b) => r.push(r[a] - r[b]),
                Op::Mul(a, b) => r.push(r[a] * r[b]),
                Op::Neg(a) => r.push(-r[a]),
            }
        }
        Ok(self
            .entries
            .iter()
            .map(|output| output.iter().map(|&register| r[register]).collect())
            .collect())
    }
}

/// The arguments of a call (none for anything else).
fn arguments(call: &Expr) -> &[Expr] {
    match call {
        Expr::Call { arguments, .. } => arguments,
        _ => &[],
    }
}

/// The twelve entries (row-major, translation last in each row) of
/// `(Matrix3::new(r00, r01, .., r22), Vector3::new(x, y, z))` given as its two arguments.
fn pose_entries<'a>(mut parts: impl Iterator<Item = &'a Expr>) -> Result<Vec<Expr>, String> {
    let constructor = |expression: Option<&Expr>, name: &str, count: usize| match expression {
        Some(call)
            if is_path(call, &["dh_runtime", "nalgebra", name, "new"], true)
                && arguments(call).len() == count =>
        {
            Ok(arguments(call).to_vec())
        }
        _ => Err(unsupported(&format!(
            "a pose part that is not `::dh_runtime::nalgebra::{name}::new` with {count} values"
        ))),
    };
    let rotation = constructor(parts.next(), "Matrix3", 9)?;
    let translation = constructor(parts.next(), "Vector3", 3)?;
    if parts.next().is_some() {
        return Err(unsupported("a pose of more than two parts"));
    }
    let mut entries = Vec::with_capacity(12);
    for row in 0..3 {
        entries.extend(rotation[3 * row..3 * row + 3].iter().cloned());
        entries.push(translation[row].clone());
    }
    Ok(entries)
}

/// The entries, column by column, of
/// `::dh_runtime::nalgebra::SMatrix::from_array_storage(::dh_runtime::nalgebra::ArrayStorage([[..6], ..]))`.
fn jacobian_entries(expression: Option<&Expr>) -> Result<Vec<Expr>, String> {
    let not_a_jacobian = || {
        unsupported(
            "a Jacobian that is not `::dh_runtime::nalgebra::SMatrix::from_array_storage(\
             ::dh_runtime::nalgebra::ArrayStorage([[..], ..]))` of six-entry columns",
        )
    };
    let outer = expression.ok_or_else(not_a_jacobian)?;
    let storage = match arguments(outer) {
        [storage]
            if is_path(
                outer,
                &["dh_runtime", "nalgebra", "SMatrix", "from_array_storage"],
                true,
            ) =>
        {
            storage
        }
        _ => return Err(not_a_jacobian()),
    };
    let columns = match arguments(storage) {
        [Expr::Array(columns)]
            if is_path(storage, &["dh_runtime", "nalgebra", "ArrayStorage"], true) =>
        {
            columns
        }
        _ => return Err(not_a_jacobian()),
    };
    let mut entries = Vec::new();
    for column in columns {
        match column {
            Expr::Array(column) if column.len() == 6 => entries.extend(column.iter().cloned()),
            _ => return Err(not_a_jacobian()),
        }
    }
    Ok(entries)
}

/// Whether `call` calls the path `segments` (with a leading `::` when `rooted`).
fn is_path(call: &Expr, segments: &[&str], rooted: bool) -> bool {
    match call {
        Expr::Call {
            rooted: r, path, ..
        } => *r == rooted && path.iter().map(String::as_str).eq(segments.iter().copied()),
        _ => false,
    }
}

/// One operation of a compiled body. Each pushes its value (a pair op: sine, then cosine) onto the
/// register file; operands are the registers earlier operations pushed.
#[derive(Debug, Clone, Copy)]
enum Op {
    /// A literal.
    Const(f64),
    /// `q[i]`.
    Joint(usize),
    /// `sin_cos[i]`: the given pair of joint `i`.
    Given(usize),
    /// `::dh_runtime::__private::sin_cos(x)`: a pair.
    RuntimeSinCos(usize),
    /// std's `x.sin_cos()`: a pair.
    StdSinCos(usize),
    /// std's `x.sin()`.
    Sin(usize),
    /// std's `x.cos()`.
    Cos(usize),
    Add(usize, usize),
    Sub(usize, usize),
    Mul(usize, usize),
    Neg(usize),
}

impl Op {
    /// How many registers the operation pushes.
    fn width(self) -> usize {
        match self {
            Op::Given(_) | Op::RuntimeSinCos(_) | Op::StdSinCos(_) => 2,
            _ => 1,
        }
    }
}

/// Turns the read statements and entries into [`Op`]s, once: names resolve to registers here, so
/// that running a body at a joint vector is a pass over a flat list.
#[derive(Default)]
struct Compiler {
    code: Vec<Op>,
    /// Registers pushed so far.
    registers: usize,
    /// The register of each `let`-bound name (a later `let` shadows an earlier one).
    names: HashMap<String, usize, FixedState>,
}

impl Compiler {
    fn push(&mut self, op: Op) -> usize {
        let register = self.registers;
        self.registers += op.width();
        self.code.push(op);
        register
    }

    fn statement(&mut self, pattern: &Pattern, value: &Expr) -> Result<(), String> {
        match pattern {
            Pattern::Name(name) => {
                let value = self.expression(value)?;
                self.names.insert(name.clone(), value);
            }
            Pattern::Tuple(pair) if pair.len() == 2 => {
                let sine = self.sin_cos(value)?.ok_or_else(|| {
                    unsupported("a tuple `let` that is not `trig::sin_cos(x)` or `.sin_cos()`")
                })?;
                self.bind_pair(pair, sine)?;
            }
            _ => return Err(unsupported("an unexpected `let` pattern")),
        }
        Ok(())
    }

    /// Binds the names of a `(sine, cosine)` pattern (`_` binds nothing) to the pair at `sine`.
    fn bind_pair(&mut self, pair: &[Pattern], sine: usize) -> Result<(), String> {
        for (pattern, register) in pair.iter().zip([sine, sine + 1]) {
            match pattern {
                Pattern::Name(name) => {
                    self.names.insert(name.clone(), register);
                }
                Pattern::Wild => {}
                _ => return Err(unsupported("a pair pattern that is not names or `_`")),
            }
        }
        Ok(())
    }

    /// The register of the sine of a `(sin, cos)` pair (the cosine's is the next) when
    /// `expression` is `::dh_runtime::__private::sin_cos(x)` (evaluated by that very function),
    /// std's `x.sin_cos()` or the input `sin_cos[i]`; `None` for anything else.
    fn sin_cos(&mut self, expression: &Expr) -> Result<Option<usize>, String> {
        match expression {
            Expr::Index(base, i) if **base == Expr::Name("sin_cos".into()) => {
                Ok(Some(self.push(Op::Given(*i))))
            }
            Expr::Call { arguments, .. }
                if arguments.len() == 1
                    && is_path(expression, &["dh_runtime", "__private", "sin_cos"], true) =>
            {
                let x = self.expression(&arguments[0])?;
                Ok(Some(self.push(Op::RuntimeSinCos(x))))
            }
            Expr::Method(receiver, method) if method == "sin_cos" => {
                let x = self.expression(receiver)?;
                Ok(Some(self.push(Op::StdSinCos(x))))
            }
            _ => Ok(None),
        }
    }

    /// Compiles `expression`; returns the register that holds its value.
    fn expression(&mut self, expression: &Expr) -> Result<usize, String> {
        match expression {
            Expr::Field(base, field) => {
                let sine = self
                    .sin_cos(base)?
                    .ok_or_else(|| unsupported("a field of something other than a `sin_cos`"))?;
                match field {
                    0 => Ok(sine),
                    1 => Ok(sine + 1),
                    _ => Err(unsupported("a `sin_cos` field other than `.0` or `.1`")),
                }
            }
            Expr::Number(value) => Ok(self.push(Op::Const(*value))),
            Expr::Name(name) => self
                .names
                .get(name)
                .copied()
                .ok_or_else(|| unsupported(&format!("`{name}` used before its `let`"))),
            Expr::Index(base, i) if **base == Expr::Name("q".into()) => {
                Ok(self.push(Op::Joint(*i)))
            }
            Expr::Index(..) => Err(unsupported("an index outside `q`")),
            Expr::Binary(op, left, right) => {
                let (a, b) = (self.expression(left)?, self.expression(right)?);
                let op = match op {
                    '+' => Op::Add(a, b),
                    '-' => Op::Sub(a, b),
                    '*' => Op::Mul(a, b),
                    _ => return Err(unsupported("an operator other than + - *")),
                };
                Ok(self.push(op))
            }
            Expr::Neg(inner) => {
                let a = self.expression(inner)?;
                Ok(self.push(Op::Neg(a)))
            }
            Expr::Method(receiver, method) => {
                let x = self.expression(receiver)?;
                match method.as_str() {
                    "sin" => Ok(self.push(Op::Sin(x))),
                    "cos" => Ok(self.push(Op::Cos(x))),
                    _ => Err(unsupported("a method other than sin/cos")),
                }
            }
            _ => Err(unsupported("an unexpected expression")),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proc_macro2::TokenStream;
    use quote::quote;

    #[test]
    fn evaluates_with_rust_grouping() {
        let statements = quote! {
            let (s1, c1) = (q[0] + 0.5).sin_cos();
            let t0 = 2.0 * s1 - c1 * q[1];
        };
        let entries: [TokenStream; 12] = std::array::from_fn(|n| match n {
            0 => quote! { t0 - 1.0 - 2.0 },
            1 => quote! { -(t0 + 1.0) * 3.0 },
            _ => quote! { 0.0 },
        });
        let compiled = Compiled::new(&statements, &[entries]).unwrap();
        let q = [0.25_f64, 4.0];
        let (s, c) = (q[0] + 0.5).sin_cos();
        let t0 = 2.0 * s - c * q[1];
        let out = compiled.run(&q).unwrap();
        assert_eq!(out[0][0][0], t0 - 1.0 - 2.0);
        assert_eq!(out[0][0][1], -(t0 + 1.0) * 3.0);
    }

    #[test]
    fn evaluates_the_runtime_sin_cos_and_its_fields() {
        let statements = quote! {
            let (s1, c1) = ::dh_runtime::__private::sin_cos(q[0] + q[1]);
            let s2 = ::dh_runtime::__private::sin_cos(q[1]).0;
            let c3 = ::dh_runtime::__private::sin_cos(2.0 * q[0]).1;
        };
        let entries: [TokenStream; 12] = std::array::from_fn(|n| match n {
            0 => quote! { s1 },
            1 => quote! { c1 },
            2 => quote! { s2 },
            3 => quote! { c3 },
            _ => quote! { 0.0 },
        });
        let compiled = Compiled::new(&statements, &[entries]).unwrap();
        let q = [0.25_f64, 4.0];
        let run = compiled.run(&q).unwrap()[0][0];
        let (s1, c1) = dh_runtime::trig::sin_cos(q[0] + q[1]);
        assert_eq!(
            run,
            [
                s1,
                c1,
                dh_runtime::trig::sin_cos(q[1]).0,
                dh_runtime::trig::sin_cos(0.5).1
            ]
        );
        let other_path = quote! { let (s, c) = ::other::sin_cos(q[0]); };
        assert!(
            Compiled::new(&other_path, &[std::array::from_fn(|_| quote! { 0.0 })])
                .err()
                .unwrap()
                .contains("tuple")
        );
    }

    #[test]
    fn anything_else_is_refused() {
        let entries: [TokenStream; 12] = std::array::from_fn(|_| quote! { x / 2.0 });
        let refused = Compiled::new(&quote! { let x = 1.0; }, &[entries]).err();
        assert!(refused.unwrap().contains("operator"));
        // a joint the caller does not supply is refused when the body runs
        let entries: [TokenStream; 12] = std::array::from_fn(|_| quote! { q[2] });
        let compiled = Compiled::new(&TokenStream::new(), &[entries]).unwrap();
        assert!(compiled.run(&[0.0; 2]).unwrap_err().contains("outside `q`"));
    }
}
