//! [`Graph`]: a hash-consed expression graph of f64 operations, the form code is emitted from.
//!
//! Every node is created through a constructor that simplifies (zero/one elimination, constant folding,
//! signs floated outward so `x` and `−x` share one node) and looks the node up first, so a repeated
//! subexpression anywhere in the pose is one node: common-subexpression elimination by construction.

use std::collections::HashMap;

use foldhash::fast::FixedState;

use super::angle::Angle;
use super::poly::{Atom, Poly};

/// A node of a [`Graph`]; ids are created children first, so increasing id order is a topological order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct NodeId(pub u32);

/// One operation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Node {
    /// A constant, stored as its bits (never `-0.0`).
    Const(u64),
    /// `sin` of angle number `n` of [`Graph::angles`].
    Sin(usize),
    /// `cos` of angle number `n`.
    Cos(usize),
    /// The joint value `q[j]`.
    Var(usize),
    /// `a + b`, operands ordered by id.
    Add(NodeId, NodeId),
    /// `a − b`.
    Sub(NodeId, NodeId),
    /// `a · b`, operands ordered by id.
    Mul(NodeId, NodeId),
    /// `−a`.
    Neg(NodeId),
}

/// Operation counts of a set of outputs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Counts {
    /// Distinct angles whose sine or cosine is used: one `sin_cos` call each.
    pub sin_cos: usize,
    /// Multiplications.
    pub multiplications: usize,
    /// Additions and subtractions, those in `sin_cos` arguments (`q[1] + q[2]`) included.
    pub additions: usize,
}

/// The expression graph.
#[derive(Debug, Default, Clone)]
pub struct Graph {
    nodes: Vec<Node>,
    index: HashMap<Node, NodeId, FixedState>,
    angles: Vec<Angle>,
}

impl Graph {
    /// An empty graph.
    pub fn new() -> Self {
        Graph::default()
    }

    /// The node behind `id`.
    pub fn node(&self, id: NodeId) -> Node {
        self.nodes[id.0 as usize]
    }

    /// How many nodes the graph has (ids run below it).
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// The angles referenced by `Sin`/`Cos` nodes.
    pub fn angles(&self) -> &[Angle] {
        &self.angles
    }

    fn intern(&mut self, node: Node) -> NodeId {
        if let Some(&id) = self.index.get(&node) {
            return id;
        }
        let id = NodeId(u32::try_from(self.nodes.len()).expect("graph fits in u32 ids"));
        self.nodes.push(node);
        self.index.insert(node, id);
        id
    }

    /// The value of `id` if it is a constant.
    pub fn constant_value(&self, id: NodeId) -> Option<f64> {
        match self.node(id) {
            Node::Const(bits) => Some(f64::from_bits(bits)),
            _ => None,
        }
    }

    /// The constant `value`.
    pub fn constant(&mut self, value: f64) -> NodeId {
        let value = if value == 0.0 { 0.0 } else { value };
        self.intern(Node::Const(value.to_bits()))
    }

    /// A sin/cos atom or a prismatic variable.
    pub fn atom(&mut self, atom: &Atom) -> NodeId {
        match atom {
            Atom::Var(j) => self.intern(Node::Var(*j)),
            Atom::Sin(angle) | Atom::Cos(angle) => {
                let n = match self.angles.iter().position(|a| a == angle) {
                    Some(n) => n,
                    None => {
                        self.angles.push(angle.clone());
                        self.angles.len() - 1
                    }
                };
                self.intern(match atom {
                    Atom::Sin(_) => Node::Sin(n),
                    _ => Node::Cos(n),
                })
            }
        }
    }

    /// `−a`.
    pub fn neg(&mut self, a: NodeId) -> NodeId {
        match self.node(a) {
            Node::Const(bits) => self.constant(-f64::from_bits(bits)),
            Node::Neg(inner) => inner,
            Node::Sub(x, y) => self.sub(y, x),
            _ => self.intern(Node::Neg(a)),
        }
    }

