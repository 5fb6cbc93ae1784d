//! Constant folding for the emitted solver: runtime quantities as linear combinations of named
//! values with `f64` coefficients, so that every operation with a constant vector (dot and cross
//! products, rotations about a fixed axis, projections) is emitted with its zero terms dropped and
//! its ±1 coefficients written without a multiplication.
//!
//! LLVM may not fold `0.0 * x` (it is `-0.0` or NaN for some `x`) or reassociate sums, so this has
//! to happen here, at emission.

use proc_macro2::{TokenStream, TokenTree};
use quote::{format_ident, quote};

use super::literal::float;

/// `Σ coefficientᵢ · atomᵢ + constant`, where each atom is a runtime expression that binds tighter
/// than `*` (a name, or a parenthesised product).
#[derive(Clone, Debug)]
pub struct Lin {
    constant: f64,
    /// `(coefficient, atom, atom as text)`; the text identifies equal atoms so that they merge.
    terms: Vec<(f64, TokenStream, String)>,
}

/// A runtime 3-vector, component by component.
pub type V3 = [Lin; 3];

impl Lin {
    /// The constant `value`.
    pub fn constant(value: f64) -> Self {
        Lin {
            constant: value,
            terms: Vec::new(),
        }
    }

    /// The runtime value `atom` (coefficient 1).
    pub fn atom(atom: TokenStream) -> Self {
        let key = atom.to_string();
        Lin {
            constant: 0.0,
            terms: vec![(1.0, atom, key)],
        }
    }

    /// The value if it is a compile-time constant.
    pub fn as_constant(&self) -> Option<f64> {
        self.terms.is_empty().then_some(self.constant)
    }

    /// `coefficient · atom` if that is all there is.
    fn as_single(&self) -> Option<(f64, &TokenStream)> {
        match self.terms.as_slice() {
            [(k, atom, _)] if self.constant == 0.0 => Some((*k, atom)),
            _ => None,
        }
    }

    /// `self + k · other`, equal atoms merged and zero terms dropped.
    pub fn plus_scaled(&self, k: f64, other: &Lin) -> Lin {
        let mut out = self.clone();
        out.constant += k * other.constant;
        for (coefficient, atom, key) in &other.terms {
            let added = k * coefficient;
            match out.terms.iter_mut().find(|t| &t.2 == key) {
                Some(term) => term.0 += added,
                None => out.terms.push((added, atom.clone(), key.clone())),
            }
        }
        out.terms.retain(|t| t.0 != 0.0);
        out
    }

    /// `self + other`.
    pub fn plus(&self, other: &Lin) -> Lin {
        self.plus_scaled(1.0, other)
    }

    /// `self − other`.
    pub fn minus(&self, other: &Lin) -> Lin {
        self.plus_scaled(-1.0, other)
    }

    /// `k · self`.
    pub fn scaled(&self, k: f64) -> Lin {
        Lin::constant(0.0).plus_scaled(k, self)
    }

