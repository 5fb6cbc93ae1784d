//! From joint lines to DH rows: the frames that the common normals of consecutive axes define.
//!
//! The joint axes are lines in the base link's frame at q = 0 ([`Line`]). Then:
//!
//! - **z axes.** z_i lies along axis i, pointing to the positive side of the base axis it is most
//!   along (its largest component positive). An axis the URDF points the other way (`0 0 -1`) gets
//!   `theta: -q<i>` (or `d: -q<i> + c` for a prismatic joint), so parallel axes share one z
//!   direction and twists stay 0 instead of π.
//! - **x axes: the common normals.** x_i is the common normal of axes i and i+1. For skew axes it is
//!   the unique shortest segment between them; for intersecting axes it runs through the crossing,
//!   along ±(z_i × z_{i+1}), with a = 0. For parallel (and antiparallel) axes the normal is not unique:
//!   it is placed through the point where the previous normal meets axis i, so d_i = 0 and the table
//!   keeps the smallest offsets (the KR210's shoulder–elbow pair). Coincident axes take the previous x.
//!   Of the two directions of each normal, the one closer to the previous x_{i−1} is taken, so that
//!   every θ offset lies within ±90° (a may then be negative, like the KR210's a3 = −0.054); a tie
//!   makes a positive.
//! - **Frame 0 and frame N.** Frame 0 has its z along axis 1 and its origin at the point of axis 1
//!   nearest the base link's origin, turned from the base link's frame by the smallest rotation that
//!   takes z onto axis 1; that transform is the `base:` list (empty when axis 1 is the base link's z
//!   axis). Frame N is frame N−1's normal carried onto axis N (d_N = 0, θ_N offset 0), as in the
//!   write-up's table; the remaining fixed transform to the tip link is the `tool:` list.
//! - **Fixed joints** between moving ones need no row: the lines are already in one frame.
//! - **Prismatic joints** slide along their axis, and any parallel line moves the same; the line
//!   through the URDF joint's origin is used.
//! - `base:` and `tool:` are written as translations `tx ty tz` (non-zero ones) followed by the
//!   rotation as `rz ry rx` (Z–Y–X Euler angles; at ry = ±π/2 the rx part is 0).
//!
//! Both conventions use the same normals: the modified (Craig) row i holds α_{i−1}, a_{i−1} of normal
//! i−1 (α_0 = a_0 = 0), the standard (Paul) row i those of normal i (α_N = a_N = 0); d_i and θ_i are
//! the same in both, and so are the base and tool transforms.

use std::f64::consts::PI;

use nalgebra::{Isometry3, Matrix3, Rotation3, Translation3, UnitQuaternion, Vector3};

use super::chain::Line;
use super::literal::{angle, length, Literal};
use crate::chain::compose;
use crate::{Chain, Convention, Description, Elementary, Free, IkMode, Joint, JointKind};

/// Two axes whose directions' cross product is shorter than this are parallel.
pub(crate) const PARALLEL: f64 = 1e-12;

/// Two parallel axes closer than this (metres) are one line.
const COINCIDENT: f64 = 1e-12;

/// Two candidate x directions whose dot products with the previous x differ by less than this are
/// equally good, and the tie-break decides.
const TIE: f64 = 1e-9;

/// How axis i lies relative to axis i+1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum Relation {
    /// Parallel (same z direction), `distance` apart.
    Parallel { distance: f64 },
    /// Meeting in one point at `angle` (radians).
    Intersecting { angle: f64 },
    /// Neither: the common normal is `distance` long, the axes `angle` apart.
    Skew { distance: f64, angle: f64 },
}

/// The common normal of axes i and i+1.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Normal {
    /// Where it meets axis i.
    on_this: Vector3<f64>,
    /// Where it meets axis i+1.
    on_next: Vector3<f64>,
    /// Its unit direction: x_i.
    x: Vector3<f64>,
    relation: Relation,
}

