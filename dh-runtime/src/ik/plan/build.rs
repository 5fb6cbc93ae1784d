//! Building a [`Plan`] from an arm's [`Geometry`]: which family fits (tried on the chain as given,
//! then read from the tool back to the base), every constant of its steps, and the most solutions
//! one pose can have within the joint limits.

use alloc::vec::Vec;
use core::f64::consts::PI;

use nalgebra::Vector3;

use super::super::angles::{equivalent_range, max_equivalents, LIMIT_TOLERANCE};
use super::families::{Family, Parallel, Spherical};
use super::geometry::{snap, Geometry, GeometryJoint};
use super::refusal::{Mismatch, NotClosedForm};
use super::steps::{Elbow, ParallelWrist, Position, Shoulder, Third, Wrist};
use super::Plan;
use crate::{Description, JointKind};

/// Distance (metres) below which two axes count as meeting, and the sine of the angle below which
/// two axes count as parallel.
pub const STRUCTURE_TOLERANCE: f64 = 1e-9;

/// The most solutions per pose a plan may have: the capacity of the largest solution set a
/// generated robot returns (a 6-joint arm: 8 · 6 · 1 024 = 48 KiB on the stack).
pub const MAX_SOLUTIONS: usize = 1024;

fn array(x: Vector3<f64>) -> [f64; 3] {
    [x.x, x.y, x.z]
}

fn parallel(a: &Vector3<f64>, b: &Vector3<f64>) -> bool {
    a.cross(b).norm() < STRUCTURE_TOLERANCE
}

fn degrees(a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    a.cross(b).norm().min(1.0).asin().to_degrees()
}

/// The common normal of two axes: its length and its midpoint (`None` for parallel axes, whose
/// distance is returned instead).
fn common_normal(p: &GeometryJoint, q: &GeometryJoint) -> (f64, Option<Vector3<f64>>) {
    let w = p.point - q.point;
    let b = p.direction.dot(&q.direction);
    if parallel(&p.direction, &q.direction) {
        let across = w - q.direction * q.direction.dot(&w);
        return (across.norm(), None);
    }
    let den = 1.0 - b * b;
    let (d, e) = (p.direction.dot(&w), q.direction.dot(&w));
    let on_p = p.point + p.direction * ((b * e - d) / den);
    let on_q = q.point + q.direction * ((e - b * d) / den);
    ((on_p - on_q).norm(), Some((on_p + on_q) * 0.5))
}

fn distance_to_axis(x: &Vector3<f64>, axis: &GeometryJoint) -> f64 {
    let w = x - axis.point;
    (w - axis.direction * axis.direction.dot(&w)).norm()
}

fn perpendicular_part(x: Vector3<f64>, unit: &Vector3<f64>) -> Vector3<f64> {
    x - unit * unit.dot(&x)
}

/// A unit vector perpendicular to `axis`, as simple as possible (exact for basis axes).
pub(super) fn reference_for(axis: &Vector3<f64>) -> Vector3<f64> {
    let across_x = axis.cross(&Vector3::x());
    snap(
        if across_x.norm() > 0.5 {
            across_x
        } else {
            axis.cross(&Vector3::y())
        }
        .normalize(),
    )
}

/// Where the axes of joints `i`, `j`, `k` (0-based) meet, or why they do not.
pub(super) fn meeting_point(
    g: &Geometry,
    i: usize,
    j: usize,
    k: usize,
) -> Result<Vector3<f64>, Mismatch> {
    let rows = [g.joints[i].row, g.joints[j].row, g.joints[k].row];
    let (a, b, c) = (&g.joints[i], &g.joints[j], &g.joints[k]);
    let point = match common_normal(a, b) {
        (_, None) => {
            return Err(Mismatch::AxesParallel {
                joints: [rows[0], rows[1]],
            })
        }
        (length, Some(_)) if length > STRUCTURE_TOLERANCE => {
            return Err(Mismatch::AxesDoNotMeet {
                joints: rows,
                distance: length,
            })
        }
        (_, Some(point)) => point,
    };
    if parallel(&b.direction, &c.direction) {
        return Err(Mismatch::AxesParallel {
            joints: [rows[1], rows[2]],
        });
    }
    let off = distance_to_axis(&point, c);
    if off > STRUCTURE_TOLERANCE {
        // Name the distance along the middle axis when the third meets it elsewhere (a UR wrist).
        let distance = match common_normal(b, c) {
            (length, Some(meet)) if length <= STRUCTURE_TOLERANCE => (meet - point).norm(),
            _ => off,
        };
        return Err(Mismatch::AxesDoNotMeet {
            joints: rows,
            distance,
        });
    }
    Ok(snap(point))
}

