//! Straight-line Rust from a [`Program`]: one `sin_cos` per angle, one `let` per shared subexpression,
//! everything else inlined into the entry that uses it.

use std::collections::HashSet;

use proc_macro2::{Ident, Literal, TokenStream};
use quote::{format_ident, quote};

use crate::literal::float;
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
    /// Names of the sine and cosine of each used angle, by angle number.
    trig: Vec<Option<(Ident, Ident)>>,
    /// Names of the `let`-bound nodes, by node id.
    bound: Vec<Option<Ident>>,
}

/// Where the sines and cosines of the angles come from.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Trig {
    /// One `dh_runtime::__private::sin_cos` (the runtime's `trig::sin_cos`) per angle of `q: &[f64; N]`.
    FromJoints,
    /// Angle-addition products of the joints' given `sin_cos: &[(f64, f64); N]` (no trigonometry).
    Given,
}

/// Emits `program` as straight-line code over `q: &[f64; N]`.
pub fn body(program: &Program) -> Body {
    body_with(program, Trig::FromJoints)
}

/// Emits `program` as straight-line code over `sin_cos: &[(f64, f64); N]`, each joint's
/// `(sin qᵢ, cos qᵢ)`: sum angles such as `q2 + q3` become angle-addition products and constant
/// offsets fold into the coefficients, so the body evaluates no trigonometric function. `None`
/// when the program uses a joint value itself (a prismatic joint).
pub fn body_from_sin_cos(program: &Program) -> Option<Body> {
    let reachable = program.graph.reachable(&program.roots());
    if reachable
        .iter()
        .any(|&id| matches!(program.graph.node(id), Node::Var(_)))
    {
        return None;
    }
    Some(body_with(program, Trig::Given))
}

fn body_with(program: &Program, trig: Trig) -> Body {
    let roots = program.roots();
    let (statements, flat) = emit(&program.graph, &roots, trig);
    let mut flat = flat.into_iter();
    let entries = program
        .outputs
        .iter()
        .map(|_| std::array::from_fn(|_| flat.next().expect("twelve entries per output")))
        .collect();
    Body {
        statements,
        entries,
    }
}

/// Emits the nodes `roots` of `graph` as straight-line code over `q: &[f64; N]`: the statements,
/// and one expression per root, in order.
pub fn roots_body(graph: &Graph, roots: &[NodeId]) -> (TokenStream, Vec<TokenStream>) {
    emit(graph, roots, Trig::FromJoints)
}

