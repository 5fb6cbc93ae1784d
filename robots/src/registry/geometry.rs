//! Geometry of a solution: joint axes from the frames, the wrist centre, the configuration branch.

use dh_runtime::nalgebra::{Point3, Vector3};
use dh_runtime::{Convention, Description, JointKind};

use super::{Robot, RobotError};

/// The configuration branch of one solution of a 6R arm with a spherical wrist.
///
/// Geometric, so it means the same for every robot whatever its DH signs and offsets:
/// - `shoulder_front`: the wrist centre lies on the same side of axis 1 as in the zero configuration;
/// - `elbow_up`: with the shoulder in front, the elbow bends about axis 2 the way it does at zero
///   (for the usual zero pose, upper arm up and forearm forward: the elbow above the shoulder–wrist
///   line); with the shoulder behind, the other way. That is the elbow above the line as seen from
///   the wrist's side, like Paul's ELBOW indicator of the PUMA: the sign of q3 minus its stretched
///   value, times the shoulder's side;
/// - `wrist_flip`: the 5th joint value is negative.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Branch {
    /// Wrist centre in front of axis 1 (as at zero) rather than behind it.
    pub shoulder_front: bool,
    /// Elbow above the shoulder–wrist line (see above).
    pub elbow_up: bool,
    /// Joint 5 negative.
    pub wrist_flip: bool,
}

impl Branch {
    /// `front`/`back`.
    pub fn shoulder(&self) -> &'static str {
        if self.shoulder_front {
            "front"
        } else {
            "back"
        }
    }

    /// `up`/`down`.
    pub fn elbow(&self) -> &'static str {
        if self.elbow_up {
            "up"
        } else {
            "down"
        }
    }

    /// `flip`/`no-flip`.
    pub fn wrist(&self) -> &'static str {
        if self.wrist_flip {
            "flip"
        } else {
            "no-flip"
        }
    }
}

/// One joint axis in the base frame: a point on it and its unit direction.
#[derive(Debug, Clone, Copy)]
pub struct Axis {
    /// A point on the axis (the origin of the frame that carries it).
    pub point: Point3<f64>,
    /// Its direction.
    pub direction: Vector3<f64>,
}

/// The joint axes at `q`: in the modified convention axis i is the z axis of frame i, in the standard
/// convention that of frame i − 1.
pub fn joint_axes<R: Robot + ?Sized>(robot: &R, q: &[f64]) -> Result<Vec<Axis>, RobotError> {
    let frames = robot.frames(q)?;
    let dof = robot.dof();
    let carrier = |i: usize| match robot.description().convention {
        Convention::Modified => i + 1,
        Convention::Standard => i,
    };
    Ok((0..dof)
        .map(|i| {
            let frame = &frames[carrier(i)];
            Axis {
                point: Point3::from(frame.translation.vector),
                direction: frame.rotation * Vector3::z(),
            }
        })
        .collect())
}

/// How close (metres) two axes must pass to count as meeting.
const MEET_TOLERANCE: f64 = 1e-9;

/// The point where the wrist axes 4, 5, 6 meet, if the robot is a 6R arm with a spherical wrist.
pub(super) fn spherical_wrist(description: &Description, axes: &[Axis]) -> Option<Point3<f64>> {
    if axes.len() != 6
        || description
            .joints
            .iter()
            .any(|j| j.kind != JointKind::Revolute)
    {
        return None;
    }
    let centre = closest_point(&axes[3], &axes[4])?;
    let off_axis = |axis: &Axis| {
        let r = centre - axis.point;
        (r - axis.direction * r.dot(&axis.direction)).norm()
    };
    (off_axis(&axes[3]) < MEET_TOLERANCE
        && off_axis(&axes[4]) < MEET_TOLERANCE
        && off_axis(&axes[5]) < MEET_TOLERANCE)
        .then_some(centre)
}

/// The point on `a` closest to `b`, unless the axes are parallel.
fn closest_point(a: &Axis, b: &Axis) -> Option<Point3<f64>> {
    let w = a.point - b.point;
    let (da, db) = (a.direction, b.direction);
    let c = da.dot(&db);
    let denominator = 1.0 - c * c;
    if denominator < 1e-12 {
        return None;
    }
    let s = (c * db.dot(&w) - da.dot(&w)) / denominator;
    Some(a.point + da * s)
}

/// The wrist centre expressed in the tool frame (constant: the wrist centre is fixed in the last link).
pub(super) fn wrist_centre_in_tool<R: Robot + ?Sized>(robot: &R) -> Option<Point3<f64>> {
    let zero = vec![0.0; robot.dof()];
    let centre = robot.wrist_centre_at(&zero).ok()??;
    let tool = robot.forward(&zero).ok()?;
    Some(tool.inverse_transform_point(&centre))
}

pub(super) fn branch_of<R: Robot + ?Sized>(
    robot: &R,
    q: &[f64],
) -> Result<Option<Branch>, RobotError> {
    let axes = joint_axes(robot, q)?;
    let Some(centre) = spherical_wrist(robot.description(), &axes) else {
        return Ok(None);
    };
    let zero_axes = joint_axes(robot, &vec![0.0; robot.dof()])?;
    let Some(zero_centre) = spherical_wrist(robot.description(), &zero_axes) else {
        return Ok(None);
    };
    // z1 × z2 turns rigidly with joint 1, so its sign against the wrist centre tells the side of axis 1.
    let side = |axes: &[Axis], centre: &Point3<f64>| {
        let across = axes[0].direction.cross(&axes[1].direction);
        (centre - axes[0].point).dot(&across)
    };
    let shoulder_front = side(&axes, &centre).signum() == side(&zero_axes, &zero_centre).signum();

    // The elbow's bend about axis 2, compared with the bend at zero; seen from the other side of
    // axis 1 (shoulder back) the same bend looks the other way up, as in Paul's PUMA indicators.
    let bend = |axes: &[Axis], centre: &Point3<f64>| {
        let (shoulder, elbow) = (axes[1].point, axes[2].point);
        (elbow - shoulder)
            .cross(&(centre - elbow))
            .dot(&axes[1].direction)
    };
    let same_bend = bend(&axes, &centre).signum() == bend(&zero_axes, &zero_centre).signum();
    let elbow_up = same_bend == shoulder_front;

    Ok(Some(Branch {
        shoulder_front,
        elbow_up,
        wrist_flip: q[4] < 0.0,
    }))
}