pub(super) fn revolute(g: &Geometry, joints: &[usize]) -> Result<(), Mismatch> {
    match joints
        .iter()
        .find(|&&j| g.joints[j].kind == JointKind::Prismatic)
    {
        Some(&j) => Err(Mismatch::Prismatic {
            joint: g.joints[j].row,
        }),
        None => Ok(()),
    }
}

/// The elbow step for parallel axes 2 and 3 (0-based `second`, `third`) placing `point`.
fn elbow(
    g: &Geometry,
    second: usize,
    third: usize,
    point: Vector3<f64>,
) -> Result<Elbow, Mismatch> {
    let (a2, a3) = (&g.joints[second], &g.joints[third]);
    let n = a3.direction;
    let forearm = snap(perpendicular_part(point - a3.point, &n));
    let upper_arm = snap(perpendicular_part(a2.point - a3.point, &n));
    if upper_arm.norm() < STRUCTURE_TOLERANCE {
        return Err(Mismatch::AxesCoincide {
            joints: [a2.row, a3.row],
        });
    }
    if forearm.norm() < STRUCTURE_TOLERANCE {
        return Err(Mismatch::PointOnAxis { joint: a3.row });
    }
    let turned = snap(n.cross(&forearm));
    let (u2, v2) = (forearm.norm_squared(), upper_arm.norm_squared());
    let (u, v) = (u2.sqrt(), v2.sqrt());
    let (cos_k, sin_k) = (upper_arm.dot(&forearm), upper_arm.dot(&turned));
    Ok(Elbow {
        axis2: array(a2.direction),
        forearm: array(forearm),
        forearm_turned: array(turned),
        upper_arm: array(upper_arm),
        cos_coefficient: cos_k,
        sin_coefficient: sin_k,
        half_square_sum: 0.5 * (u2 + v2),
        r2: u2 * v2,
        reach: ((u - v).abs(), u + v),
        twice_phase: 2.0 * sin_k.atan2(cos_k),
        parallel_sign: a2.direction.dot(&a3.direction).signum(),
    })
}

fn shoulder(g: &Geometry, normal: &Vector3<f64>, point: &Vector3<f64>, reach: f64) -> Shoulder {
    let a1 = &g.joints[0];
    let dot = a1.direction.dot(normal);
    let height = normal.dot(&(point - a1.point));
    let (dot, height) = (snap_scalar(dot), snap_scalar(height));
    Shoulder {
        axis: array(a1.direction),
        point: array(a1.point),
        normal: array(*normal),
        cross: array(snap(a1.direction.cross(normal))),
        dot,
        height,
        half_turn: dot == 0.0 && height == 0.0,
        reach,
    }
}

fn snap_scalar(x: f64) -> f64 {
    if x.abs() < 1e-14 {
        0.0
    } else {
        x
    }
}