fn emit(graph: &Graph, roots: &[NodeId], trig: Trig) -> (TokenStream, Vec<TokenStream>) {
    let reachable = graph.reachable(roots);
    // uses[id]: how many operations and roots read node `id`
    let mut uses = vec![0usize; graph.node_count()];
    for &id in &reachable {
        for child in graph.children(id) {
            uses[child.0 as usize] += 1;
        }
    }
    for &root in roots {
        uses[root.0 as usize] += 1;
    }

    let mut statements = TokenStream::new();
    let mut emitter = Emitter {
        graph,
        trig: vec![None; graph.angles().len()],
        bound: vec![None; graph.node_count()],
    };
    statements.extend(emitter.trig_statements(&reachable, trig));
    let mut next = 0usize;
    for &id in &reachable {
        let shared = uses[id.0 as usize] > 1;
        let operation = matches!(
            graph.node(id),
            Node::Add(..) | Node::Sub(..) | Node::Mul(..) | Node::Neg(..)
        );
        if shared && operation {
            let (expression, _) = emitter.expression(id);
            let name = format_ident!("t{}", next);
            next += 1;
            statements.extend(quote! { let #name = #expression; });
            emitter.bound[id.0 as usize] = Some(name);
        }
    }
    let entries = roots.iter().map(|&id| emitter.expression(id).0).collect();
    (statements, entries)
}

impl Emitter<'_> {
    fn trig_statements(&mut self, reachable: &[NodeId], trig: Trig) -> TokenStream {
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
        let mut given = GivenTrig::default();
        for (n, sin, cos) in used {
            let angle = &self.graph.angles()[n];
            let stem = unique(stem(angle), &mut taken);
            let (s, c) = (format_ident!("s{}", stem), format_ident!("c{}", stem));
            if trig == Trig::Given {
                out.extend(given.statements(angle, &s, &c));
            } else {
                // one shared range reduction for both (std's `sin_cos` is two libm calls); when only
                // one is used, inlining drops the other kernel
                let argument = angle_expression(angle);
                let sin_cos = quote! { ::dh_runtime::__private::sin_cos(#argument) };
                out.extend(match (sin, cos) {
                    (true, true) => quote! { let (#s, #c) = #sin_cos; },
                    (true, false) => quote! { let #s = #sin_cos.0; },
                    _ => quote! { let #c = #sin_cos.1; },
                });
            }
            self.trig[n] = Some((s, c));
        }
        given.prefix().into_iter().chain(out).collect()
    }

    fn expression(&self, id: NodeId) -> (TokenStream, Precedence) {
        if let Some(name) = &self.bound[id.0 as usize] {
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
                let s = &self.trig_names(n).0;
                (quote! { #s }, Precedence::Primary)
            }
            Node::Cos(n) => {
                let c = &self.trig_names(n).1;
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

    /// The names of the sine and cosine of angle `n`, bound by [`Emitter::trig_statements`].
    fn trig_names(&self, n: usize) -> &(Ident, Ident) {
        self.trig[n]
            .as_ref()
            .expect("every reachable angle has its statements")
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

/// The sines and cosines of angles from the joints' given ones, by angle addition.
#[derive(Default)]
struct GivenTrig {
    /// Joints whose `(sin, cos)` is read from `sin_cos`, as `(sqN, cqN)`.
    joints: Vec<usize>,
}

impl GivenTrig {
    /// `let (sqN, cqN) = sin_cos[N - 1];` for every joint used.
    fn prefix(&self) -> TokenStream {
        let mut joints = self.joints.clone();
        joints.sort_unstable();
        let mut out = TokenStream::new();
        for j in joints {
            let (s, c) = (format_ident!("sq{}", j + 1), format_ident!("cq{}", j + 1));
            let index = Literal::usize_unsuffixed(j);
            out.extend(quote! { let (#s, #c) = sin_cos[#index]; });
        }
        out
    }

    /// `let s = …; let c = …;` for `angle`: `Σ kᵢ qᵢ + offset` built up term by term with
    /// `sin(α + β) = sα cβ + cα sβ`, `cos(α + β) = cα cβ − sα sβ`.
    fn statements(&mut self, angle: &Angle, s: &Ident, c: &Ident) -> TokenStream {
        // (sin, cos) of the partial sum so far; `None` while it is still 0.
        let mut partial: Option<(TokenStream, TokenStream)> = None;
        if angle.offset != 0.0 {
            let (so, co) = angle.offset.sin_cos();
            let (so, co) = (constant(so).0, constant(co).0);
            partial = Some((quote!((#so)), quote!((#co))));
        }
        for &(joint, coefficient) in &angle.terms {
            if !self.joints.contains(&joint) {
                self.joints.push(joint);
            }
            let (sj, cj) = (
                format_ident!("sq{}", joint + 1),
                format_ident!("cq{}", joint + 1),
            );
            // A negative coefficient turns by −qⱼ: sine negated.
            let sine = if coefficient < 0 {
                quote!((-#sj))
            } else {
                quote!(#sj)
            };
            for _ in 0..coefficient.unsigned_abs() {
                partial = Some(match partial {
                    None => (sine.clone(), quote!(#cj)),
                    Some((sa, ca)) => (
                        quote!((#sa * #cj + #ca * #sine)),
                        quote!((#ca * #cj - #sa * #sine)),
                    ),
                });
            }
        }
        let (sa, ca) = partial.unwrap_or_else(|| (quote!(0.0), quote!(1.0)));
        quote! { let #s = #sa; let #c = #ca; }
    }
}

/// A constant and how tightly it binds (a negative one is a unary minus).
fn constant(value: f64) -> (TokenStream, Precedence) {
    let precedence = if value.is_sign_negative() {
        Precedence::Unary
    } else {
        Precedence::Primary
    };
    (float(value), precedence)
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
            let k = float(f64::from(magnitude));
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
        let offset = float(angle.offset.abs());
        out.extend(if angle.offset < 0.0 {
            quote! { - #offset }
        } else {
            quote! { + #offset }
        });
    }
    out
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

    /// The sin/cos variant computes what the graph computes, to rounding, from the joints' sines
    /// and cosines alone.
    #[test]
    fn sin_cos_body_is_the_graph() {
        for description in [test_robots::kr210(), test_robots::snake(7)] {
            let plan = Plan::new(&Model::new(&description));
            let program = &plan.forward;
            let emitted = body_from_sin_cos(program).expect("all joints revolute");
            let statements = &emitted.statements;
            let q: Vec<f64> = (0..description.dof())
                .map(|i| 0.3 + 0.7 * i as f64)
                .collect();
            // The interpreter has no arrays: read each joint's pair as `q[i].sin_cos()` instead.
            let mut text = statements.to_string();
            for i in 0..q.len() {
                text = text.replace(&format!("sin_cos [{i}]"), &format!("q [{i}] . sin_cos ()"));
            }
            let statements: TokenStream = text.parse().unwrap();
            let compiled = Compiled::new(&statements, &emitted.entries).unwrap();
            let values = program.graph.eval(&q);
            let outputs = compiled.run(&q).unwrap();
            for (n, id) in program.outputs[0].entries().iter().enumerate() {
                let expected = values[id.0 as usize];
                let got = outputs[0][n / 4][n % 4];
                assert!(
                    (got - expected).abs() < 1e-13,
                    "{} {got} {expected}",
                    description.name
                );
            }
        }
    }

    /// Every function or method call in `tokens`, as the name called (`sin_cos` of
    /// `::dh_runtime::__private::sin_cos(x)`, `sin` of `x.sin()`): an identifier other than a
    /// keyword (`let (s, c) = …`) followed by a parenthesised group, at any depth.
    fn calls(tokens: TokenStream) -> Vec<String> {
        use proc_macro2::{Delimiter, TokenTree};
        const KEYWORDS: [&str; 8] = ["let", "mut", "if", "match", "while", "in", "return", "as"];
        let mut found = Vec::new();
        let mut previous: Option<TokenTree> = None;
        for token in tokens {
            if let TokenTree::Group(group) = &token {
                if let (Some(TokenTree::Ident(name)), Delimiter::Parenthesis) =
                    (&previous, group.delimiter())
                {
                    if !KEYWORDS.contains(&name.to_string().as_str()) {
                        found.push(name.to_string());
                    }
                }
                found.extend(calls(group.stream()));
            }
            previous = Some(token);
        }
        found
    }

    #[test]
    fn call_finder_sees_every_kind_of_trigonometry() {
        let emitted = body(&Plan::new(&Model::new(&test_robots::kr210())).forward);
        let found = calls(emitted.statements);
        assert_eq!(found.len(), 6, "{found:?}");
        assert!(found.iter().all(|name| name == "sin_cos"), "{found:?}");
        let std_calls = quote! { let s = (q[0] + 0.5).sin(); let (s, c) = x.sin_cos(); };
        assert_eq!(calls(std_calls), ["sin", "sin_cos"]);
    }

    /// The sin/cos variant calls nothing at all (no trigonometric function, runtime's or std's):
    /// every sine and cosine is read from `sin_cos[i]` or built by angle addition.
    #[test]
    fn sin_cos_body_evaluates_no_trigonometry() {
        for description in [test_robots::kr210(), test_robots::snake(7)] {
            let plan = Plan::new(&Model::new(&description));
            let emitted = body_from_sin_cos(&plan.forward).unwrap();
            let mut code = emitted.statements.clone();
            code.extend(emitted.entries.iter().flatten().cloned());
            assert_eq!(calls(code), Vec::<String>::new(), "{}", description.name);
            let text = emitted.statements.to_string();
            // the KR210's q2 + q3 comes from q2's and q3's pairs by angle addition
            assert!(text.contains("sin_cos [2]"), "{text}");
        }
    }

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
