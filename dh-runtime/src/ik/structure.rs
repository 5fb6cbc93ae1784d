//! Structure analysis: from a description to the joint axes as lines at q = 0, the classification
//! of the arm, and the [`SphericalWristArm`] geometry of the closed-form solver.
//!
//! The analysis uses only the numeric [`Chain`]'s frames at q = 0, so it does not
//! depend on the DH convention, on joint offsets or on the signs the table's author chose.

use std::borrow::Cow;
use std::fmt;

use nalgebra::{Isometry3, Vector3};

use super::angles::{equivalents, max_equivalents, MAX_EQUIVALENTS};
use super::spherical_wrist::SphericalWristArm;
use crate::chain::{compose, dh_transform};
use crate::{Chain, Convention, Description, JointKind, Solutions};

/// Distance (metres) below which two axes count as meeting, and the sine of the angle below which
/// two axes count as parallel.
pub const STRUCTURE_TOLERANCE: f64 = 1e-9;

/// Why a description has no closed-form inverse kinematics: what was found, why that rules out
/// the closed form, and how to proceed.
#[derive(Debug, Clone, PartialEq)]
pub struct NotClosedForm {
    /// The full message.
    pub reason: String,
}

impl fmt::Display for NotClosedForm {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.reason)
    }
}

impl std::error::Error for NotClosedForm {}

const HOW_TO_PROCEED: &str =
    "write `ik: numeric` (the runtime's numeric solver, seeded by `current`) or `ik: none` in the robot's YAML file";

/// A length for a message: micrometre resolution, no trailing zeros (`0.09465 m`).
fn metres(x: f64) -> String {
    let text = format!("{x:.6}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    format!("{text} m")
}

fn refuse(found: String) -> NotClosedForm {
    NotClosedForm {
        reason: format!(
            "no closed-form inverse kinematics: {found}. The closed form covers 6 revolute joints whose \
             axes 1 and 2 are not parallel, axes 2 and 3 parallel, and axes 4, 5, 6 meeting in one point \
             (a spherical wrist); {HOW_TO_PROCEED}"
        ),
    }
}

/// A joint axis at q = 0: a unit direction (joint sign included) through a point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Axis {
    /// Unit direction; positive joint values turn right-handed about it.
    pub direction: Vector3<f64>,
    /// A point on the axis (the origin of the frame the joint turns).
    pub point: Vector3<f64>,
}

/// Removes rounding residues such as cos(π/2) = 6e-17 so that exact geometry stays exact.
fn snap(x: Vector3<f64>) -> Vector3<f64> {
    x.map(|c| if c.abs() < 1e-14 { 0.0 } else { c })
}

/// The joint axes of `description` at q = 0, in the base frame (base transform included).
pub fn joint_axes(description: &Description) -> Vec<Axis> {
    let mut frame: Isometry3<f64> = compose(&description.base);
    let mut axes = Vec::with_capacity(description.dof());
    for joint in description.joints.iter() {
        let (alpha, a, d, theta) = joint.parameters(0.0);
        // The frame in which the row's RotZ(θ) (or TransZ(d)) acts.
        let acting = match description.convention {
            Convention::Modified => frame * dh_transform(Convention::Modified, alpha, a, 0.0, 0.0),
            Convention::Standard => frame,
        };
        let z = acting.rotation * Vector3::z();
        axes.push(Axis {
            direction: snap(z * joint.sign).normalize(),
            point: snap(acting.translation.vector),
        });
        frame *= dh_transform(description.convention, alpha, a, d, theta);
    }
    axes
}

/// The common normal of two lines: its length and its midpoint (`None` for parallel lines, whose
/// distance is returned instead).
fn common_normal(p: &Axis, q: &Axis) -> (f64, Option<Vector3<f64>>) {
    let w = p.point - q.point;
    let b = p.direction.dot(&q.direction);
    let den = 1.0 - b * b;
    if p.direction.cross(&q.direction).norm() < STRUCTURE_TOLERANCE {
        let across = w - q.direction * q.direction.dot(&w);
        return (across.norm(), None);
    }
    let (d, e) = (p.direction.dot(&w), q.direction.dot(&w));
    let on_p = p.point + p.direction * ((b * e - d) / den);
    let on_q = q.point + q.direction * ((e - b * d) / den);
    ((on_p - on_q).norm(), Some((on_p + on_q) * 0.5))
}

