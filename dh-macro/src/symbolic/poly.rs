//! [`Poly`]: a sum of monomials in sin/cos atoms and prismatic joint variables, with f64 coefficients.
//!
//! Entries of DH matrices and of their products are such polynomials. The canonical form (a sorted map
//! from monomial to coefficient) makes zero/one elimination and constant folding automatic, and
//! [`Poly::merge_sum_angles`] applies the angle-addition identities backwards, so that
//! `cos(q2)·cos(q3) − sin(q2)·sin(q3)` becomes `cos(q2 + q3)`.

use std::cmp::Ordering;
use std::collections::btree_map::Entry;
use std::collections::BTreeMap;

use super::angle::{exact_sin_cos, shift, Angle};

/// Coefficients smaller than this (absolute) are rounding residues of cancelling constants, not terms.
const NEGLIGIBLE: f64 = 1e-15;

/// Two coefficients this close (relative) are the same product of constants, multiplied in another order.
const SAME: f64 = 8.0 * f64::EPSILON;

/// A factor of a monomial.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Atom {
    /// `cos(angle)`.
    Cos(Angle),
    /// `sin(angle)`.
    Sin(Angle),
    /// The variable of a prismatic joint (0-based index).
    Var(usize),
}

impl Atom {
    /// The angle of a sin/cos atom.
    pub fn angle(&self) -> Option<&Angle> {
        match self {
            Atom::Cos(a) | Atom::Sin(a) => Some(a),
            Atom::Var(_) => None,
        }
    }

    /// Sorting key: the first joint involved, so that factors print in chain order.
    fn first_joint(&self) -> usize {
        match self {
            Atom::Cos(a) | Atom::Sin(a) => a.terms.first().map_or(usize::MAX, |t| t.0),
            Atom::Var(j) => *j,
        }
    }

    fn rank(&self) -> u8 {
        match self {
            Atom::Cos(_) => 0,
            Atom::Sin(_) => 1,
            Atom::Var(_) => 2,
        }
    }

    /// The value at joint values `q`.
    pub fn eval(&self, q: &[f64]) -> f64 {
        match self {
            Atom::Cos(a) => a.eval(q).cos(),
            Atom::Sin(a) => a.eval(q).sin(),
            Atom::Var(j) => q[*j],
        }
    }
}

impl PartialOrd for Atom {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

impl Ord for Atom {
    fn cmp(&self, other: &Self) -> Ordering {
        self.first_joint()
            .cmp(&other.first_joint())
            .then_with(|| self.angle().cmp(&other.angle()))
            .then_with(|| self.rank().cmp(&other.rank()))
            .then_with(|| match (self, other) {
                (Atom::Var(a), Atom::Var(b)) => a.cmp(b),
                _ => Ordering::Equal,
            })
    }
}

/// A product of atoms, kept sorted; the empty monomial is the constant 1.
pub type Monomial = Vec<Atom>;

/// A polynomial in [`Atom`]s: monomial → coefficient, no zero coefficient stored.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Poly {
    terms: BTreeMap<Monomial, f64>,
}

impl Poly {
    /// The constant `value`.
    pub fn constant(value: f64) -> Self {
        let mut p = Poly::default();
        p.add_term(Vec::new(), value);
        p
    }

    /// Zero.
    pub fn zero() -> Self {
        Poly::default()
    }

    /// The variable of prismatic joint `joint`.
    pub fn var(joint: usize) -> Self {
        let mut p = Poly::default();
        p.add_term(vec![Atom::Var(joint)], 1.0);
        p
    }

    /// `sin(angle)`, with multiples of π/2 in the offset and a leading minus sign taken out exactly.
    pub fn sin(angle: &Angle) -> Self {
        Self::trig(angle).0
    }

    /// `cos(angle)`, like [`Poly::sin`].
    pub fn cos(angle: &Angle) -> Self {
        Self::trig(angle).1
    }

    /// `(sin, cos)` of `angle` in canonical atoms.
    fn trig(angle: &Angle) -> (Poly, Poly) {
        let (quarter_turns, rest) = shift(angle.offset);
        if angle.is_constant() {
            let (s, c) = exact_sin_cos(angle.offset);
            return (Poly::constant(s), Poly::constant(c));
        }
        let mut base = angle.clone();
        base.offset = rest;
        // sin(−A) = −sin(A), cos(−A) = cos(A)
        let flip = if base.leads_negative() {
            base = base.negated();
            -1.0
        } else {
            1.0
        };
        let mut s = Poly::default();
        s.add_term(vec![Atom::Sin(base.clone())], flip);
        let mut c = Poly::default();
        c.add_term(vec![Atom::Cos(base)], 1.0);
        match quarter_turns {
            0 => (s, c),
            1 => (c, s.scaled(-1.0)),
            2 => (s.scaled(-1.0), c.scaled(-1.0)),
            _ => (c.scaled(-1.0), s),
        }
    }

