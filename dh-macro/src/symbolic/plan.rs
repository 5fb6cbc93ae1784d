//! [`Plan`]: the expression graphs of the generated functions — the tool pose, every frame, every link.
//!
//! The tool pose is the product of the parallel-axis groups (base folded into the first, tool into the
//! last, so constant rotations cost nothing), associated in the order that needs the fewest operations
//! (a matrix-chain search over the actual, simplified and shared graph).

use dh_runtime::{Convention, JointKind};

use super::frame::NodeTransform;
use super::graph::{Counts, Graph, NodeId};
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

/// One Jacobian column, `[v; ω]`: linear-velocity entries, then angular.
pub type Column = [NodeId; 6];

/// The velocity kinematics: the tool pose of `forward` and the geometric Jacobian, in one graph.
///
/// The graph is the forward program's, extended: the pose's nodes are the very nodes `forward_parts`
/// evaluates (so `forward_with_jacobian` returns bit for bit what `forward` and `jacobian` return),
/// and the joint frames the columns need share every sine, cosine and subexpression with it.
#[derive(Debug)]
pub struct Velocity {
    /// The shared expression graph.
    pub graph: Graph,
    /// The tool pose, the forward program's output.
    pub pose: NodeTransform,
    /// The Jacobian in the base frame, one column per joint.
    pub base: Vec<Column>,
    /// The Jacobian in the tool frame (each half of a column rotated by the tool rotation's transpose).
    pub tool: Vec<Column>,
}

impl Velocity {
    /// Every entry of `columns`, column by column (column-major, as nalgebra stores a matrix).
    pub fn entries(columns: &[Column]) -> Vec<NodeId> {
        columns.iter().flatten().copied().collect()
    }

    /// What evaluating the base-frame Jacobian alone costs.
    pub fn counts(&self) -> Counts {
        self.graph.counts(&Self::entries(&self.base))
    }
}

/// The graphs of `forward`, `frames`, `link_transforms` and the Jacobians.
#[derive(Debug)]
pub struct Plan {
    /// The tool pose (one output).
    pub forward: Program,
    /// Base, each joint frame, tool (`dof + 2` outputs).
    pub frames: Program,
    /// Each link transform (`dof` outputs).
    pub links: Program,
    /// The tool pose with the Jacobians.
    pub velocity: Velocity,
}

impl Plan {
    /// Plans the functions of `model`.
    pub fn new(model: &Model) -> Self {
        let forward = forward(model);
        let velocity = velocity(model, &forward);
        Plan {
            forward,
            frames: frames(model),
            links: links(model),
            velocity,
        }
    }
}

/// The Jacobians on top of `forward`'s graph. Column i is `[zᵢ × (p − oᵢ); zᵢ]` for a revolute
/// joint and `[zᵢ; 0]` for a prismatic one (zᵢ the joint's axis, oᵢ a point on it, p the tool
/// point), negated for a joint whose variable enters with a minus sign; the tool-frame Jacobian
/// rotates both halves by Rᵀ, R the tool rotation.
fn velocity(model: &Model, forward: &Program) -> Velocity {
    let mut graph = forward.graph.clone();
    let pose = forward.outputs[0];
    // base · T_0_k for k = 0..=N, built group by group like `frames`, so that a run of parallel axes
    // keeps its sum angle
    let mut frames = vec![NodeTransform::from_transform(&mut graph, &model.base)];
    for range in &model.groups {
        let before_group = *frames.last().expect("the base is there");
        for end in range.clone() {
            let partial = product(&model.links[range.start..=end]);
            let partial = NodeTransform::from_transform(&mut graph, &partial);
            frames.push(NodeTransform::mul(&mut graph, &before_group, &partial));
        }
    }
    let tip = pose.translation;
    let base: Vec<Column> = model
        .joints
        .iter()
        .enumerate()
        .map(|(i, &(kind, sign))| {
            let frame = match model.convention {
                Convention::Modified => frames[i + 1],
                Convention::Standard => frames[i],
            };
            let axis = frame.rotation.map(|row| row[2]);
            let zero = graph.constant(0.0);
            let (linear, angular) = match kind {
                JointKind::Revolute => {
                    let lever: [NodeId; 3] =
                        std::array::from_fn(|k| graph.sub(tip[k], frame.translation[k]));
                    (cross(&mut graph, axis, lever), axis)
                }
                JointKind::Prismatic => (axis, [zero; 3]),
            };
            let column = [linear, angular].concat();
            std::array::from_fn(|k| {
                if sign < 0.0 {
                    graph.neg(column[k])
                } else {
                    column[k]
                }
            })
        })
        .collect();
    let transposed: [[NodeId; 3]; 3] = std::array::from_fn(|i| pose.rotation.map(|row| row[i]));
    let tool = base
        .iter()
        .map(|column| {
            let [v0, v1, v2, w0, w1, w2] = *column;
            let (v, w) = ([v0, v1, v2], [w0, w1, w2]);
            let rotate = |graph: &mut Graph, x: [NodeId; 3], k: usize| dot(graph, transposed[k], x);
            std::array::from_fn(|k| {
                if k < 3 {
                    rotate(&mut graph, v, k)
                } else {
                    rotate(&mut graph, w, k - 3)
                }
            })
        })
        .collect();
    Velocity {
        graph,
        pose,
        base,
        tool,
    }
}

/// `a × b`.
fn cross(graph: &mut Graph, a: [NodeId; 3], b: [NodeId; 3]) -> [NodeId; 3] {
    std::array::from_fn(|k| {
        let (i, j) = ((k + 1) % 3, (k + 2) % 3);
        let left = graph.mul(a[i], b[j]);
        let right = graph.mul(a[j], b[i]);
        graph.sub(left, right)
    })
}

/// `a · b`; zero terms cost nothing.
fn dot(graph: &mut Graph, a: [NodeId; 3], b: [NodeId; 3]) -> NodeId {
    let mut sum = graph.constant(0.0);
    for k in 0..3 {
        let p = graph.mul(a[k], b[k]);
        sum = graph.add(sum, p);
    }
    sum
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
    use crate::symbolic::render::text_matrix;
    use crate::test_robots;

    /// The KR210's tool pose as planned today: a change in the simplification or the association
    /// search shows here first (the `tests` crate checks the same figures on the generated code).
    #[test]
    fn kr210_pose_costs_6_sin_cos_49_multiplications_26_additions() {
        let model = Model::new(&test_robots::kr210());
        let plan = Plan::new(&model);
        let counts = plan.forward.counts();
        for named in &model.shown {
            println!("{}", text_matrix(named));
        }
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