    /// `self · atom` for a runtime name `atom`: each term's atom becomes `(term * atom)`.
    pub fn times_atom(&self, atom: &TokenStream) -> Lin {
        let mut out = Lin::constant(0.0);
        if self.constant != 0.0 {
            out = out.plus_scaled(self.constant, &Lin::atom(atom.clone()));
        }
        for (k, term, _) in &self.terms {
            out = out.plus_scaled(*k, &Lin::atom(quote!((#term * #atom))));
        }
        out
    }

    /// The expression, e.g. `wx - 0.35 * c1 + 1.25`; `0.0` when nothing is left.
    pub fn emit(&self) -> TokenStream {
        let mut out = TokenStream::new();
        for (n, (k, atom, _)) in self.terms.iter().enumerate() {
            let magnitude = k.abs();
            let term = if magnitude == 1.0 {
                quote!(#atom)
            } else {
                let m = float(magnitude);
                quote!(#m * #atom)
            };
            out.extend(match (n, *k < 0.0) {
                (0, false) => term,
                (0, true) => quote!(-#term),
                (_, false) => quote!(+ #term),
                (_, true) => quote!(- #term),
            });
        }
        if self.terms.is_empty() {
            return float(self.constant);
        }
        if self.constant != 0.0 {
            let m = float(self.constant.abs());
            out.extend(if self.constant < 0.0 {
                quote!(- #m)
            } else {
                quote!(+ #m)
            });
        }
        out
    }
}

/// The constant vector `c`.
pub fn constant(c: &[f64; 3]) -> V3 {
    c.map(Lin::constant)
}

/// `Σ cᵢ vᵢ`.
pub fn dot_constant(c: &[f64; 3], v: &V3) -> Lin {
    (0..3).fold(Lin::constant(0.0), |sum, i| sum.plus_scaled(c[i], &v[i]))
}

/// `c × v`.
pub fn cross_constant(c: &[f64; 3], v: &V3) -> V3 {
    let component = |i: usize, j: usize| v[j].scaled(c[i]);
    [
        component(1, 2).minus(&component(2, 1)),
        component(2, 0).minus(&component(0, 2)),
        component(0, 1).minus(&component(1, 0)),
    ]
}

/// `a + k · b`, componentwise.
pub fn plus_scaled(a: &V3, k: f64, b: &V3) -> V3 {
    std::array::from_fn(|i| a[i].plus_scaled(k, &b[i]))
}

/// `c · s` for a constant vector `c` and a runtime scalar `s`.
pub fn constant_times(c: &[f64; 3], s: &Lin) -> V3 {
    c.map(|k| s.scaled(k))
}

/// `v − ω (ω · v)`: `v` without its component along the constant unit `axis`.
pub fn perpendicular(axis: &[f64; 3], v: &V3) -> V3 {
    let along = dot_constant(axis, v);
    std::array::from_fn(|i| v[i].minus(&along.scaled(axis[i])))
}

/// The axis index `k` if `axis` is exactly ±e_k.
fn basis_axis(axis: &[f64; 3]) -> Option<usize> {
    let nonzero: Vec<usize> = (0..3).filter(|&i| axis[i] != 0.0).collect();
    match nonzero.as_slice() {
        [k] if axis[*k].abs() == 1.0 => Some(*k),
        _ => None,
    }
}

/// Straight-line statements under construction, with fresh names for temporaries.
#[derive(Default)]
pub struct Block {
    statements: TokenStream,
    next: usize,
}

impl Block {
    /// The statements so far (the block is left empty).
    pub fn take(&mut self) -> TokenStream {
        std::mem::take(&mut self.statements)
    }

    /// Appends hand-written statements.
    pub fn push(&mut self, statements: TokenStream) {
        self.statements.extend(statements);
    }

    /// `value` bound to `let name = …;` and returned as that name; constants and single names are
    /// returned as they are (no statement).
    pub fn bind(&mut self, name: &str, value: &Lin) -> Lin {
        if value.as_constant().is_some() {
            return value.clone();
        }
        if let Some((k, _)) = value.as_single() {
            if k == 1.0 {
                return value.clone();
            }
        }
        let ident = format_ident!("{}", name);
        let expression = value.emit();
        self.statements.extend(quote! { let #ident = #expression; });
        Lin::atom(quote!(#ident))
    }

    /// `value` bound to `let name = …;` even when it is constant or a single name (for values the
    /// hand-written code refers to by name).
    pub fn bind_named(&mut self, name: &str, value: &Lin) -> TokenStream {
        let ident = format_ident!("{}", name);
        let expression = value.emit();
        self.statements.extend(quote! { let #ident = #expression; });
        quote!(#ident)
    }

    /// A fresh temporary holding `value` (see [`bind`](Self::bind)).
    pub fn temporary(&mut self, value: &Lin) -> Lin {
        let name = format!("t{}", self.next);
        self.next += 1;
        self.bind(&name, value)
    }

    /// Each component bound as `{name}_x`, `{name}_y`, `{name}_z`.
    pub fn bind_vector(&mut self, name: &str, v: &V3) -> V3 {
        let [x, y, z] = v;
        [
            self.bind(&format!("{name}_x"), x),
            self.bind(&format!("{name}_y"), y),
            self.bind(&format!("{name}_z"), z),
        ]
    }

    /// `a · b` for runtime scalars (bound first where they are not single names).
    pub fn product(&mut self, a: &Lin, b: &Lin) -> Lin {
        if let Some(k) = a.as_constant() {
            return b.scaled(k);
        }
        if let Some(k) = b.as_constant() {
            return a.scaled(k);
        }
        let a = self.temporary(a);
        let b = self.temporary(b);
        let ((ka, ta), (kb, tb)) = (a.as_single().unwrap(), b.as_single().unwrap());
        Lin::atom(quote!((#ta * #tb))).scaled(ka * kb)
    }

    /// `a · b` for runtime vectors.
    pub fn dot(&mut self, a: &V3, b: &V3) -> Lin {
        let mut sum = Lin::constant(0.0);
        for i in 0..3 {
            let term = self.product(&a[i], &b[i]);
            sum = sum.plus(&term);
        }
        sum
    }

    /// `c · (a × b)` for a constant `c` and runtime vectors `a`, `b`.
    pub fn triple(&mut self, c: &[f64; 3], a: &V3, b: &V3) -> Lin {
        let mut sum = Lin::constant(0.0);
        for (i, j, k) in [(0, 1, 2), (1, 2, 0), (2, 0, 1)] {
            if c[i] == 0.0 {
                continue;
            }
            let plus = self.product(&a[j], &b[k]);
            let minus = self.product(&a[k], &b[j]);
            sum = sum.plus_scaled(c[i], &plus.minus(&minus));
        }
        sum
    }

    /// `v` rotated about the constant unit `axis` by the angle whose cosine is `cos` and whose sine
    /// is `sin_sign · sin` (Rodrigues: `v cos + (ω × v) sin + ω (ω · v)(1 − cos)`). About ±e_k the
    /// k-th component is `v_k` itself.
    pub fn rotate(
        &mut self,
        axis: &[f64; 3],
        cos: &TokenStream,
        sin: &TokenStream,
        sin_sign: f64,
        v: &V3,
    ) -> V3 {
        let v = std::array::from_fn::<Lin, 3, _>(|i| self.temporary(&v[i]));
        let cross = cross_constant(axis, &v);
        let basis = basis_axis(axis);
        let along = match basis {
            Some(_) => Lin::constant(0.0),
            None => {
                let along = self.temporary(&dot_constant(axis, &v));
                match (along.as_single(), along.as_constant()) {
                    (Some((k, t)), _) => Lin::atom(quote!((#t * (1.0 - #cos)))).scaled(k),
                    (None, Some(k)) => Lin::atom(quote!((1.0 - #cos))).scaled(k),
                    (None, None) => unreachable!("a temporary is a constant or a single name"),
                }
            }
        };
        std::array::from_fn(|i| {
            if basis == Some(i) {
                return v[i].clone();
            }
            v[i].times_atom(cos)
                .plus_scaled(sin_sign, &cross[i].times_atom(sin))
                .plus_scaled(axis[i], &along)
        })
    }
}

/// `tokens` without the `let name = …;` statements whose name is never used (folding leaves
/// some: a component that a projection cancelled, say). Only plain `let ident = expression;`
/// statements go, and the emitted expressions have no side effects.
pub fn prune_unused_lets(tokens: TokenStream) -> TokenStream {
    let mut tokens = tokens;
    loop {
        let mut counts = std::collections::HashMap::new();
        count_idents(&tokens, &mut counts);
        let (pruned, removed) = prune(tokens, &counts);
        tokens = pruned;
        if !removed {
            return tokens;
        }
    }
}

fn count_idents(tokens: &TokenStream, counts: &mut std::collections::HashMap<String, usize>) {
    for tree in tokens.clone() {
        match tree {
            TokenTree::Ident(ident) => *counts.entry(ident.to_string()).or_default() += 1,
            TokenTree::Group(group) => count_idents(&group.stream(), counts),
            _ => {}
        }
    }
}

fn prune(
    tokens: TokenStream,
    counts: &std::collections::HashMap<String, usize>,
) -> (TokenStream, bool) {
    let trees: Vec<TokenTree> = tokens.into_iter().collect();
    let mut out = Vec::with_capacity(trees.len());
    let mut removed = false;
    let mut i = 0;
    while i < trees.len() {
        if let (
            TokenTree::Ident(keyword),
            Some(TokenTree::Ident(name)),
            Some(TokenTree::Punct(eq)),
        ) = (&trees[i], trees.get(i + 1), trees.get(i + 2))
        {
            let unused = keyword == "let"
                && eq.as_char() == '='
                && eq.spacing() == proc_macro2::Spacing::Alone
                && counts.get(&name.to_string()) == Some(&1);
            if unused {
                let end = trees[i..]
                    .iter()
                    .position(|t| matches!(t, TokenTree::Punct(p) if p.as_char() == ';'));
                if let Some(end) = end {
                    i += end + 1;
                    removed = true;
                    continue;
                }
            }
        }
        match &trees[i] {
            TokenTree::Group(group) => {
                let (inner, inner_removed) = prune(group.stream(), counts);
                removed |= inner_removed;
                let mut rebuilt = proc_macro2::Group::new(group.delimiter(), inner);
                rebuilt.set_span(group.span());
                out.push(TokenTree::Group(rebuilt));
            }
            tree => out.push(tree.clone()),
        }
        i += 1;
    }
    (out.into_iter().collect(), removed)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn text(lin: &Lin) -> String {
        lin.emit().to_string()
    }

    #[test]
    fn zero_terms_vanish_and_unit_coefficients_need_no_multiplication() {
        let v = [
            Lin::atom(quote!(x)),
            Lin::atom(quote!(y)),
            Lin::atom(quote!(z)),
        ];
        assert_eq!(text(&dot_constant(&[0.0, 1.0, 0.0], &v)), "y");
        assert_eq!(
            text(&dot_constant(&[0.0, -1.0, 0.5], &v)),
            "- y + 0.5f64 * z"
        );
        assert_eq!(text(&dot_constant(&[0.0; 3], &v)), "0f64");
        let cross = cross_constant(&[0.0, 0.0, 1.0], &v);
        assert_eq!(text(&cross[0]), "- y");
        assert_eq!(text(&cross[2]), "0f64");
    }

    #[test]
    fn equal_atoms_merge_and_cancel() {
        let x = Lin::atom(quote!(x));
        assert_eq!(text(&x.minus(&x)), "0f64");
        assert_eq!(text(&x.plus(&x.scaled(2.0))), "3f64 * x");
    }

    #[test]
    fn rotation_about_a_basis_axis_keeps_that_component() {
        let mut block = Block::default();
        let v = [
            Lin::atom(quote!(x)),
            Lin::atom(quote!(y)),
            Lin::atom(quote!(z)),
        ];
        let r = block.rotate(&[0.0, 0.0, 1.0], &quote!(c), &quote!(s), -1.0, &v);
        assert_eq!(text(&r[2]), "z");
        assert_eq!(text(&r[0]), "(x * c) + (y * s)");
        assert!(block.take().is_empty());
    }

    #[test]
    fn unused_lets_are_pruned_transitively() {
        let code = quote! { let a = x; let b = a * 2.0; let c = y; f(c); };
        assert_eq!(prune_unused_lets(code).to_string(), "let c = y ; f (c) ;");
    }
}