    /// The terms, monomial → coefficient, in canonical order.
    pub fn terms(&self) -> impl Iterator<Item = (&Monomial, f64)> {
        self.terms.iter().map(|(m, &c)| (m, c))
    }

    /// Whether the polynomial is identically zero.
    #[cfg(test)]
    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    /// The value if the polynomial is a constant.
    #[cfg(test)]
    pub fn as_constant(&self) -> Option<f64> {
        match self.terms.len() {
            0 => Some(0.0),
            1 => self.terms.get(&Vec::new()).copied(),
            _ => None,
        }
    }

    /// Adds `coefficient · monomial`: a coefficient that cancels to below [`NEGLIGIBLE`] removes
    /// the term, one within [`SAME`] of ±1 becomes exactly ±1.
    fn add_term(&mut self, monomial: Monomial, coefficient: f64) {
        let snapped = |value: f64| {
            if (value.abs() - 1.0).abs() <= SAME {
                value.signum()
            } else {
                value
            }
        };
        match self.terms.entry(monomial) {
            Entry::Vacant(vacant) => {
                let value = 0.0 + coefficient;
                if value.abs() >= NEGLIGIBLE {
                    vacant.insert(snapped(value));
                }
            }
            Entry::Occupied(mut occupied) => {
                let value = *occupied.get() + coefficient;
                if value.abs() < NEGLIGIBLE {
                    occupied.remove();
                } else {
                    *occupied.get_mut() = snapped(value);
                }
            }
        }
    }

    /// `self + other`.
    pub fn add(&self, other: &Poly) -> Poly {
        let mut sum = self.clone();
        sum.add_assign(other.clone());
        sum
    }

    /// `self += other`, term by term in `other`'s order (as [`Poly::add`]).
    pub fn add_assign(&mut self, other: Poly) {
        for (m, c) in other.terms {
            self.add_term(m, c);
        }
    }

    /// `factor · self`.
    pub fn scaled(&self, factor: f64) -> Poly {
        let mut p = Poly::default();
        for (m, c) in self.terms() {
            p.add_term(m.clone(), c * factor);
        }
        p
    }

    /// `self · other`.
    pub fn mul(&self, other: &Poly) -> Poly {
        let mut product = Poly::default();
        for (ma, ca) in self.terms() {
            for (mb, cb) in other.terms() {
                let mut m: Monomial = ma.iter().chain(mb).cloned().collect();
                m.sort();
                product.add_term(m, ca * cb);
            }
        }
        product
    }

    /// The value at joint values `q`.
    pub fn eval(&self, q: &[f64]) -> f64 {
        self.terms()
            .map(|(m, c)| m.iter().fold(c, |acc, atom| acc * atom.eval(q)))
            .sum()
    }

    /// Applies `cos A cos B ∓ sin A sin B = cos(A ± B)` and `sin A cos B ± cos A sin B = sin(A ± B)`
    /// until no pair of terms matches.
    pub fn merge_sum_angles(&mut self) {
        while self.merge_one() {}
    }

    /// Finds and rewrites one matching pair of terms; returns whether it did.
    fn merge_one(&mut self) -> bool {
        let Some((remove, add)) = self.find_rewrite() else {
            return false;
        };
        for m in remove {
            self.terms.remove(&m);
        }
        for (m, c) in add.terms() {
            self.add_term(m.clone(), c);
        }
        true
    }

    /// The first angle-addition pattern among the terms, if any.
    fn find_rewrite(&self) -> Option<(Vec<Monomial>, Poly)> {
        self.terms.iter().find_map(|(monomial, &k)| {
            (0..monomial.len()).find_map(|i| {
                (0..monomial.len())
                    .filter(|&j| j != i)
                    .find_map(|j| self.pair_rewrite(monomial, k, i, j))
            })
        })
    }