/// Joints 1–3 placing `point` (fixed to link 3), or why none of the position steps fits.
fn position(g: &Geometry, point: Vector3<f64>) -> Result<Position, Mismatch> {
    let (a1, a2, a3) = (&g.joints[0], &g.joints[1], &g.joints[2]);
    revolute(g, &[0, 1])?;
    if a3.kind == JointKind::Revolute && parallel(&a2.direction, &a3.direction) {
        if parallel(&a1.direction, &a2.direction) {
            return Err(Mismatch::AxesParallel {
                joints: [a1.row, a2.row],
            });
        }
        let elbow = elbow(g, 1, 2, point)?;
        let reach = elbow.reach.1 + (a2.point - a1.point).norm();
        return Ok(Position::Parallel {
            shoulder: shoulder(g, &a2.direction, &point, reach),
            point2: array(a2.point),
            elbow,
        });
    }
    let (length, centre) = common_normal(a1, a2);
    let centre = match centre {
        Some(centre) if length <= STRUCTURE_TOLERANCE => snap(centre),
        _ => {
            return Err(Mismatch::ArmNotDecoupled {
                joints: [a1.row, a2.row, a3.row],
                degrees: degrees(&a2.direction, &a3.direction),
                distance: length,
            })
        }
    };
    let (w1, w2) = (a1.direction, a2.direction);
    let dot12 = snap_scalar(w1.dot(&w2));
    let (third, reach) = match a3.kind {
        JointKind::Revolute => {
            let w3 = a3.direction;
            let arm = snap(point - a3.point);
            let seen = snap(centre - a3.point);
            let arm_across = perpendicular_part(arm, &w3);
            let cos_k = seen.dot(&arm_across);
            let sin_k = seen.dot(&w3.cross(&arm));
            let k0 = seen.dot(&w3) * w3.dot(&arm);
            let r2 = cos_k * cos_k + sin_k * sin_k;
            if r2 < STRUCTURE_TOLERANCE * STRUCTURE_TOLERANCE {
                return Err(Mismatch::PointOnAxis { joint: a3.row });
            }
            let base = arm.norm_squared() + seen.norm_squared() - 2.0 * k0;
            let r = r2.sqrt();
            let reach = ((base - 2.0 * r).max(0.0).sqrt(), (base + 2.0 * r).sqrt());
            (
                Third::Revolute {
                    axis: array(w3),
                    arm: array(arm),
                    centre: array(seen),
                    cos_coefficient: cos_k,
                    sin_coefficient: sin_k,
                    offset: 0.5 * (arm.norm_squared() + seen.norm_squared()) - k0,
                    r2,
                    reach,
                },
                reach.1,
            )
        }
        JointKind::Prismatic => {
            let v = a3.direction;
            let offset = snap(point - centre);
            let along = v.dot(&offset);
            let across = perpendicular_part(offset, &v);
            let stroke = a3
                .limits
                .map_or(1e6, |(lower, upper)| lower.abs().max(upper.abs()));
            (
                Third::Prismatic {
                    direction: array(v),
                    offset: array(offset),
                    along,
                    across2: across.norm_squared(),
                },
                offset.norm() + stroke,
            )
        }
    };
    Ok(Position::Intersecting {
        centre: array(centre),
        axis1: array(w1),
        axis2: array(w2),
        dot12,
        cross12: array(snap(w1.cross(&w2))),
        third,
        reach,
    })
}

/// The spherical-wrist family on `g`.
fn spherical(g: &Geometry) -> Result<Family, Mismatch> {
    revolute(g, &[3, 4, 5])?;
    let centre = meeting_point(g, 3, 4, 5)?;
    let position = position(g, centre)?;
    let (w4, w5, w6) = (
        g.joints[3].direction,
        g.joints[4].direction,
        g.joints[5].direction,
    );
    let rotation = g.zero.rotation.to_rotation_matrix();
    let reference = reference_for(&w6);
    let (dot45, dot56) = (snap_scalar(w4.dot(&w5)), snap_scalar(w5.dot(&w6)));
    // β, the angle about ω5 from ω4 to ω6 (for an orthogonal wrist: ω6 = R5(β) ω4).
    let beta = w5.cross(&w4).dot(&w6).atan2(w4.dot(&w6));
    let twice = snap_scalar(2.0 * beta);
    let flip5 = [twice, snap_scalar(twice.cos()), snap_scalar(twice.sin())];
    Ok(Family::Spherical(Spherical {
        wrist_in_tool: array(snap(g.zero.inverse_transform_point(&centre.into()).coords)),
        tool_axis6: array(snap(rotation.transpose() * w6)),
        tool_reference: array(snap(rotation.transpose() * reference)),
        position,
        wrist: Wrist {
            axis4: array(w4),
            axis5: array(w5),
            axis6: array(w6),
            cross45: array(snap(w4.cross(&w5))),
            orthogonal: dot45 == 0.0 && dot56 == 0.0,
            dot45,
            dot56,
            cross56: array(snap(w5.cross(&w6))),
            axis6_perpendicular: array(snap(w6 - w5 * dot56)),
            reference: array(reference),
            reference_turned: array(snap(w6.cross(&reference))),
            flip5,
        },
    }))
}

