//! [`Transform`]: a homogeneous transform whose entries are [`Poly`]s, built from DH rows and
//! elementary transforms and multiplied exactly.

use dh_runtime::{Convention, Elementary, Joint, JointKind};

use super::angle::{exact_sin_cos, Angle};
use super::poly::Poly;

/// A rigid transform `[R p; 0 1]` with polynomial entries.
#[derive(Debug, Clone, PartialEq)]
pub struct Transform {
    /// Rotation, row-major.
    pub rotation: [[Poly; 3]; 3],
    /// Translation.
    pub translation: [Poly; 3],
}

impl Transform {
    /// The identity.
    pub fn identity() -> Self {
        let entry = |i: usize, j: usize| Poly::constant(if i == j { 1.0 } else { 0.0 });
        Transform {
            rotation: std::array::from_fn(|i| std::array::from_fn(|j| entry(i, j))),
            translation: std::array::from_fn(|_| Poly::zero()),
        }
    }

    /// A pure translation.
    pub fn translation(x: Poly, y: Poly, z: Poly) -> Self {
        Transform {
            translation: [x, y, z],
            ..Transform::identity()
        }
    }

    /// A rotation about coordinate axis `axis` (0 = x, 1 = y, 2 = z) given its sine and cosine.
    pub fn rotation(axis: usize, sin: Poly, cos: Poly) -> Self {
        let mut t = Transform::identity();
        let (i, j) = ((axis + 1) % 3, (axis + 2) % 3);
        t.rotation[i][i] = cos.clone();
        t.rotation[j][j] = cos;
        t.rotation[i][j] = sin.scaled(-1.0);
        t.rotation[j][i] = sin;
        t
    }

    /// A rotation by a constant angle about coordinate axis `axis`, exact at multiples of π/2.
    pub fn constant_rotation(axis: usize, angle: f64) -> Self {
        let (s, c) = exact_sin_cos(angle);
        Transform::rotation(axis, Poly::constant(s), Poly::constant(c))
    }

    /// One elementary transform of a `base:` or `tool:` list.
    pub fn elementary(e: &Elementary) -> Self {
        let t = |x: f64, y: f64, z: f64| {
            Transform::translation(Poly::constant(x), Poly::constant(y), Poly::constant(z))
        };
        match *e {
            Elementary::Tx(v) => t(v, 0.0, 0.0),
            Elementary::Ty(v) => t(0.0, v, 0.0),
            Elementary::Tz(v) => t(0.0, 0.0, v),
            Elementary::Rx(v) => Transform::constant_rotation(0, v),
            Elementary::Ry(v) => Transform::constant_rotation(1, v),
            Elementary::Rz(v) => Transform::constant_rotation(2, v),
        }
    }

    /// The product of a list of elementary transforms, left to right.
    pub fn compose(list: &[Elementary]) -> Self {
        list.iter().fold(Transform::identity(), |acc, e| {
            acc.mul(&Transform::elementary(e))
        })
    }

    /// The transform of DH row `index` (0-based) of `joint`, its variable being `q_index`.
    pub fn dh_row(convention: Convention, joint: &Joint, index: usize) -> Self {
        let (theta_sin, theta_cos, d) = match joint.kind {
            JointKind::Revolute => {
                let angle = Angle {
                    terms: vec![(index, joint.sign as i32)],
                    offset: joint.theta,
                };
                (
                    Poly::sin(&angle),
                    Poly::cos(&angle),
                    Poly::constant(joint.d),
                )
            }
            JointKind::Prismatic => {
                let (s, c) = exact_sin_cos(joint.theta);
                let d = Poly::var(index)
                    .scaled(joint.sign)
                    .add(&Poly::constant(joint.d));
                (Poly::constant(s), Poly::constant(c), d)
            }
        };
        let rot_x = Transform::constant_rotation(0, joint.alpha);
        let trans_x = Transform::translation(Poly::constant(joint.a), Poly::zero(), Poly::zero());
        let rot_z = Transform::rotation(2, theta_sin, theta_cos);
        let trans_z = Transform::translation(Poly::zero(), Poly::zero(), d);
        match convention {
            Convention::Modified => rot_x.mul(&trans_x).mul(&rot_z).mul(&trans_z),
            Convention::Standard => rot_z.mul(&trans_z).mul(&trans_x).mul(&rot_x),
        }
    }