/// One elementary transform of `base:` or `tool:`, with its exact literal.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Step {
    /// `tx`, `ty`, `tz`, `rx`, `ry` or `rz`.
    pub key: &'static str,
    pub literal: Literal,
}

impl Step {
    pub fn elementary(&self) -> Elementary {
        let v = self.literal.value;
        match self.key {
            "tx" => Elementary::Tx(v),
            "ty" => Elementary::Ty(v),
            "tz" => Elementary::Tz(v),
            "rx" => Elementary::Rx(v),
            "ry" => Elementary::Ry(v),
            _ => Elementary::Rz(v),
        }
    }
}

/// One DH row with the literals the YAML writes.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Row {
    pub kind: JointKind,
    /// −1 when z_i points against the URDF axis.
    pub sign: f64,
    pub alpha: Literal,
    pub a: Literal,
    pub d: Literal,
    pub theta: Literal,
    /// How this axis lies relative to the next one (`None` for the last).
    pub relation: Option<Relation>,
}

/// The DH table of a chain of lines, with its base and tool transforms.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Table {
    pub rows: Vec<Row>,
    pub base: Vec<Step>,
    pub tool: Vec<Step>,
}

impl Table {
    /// The description of this table (named `joint_<i>` and without limits; the caller names them).
    pub fn description(&self, name: &str, convention: Convention) -> Description {
        let joints: Vec<Joint> = self
            .rows
            .iter()
            .enumerate()
            .map(|(i, row)| Joint {
                name: format!("joint_{}", i + 1).into(),
                kind: row.kind,
                alpha: row.alpha.value,
                a: row.a.value,
                d: row.d.value,
                theta: row.theta.value,
                sign: row.sign,
                limits: None,
                velocity: None,
            })
            .collect();
        Description {
            name: name.to_string().into(),
            convention,
            ik: IkMode::Numeric,
            free: Free::Auto,
            joints: joints.into(),
            base: elementaries(&self.base).into(),
            tool: elementaries(&self.tool).into(),
        }
    }
}

fn elementaries(steps: &[Step]) -> Vec<Elementary> {
    steps.iter().map(Step::elementary).collect()
}

/// The DH table of the axes `lines` (at least one) whose tip link sits at `tip` at q = 0.
pub(crate) fn table(lines: &[Line], tip: &Isometry3<f64>, convention: Convention) -> Table {
    let n = lines.len();
    let z: Vec<Vector3<f64>> = lines.iter().map(|l| preferred(l.direction)).collect();

    // Frame 0: on axis 1, nearest the base origin, turned by the smallest rotation z -> z1.
    let (p1, z1) = (lines[0].point, z[0]);
    let origin = p1 - z1 * z1.dot(&p1);
    let turn = smallest_rotation(&Vector3::z(), &z1);
    let base = steps(&Isometry3::from_parts(Translation3::from(origin), turn));
    let frame0 = compose(&elementaries(&base));
    let foot0 = on_line(frame0.translation.vector, p1, z1);
    let x0 = perpendicular(frame0.rotation * Vector3::x(), z1);

    let mut normals: Vec<Normal> = Vec::with_capacity(n.saturating_sub(1));
    for i in 0..n.saturating_sub(1) {
        let (previous_foot, previous_x) = match normals.last() {
            Some(normal) => (normal.on_next, normal.x),
            None => (foot0, x0),
        };
        normals.push(normal(
            (lines[i].point, z[i]),
            (lines[i + 1].point, z[i + 1]),
            previous_foot,
            previous_x,
        ));
    }

    let mut rows = Vec::with_capacity(n);
    for j in 0..n {
        let (previous_foot, previous_x) = match j.checked_sub(1) {
            Some(k) => (normals[k].on_next, normals[k].x),
            None => (foot0, x0),
        };
        let (foot, x) = match normals.get(j) {
            Some(normal) => (normal.on_this, normal.x),
            None => (previous_foot, previous_x),
        };
        let d = (foot - previous_foot).dot(&z[j]);
        let theta = (previous_x.cross(&x).dot(&z[j])).atan2(previous_x.dot(&x));
        let twist = |k: usize| {
            let normal = &normals[k];
            let alpha = z[k]
                .cross(&z[k + 1])
                .dot(&normal.x)
                .atan2(z[k].dot(&z[k + 1]));
            let a = (normal.on_next - normal.on_this).dot(&normal.x);
            (alpha, a)
        };
        let (alpha, a) = match convention {
            Convention::Modified if j > 0 => twist(j - 1),
            Convention::Standard if j + 1 < n => twist(j),
            _ => (0.0, 0.0),
        };
        let sign = if z[j].dot(&lines[j].direction) < 0.0 {
            -1.0
        } else {
            1.0
        };
        rows.push(Row {
            kind: if lines[j].prismatic {
                JointKind::Prismatic
            } else {
                JointKind::Revolute
            },
            sign,
            alpha: angle(alpha),
            a: length(a),
            d: length(d),
            theta: angle(wrap(theta)),
            relation: normals.get(j).map(|n| n.relation),
        });
    }

    // The tool: whatever is left from frame N (as the rounded table puts it) to the tip.
    let mut table = Table {
        rows,
        base,
        tool: Vec::new(),
    };
    let frame_n = Chain::new(&table.description("", convention))
        .end_pose(&vec![0.0; n])
        .unwrap_or_else(|_| Isometry3::identity());
    table.tool = steps(&(frame_n.inverse() * tip));
    table
}

