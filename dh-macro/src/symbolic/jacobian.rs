//! [`SymbolicJacobian`]: the geometric Jacobian as polynomials, for the documentation and `dh show`
//! (the emitted code comes from the graph of [`plan::Velocity`](super::plan::Velocity); this is its
//! readable twin, checked against the numeric chain like the shown matrices).

use dh_runtime::{Convention, JointKind};

use super::matrix::Transform;
use super::model::{Model, SHOWN_TERMS};
use super::poly::Poly;
use super::render::{poly, Style};

/// The base-frame Jacobian, one column `[v; ω]` per joint.
#[derive(Debug, Clone)]
pub struct SymbolicJacobian {
    /// The columns.
    pub columns: Vec<[Poly; 6]>,
}

impl SymbolicJacobian {
    /// The Jacobian of `model`, or `None` when its entries together would exceed the shown budget
    /// ([`SHOWN_TERMS`] per column on average).
    pub fn new(model: &Model) -> Option<Self> {
        // base · T_0_k, k = 0..=N, sum angles merged after every factor
        let mut frames = vec![model.base.clone()];
        for link in &model.links {
            let mut next = frames.last().expect("the base is there").mul(link);
            next.merge_sum_angles();
            if next.term_count() > SHOWN_TERMS {
                return None;
            }
            frames.push(next);
        }
        let mut end = frames.last().expect("at least the base").mul(&model.tool);
        end.merge_sum_angles();
        let tip = &end.translation;
        let mut columns = Vec::with_capacity(model.dof);
        let mut terms = 0;
        for (i, &(kind, sign)) in model.joints.iter().enumerate() {
            let frame: &Transform = match model.convention {
                Convention::Modified => &frames[i + 1],
                Convention::Standard => &frames[i],
            };
            let axis: [Poly; 3] = std::array::from_fn(|k| frame.rotation[k][2].clone());
            let (linear, angular) = match kind {
                JointKind::Revolute => {
                    let lever: [Poly; 3] =
                        std::array::from_fn(|k| tip[k].add(&frame.translation[k].scaled(-1.0)));
                    (cross(&axis, &lever), axis)
                }
                JointKind::Prismatic => (axis, std::array::from_fn(|_| Poly::zero())),
            };
            let column: [Poly; 6] = std::array::from_fn(|k| {
                let entry = if k < 3 { &linear[k] } else { &angular[k - 3] };
                entry.scaled(sign)
            });
            terms += column.iter().map(|p| p.terms().count()).sum::<usize>();
            if terms > SHOWN_TERMS * model.dof.max(1) {
                return None;
            }
            columns.push(column);
        }
        Some(SymbolicJacobian { columns })
    }

    /// The entries at `q`, column by column.
    pub fn eval(&self, q: &[f64]) -> Vec<f64> {
        self.columns.iter().flatten().map(|p| p.eval(q)).collect()
    }

    /// Plain text: each column with the joint's name, one row per line.
    pub fn text(&self, names: &[&str]) -> String {
        let mut out = String::from(
            "J (geometric Jacobian of the tool point in the base frame, rows [v; w], \
             column i = joint i):\n",
        );
        for (i, column) in self.columns.iter().enumerate() {
            out.push_str(&format!(
                "\nJ[:, {}] ({}) =\n",
                i + 1,
                names.get(i).unwrap_or(&"")
            ));
            for (label, entry) in ROWS.iter().zip(column) {
                out.push_str(&format!("  {label} = {}\n", poly(entry, Style::Text)));
            }
        }
        out
    }

    /// LaTeX: one `bmatrix` column vector per joint in an `aligned` environment.
    pub fn latex(&self) -> String {
        let lines: Vec<String> = self
            .columns
            .iter()
            .enumerate()
            .map(|(i, column)| {
                let rows: Vec<String> = column.iter().map(|p| poly(p, Style::Latex)).collect();
                format!(
                    "J_{{{}}} &= \\begin{{bmatrix}} {} \\end{{bmatrix}}",
                    i + 1,
                    rows.join(" \\\\ ")
                )
            })
            .collect();
        format!(
            "\\begin{{aligned}}\n{}\n\\end{{aligned}}\n",
            lines.join(" \\\\\n")
        )
    }
}

/// The row labels: linear velocity, then angular.
const ROWS: [&str; 6] = ["vx", "vy", "vz", "wx", "wy", "wz"];

/// `a × b`, sum angles merged.
fn cross(a: &[Poly; 3], b: &[Poly; 3]) -> [Poly; 3] {
    std::array::from_fn(|k| {
        let (i, j) = ((k + 1) % 3, (k + 2) % 3);
        let mut entry = a[i].mul(&b[j]).add(&a[j].mul(&b[i]).scaled(-1.0));
        entry.merge_sum_angles();
        entry
    })
}
