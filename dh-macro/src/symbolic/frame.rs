//! [`NodeTransform`]: a homogeneous transform whose entries are nodes of a [`Graph`].

use super::graph::{Graph, NodeId};
use super::matrix::Transform;

/// `[R p; 0 1]` with graph-node entries.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct NodeTransform {
    /// Rotation, row-major.
    pub rotation: [[NodeId; 3]; 3],
    /// Translation.
    pub translation: [NodeId; 3],
}

impl NodeTransform {
    /// The graph of every entry of a polynomial transform.
    pub fn from_transform(graph: &mut Graph, t: &Transform) -> Self {
        NodeTransform {
            rotation: std::array::from_fn(|i| {
                std::array::from_fn(|j| graph.poly(&t.rotation[i][j]))
            }),
            translation: std::array::from_fn(|i| graph.poly(&t.translation[i])),
        }
    }

    /// `a · b`: `R = Ra·Rb`, `p = Ra·pb + pa`; zero entries cost nothing.
    pub fn mul(graph: &mut Graph, a: &NodeTransform, b: &NodeTransform) -> Self {
        let dot = |graph: &mut Graph, row: [NodeId; 3], column: [NodeId; 3]| {
            let mut sum = graph.constant(0.0);
            for k in 0..3 {
                let p = graph.mul(row[k], column[k]);
                sum = graph.add(sum, p);
            }
            sum
        };
        let rotation = std::array::from_fn(|i| {
            std::array::from_fn(|j| dot(graph, a.rotation[i], b.rotation.map(|r| r[j])))
        });
        let translation = std::array::from_fn(|i| {
            let rotated = dot(graph, a.rotation[i], b.translation);
            graph.add(rotated, a.translation[i])
        });
        NodeTransform {
            rotation,
            translation,
        }
    }

    /// The twelve entries, row-major like [`Transform::entries`].
    pub fn entries(&self) -> [NodeId; 12] {
        std::array::from_fn(|n| {
            let (i, j) = (n / 4, n % 4);
            if j == 3 {
                self.translation[i]
            } else {
                self.rotation[i][j]
            }
        })
    }
}