fn distance_to_line(x: &Vector3<f64>, line: &Axis) -> f64 {
    let w = x - line.point;
    (w - line.direction * line.direction.dot(&w)).norm()
}

fn perpendicular_part(x: Vector3<f64>, unit: &Vector3<f64>) -> Vector3<f64> {
    x - unit * unit.dot(&x)
}

fn array(x: Vector3<f64>) -> [f64; 3] {
    [x.x, x.y, x.z]
}

/// Classifies `description` and derives the geometry of its closed-form solver, or says why there
/// is none.
///
/// ```
/// # use std::borrow::Cow;
/// use dh_runtime::{Convention, Description, IkMode, Joint, JointKind};
/// let row = |alpha: f64, a: f64, d: f64, theta: f64| Joint {
///     name: Cow::Borrowed("j"), kind: JointKind::Revolute, alpha, a, d, theta,
///     sign: 1.0, limits: None, velocity: None,
/// };
/// let h = std::f64::consts::FRAC_PI_2;
/// // A KR210-like table, but with 0.1 m between axes 5 and 6.
/// let description = Description {
///     name: Cow::Borrowed("bent wrist"), convention: Convention::Modified, ik: IkMode::Closed,
///     joints: Cow::Owned(vec![
///         row(0.0, 0.0, 0.75, 0.0), row(-h, 0.35, 0.0, -h), row(0.0, 1.25, 0.0, 0.0),
///         row(-h, -0.054, 1.5, 0.0), row(h, 0.0, 0.0, 0.0), row(-h, 0.1, 0.0, 0.0),
///     ]),
///     base: Cow::Borrowed(&[]), tool: Cow::Borrowed(&[]),
/// };
/// let error = dh_runtime::ik::structure::analyse(&description).unwrap_err();
/// assert!(error.reason.contains("joint axes 4, 5, 6 do not meet"), "{error}");
/// ```
pub fn analyse(description: &Description) -> Result<SphericalWristArm, NotClosedForm> {
    if description.dof() != 6 {
        return Err(refuse(format!(
            "the arm has {} joints, not 6",
            description.dof()
        )));
    }
    if let Some((i, joint)) = description
        .joints
        .iter()
        .enumerate()
        .find(|(_, j)| j.kind == JointKind::Prismatic)
    {
        return Err(refuse(format!(
            "joint {} (`{}`) is prismatic",
            i + 1,
            joint.name
        )));
    }
    let axes = joint_axes(description);
    let [a1, a2, a3, a4, a5, a6] = [axes[0], axes[1], axes[2], axes[3], axes[4], axes[5]];

    // The wrist: axes 4, 5, 6 meet in one point W0.
    let wrist_centre_zero = match common_normal(&a4, &a5) {
        (_, None) => {
            return Err(refuse(
                "joint axes 4 and 5 are parallel, so they do not form a wrist".into(),
            ))
        }
        (length, Some(_)) if length > STRUCTURE_TOLERANCE => {
            return Err(refuse(format!(
                "joint axes 4, 5, 6 do not meet: the common normal of 4 and 5 is {}",
                metres(length)
            )))
        }
        (_, Some(point)) => point,
    };
    if a5.direction.cross(&a6.direction).norm() < STRUCTURE_TOLERANCE {
        return Err(refuse(
            "joint axes 5 and 6 are parallel, so they do not form a wrist".into(),
        ));
    }
    let off = distance_to_line(&wrist_centre_zero, &a6);
    if off > STRUCTURE_TOLERANCE {
        let found = match common_normal(&a5, &a6) {
            (length, Some(meet56)) if length <= STRUCTURE_TOLERANCE => format!(
                "joint axes 4, 5, 6 do not meet in one point: axes 4 and 5 meet, and so do axes 5 \
                 and 6, but {} apart along axis 5",
                metres((meet56 - wrist_centre_zero).norm())
            ),
            (length, _) => format!(
                "joint axes 4, 5, 6 do not meet: the common normal of 5 and 6 is {}, and axis 6 \
                 passes {} from the point where axes 4 and 5 meet",
                metres(length),
                metres(off)
            ),
        };
        return Err(refuse(found));
    }
    let wrist_centre_zero = snap(wrist_centre_zero);

    // The arm: axis 1 not parallel to axis 2, axis 2 parallel to axis 3 (and distinct from it).
    let sine12 = a1.direction.cross(&a2.direction).norm();
    if sine12 < STRUCTURE_TOLERANCE {
        return Err(refuse("joint axes 1 and 2 are parallel".into()));
    }
    let sine23 = a2.direction.cross(&a3.direction).norm();
    if sine23 > STRUCTURE_TOLERANCE {
        return Err(refuse(format!(
            "joint axes 2 and 3 are not parallel (they are {:.6}° apart)",
            sine23.asin().to_degrees()
        )));
    }
    let n = a3.direction;
    let forearm = snap(perpendicular_part(wrist_centre_zero - a3.point, &n));
    let upper_arm = snap(perpendicular_part(a2.point - a3.point, &n));
    if upper_arm.norm() < STRUCTURE_TOLERANCE {
        return Err(refuse("joint axes 2 and 3 coincide".into()));
    }
    if forearm.norm() < STRUCTURE_TOLERANCE {
        return Err(refuse(
            "the wrist centre lies on joint axis 3, so joint 3 cannot move it".into(),
        ));
    }

    let limits: [Option<(f64, f64)>; 6] =
        std::array::from_fn(|i| description.joints[i].limits.map(|l| (l.lower, l.upper)));

    let zero = Chain::new(description)
        .end_pose(&[0.0; 6])
        .map_err(|mismatch| refuse(mismatch.to_string()))?;
    let zero_rotation = zero.rotation.to_rotation_matrix();
    let wrist_centre_in_tool = snap(
        zero.inverse_transform_point(&wrist_centre_zero.into())
            .coords,
    );
    let (w4, w5, w6) = (a4.direction, a5.direction, a6.direction);
    let reference = {
        let across_x = w6.cross(&Vector3::x());
        snap(
            if across_x.norm() > 0.5 {
                across_x
            } else {
                w6.cross(&Vector3::y())
            }
            .normalize(),
        )
    };
    let forearm_turned = snap(n.cross(&forearm));
    let (u2, v2) = (forearm.norm_squared(), upper_arm.norm_squared());
    let (u, v) = (u2.sqrt(), v2.sqrt());
    let dot56 = w5.dot(&w6);
    let shoulder_dot = a1.direction.dot(&a2.direction);
    let shoulder_height = a2.direction.dot(&(wrist_centre_zero - a1.point));
    let half_turn_flip =
        w4.dot(&w5).abs() < STRUCTURE_TOLERANCE && w4.cross(&w6).norm() < STRUCTURE_TOLERANCE;

    // The two shoulder solutions are φ ± π/2, half a turn apart, when D of subproblem 4 is 0.
    let nearly_half_turn =
        shoulder_dot.abs() < STRUCTURE_TOLERANCE && shoulder_height.abs() < STRUCTURE_TOLERANCE;
    let most = most_solutions(&limits, nearly_half_turn, half_turn_flip);
    if most > Solutions::<6>::CAPACITY {
        return Err(NotClosedForm {
            reason: format!(
                "the joint limits allow up to {most} solutions per pose (branches times the \
                 2π-equivalents of the multi-turn joints), more than `Solutions` holds ({}); narrow \
                 the limits of the multi-turn joints",
                Solutions::<6>::CAPACITY
            ),
        });
    }
    Ok(SphericalWristArm {
        names: std::array::from_fn(|i| Cow::Owned(description.joints[i].name.to_string())),
        limits,
        axes: std::array::from_fn(|i| array(axes[i].direction)),
        points: [array(a1.point), array(a2.point), array(a3.point)],
        wrist_centre_zero: array(wrist_centre_zero),
        wrist_centre_in_tool: array(wrist_centre_in_tool),
        shoulder_cross: array(snap(a1.direction.cross(&a2.direction))),
        shoulder_dot,
        shoulder_height,
        shoulder_half_turn: shoulder_dot == 0.0 && shoulder_height == 0.0,
        elbow_forearm: array(forearm),
        elbow_forearm_turned: array(forearm_turned),
        elbow_upper_arm: array(upper_arm),
        elbow_cos_coefficient: upper_arm.dot(&forearm),
        elbow_sin_coefficient: upper_arm.dot(&forearm_turned),
        elbow_phase: upper_arm
            .dot(&forearm_turned)
            .atan2(upper_arm.dot(&forearm)),
        elbow_half_square_sum: 0.5 * (u2 + v2),
        elbow_r2: u2 * v2,
        elbow_reach: ((u - v).abs(), u + v),
        parallel_sign: a2.direction.dot(&a3.direction).signum(),
        wrist_dot_45: w4.dot(&w5),
        wrist_dot_56: dot56,
        wrist_cross_45: array(snap(w4.cross(&w5))),
        wrist_cross_56: array(snap(w5.cross(&w6))),
        wrist_axis6_perpendicular: array(snap(w6 - w5 * dot56)),
        wrist_reference: array(reference),
        wrist_reference_turned: array(snap(w6.cross(&reference))),
        tool_axis6: array(snap(zero_rotation.transpose() * w6)),
        tool_reference: array(snap(zero_rotation.transpose() * reference)),
        half_turn_flip,
    })
}