/// The smallest rotation taking unit `from` onto unit `to`. Its angle comes from atan2 of the
/// cross and dot products, exact also for tiny angles (nalgebra's `rotation_between` takes an
/// arccosine, which loses half the digits there).
fn smallest_rotation(from: &Vector3<f64>, to: &Vector3<f64>) -> UnitQuaternion<f64> {
    let axis = from.cross(to);
    let sine = axis.norm();
    let angle = sine.atan2(from.dot(to));
    if sine < 1e-300 {
        return if angle > 1.0 {
            UnitQuaternion::from_axis_angle(&Vector3::x_axis(), PI)
        } else {
            UnitQuaternion::identity()
        };
    }
    UnitQuaternion::from_axis_angle(&nalgebra::Unit::new_unchecked(axis / sine), angle)
}

/// The direction of `u` (unit) whose largest component is positive (the first of equal ones).
fn preferred(u: Vector3<f64>) -> Vector3<f64> {
    let largest = u.amax();
    match u.iter().find(|c| c.abs() >= largest - TIE) {
        Some(c) if *c < 0.0 => -u,
        _ => u,
    }
}

/// The point of the line through `point` along unit `direction` nearest `x`.
fn on_line(x: Vector3<f64>, point: Vector3<f64>, direction: Vector3<f64>) -> Vector3<f64> {
    point + direction * direction.dot(&(x - point))
}

/// `v` made perpendicular to unit `z` and unit, or some perpendicular when `v` is along `z`.
fn perpendicular(v: Vector3<f64>, z: Vector3<f64>) -> Vector3<f64> {
    for candidate in [v, Vector3::x(), Vector3::y()] {
        let across = candidate - z * z.dot(&candidate);
        if across.norm() > 1e-6 {
            return across.normalize();
        }
    }
    Vector3::z()
}

