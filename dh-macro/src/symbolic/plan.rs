//! [`Plan`]: the expression graphs of the generated functions — the tool pose, every frame, every link.
//!
//! The tool pose is the product of the parallel-axis groups (base folded into the first, tool into the
//! last, so constant rotations cost nothing), associated in the order that needs the fewest operations
//! (a matrix-chain search over the actual, simplified and shared graph).

use super::frame::NodeTransform;
use super::graph::{Counts, Graph};
use super::model::{product, Model};

/// One generated function: a graph and the transforms it returns.
#[derive(Debug)]
pub struct Program {
    /// The shared expression graph.
    pub graph: Graph,
    /// The returned transforms, in order.
    pub outputs: Vec<NodeTransform>,
}

impl Program {
    /// The operation counts of all outputs together.
    pub fn counts(&self) -> Counts {
        self.graph.counts(&self.roots())
    }

    /// Every output entry, in order.
    pub fn roots(&self) -> Vec<crate::symbolic::graph::NodeId> {
        self.outputs.iter().flat_map(|t| t.entries()).collect()
    }
}

/// The graphs of `forward`, `frames` and `link_transforms`.
#[derive(Debug)]
pub struct Plan {
    /// The tool pose (one output).
    pub forward: Program,
    /// Base, each joint frame, tool (`dof + 2` outputs).
    pub frames: Program,
    /// Each link transform (`dof` outputs).
    pub links: Program,
}

impl Plan {
    /// Plans the three functions of `model`.
    pub fn new(model: &Model) -> Self {
        Plan {
            forward: forward(model),
            frames: frames(model),
            links: links(model),
        }
    }
}

fn forward(model: &Model) -> Program {
    let mut units = model.group_transforms.clone();
    let last = units.len() - 1;
    units[0] = product(&[model.base.clone(), units[0].clone()]);
    units[last] = product(&[units[last].clone(), model.tool.clone()]);
    let mut graph = Graph::new();
    let leaves: Vec<NodeTransform> = units
        .iter()
        .map(|u| NodeTransform::from_transform(&mut graph, u))
        .collect();
    let pose = cheapest_product(&mut graph, &leaves);
    Program {
        graph,
        outputs: vec![pose],
    }
}

/// Longer chains of factors are multiplied left to right: the search is cubic in their number.
const SEARCHED_FACTORS: usize = 12;

/// The product of `factors` in the association order with the fewest operations.
fn cheapest_product(graph: &mut Graph, factors: &[NodeTransform]) -> NodeTransform {
    let n = factors.len();
    if n > SEARCHED_FACTORS {
        let mut product = factors[0];
        for f in &factors[1..] {
            product = NodeTransform::mul(graph, &product, f);
        }
        return product;
    }
    let cost = |graph: &Graph, t: &NodeTransform| {
        let c = graph.counts(&t.entries());
        c.multiplications + c.additions
    };
    // best[i][j]: the cheapest product of factors i..=j
    let mut best: Vec<Vec<Option<NodeTransform>>> = vec![vec![None; n]; n];
    for (i, f) in factors.iter().enumerate() {
        best[i][i] = Some(*f);
    }
    for length in 2..=n {
        for i in 0..=n - length {
            let j = i + length - 1;
            let mut chosen: Option<(usize, NodeTransform)> = None;
            for k in i..j {
                let left = best[i][k].expect("shorter intervals are done");
                let right = best[k + 1][j].expect("shorter intervals are done");
                let candidate = NodeTransform::mul(graph, &left, &right);
                let c = cost(graph, &candidate);
                if chosen.is_none_or(|(best_cost, _)| c < best_cost) {
                    chosen = Some((c, candidate));
                }
            }
            best[i][j] = chosen.map(|(_, t)| t);
        }
    }
    best[0][n - 1].expect("at least one factor")
}

fn frames(model: &Model) -> Program {
    let mut graph = Graph::new();
    let base = NodeTransform::from_transform(&mut graph, &model.base);
    let mut outputs = vec![base];
    let mut before_group = base;
    for range in &model.groups {
        for end in range.clone() {
            let partial = product(&model.links[range.start..=end]);
            let partial = NodeTransform::from_transform(&mut graph, &partial);
            outputs.push(NodeTransform::mul(&mut graph, &before_group, &partial));
        }
        before_group = *outputs.last().expect("the group pushed a frame");
    }
    let tool = NodeTransform::from_transform(&mut graph, &model.tool);
    outputs.push(NodeTransform::mul(&mut graph, &before_group, &tool));
    Program { graph, outputs }
}

fn links(model: &Model) -> Program {
    let mut graph = Graph::new();
    let outputs = model
        .links
        .iter()
        .map(|link| NodeTransform::from_transform(&mut graph, link))
        .collect();
    Program { graph, outputs }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::symbolic::render::text_document;
    use crate::test_robots;

    /// The KR210's tool pose as planned today: a change in the simplification or the association
    /// search shows here first (the `tests` crate checks the same figures on the generated code).
    #[test]
    fn kr210_pose_costs_6_sin_cos_49_multiplications_26_additions() {
        let model = Model::new(&test_robots::kr210());
        let plan = Plan::new(&model);
        let counts = plan.forward.counts();
        println!("{}", text_document(&model.shown));
        let expected = Counts {
            sin_cos: 6,
            multiplications: 49,
            additions: 26,
        };
        assert_eq!(counts, expected);
    }

    #[test]
    fn parallel_axes_become_one_sum_angle() {
        let model = Model::new(&test_robots::planar(8));
        assert_eq!(model.groups, vec![0..8]);
        let plan = Plan::new(&model);
        let angles = plan.forward.graph.angles();
        let counts = plan.forward.counts();
        // q1, q1+q2, ..., q1+...+q8: one sin_cos each, nothing else
        assert_eq!(counts.sin_cos, 8, "{angles:?}");
        assert!(angles.iter().any(|a| a.terms.len() == 8));
    }

    #[test]
    fn long_chains_stay_tractable() {
        let started = std::time::Instant::now();
        let model = Model::new(&test_robots::snake(64));
        let plan = Plan::new(&model);
        assert!(model.frames_omitted());
        assert_eq!(plan.frames.outputs.len(), 66);
        assert!(
            started.elapsed().as_secs_f64() < 5.0,
            "{:?}",
            started.elapsed()
        );
    }
}