/// How many 2π-equivalents of `x` the solver enumerates within `limits`.
fn count_at(x: f64, limits: Option<(f64, f64)>) -> usize {
    equivalents(x, limits, &mut [0.0; MAX_EQUIVALENTS])
}

/// Angles at which the equivalent counts of `x` and `x + π` can change, and one angle inside every
/// stretch between them: the count is piecewise constant, so its maximum is attained at one of these.
fn phase_candidates(limits: Option<(f64, f64)>) -> Vec<f64> {
    use std::f64::consts::{PI, TAU};
    let Some((lower, upper)) = limits else {
        return vec![0.0];
    };
    let tol = super::angles::LIMIT_TOLERANCE;
    let mut breaks: Vec<f64> = [lower - tol, upper + tol, lower - tol - PI, upper + tol - PI]
        .iter()
        .map(|b| b.rem_euclid(TAU))
        .collect();
    breaks.sort_by(f64::total_cmp);
    let mut candidates = breaks.clone();
    for (i, b) in breaks.iter().enumerate() {
        let next = breaks.get(i + 1).copied().unwrap_or(breaks[0] + TAU);
        candidates.push(0.5 * (b + next));
    }
    candidates
}

/// The most solutions one pose can have within `limits`: 2 shoulder × 2 elbow × 2 wrist branches,
/// each with the product of its joints' 2π-equivalents. Branch pairs half a turn apart (the
/// shoulder pair when `shoulder_half_turn`, joints 4 and 6 of the wrist flip when `half_turn_flip`)
/// are counted together, which is exact for them and much tighter than 8 × the worst case.
fn most_solutions(
    limits: &[Option<(f64, f64)>; 6],
    shoulder_half_turn: bool,
    half_turn_flip: bool,
) -> usize {
    use std::f64::consts::PI;
    let worst = |j: usize| limits[j].map_or(1, |(lo, hi)| max_equivalents(lo, hi));
    let shoulder = if shoulder_half_turn {
        phase_candidates(limits[0])
            .iter()
            .map(|&x| count_at(x, limits[0]) + count_at(x + PI, limits[0]))
            .max()
            .unwrap_or(0)
    } else {
        2 * worst(0)
    };
    let wrist = if half_turn_flip {
        let (xs, ys) = (phase_candidates(limits[3]), phase_candidates(limits[5]));
        xs.iter()
            .flat_map(|&x| ys.iter().map(move |&y| (x, y)))
            .map(|(x, y)| {
                count_at(x, limits[3]) * count_at(y, limits[5])
                    + count_at(x + PI, limits[3]) * count_at(y + PI, limits[5])
            })
            .max()
            .unwrap_or(0)
    } else {
        2 * worst(3) * worst(5)
    };
    shoulder * 2 * worst(1) * worst(2) * worst(4) * wrist
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kr210_limits_allow_48_solutions() {
        let d = |deg: f64| deg.to_radians();
        let limits = [
            Some((d(-185.0), d(185.0))),
            Some((d(-45.0), d(85.0))),
            Some((d(-210.0), d(65.0))),
            Some((d(-350.0), d(350.0))),
            Some((d(-125.0), d(125.0))),
            Some((d(-350.0), d(350.0))),
        ];
        // Shoulder: 2 + 1 (only one of q1, q1 + π can lie within 5° of ±180°); wrist: 2·2 + 2·2.
        assert_eq!(most_solutions(&limits, true, true), 3 * 2 * 8);
        assert_eq!(most_solutions(&limits, false, false), 2 * 2 * 2 * 2 * 2 * 2);
    }
}