/// The common normal of axes `this` and `next` (points and unit z directions), given where the
/// previous normal met `this` and its direction.
fn normal(
    (p, zp): (Vector3<f64>, Vector3<f64>),
    (q, zq): (Vector3<f64>, Vector3<f64>),
    previous_foot: Vector3<f64>,
    previous_x: Vector3<f64>,
) -> Normal {
    let cross = zp.cross(&zq);
    let sine = cross.norm();
    if sine < PARALLEL {
        // Parallel: through the previous normal's foot, so that d stays 0.
        let on_this = previous_foot;
        let on_next = on_line(on_this, q, zq);
        let between = on_next - on_this;
        let across = between - zp * zp.dot(&between);
        let distance = across.norm();
        let x = if distance > COINCIDENT {
            closer_to(across / distance, previous_x, |x| x)
        } else {
            perpendicular(previous_x, zp)
        };
        return Normal {
            on_this,
            on_next,
            x,
            relation: Relation::Parallel { distance },
        };
    }
    // Closest points of the two lines; the denominator is |zp × zq|², exact for nearly parallel axes.
    let w = p - q;
    let (b, d, e) = (zp.dot(&zq), zp.dot(&w), zq.dot(&w));
    let denominator = sine * sine;
    let on_this = p + zp * ((b * e - d) / denominator);
    let on_next = q + zq * ((e - b * d) / denominator);
    let between = on_next - on_this;
    let distance = between.norm();
    let x = cross / sine;
    let x = closer_to(x, previous_x, |x| {
        if between.dot(&x).abs() > COINCIDENT {
            x * between.dot(&x).signum()
        } else {
            x
        }
    });
    let angle = sine.atan2(b);
    Normal {
        on_this,
        on_next,
        x,
        relation: if distance > COINCIDENT {
            Relation::Skew { distance, angle }
        } else {
            Relation::Intersecting { angle }
        },
    }
}

/// `x` or `−x`, whichever is closer to `previous`; `tie` decides when both are as close.
fn closer_to(
    x: Vector3<f64>,
    previous: Vector3<f64>,
    tie: impl Fn(Vector3<f64>) -> Vector3<f64>,
) -> Vector3<f64> {
    let dot = x.dot(&previous);
    if dot > TIE {
        x
    } else if dot < -TIE {
        -x
    } else {
        tie(x)
    }
}

fn wrap(angle: f64) -> f64 {
    if angle <= -PI {
        angle + 2.0 * PI
    } else {
        angle
    }
}

/// A rigid transform as elementary steps: the non-zero translations, then the rotation as
/// Z–Y–X Euler angles (non-zero ones).
pub(crate) fn steps(transform: &Isometry3<f64>) -> Vec<Step> {
    let mut steps = Vec::new();
    let t = transform.translation.vector;
    for (key, value) in [("tx", t.x), ("ty", t.y), ("tz", t.z)] {
        let literal = length(value);
        if literal.value != 0.0 {
            steps.push(Step { key, literal });
        }
    }
    let (z, y, x) = zyx(transform.rotation.to_rotation_matrix().matrix());
    for (key, value) in [("rz", z), ("ry", y), ("rx", x)] {
        let literal = angle(wrap(value));
        if literal.value != 0.0 {
            steps.push(Step { key, literal });
        }
    }
    steps
}

