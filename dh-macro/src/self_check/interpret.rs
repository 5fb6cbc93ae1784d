//! A tiny interpreter for the straight-line code the macro emits, so that the self-check runs the
//! emitted tokens themselves, not only the graph they were printed from.
//!
//! It understands exactly the emitted subset — `let` of a value, of a `(sin, cos)` pair (from
//! `::dh_runtime::__private::sin_cos(x)`, std's `.sin_cos()`, or the input `sin_cos[i]`) or of an
//! array of pairs (from `::dh_runtime::__private::sin_cos_array([x, ..])`), `f64`
//! literals, names, `q[i]`, `+ - *`, unary `-`, parentheses, the `.0` / `.1` of a `sin_cos`, std's
//! `.sin()`, `.cos()` — and the assembly of a function's result: `(Matrix3::new(..),
//! Vector3::new(..))` or an array of `Self::isometry(Matrix3::new(..), Vector3::new(..))`, all
//! paths in full. A body is parsed once and compiled to a flat list of operations on registers
//! (names resolved, literals read), which then runs at every sample joint vector: Rust's own
//! operator grouping (syn parses it as rustc does), f64 arithmetic and the same trigonometry.
//! Anything outside the subset is refused when the body is compiled.

use std::collections::HashMap;

use foldhash::fast::FixedState;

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
    /// Compiles a whole emitted function body, as parsed: its statements, then the result
    /// expression that assembles the outputs (see the module docs).
    pub fn function(body: &syn::Block) -> Result<Self, String> {
        let Some((syn::Stmt::Expr(result, None), statements)) = body.stmts.split_last() else {
            return Err(unsupported("a function body without a result expression"));
        };
        let entries = match result {
            // `forward_with_jacobian`: `(Self::isometry(..), SMatrix::from_array_storage(..))`
            syn::Expr::Tuple(tuple)
                if matches!(tuple.elems.first(), Some(syn::Expr::Call(call))
                    if is_path(&call.func, &["Self", "isometry"], false)) =>
            {
                let mut elements = tuple.elems.iter();
                let Some(syn::Expr::Call(pose)) = elements.next() else {
                    unreachable!("matched above")
                };
                let jacobian = jacobian_entries(elements.next())?;
                if elements.next().is_some() {
                    return Err(unsupported("a pose and Jacobian tuple of more than two"));
                }
                vec![pose_entries(pose.args.iter())?, jacobian]
            }
            syn::Expr::Tuple(tuple) => vec![pose_entries(tuple.elems.iter())?],
            syn::Expr::Call(_) => vec![jacobian_entries(Some(result))?],
            syn::Expr::Array(array) => array
                .elems
                .iter()
                .map(|element| match element {
                    syn::Expr::Call(call) if is_path(&call.func, &["Self", "isometry"], false) => {
                        pose_entries(call.args.iter())
                    }
                    _ => Err(unsupported(
                        "an array element that is not `Self::isometry(..)`",
                    )),
                })
                .collect::<Result<Vec<_>, _>>()?,
            _ => {
                return Err(unsupported(
                    "a result that is not a pose, an array of poses or a Jacobian",
                ))
            }
        };
        Compiled::compile(statements, &entries)
    }

    /// Compiles parsed `statements` and each output's entry expressions.
    fn compile(statements: &[syn::Stmt], entries: &[Vec<syn::Expr>]) -> Result<Self, String> {
        let mut compiler = Compiler::default();
        for statement in statements {
            compiler.statement(statement)?;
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

    /// Parses `statements` and each output's entry expressions (tests of the parts of a body).
    #[cfg(test)]
    pub fn new(
        statements: &proc_macro2::TokenStream,
        entries: &[[proc_macro2::TokenStream; 12]],
    ) -> Result<Self, String> {
        let block: syn::Block =
            syn::parse2(quote::quote! { { #statements } }).map_err(unparsable)?;
        let entries = entries
            .iter()
            .map(|output| {
                output
                    .iter()
                    .map(|e| syn::parse2::<syn::Expr>(e.clone()).map_err(unparsable))
                    .collect::<Result<Vec<_>, _>>()
            })
            .collect::<Result<Vec<_>, _>>()?;
        Compiled::compile(&block.stmts, &entries)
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

#[cfg(test)]
fn unparsable(e: syn::Error) -> String {
    format!("dh-macro generated code that does not parse ({e}); this is a bug in dh-macro")
}

fn unsupported(what: &str) -> String {
    format!("dh-macro's self-check met {what} in the generated code; this is a bug in dh-macro")
}

/// The twelve entries (row-major, translation last in each row) of
/// `(Matrix3::new(r00, r01, .., r22), Vector3::new(x, y, z))` given as its two arguments.
fn pose_entries<'a>(
    mut parts: impl Iterator<Item = &'a syn::Expr>,
) -> Result<Vec<syn::Expr>, String> {
    let constructor = |expression: Option<&syn::Expr>, name: &str, count: usize| match expression {
        Some(syn::Expr::Call(call))
            if is_path(&call.func, &["dh_runtime", "nalgebra", name, "new"], true)
                && call.args.len() == count =>
        {
            Ok(call.args.iter().cloned().collect::<Vec<_>>())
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
fn jacobian_entries(expression: Option<&syn::Expr>) -> Result<Vec<syn::Expr>, String> {
    let not_a_jacobian = || {
        unsupported(
            "a Jacobian that is not `::dh_runtime::nalgebra::SMatrix::from_array_storage(\
             ::dh_runtime::nalgebra::ArrayStorage([[..], ..]))` of six-entry columns",
        )
    };
    let Some(syn::Expr::Call(outer)) = expression else {
        return Err(not_a_jacobian());
    };
    if !is_path(
        &outer.func,
        &["dh_runtime", "nalgebra", "SMatrix", "from_array_storage"],
        true,
    ) || outer.args.len() != 1
    {
        return Err(not_a_jacobian());
    }
    let syn::Expr::Call(storage) = &outer.args[0] else {
        return Err(not_a_jacobian());
    };
    if !is_path(
        &storage.func,
        &["dh_runtime", "nalgebra", "ArrayStorage"],
        true,
    ) || storage.args.len() != 1
    {
        return Err(not_a_jacobian());
    }
    let syn::Expr::Array(columns) = &storage.args[0] else {
        return Err(not_a_jacobian());
    };
    let mut entries = Vec::new();
    for column in &columns.elems {
        match column {
            syn::Expr::Array(column) if column.elems.len() == 6 => {
                entries.extend(column.elems.iter().cloned());
            }
            _ => return Err(not_a_jacobian()),
        }
    }
    Ok(entries)
}

/// Whether `function` is the path `segments` (with a leading `::` when `rooted`).
fn is_path(function: &syn::Expr, segments: &[&str], rooted: bool) -> bool {
    let syn::Expr::Path(path) = function else {
        return false;
    };
    let names: Vec<String> = path
        .path
        .segments
        .iter()
        .map(|s| s.ident.to_string())
        .collect();
    path.path.leading_colon.is_some() == rooted && names == segments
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

/// Turns the parsed statements and entries into [`Op`]s, once: names resolve to registers here, so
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

    fn statement(&mut self, statement: &syn::Stmt) -> Result<(), String> {
        let syn::Stmt::Local(local) = statement else {
            return Err(unsupported("a statement that is not `let`"));
        };
        let init = local
            .init
            .as_ref()
            .ok_or_else(|| unsupported("a `let` without a value"))?;
        match &local.pat {
            syn::Pat::Ident(name) => {
                let value = self.expression(&init.expr)?;
                self.names.insert(name.ident.to_string(), value);
            }
            syn::Pat::Tuple(pair) if pair.elems.len() == 2 => {
                let sine = self.sin_cos(&init.expr)?.ok_or_else(|| {
                    unsupported("a tuple `let` that is not `trig::sin_cos(x)` or `.sin_cos()`")
                })?;
                for (pattern, register) in pair.elems.iter().zip([sine, sine + 1]) {
                    let syn::Pat::Ident(name) = pattern else {
                        return Err(unsupported("a tuple pattern that is not two names"));
                    };
                    self.names.insert(name.ident.to_string(), register);
                }
            }
            syn::Pat::Slice(pairs) => self.sin_cos_array(pairs, &init.expr)?,
            _ => return Err(unsupported("an unexpected `let` pattern")),
        }
        Ok(())
    }

    /// `let [(s1, c1), (_, c2), ..] = ::dh_runtime::__private::sin_cos_array([x1, x2, ..]);`:
    /// each pair is `trig::sin_cos` of its angle (what `sin_cos_array` returns, bit for bit).
    fn sin_cos_array(&mut self, pairs: &syn::PatSlice, init: &syn::Expr) -> Result<(), String> {
        let arguments = match init {
            syn::Expr::Call(call) if call.args.len() == 1 && is_trig_sin_cos_array(&call.func) => {
                match &call.args[0] {
                    syn::Expr::Array(array) => &array.elems,
                    _ => {
                        return Err(unsupported(
                            "a `sin_cos_array` argument that is not an array",
                        ))
                    }
                }
            }
            _ => {
                return Err(unsupported(
                    "an array `let` that is not `sin_cos_array([..])`",
                ))
            }
        };
        if arguments.len() != pairs.elems.len() {
            return Err(unsupported(
                "a `sin_cos_array` pattern of another length than its array",
            ));
        }
        for (pattern, argument) in pairs.elems.iter().zip(arguments) {
            let syn::Pat::Tuple(pair) = pattern else {
                return Err(unsupported(
                    "a `sin_cos_array` element pattern that is not a pair",
                ));
            };
            if pair.elems.len() != 2 {
                return Err(unsupported(
                    "a `sin_cos_array` element pattern that is not a pair",
                ));
            }
            let x = self.expression(argument)?;
            let sine = self.push(Op::RuntimeSinCos(x));
            for (pattern, register) in pair.elems.iter().zip([sine, sine + 1]) {
                match pattern {
                    syn::Pat::Ident(name) => {
                        self.names.insert(name.ident.to_string(), register);
                    }
                    syn::Pat::Wild(_) => {}
                    _ => return Err(unsupported("a pair pattern that is not names or `_`")),
                }
            }
        }
        Ok(())
    }

    /// The register of the sine of a `(sin, cos)` pair (the cosine's is the next) when
    /// `expression` is `::dh_runtime::__private::sin_cos(x)` (evaluated by that very function),
    /// std's `x.sin_cos()` or the input `sin_cos[i]`; `None` for anything else.
    fn sin_cos(&mut self, expression: &syn::Expr) -> Result<Option<usize>, String> {
        match expression {
            syn::Expr::Index(index) if matches!(&*index.expr, syn::Expr::Path(p) if p.path.is_ident("sin_cos")) =>
            {
                let i = literal_index(&index.index, "a `sin_cos` index that is not a literal")?;
                Ok(Some(self.push(Op::Given(i))))
            }
            syn::Expr::Call(call) if call.args.len() == 1 && is_trig_sin_cos(&call.func) => {
                let x = self.expression(&call.args[0])?;
                Ok(Some(self.push(Op::RuntimeSinCos(x))))
            }
            syn::Expr::MethodCall(call) if call.method == "sin_cos" && call.args.is_empty() => {
                let x = self.expression(&call.receiver)?;
                Ok(Some(self.push(Op::StdSinCos(x))))
            }
            _ => Ok(None),
        }
    }

    /// Compiles `expression`; returns the register that holds its value.
    fn expression(&mut self, expression: &syn::Expr) -> Result<usize, String> {
        match expression {
            syn::Expr::Field(field) => {
                let sine = self
                    .sin_cos(&field.base)?
                    .ok_or_else(|| unsupported("a field of something other than a `sin_cos`"))?;
                match &field.member {
                    syn::Member::Unnamed(i) if i.index == 0 => Ok(sine),
                    syn::Member::Unnamed(i) if i.index == 1 => Ok(sine + 1),
                    _ => Err(unsupported("a `sin_cos` field other than `.0` or `.1`")),
                }
            }
            syn::Expr::Lit(literal) => {
                let value = match &literal.lit {
                    syn::Lit::Float(f) => f.base10_parse::<f64>().map_err(|e| e.to_string())?,
                    syn::Lit::Int(i) => i.base10_parse::<f64>().map_err(|e| e.to_string())?,
                    _ => return Err(unsupported("a literal that is not a number")),
                };
                Ok(self.push(Op::Const(value)))
            }
            syn::Expr::Path(path) => {
                let name = path
                    .path
                    .get_ident()
                    .ok_or_else(|| unsupported("a path"))?
                    .to_string();
                self.names
                    .get(&name)
                    .copied()
                    .ok_or_else(|| unsupported(&format!("`{name}` used before its `let`")))
            }
            syn::Expr::Index(index) => {
                let is_q = matches!(&*index.expr, syn::Expr::Path(p) if p.path.is_ident("q"));
                let i = literal_index(&index.index, "an index that is not a literal")?;
                if !is_q {
                    return Err(unsupported("an index outside `q`"));
                }
                Ok(self.push(Op::Joint(i)))
            }
            syn::Expr::Binary(binary) => {
                let (a, b) = (
                    self.expression(&binary.left)?,
                    self.expression(&binary.right)?,
                );
                let op = match binary.op {
                    syn::BinOp::Add(_) => Op::Add(a, b),
                    syn::BinOp::Sub(_) => Op::Sub(a, b),
                    syn::BinOp::Mul(_) => Op::Mul(a, b),
                    _ => return Err(unsupported("an operator other than + - *")),
                };
                Ok(self.push(op))
            }
            syn::Expr::Unary(unary) if matches!(unary.op, syn::UnOp::Neg(_)) => {
                let a = self.expression(&unary.expr)?;
                Ok(self.push(Op::Neg(a)))
            }
            syn::Expr::Paren(inner) => self.expression(&inner.expr),
            syn::Expr::MethodCall(call) if call.args.is_empty() => {
                let x = self.expression(&call.receiver)?;
                match call.method.to_string().as_str() {
                    "sin" => Ok(self.push(Op::Sin(x))),
                    "cos" => Ok(self.push(Op::Cos(x))),
                    _ => Err(unsupported("a method other than sin/cos")),
                }
            }
            _ => Err(unsupported("an unexpected expression")),
        }
    }
}

/// The value of an integer literal index.
fn literal_index(index: &syn::Expr, otherwise: &str) -> Result<usize, String> {
    let syn::Expr::Lit(syn::ExprLit {
        lit: syn::Lit::Int(i),
        ..
    }) = index
    else {
        return Err(unsupported(otherwise));
    };
    i.base10_parse().map_err(|e| e.to_string())
}

/// Whether `function` is the path `::dh_runtime::__private::sin_cos`.
fn is_trig_sin_cos(function: &syn::Expr) -> bool {
    is_path(function, &["dh_runtime", "__private", "sin_cos"], true)
}

fn is_trig_sin_cos_array(function: &syn::Expr) -> bool {
    is_path(
        function,
        &["dh_runtime", "__private", "sin_cos_array"],
        true,
    )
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
