//! Straight-line Rust from a [`Program`]: one `sin_cos` per angle, one `let` per shared subexpression,
//! everything else inlined into the entry that uses it.

use std::collections::{HashMap, HashSet};

use proc_macro2::{Ident, Literal, TokenStream};
use quote::{format_ident, quote};

use crate::symbolic::angle::Angle;
use crate::symbolic::graph::{Graph, Node, NodeId};
use crate::symbolic::plan::Program;

/// The statements of a function body and the expressions of every output entry.
pub struct Body {
    /// `let` statements: the sines and cosines, then the shared subexpressions.
    pub statements: TokenStream,
    /// For each output transform, its twelve entries (row-major, like `NodeTransform::entries`).
    pub entries: Vec<[TokenStream; 12]>,
}

/// Binding strength of an emitted expression, to parenthesise only where needed.
#[derive(Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Precedence {
    Sum,
    Product,
    Unary,
    Primary,
}

struct Emitter<'a> {
    graph: &'a Graph,
    /// Names of the sine and cosine of each used angle.
    trig: HashMap<usize, (Ident, Ident)>,
    /// Names of the `let`-bound nodes.
    bound: HashMap<NodeId, Ident>,
}

/// Emits `program` as straight-line code over `q: &[f64; N]`.
pub fn body(program: &Program) -> Body {
    let graph = &program.graph;
    let roots = program.roots();
    let reachable = graph.reachable(&roots);
    let mut uses: HashMap<NodeId, usize> = HashMap::new();
    for &id in &reachable {
        for child in graph.children(id) {
            *uses.entry(child).or_default() += 1;
        }
    }
    for &root in &roots {
        *uses.entry(root).or_default() += 1;
    }

    let mut statements = TokenStream::new();
    let mut emitter = Emitter {
        graph,
        trig: HashMap::new(),
        bound: HashMap::new(),
    };
    statements.extend(emitter.trig_statements(&reachable));
    let mut next = 0usize;
    for &id in &reachable {
        let shared = uses.get(&id).copied().unwrap_or(0) > 1;
        let operation = matches!(
            graph.node(id),
            Node::Add(..) | Node::Sub(..) | Node::Mul(..) | Node::Neg(..)
        );
        if shared && operation {
            let (expression, _) = emitter.expression(id);
            let name = format_ident!("t{}", next);
            next += 1;
            statements.extend(quote! { let #name = #expression; });
            emitter.bound.insert(id, name);
        }
    }
    let entries = program
        .outputs
        .iter()
        .map(|t| t.entries().map(|id| emitter.expression(id).0))
        .collect();
    Body {
        statements,
        entries,
    }
}

impl Emitter<'_> {
    fn trig_statements(&mut self, reachable: &[NodeId]) -> TokenStream {
        let mut used: Vec<(usize, bool, bool)> = Vec::new();
        for &id in reachable {
            let (n, is_sin) = match self.graph.node(id) {
                Node::Sin(n) => (n, true),
                Node::Cos(n) => (n, false),
                _ => continue,
            };
            match used.iter_mut().find(|u| u.0 == n) {
                Some(u) => {
                    u.1 |= is_sin;
                    u.2 |= !is_sin;
                }
                None => used.push((n, is_sin, !is_sin)),
            }
        }
        used.sort_unstable_by(|a, b| self.graph.angles()[a.0].cmp(&self.graph.angles()[b.0]));
        let mut taken = HashSet::new();
        let mut out = TokenStream::new();
        for (n, sin, cos) in used {
            let angle = &self.graph.angles()[n];
            let stem = unique(stem(angle), &mut taken);
            let (s, c) = (format_ident!("s{}", stem), format_ident!("c{}", stem));
            let argument = angle_expression(angle);
            out.extend(match (sin, cos) {
                (true, true) => quote! { let (#s, #c) = #argument.sin_cos(); },
                (true, false) => quote! { let #s = #argument.sin(); },
                _ => quote! { let #c = #argument.cos(); },
            });
            self.trig.insert(n, (s, c));
        }
        out
    }

    fn expression(&self, id: NodeId) -> (TokenStream, Precedence) {
        if let Some(name) = self.bound.get(&id) {
            return (quote! { #name }, Precedence::Primary);
        }
        let wrap = |(tokens, p): (TokenStream, Precedence), at_least: Precedence| {
            if p < at_least {
                quote! { (#tokens) }
            } else {
                tokens
            }
        };
        match self.graph.node(id) {
            Node::Const(bits) => constant(f64::from_bits(bits)),
            Node::Sin(n) => {
                let s = &self.trig[&n].0;
                (quote! { #s }, Precedence::Primary)
            }
            Node::Cos(n) => {
                let c = &self.trig[&n].1;
                (quote! { #c }, Precedence::Primary)
            }
            Node::Var(j) => {
                let j = Literal::usize_unsuffixed(j);
                (quote! { q[#j] }, Precedence::Primary)
            }
            Node::Mul(a, b) => {
                let (a, b) = self.ordered_factors(a, b);
                let a = wrap(self.expression(a), Precedence::Product);
                let b = wrap(self.expression(b), Precedence::Unary);
                (quote! { #a * #b }, Precedence::Product)
            }
            Node::Add(a, b) => {
                let a = self.expression(a).0;
                let b = wrap(self.expression(b), Precedence::Product);
                (quote! { #a + #b }, Precedence::Sum)
            }
            Node::Sub(a, b) => {
                let a = self.expression(a).0;
                let b = wrap(self.expression(b), Precedence::Product);
                (quote! { #a - #b }, Precedence::Sum)
            }
            Node::Neg(a) => {
                let a = wrap(self.expression(a), Precedence::Unary);
                (quote! { -#a }, Precedence::Unary)
            }
        }
    }

    /// A constant factor goes first (`0.35 * c1`), as one writes it.
    fn ordered_factors(&self, a: NodeId, b: NodeId) -> (NodeId, NodeId) {
        if self.graph.constant_value(b).is_some() {
            (b, a)
        } else {
            (a, b)
        }
    }
}

fn constant(value: f64) -> (TokenStream, Precedence) {
    let literal = Literal::f64_unsuffixed(value.abs());
    if value < 0.0 {
        (quote! { -#literal }, Precedence::Unary)
    } else {
        (quote! { #literal }, Precedence::Primary)
    }
}

/// `q[1] + q[2]`, `q[0] - 0.3`, `2.0 * q[3]`: the argument of a `sin_cos`.
fn angle_expression(angle: &Angle) -> TokenStream {
    let mut out = TokenStream::new();
    for (n, &(joint, coefficient)) in angle.terms.iter().enumerate() {
        let joint = Literal::usize_unsuffixed(joint);
        let magnitude = coefficient.unsigned_abs();
        let term = if magnitude == 1 {
            quote! { q[#joint] }
        } else {
            let k = Literal::f64_unsuffixed(f64::from(magnitude));
            quote! { #k * q[#joint] }
        };
        out.extend(match (n, coefficient < 0) {
            (0, false) => term,
            (0, true) => quote! { -#term },
            (_, false) => quote! { + #term },
            (_, true) => quote! { - #term },
        });
    }
    if angle.offset != 0.0 {
        let offset = Literal::f64_unsuffixed(angle.offset.abs());
        out.extend(if angle.offset < 0.0 {
            quote! { - #offset }
        } else {
            quote! { + #offset }
        });
    }
    if angle.terms.len() == 1 && angle.offset == 0.0 && angle.terms[0].1 == 1 {
        out
    } else {
        quote! { (#out) }
    }
}

/// `1`, `23` (q2 + q3), `2m3` (q2 − q3), `1o` (q1 plus a constant): the suffix of `s`/`c` names.
fn stem(angle: &Angle) -> String {
    let wide = angle.terms.iter().any(|&(j, _)| j + 1 >= 10);
    let mut out = String::new();
    for (n, &(joint, coefficient)) in angle.terms.iter().enumerate() {
        if wide && n > 0 {
            out.push('_');
        }
        if coefficient < 0 {
            out.push('m');
        }
        if coefficient.unsigned_abs() != 1 {
            out.push_str(&format!("{}x", coefficient.unsigned_abs()));
        }
        out.push_str(&(joint + 1).to_string());
    }
    if angle.offset != 0.0 {
        out.push('o');
    }
    out
}

fn unique(stem: String, taken: &mut HashSet<String>) -> String {
    let mut candidate = stem.clone();
    let mut n = 2;
    while !taken.insert(candidate.clone()) {
        candidate = format!("{stem}_{n}");
        n += 1;
    }
    candidate
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::self_check::interpret::Compiled;
    use crate::symbolic::model::Model;
    use crate::symbolic::plan::Plan;
    use crate::test_robots;

    /// The printed code computes bit for bit what the graph computes: parentheses and operand order
    /// survive printing.
    #[test]
    fn emitted_code_is_the_graph() {
        for description in [
            test_robots::kr210(),
            test_robots::mixed(),
            test_robots::snake(7),
        ] {
            let plan = Plan::new(&Model::new(&description));
            for program in [&plan.forward, &plan.frames, &plan.links] {
                let emitted = body(program);
                let compiled = Compiled::new(&emitted.statements, &emitted.entries).unwrap();
                let q: Vec<f64> = (0..description.dof())
                    .map(|i| 0.3 + 0.7 * i as f64)
                    .collect();
                let values = program.graph.eval(&q);
                let outputs = compiled.run(&q).unwrap();
                for (output, run) in program.outputs.iter().zip(&outputs) {
                    for (n, id) in output.entries().iter().enumerate() {
                        let expected = values[id.0 as usize];
                        assert_eq!(
                            run[n / 4][n % 4].to_bits(),
                            expected.to_bits(),
                            "{}",
                            description.name
                        );
                    }
                }
            }
        }
    }
}