    /// `a · b`.
    pub fn mul(&mut self, a: NodeId, b: NodeId) -> NodeId {
        match (self.node(a), self.node(b)) {
            (Node::Neg(x), _) => {
                let p = self.mul(x, b);
                self.neg(p)
            }
            (_, Node::Neg(y)) => {
                let p = self.mul(a, y);
                self.neg(p)
            }
            (Node::Const(x), Node::Const(y)) => {
                self.constant(f64::from_bits(x) * f64::from_bits(y))
            }
            (Node::Const(_), _) => self.scale(f64::from_bits(self.const_bits(a)), b),
            (_, Node::Const(_)) => self.scale(f64::from_bits(self.const_bits(b)), a),
            _ => {
                let (x, y) = if a <= b { (a, b) } else { (b, a) };
                self.intern(Node::Mul(x, y))
            }
        }
    }

    fn const_bits(&self, id: NodeId) -> u64 {
        match self.node(id) {
            Node::Const(bits) => bits,
            _ => unreachable!("caller checked the node is a constant"),
        }
    }

    /// `c · a` for a constant `c` and a non-constant, non-negated `a`: constants fold into one factor.
    fn scale(&mut self, c: f64, a: NodeId) -> NodeId {
        if c == 0.0 {
            return self.constant(0.0);
        }
        if c == 1.0 {
            return a;
        }
        if c < 0.0 {
            let p = self.scale(-c, a);
            return self.neg(p);
        }
        if let Node::Mul(x, y) = self.node(a) {
            if let Some(inner) = self.constant_value(x) {
                return self.scale(c * inner, y);
            }
            if let Some(inner) = self.constant_value(y) {
                return self.scale(c * inner, x);
            }
        }
        let k = self.constant(c);
        let (x, y) = if k <= a { (k, a) } else { (a, k) };
        self.intern(Node::Mul(x, y))
    }

    /// `a + b`.
    pub fn add(&mut self, a: NodeId, b: NodeId) -> NodeId {
        match (self.node(a), self.node(b)) {
            (Node::Const(x), Node::Const(y)) => {
                self.constant(f64::from_bits(x) + f64::from_bits(y))
            }
            (Node::Const(0), _) => b,
            (_, Node::Const(0)) => a,
            (Node::Neg(x), Node::Neg(y)) => {
                let s = self.add(x, y);
                self.neg(s)
            }
            (_, Node::Neg(y)) => self.sub(a, y),
            (Node::Neg(x), _) => self.sub(b, x),
            // `x + (−c)` reads and emits as `x − c`
            (_, Node::Const(y)) if f64::from_bits(y) < 0.0 => {
                let c = self.constant(-f64::from_bits(y));
                self.sub(a, c)
            }
            (Node::Const(x), _) if f64::from_bits(x) < 0.0 => {
                let c = self.constant(-f64::from_bits(x));
                self.sub(b, c)
            }
            _ => {
                let (x, y) = if a <= b { (a, b) } else { (b, a) };
                self.intern(Node::Add(x, y))
            }
        }
    }

    /// `a − b`.
    pub fn sub(&mut self, a: NodeId, b: NodeId) -> NodeId {
        match (self.node(a), self.node(b)) {
            (Node::Const(x), Node::Const(y)) => {
                self.constant(f64::from_bits(x) - f64::from_bits(y))
            }
            (_, Node::Const(0)) => a,
            (Node::Const(0), _) => self.neg(b),
            (_, Node::Neg(y)) => self.add(a, y),
            (Node::Neg(x), _) => {
                let s = self.add(x, b);
                self.neg(s)
            }
            (_, Node::Const(y)) if f64::from_bits(y) < 0.0 => {
                let c = self.constant(-f64::from_bits(y));
                self.add(a, c)
            }
            (Node::Const(x), _) if f64::from_bits(x) < 0.0 => {
                let c = self.constant(-f64::from_bits(x));
                let s = self.add(c, b);
                self.neg(s)
            }
            _ if a == b => self.constant(0.0),
            _ => self.intern(Node::Sub(a, b)),
        }
    }

    /// The graph of a polynomial: each term a product of its atoms and coefficient, summed in order.
    pub fn poly(&mut self, poly: &Poly) -> NodeId {
        let mut sum = self.constant(0.0);
        for (monomial, coefficient) in poly.terms() {
            let mut product = self.constant(coefficient);
            for atom in monomial {
                let a = self.atom(atom);
                product = self.mul(product, a);
            }
            sum = self.add(sum, product);
        }
        sum
    }