/// Angles (a, b, c) with R = Rz(a)·Ry(b)·Rx(c). a is found first and b, c from Rz(a)ᵀ·R, so that
/// near ry = ±π/2, where a and c are ill-determined apart, their combination stays exact.
fn zyx(r: &Matrix3<f64>) -> (f64, f64, f64) {
    // Only at the lock itself (to rounding) is a free; just off it, atan2 of the small entries
    // is what keeps the rebuilt rotation exact.
    let a = if r[(0, 0)].hypot(r[(1, 0)]) < 1e-15 {
        (-r[(0, 1)]).atan2(r[(1, 1)])
    } else {
        r[(1, 0)].atan2(r[(0, 0)])
    };
    let rest = Rotation3::from_axis_angle(&Vector3::z_axis(), a)
        .inverse()
        .matrix()
        * r;
    let b = (-rest[(2, 0)]).atan2(rest[(0, 0)]);
    let c = (-rest[(1, 2)]).atan2(rest[(1, 1)]);
    (a, b, c)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pose::pose_error;

    fn line(point: [f64; 3], direction: [f64; 3]) -> Line {
        Line {
            point: Vector3::from(point),
            direction: Vector3::from(direction).normalize(),
            prismatic: false,
        }
    }

    #[test]
    fn euler_angles_rebuild_the_rotation_also_at_the_lock() {
        let rotations = [
            Rotation3::from_euler_angles(0.3, -0.2, 1.1),
            Rotation3::from_euler_angles(0.3, PI / 2.0, 1.1),
            Rotation3::from_euler_angles(0.3, -PI / 2.0 + 1e-10, 1.1),
            Rotation3::from_euler_angles(0.0, -PI / 2.0, PI),
        ];
        for r in rotations {
            let (a, b, c) = zyx(r.matrix());
            let rebuilt = Rotation3::from_axis_angle(&Vector3::z_axis(), a)
                * Rotation3::from_axis_angle(&Vector3::y_axis(), b)
                * Rotation3::from_axis_angle(&Vector3::x_axis(), c);
            assert!((rebuilt.matrix() - r.matrix()).amax() < 4e-15, "{r}");
        }
    }

    #[test]
    fn a_planar_arm_has_plain_rows() {
        // Two parallel vertical axes 1 m apart, the tip 0.5 m further along x.
        let lines = [
            line([0.0, 0.0, 0.0], [0.0, 0.0, 1.0]),
            line([1.0, 0.0, 0.2], [0.0, 0.0, -1.0]),
        ];
        let tip = Isometry3::translation(1.5, 0.0, 0.2);
        let table = table(&lines, &tip, Convention::Modified);
        let texts: Vec<[&str; 4]> = table
            .rows
            .iter()
            .map(|r| {
                [
                    r.alpha.text.as_str(),
                    r.a.text.as_str(),
                    r.d.text.as_str(),
                    r.theta.text.as_str(),
                ]
            })
            .collect();
        // The normal of the parallel pair runs through frame 0's origin, so d2 = 0, and the tool
        // carries the tip's height.
        assert_eq!(texts, [["0", "0", "0", "0"], ["0", "1", "0", "0"]]);
        assert_eq!(table.rows[1].sign, -1.0, "the second axis points down");
        assert!(table.base.is_empty());
        let tool: Vec<(&str, &str)> = table
            .tool
            .iter()
            .map(|s| (s.key, s.literal.text.as_str()))
            .collect();
        assert_eq!(tool, [("tx", "0.5"), ("tz", "0.2")]);
    }

    #[test]
    fn skew_axes_become_the_tables_joint_axes_in_both_conventions() {
        let lines = [
            line([0.1, 0.2, 0.3], [0.0, 0.6, 0.8]),
            line([0.5, -0.1, 0.9], [1.0, 0.2, -0.1]),
            line([0.7, 0.4, 1.2], [0.3, -0.4, 0.5]),
            line([0.2, 0.4, 1.2], [0.3, -0.4, 0.5]),
        ];
        let tip = Isometry3::from_parts(
            Translation3::new(0.9, 0.1, 1.4),
            UnitQuaternion::from_euler_angles(0.2, 0.4, -0.7),
        );
        for convention in [Convention::Modified, Convention::Standard] {
            let table = table(&lines, &tip, convention);
            let description = table.description("skew", convention);
            let axes = crate::ik::plan::Geometry::from_description(&description).joints;
            for (axis, line) in axes.iter().zip(&lines) {
                assert!(
                    (axis.direction - line.direction).norm() < 1e-14,
                    "{convention:?}"
                );
                let off = axis.point - line.point;
                assert!((off - line.direction * line.direction.dot(&off)).norm() < 1e-14);
            }
            let chain = Chain::new(&description);
            let (position, orientation) = pose_error(&chain.end_pose(&[0.0; 4]).unwrap(), &tip);
            assert!(
                position < 1e-14 && orientation < 1e-14,
                "{position} {orientation}"
            );
        }
    }
}