/// The three-parallel-axes family on `g`.
fn parallel_family(g: &Geometry) -> Result<Family, Mismatch> {
    revolute(g, &[0, 1, 2, 3, 4, 5])?;
    let [a1, a2, a3, a4, a5, a6] = [0, 1, 2, 3, 4, 5].map(|i| &g.joints[i]);
    let n = a2.direction;
    for (a, b) in [(a2, a3), (a3, a4)] {
        if !parallel(&a.direction, &b.direction) {
            return Err(Mismatch::AxesNotParallel {
                joints: [a.row, b.row],
                degrees: degrees(&a.direction, &b.direction),
            });
        }
    }
    if parallel(&a1.direction, &n) {
        return Err(Mismatch::AxesParallel {
            joints: [a1.row, a2.row],
        });
    }
    if parallel(&a5.direction, &n) {
        return Err(Mismatch::AxesParallel {
            joints: [a4.row, a5.row],
        });
    }
    let w0 = match common_normal(a5, a6) {
        (_, None) => {
            return Err(Mismatch::AxesParallel {
                joints: [a5.row, a6.row],
            })
        }
        (length, Some(point)) if length <= STRUCTURE_TOLERANCE => snap(point),
        (length, Some(_)) => {
            return Err(Mismatch::AxisPairDoesNotMeet {
                joints: [a5.row, a6.row],
                distance: length,
            })
        }
    };
    let q0 = snap(a4.point + a4.direction * a4.direction.dot(&(w0 - a4.point)));
    let elbow = elbow(g, 1, 2, q0)?;
    let (w5, w6) = (a5.direction, a6.direction);
    let (n5, c56) = (snap_scalar(n.dot(&w5)), snap_scalar(w5.dot(&w6)));
    let cos_k = n.dot(&(w6 - w5 * c56));
    let sin_k = n.dot(&w5.cross(&w6));
    let spin = reference_for(&n);
    let rotation = g.zero.rotation.to_rotation_matrix();
    let rows = |m: nalgebra::Matrix3<f64>| {
        [0, 1, 2].map(|i| array(snap(Vector3::new(m[(i, 0)], m[(i, 1)], m[(i, 2)]))))
    };
    let reach = elbow.reach.1 + (a2.point - a1.point).norm() + (w0 - q0).norm();
    Ok(Family::Parallel(Parallel {
        shoulder: shoulder(g, &n, &w0, reach),
        point2: array(a2.point),
        elbow,
        wrist: ParallelWrist {
            normal: array(n),
            axis5: array(w5),
            axis6: array(w6),
            cos_coefficient: cos_k,
            sin_coefficient: sin_k,
            offset: n5 * c56,
            r2: cos_k * cos_k + sin_k * sin_k,
            orthogonal: n5 == 0.0 && c56 == 0.0,
            spin: array(spin),
            spin_turned: array(snap(n.cross(&spin))),
            twice_phase: 2.0 * sin_k.atan2(cos_k),
        },
        intersection_in_tool: array(snap(g.zero.inverse_transform_point(&w0.into()).coords)),
        tool_axis6: array(snap(rotation.transpose() * w6)),
        tool_rotation: rows(*rotation.matrix()),
        tool_rotation_transposed: rows(rotation.matrix().transpose()),
        offset: array(snap(w0 - q0)),
        sign3: a3.direction.dot(&n).signum(),
        sign4: a4.direction.dot(&n).signum(),
    }))
}

impl Plan {
    /// The plan of `description`'s closed-form inverse kinematics, or why there is none.
    ///
    /// ```
    /// use dh_runtime::ik::plan::Plan;
    /// use dh_runtime::Description;
    /// let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/kr210.yaml");
    /// let plan = Plan::build(&Description::from_file(path)?)?;
    /// assert_eq!(plan.family_name(), "spherical wrist");
    /// # Ok::<(), Box<dyn std::error::Error>>(())
    /// ```
    pub fn build(description: &Description) -> Result<Plan, NotClosedForm> {
        Self::from_geometry(&Geometry::from_description(description))
    }

    /// The plan of a 6-joint arm's geometry: each family on the chain as given, then on the chain
    /// read from the tool back to the base.
    pub fn from_geometry(geometry: &Geometry) -> Result<Plan, NotClosedForm> {
        if geometry.dof() != 6 {
            return Err(NotClosedForm::NotSixJoints {
                found: geometry.dof(),
            });
        }
        let reversed = geometry.reversed();
        let forward_spherical = spherical(geometry);
        let attempt = forward_spherical
            .clone()
            .map(|family| (family, geometry))
            .or_else(|_| spherical(&reversed).map(|family| (family, &reversed)))
            .or_else(|_| parallel_family(geometry).map(|family| (family, geometry)))
            .or_else(|_| parallel_family(&reversed).map(|family| (family, &reversed)));
        let (family, solved) = match attempt {
            Ok(found) => found,
            Err(_) => {
                return Err(NotClosedForm::NoFamily {
                    spherical: forward_spherical.expect_err("tried above"),
                    parallel: parallel_family(geometry).expect_err("tried above"),
                })
            }
        };
        let mut limits: [Option<(f64, f64)>; 6] = [None; 6];
        let mut prismatic = [false; 6];
        for (j, joint) in geometry.joints.iter().enumerate() {
            limits[j] = joint.limits;
            prismatic[j] = joint.kind == JointKind::Prismatic;
        }
        let plan_limits = limits.map(|l| l.map(|(lower, upper)| crate::Limits { lower, upper }));
        let plan = Plan {
            family,
            reversed: solved.reversed != geometry.reversed,
            ranges: Plan::joint_ranges(&plan_limits, &prismatic),
            limits: plan_limits,
            prismatic,
        };
        let most = most_solutions(&plan);
        if most > MAX_SOLUTIONS {
            let joints = (0..6)
                .filter(|&j| {
                    !prismatic[j] && limits[j].is_some_and(|(lo, hi)| max_equivalents(lo, hi) > 1)
                })
                .map(|j| j + 1)
                .collect();
            return Err(NotClosedForm::TooManySolutions {
                most,
                limit: MAX_SOLUTIONS,
                joints,
            });
        }
        Ok(plan)
    }
}