    /// If factors `i` and `j` of `monomial` (coefficient `k`) and a partner term form an angle-addition
    /// pattern, the two monomials to remove and the polynomial that replaces them.
    fn pair_rewrite(
        &self,
        monomial: &Monomial,
        k: f64,
        i: usize,
        j: usize,
    ) -> Option<(Vec<Monomial>, Poly)> {
        // Only a `cos A cos B` or a `sin A cos B` pair of distinct angles can start a pattern: look
        // at the two factors before building anything.
        let (first_is_sin, a, b) = match (&monomial[i], &monomial[j]) {
            (Atom::Cos(a), Atom::Cos(b)) if i < j && a != b => (false, a, b),
            (Atom::Sin(a), Atom::Cos(b)) if a != b => (true, a, b),
            _ => return None,
        };
        let rest: Monomial = monomial
            .iter()
            .enumerate()
            .filter(|&(n, _)| n != i && n != j)
            .map(|(_, a)| a.clone())
            .collect();
        let with = |x: Atom, y: Atom| -> Monomial {
            let mut m = rest.clone();
            m.push(x);
            m.push(y);
            m.sort();
            m
        };
        let rest_poly = || {
            let mut p = Poly::default();
            p.add_term(rest.clone(), 1.0);
            p
        };
        if first_is_sin {
            // sin A cos B with partner cos A sin B
            let partner = with(Atom::Cos(a.clone()), Atom::Sin(b.clone()));
            let k2 = *self.terms.get(&partner)?;
            let (angle, coefficient) = if same(k, k2) {
                (a.combine(b, 1), (k + k2) / 2.0)
            } else if same(k, -k2) {
                (a.combine(b, -1), (k - k2) / 2.0)
            } else {
                return None;
            };
            let replacement = rest_poly().mul(&Poly::sin(&angle)).scaled(coefficient);
            Some((vec![monomial.clone(), partner], replacement))
        } else {
            // cos A cos B with partner sin A sin B
            let partner = with(Atom::Sin(a.clone()), Atom::Sin(b.clone()));
            let k2 = *self.terms.get(&partner)?;
            let (angle, coefficient) = if same(k, -k2) {
                (a.combine(b, 1), (k - k2) / 2.0)
            } else if same(k, k2) {
                (a.combine(b, -1), (k + k2) / 2.0)
            } else {
                return None;
            };
            let replacement = rest_poly().mul(&Poly::cos(&angle)).scaled(coefficient);
            Some((vec![monomial.clone(), partner], replacement))
        }
    }
}

fn same(a: f64, b: f64) -> bool {
    (a - b).abs() <= SAME * a.abs().max(b.abs())
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    fn offset(joint: usize, value: f64) -> Angle {
        let mut a = Angle::joint(joint);
        a.offset = value;
        a
    }

    #[test]
    fn right_angle_offset_swaps_sin_and_cos_exactly() {
        let q = offset(1, -FRAC_PI_2);
        assert_eq!(Poly::cos(&q), Poly::sin(&Angle::joint(1)));
        assert_eq!(Poly::sin(&q), Poly::cos(&Angle::joint(1)).scaled(-1.0));
    }

    #[test]
    fn negative_angle_is_canonical() {
        let minus = Angle::joint(0).negated();
        assert_eq!(Poly::sin(&minus), Poly::sin(&Angle::joint(0)).scaled(-1.0));
        assert_eq!(Poly::cos(&minus), Poly::cos(&Angle::joint(0)));
    }

    #[test]
    fn products_of_sin_and_cos_merge_into_sums() {
        let (a, b) = (Angle::joint(1), Angle::joint(2));
        let cc = Poly::cos(&a).mul(&Poly::cos(&b));
        let ss = Poly::sin(&a).mul(&Poly::sin(&b));
        let mut sum = cc.add(&ss.scaled(-1.0)).scaled(1.5);
        sum.merge_sum_angles();
        assert_eq!(sum, Poly::cos(&a.combine(&b, 1)).scaled(1.5));
        let mut difference = Poly::sin(&a)
            .mul(&Poly::cos(&b))
            .add(&Poly::cos(&a).mul(&Poly::sin(&b)).scaled(-1.0));
        difference.merge_sum_angles();
        assert_eq!(difference, Poly::sin(&a.combine(&b, -1)));
    }

    #[test]
    fn evaluation_matches_the_trigonometry() {
        let q: [f64; 3] = [0.3, -1.1, 0.7];
        let mut p = Poly::cos(&offset(1, 0.25))
            .mul(&Poly::var(2))
            .add(&Poly::constant(2.0));
        p.merge_sum_angles();
        let expected = (q[1] + 0.25).cos() * q[2] + 2.0;
        assert!((p.eval(&q) - expected).abs() < 1e-15);
    }

    #[test]
    fn cancelling_terms_vanish() {
        let s = Poly::sin(&Angle::joint(0));
        assert!(s.add(&s.scaled(-1.0)).is_zero());
        assert_eq!(Poly::constant(0.0).as_constant(), Some(0.0));
    }
}