    /// `self · other`.
    pub fn mul(&self, other: &Transform) -> Transform {
        fn dot(row: &[Poly; 3], column: [&Poly; 3]) -> Poly {
            let mut sum = Poly::zero();
            for (entry, factor) in row.iter().zip(column) {
                sum.add_assign(entry.mul(factor));
            }
            sum
        }
        let rotation = std::array::from_fn(|i| {
            std::array::from_fn(|j| {
                dot(
                    &self.rotation[i],
                    std::array::from_fn(|k| &other.rotation[k][j]),
                )
            })
        });
        let translation = std::array::from_fn(|i| {
            let mut entry = dot(
                &self.rotation[i],
                std::array::from_fn(|k| &other.translation[k]),
            );
            entry.add_assign(self.translation[i].clone());
            entry
        });
        Transform {
            rotation,
            translation,
        }
    }

    /// The number of terms in all entries together.
    pub fn term_count(&self) -> usize {
        self.entries().iter().map(|p| p.terms().count()).sum()
    }

    /// Merges sin/cos products into sum angles in every entry.
    pub fn merge_sum_angles(&mut self) {
        for entry in self.entries_mut() {
            entry.merge_sum_angles();
        }
    }

    /// The twelve non-trivial entries, row-major: `R[0][0..3], p[0], R[1][..], p[1], R[2][..], p[2]`.
    pub fn entries(&self) -> [&Poly; 12] {
        std::array::from_fn(|n| {
            let (i, j) = (n / 4, n % 4);
            if j == 3 {
                &self.translation[i]
            } else {
                &self.rotation[i][j]
            }
        })
    }

    fn entries_mut(&mut self) -> impl Iterator<Item = &mut Poly> {
        self.rotation
            .iter_mut()
            .flat_map(|row| row.iter_mut())
            .chain(self.translation.iter_mut())
    }

    /// The numeric value at joint values `q`, as the top three rows of the 4×4 matrix.
    pub fn eval(&self, q: &[f64]) -> [[f64; 4]; 3] {
        let e = self.entries();
        std::array::from_fn(|i| std::array::from_fn(|j| e[4 * i + j].eval(q)))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::FRAC_PI_2;

    fn joint(alpha: f64, a: f64, d: f64, theta: f64) -> Joint {
        Joint::revolute("j", alpha, a, d, theta)
    }

    #[test]
    fn modified_row_matches_the_numeric_chain() {
        let row = joint(0.7, 0.2, 0.3, 0.1);
        let t = Transform::dh_row(Convention::Modified, &row, 0);
        let reference = dh_runtime::chain::dh_transform(Convention::Modified, 0.7, 0.2, 0.3, 0.4);
        let m = reference.to_homogeneous();
        let value = t.eval(&[0.3]);
        for (i, row) in value.iter().enumerate() {
            for (j, v) in row.iter().enumerate() {
                assert!((v - m[(i, j)]).abs() < 1e-15, "({i},{j})");
            }
        }
    }

    #[test]
    fn right_angle_twist_gives_exact_zeros_and_ones() {
        let row = joint(-FRAC_PI_2, 0.35, 0.0, -FRAC_PI_2);
        let t = Transform::dh_row(Convention::Modified, &row, 1);
        assert_eq!(t.rotation[1][2].as_constant(), Some(1.0));
        assert_eq!(t.rotation[1][0].as_constant(), Some(0.0));
        assert_eq!(t.rotation[2][2].as_constant(), Some(0.0));
        assert_eq!(t.translation[0].as_constant(), Some(0.35));
    }
}