/// How many 2π-equivalents of `x` the solver enumerates within `limits`.
fn count_at(x: f64, limits: Option<(f64, f64)>) -> usize {
    equivalent_range(x, limits).1
}

/// Angles at which the equivalent counts of `x` and `x + π` can change, and one angle inside every
/// stretch between them: the count is piecewise constant, so its maximum is attained at one of these.
fn phase_candidates(limits: Option<(f64, f64)>) -> Vec<f64> {
    use core::f64::consts::TAU;
    let Some((lower, upper)) = limits else {
        return alloc::vec![0.0];
    };
    let tol = LIMIT_TOLERANCE;
    let mut breaks: Vec<f64> = [lower - tol, upper + tol, lower - tol - PI, upper + tol - PI]
        .iter()
        .flat_map(|b| [b.rem_euclid(TAU), (b - 2.0 * tol).rem_euclid(TAU)])
        .collect();
    breaks.sort_by(f64::total_cmp);
    let mut candidates = breaks.clone();
    for (i, b) in breaks.iter().enumerate() {
        let next = breaks.get(i + 1).copied().unwrap_or(breaks[0] + TAU);
        candidates.push(0.5 * (b + next));
    }
    candidates
        .into_iter()
        .map(super::super::angles::wrap)
        .collect()
}

/// The most values joint `j`'s half-turn pair (x, x + π) can take together within `limits`.
fn half_turn_pair(limits: Option<(f64, f64)>) -> usize {
    phase_candidates(limits)
        .iter()
        .map(|&x| count_at(x, limits) + count_at(super::steps::half_turn(x), limits))
        .max()
        .unwrap_or(2)
}

/// The most solutions one pose can have within the plan's limits: the product of each step's
/// branches and each joint's 2π-equivalents. Pairs known to be exactly half a turn apart (the
/// shoulder of an arm with no lateral offset, joint 4 of an orthogonal wrist) are counted together,
/// which is exact for them and tighter than twice the worst case.
pub fn most_solutions(plan: &Plan) -> usize {
    // The plan's joint j is the description's `joint(j)`.
    let joint = |j: usize| if plan.reversed { 5 - j } else { j };
    let pairs = plan.limit_pairs();
    let limits = |j: usize| pairs[joint(j)];
    let worst = |j: usize| {
        if plan.prismatic[joint(j)] {
            1
        } else {
            limits(j).map_or(1, |(lo, hi)| max_equivalents(lo, hi))
        }
    };
    match &plan.family {
        Family::Spherical(spherical) => {
            let arm = match &spherical.position {
                Position::Parallel { shoulder, .. } => {
                    let first = if shoulder.half_turn {
                        half_turn_pair(limits(0))
                    } else {
                        2 * worst(0)
                    };
                    first * 2 * worst(1) * worst(2)
                }
                Position::Intersecting { .. } => 2 * 2 * worst(0) * worst(1) * worst(2),
            };
            let wrist = if spherical.wrist.orthogonal {
                half_turn_pair(limits(3)) * worst(4) * worst(5)
            } else {
                2 * worst(3) * worst(4) * worst(5)
            };
            arm * wrist
        }
        Family::Parallel(parallel) => {
            let first = if parallel.shoulder.half_turn {
                half_turn_pair(limits(0))
            } else {
                2 * worst(0)
            };
            first * 2 * worst(4) * 2 * worst(1) * worst(2) * worst(3) * worst(5)
        }
    }
}