    /// Every node `roots` depend on (themselves included), in increasing id (topological) order.
    pub fn reachable(&self, roots: &[NodeId]) -> Vec<NodeId> {
        let mut seen = vec![false; self.nodes.len()];
        let mut stack: Vec<NodeId> = roots.to_vec();
        while let Some(id) = stack.pop() {
            if std::mem::replace(&mut seen[id.0 as usize], true) {
                continue;
            }
            stack.extend(self.children(id));
        }
        (0..self.nodes.len())
            .filter(|&n| seen[n])
            .map(|n| NodeId(n as u32))
            .collect()
    }

    /// The operands of `id`.
    pub fn children(&self, id: NodeId) -> Vec<NodeId> {
        match self.node(id) {
            Node::Add(a, b) | Node::Sub(a, b) | Node::Mul(a, b) => vec![a, b],
            Node::Neg(a) => vec![a],
            _ => Vec::new(),
        }
    }

    /// What evaluating `roots` costs.
    pub fn counts(&self, roots: &[NodeId]) -> Counts {
        let mut counts = Counts::default();
        let mut angles = vec![false; self.angles.len()];
        for id in self.reachable(roots) {
            match self.node(id) {
                Node::Sin(n) | Node::Cos(n) => angles[n] = true,
                Node::Mul(..) => counts.multiplications += 1,
                Node::Add(..) | Node::Sub(..) => counts.additions += 1,
                _ => {}
            }
        }
        // the arguments of the sin_cos calls: `q[1] + q[2]`, `q[5] + 0.3`, `2.0 * q[0]`
        for (angle, _) in self.angles.iter().zip(&angles).filter(|(_, &used)| used) {
            counts.sin_cos += 1;
            counts.additions += angle.terms.len() - 1 + usize::from(angle.offset != 0.0);
            counts.multiplications += angle.terms.iter().filter(|t| t.1.abs() != 1).count();
        }
        counts
    }

    /// The values of all nodes at joint values `q`, evaluated exactly as the emitted code does.
    #[cfg(test)]
    pub fn eval(&self, q: &[f64]) -> Vec<f64> {
        let trig: Vec<(f64, f64)> = self
            .angles
            .iter()
            .map(|a| dh_runtime::trig::sin_cos(a.eval(q)))
            .collect();
        let mut values: Vec<f64> = Vec::with_capacity(self.nodes.len());
        for node in &self.nodes {
            let v = |id: &NodeId| values[id.0 as usize];
            let value = match node {
                Node::Const(bits) => f64::from_bits(*bits),
                Node::Sin(n) => trig[*n].0,
                Node::Cos(n) => trig[*n].1,
                Node::Var(j) => q[*j],
                Node::Add(a, b) => v(a) + v(b),
                Node::Sub(a, b) => v(a) - v(b),
                Node::Mul(a, b) => v(a) * v(b),
                Node::Neg(a) => -v(a),
            };
            values.push(value);
        }
        values
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn zeros_and_ones_vanish_and_constants_fold() {
        let mut g = Graph::new();
        let x = g.atom(&Atom::Var(0));
        let zero = g.constant(0.0);
        let one = g.constant(1.0);
        assert_eq!(g.mul(x, one), x);
        assert_eq!(g.mul(x, zero), zero);
        assert_eq!(g.add(x, zero), x);
        let two = g.constant(2.0);
        let three = g.constant(3.0);
        let six_x = {
            let t = g.mul(two, x);
            g.mul(three, t)
        };
        assert_eq!(g.node(six_x), Node::Mul(x, g.constant(6.0)).min_order(&g));
    }

    #[test]
    fn equal_subexpressions_share_a_node_and_signs_float_out() {
        let mut g = Graph::new();
        let x = g.atom(&Atom::Var(0));
        let y = g.atom(&Atom::Var(1));
        let xy = g.mul(x, y);
        assert_eq!(g.mul(y, x), xy);
        let minus_y = g.neg(y);
        let minus_xy = g.mul(x, minus_y);
        assert_eq!(g.node(minus_xy), Node::Neg(xy));
        let difference = g.add(x, minus_xy);
        assert_eq!(g.node(difference), Node::Sub(x, xy));
        let counts = g.counts(&[difference]);
        assert_eq!((counts.multiplications, counts.additions), (1, 1));
    }

    impl Node {
        /// The node with commutative operands in canonical order (test helper).
        fn min_order(self, _graph: &Graph) -> Node {
            match self {
                Node::Mul(a, b) if b < a => Node::Mul(b, a),
                other => other,
            }
        }
    }
}
