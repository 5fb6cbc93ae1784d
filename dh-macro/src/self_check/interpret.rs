//! A tiny interpreter for the straight-line code the macro emits, so that the self-check runs the
//! emitted tokens themselves, not only the graph they were printed from.
//!
//! It understands exactly the emitted subset — `let` of a value or of a `(sin, cos)` pair (from
//! `::dh_runtime::__private::sin_cos(x)`, std's `.sin_cos()`, or the input `sin_cos[i]`), `f64`
//! literals, names, `q[i]`, `+ - *`, unary `-`, parentheses, the `.0` / `.1` of a `sin_cos`, std's
//! `.sin()`, `.cos()` — and the assembly of a function's result: `(Matrix3::new(..),
//! Vector3::new(..))` or an array of `Self::isometry(Matrix3::new(..), Vector3::new(..))`, all
//! paths in full. It evaluates them with Rust's own operator grouping (syn parses it as rustc
//! does), f64 arithmetic and the same trigonometry.

use std::collections::HashMap;

use proc_macro2::TokenStream;
use quote::quote;

/// The parsed statements and output entries of one generated function body.
pub struct Compiled {
    statements: Vec<syn::Stmt>,
    entries: Vec<Vec<syn::Expr>>,
}

impl Compiled {
    /// Parses a whole emitted function body: its statements, then the result expression that
    /// assembles the outputs (see the module docs).
    pub fn function(body: &TokenStream) -> Result<Self, String> {
        let block: syn::Block = syn::parse2(quote! { { #body } }).map_err(unparsable)?;
        let mut statements = block.stmts;
        let Some(syn::Stmt::Expr(result, None)) = statements.pop() else {
            return Err(unsupported("a function body without a result expression"));
        };
        let entries = match &result {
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
            syn::Expr::Call(_) => vec![jacobian_entries(Some(&result))?],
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
        Ok(Compiled {
            statements,
            entries,
        })
    }

    /// Runs a body over the joints' `(sin, cos)` pairs (`forward_parts_sin_cos`).
    pub fn run_sin_cos(&self, sin_cos: &[(f64, f64)]) -> Result<Vec<[[f64; 4]; 3]>, String> {
        self.execute(&[], sin_cos)
    }

    /// Parses `statements` and each output's entry expressions (tests of the parts of a body).
    #[cfg(test)]
    pub fn new(statements: &TokenStream, entries: &[[TokenStream; 12]]) -> Result<Self, String> {
        let block: syn::Block = syn::parse2(quote! { { #statements } }).map_err(unparsable)?;
        let entries = entries
            .iter()
            .map(|output| {
                output
                    .iter()
                    .map(|e| syn::parse2::<syn::Expr>(e.clone()).map_err(unparsable))
                    .collect::<Result<Vec<_>, _>>()
            })
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Compiled {
            statements: block.stmts,
            entries,
        })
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
        let mut machine = Machine {
            q,
            sin_cos,
            values: HashMap::new(),
        };
        for statement in &self.statements {
            machine.statement(statement)?;
        }
        self.entries
            .iter()
            .map(|output| output.iter().map(|e| machine.eval(e)).collect())
            .collect()
    }
}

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

struct Machine<'a> {
    q: &'a [f64],
    /// The joints' `(sin, cos)` pairs, for `sin_cos[i]`.
    sin_cos: &'a [(f64, f64)],
    values: HashMap<String, f64>,
}

impl Machine<'_> {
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
                let value = self.eval(&init.expr)?;
                self.values.insert(name.ident.to_string(), value);
            }
            syn::Pat::Tuple(pair) if pair.elems.len() == 2 => {
                let (s, c) = self.sin_cos(&init.expr)?.ok_or_else(|| {
                    unsupported("a tuple `let` that is not `trig::sin_cos(x)` or `.sin_cos()`")
                })?;
                for (pattern, value) in pair.elems.iter().zip([s, c]) {
                    let syn::Pat::Ident(name) = pattern else {
                        return Err(unsupported("a tuple pattern that is not two names"));
                    };
                    self.values.insert(name.ident.to_string(), value);
                }
            }
            _ => return Err(unsupported("an unexpected `let` pattern")),
        }
        Ok(())
    }

    /// `(sin x, cos x)` when `expression` is `::dh_runtime::__private::sin_cos(x)` (evaluated by that
    /// very function) or std's `x.sin_cos()`; `None` for anything else.
    fn sin_cos(&self, expression: &syn::Expr) -> Result<Option<(f64, f64)>, String> {
        match expression {
            syn::Expr::Index(index) if matches!(&*index.expr, syn::Expr::Path(p) if p.path.is_ident("sin_cos")) =>
            {
                let syn::Expr::Lit(syn::ExprLit {
                    lit: syn::Lit::Int(i),
                    ..
                }) = &*index.index
                else {
                    return Err(unsupported("a `sin_cos` index that is not a literal"));
                };
                let i: usize = i.base10_parse().map_err(|e| e.to_string())?;
                self.sin_cos
                    .get(i)
                    .copied()
                    .map(Some)
                    .ok_or_else(|| unsupported("an index outside `sin_cos`"))
            }
            syn::Expr::Call(call) if call.args.len() == 1 && is_trig_sin_cos(&call.func) => {
                Ok(Some(dh_runtime::trig::sin_cos(self.eval(&call.args[0])?)))
            }
            syn::Expr::MethodCall(call) if call.method == "sin_cos" && call.args.is_empty() => {
                Ok(Some(self.eval(&call.receiver)?.sin_cos()))
            }
            _ => Ok(None),
        }
    }

    fn eval(&self, expression: &syn::Expr) -> Result<f64, String> {
        match expression {
            syn::Expr::Field(field) => {
                let pair = self
                    .sin_cos(&field.base)?
                    .ok_or_else(|| unsupported("a field of something other than a `sin_cos`"))?;
                match &field.member {
                    syn::Member::Unnamed(i) if i.index == 0 => Ok(pair.0),
                    syn::Member::Unnamed(i) if i.index == 1 => Ok(pair.1),
                    _ => Err(unsupported("a `sin_cos` field other than `.0` or `.1`")),
                }
            }
            syn::Expr::Lit(literal) => match &literal.lit {
                syn::Lit::Float(f) => f.base10_parse::<f64>().map_err(|e| e.to_string()),
                syn::Lit::Int(i) => i.base10_parse::<f64>().map_err(|e| e.to_string()),
                _ => Err(unsupported("a literal that is not a number")),
            },
            syn::Expr::Path(path) => {
                let name = path
                    .path
                    .get_ident()
                    .ok_or_else(|| unsupported("a path"))?
                    .to_string();
                self.values
                    .get(&name)
                    .copied()
                    .ok_or_else(|| unsupported(&format!("`{name}` used before its `let`")))
            }
            syn::Expr::Index(index) => {
                let is_q = matches!(&*index.expr, syn::Expr::Path(p) if p.path.is_ident("q"));
                let syn::Expr::Lit(syn::ExprLit {
                    lit: syn::Lit::Int(i),
                    ..
                }) = &*index.index
                else {
                    return Err(unsupported("an index that is not a literal"));
                };
                let i: usize = i.base10_parse().map_err(|e| e.to_string())?;
                match self.q.get(i) {
                    Some(&value) if is_q => Ok(value),
                    _ => Err(unsupported("an index outside `q`")),
                }
            }
            syn::Expr::Binary(binary) => {
                let (a, b) = (self.eval(&binary.left)?, self.eval(&binary.right)?);
                match binary.op {
                    syn::BinOp::Add(_) => Ok(a + b),
                    syn::BinOp::Sub(_) => Ok(a - b),
                    syn::BinOp::Mul(_) => Ok(a * b),
                    _ => Err(unsupported("an operator other than + - *")),
                }
            }
            syn::Expr::Unary(unary) if matches!(unary.op, syn::UnOp::Neg(_)) => {
                Ok(-self.eval(&unary.expr)?)
            }
            syn::Expr::Paren(inner) => self.eval(&inner.expr),
            syn::Expr::MethodCall(call) if call.args.is_empty() => {
                let x = self.eval(&call.receiver)?;
                match call.method.to_string().as_str() {
                    "sin" => Ok(x.sin()),
                    "cos" => Ok(x.cos()),
                    _ => Err(unsupported("a method other than sin/cos")),
                }
            }
            _ => Err(unsupported("an unexpected expression")),
        }
    }
}

/// Whether `function` is the path `::dh_runtime::__private::sin_cos`.
fn is_trig_sin_cos(function: &syn::Expr) -> bool {
    is_path(function, &["dh_runtime", "__private", "sin_cos"], true)
}

#[cfg(test)]
mod tests {
    use super::*;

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
                .unwrap()
                .run(&q)
                .unwrap_err()
                .contains("tuple")
        );
    }

    #[test]
    fn anything_else_is_refused() {
        let entries: [TokenStream; 12] = std::array::from_fn(|_| quote! { x / 2.0 });
        let compiled = Compiled::new(&quote! { let x = 1.0; }, &[entries]).unwrap();
        assert!(compiled.run(&[]).unwrap_err().contains("operator"));
    }
}
