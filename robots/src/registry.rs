//! The built-in robots behind one object-safe interface, for tools that take a robot by name (the `dh`
//! command-line tool).
//!
//! The kinematics traits are generic over the joint count `N`; a tool that picks a robot at run time
//! needs one type for all of them. [`Robot`] is that type: joint vectors are slices, checked against the
//! robot's joint count, and every failure is a [`RobotError`].
//!
//! ```
//! let kr210 = robots::registry::find("kr210").unwrap();
//! let pose = kr210.forward(&[0.0; 6]).unwrap();
//! assert!((pose.translation.x - 2.153).abs() < 1e-12);
//! assert!((pose.translation.z - 1.946).abs() < 1e-12);
//! ```

use std::fmt;

use dh_runtime::nalgebra::{Isometry3, Point3, Vector3};
use dh_runtime::{
    check, Chain, Convention, Description, IkError, InverseKinematics, JointCountMismatch,
    JointKind, Limits,
};

/// Why a request to a built-in robot failed.
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub enum RobotError {
    /// No built-in robot has this name.
    UnknownRobot {
        /// The name asked for.
        name: String,
        /// The names that exist.
        known: Vec<&'static str>,
    },
    /// A joint vector of the wrong length.
    WrongJointCount {
        /// The robot's joint count.
        expected: usize,
        /// The length given.
        found: usize,
    },
    /// A joint value that is NaN or infinite.
    NonFiniteJoint {
        /// 1-based joint index.
        joint: usize,
    },
    /// The inverse-kinematics solver found no answer.
    Ik(IkError),
}

impl fmt::Display for RobotError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            RobotError::UnknownRobot { name, known } => write!(
                f,
                "unknown robot `{name}`; the built-in robots are: {} (`dh robots` lists them)",
                known.join(", ")
            ),
            RobotError::WrongJointCount { expected, found } => {
                write!(f, "expected {expected} joint values, found {found}")
            }
            RobotError::NonFiniteJoint { joint } => {
                write!(f, "joint {joint} is not a finite number")
            }
            RobotError::Ik(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for RobotError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            RobotError::Ik(e) => Some(e),
            _ => None,
        }
    }
}

impl From<JointCountMismatch> for RobotError {
    fn from(e: JointCountMismatch) -> Self {
        RobotError::WrongJointCount {
            expected: e.expected,
            found: e.found,
        }
    }
}

impl From<IkError> for RobotError {
    fn from(e: IkError) -> Self {
        RobotError::Ik(e)
    }
}

/// The configuration branch of one solution of a 6R arm with a spherical wrist.
///
/// Geometric, so it means the same for every robot whatever its DH signs and offsets:
/// - `shoulder_front`: the wrist centre lies on the same side of axis 1 as in the zero configuration;
/// - `elbow_up`: the elbow (the origin of axis 3) lies above the line from the shoulder (axis 2) to the
///   wrist centre, "above" meaning along the world z axis;
/// - `wrist_flip`: the 5th joint value is negative.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Branch {
    /// Wrist centre in front of axis 1 (as at zero) rather than behind it.
    pub shoulder_front: bool,
    /// Elbow above the shoulder–wrist line.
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

/// A built-in robot, whatever its joint count.
pub trait Robot: Send + Sync {
    /// The short name a tool takes on its command line (`kr210`).
    fn name(&self) -> &'static str;

    /// The robot's validated description (full name, DH table, limits).
    fn description(&self) -> &Description;

    /// The numeric reference chain of the same description.
    fn chain(&self) -> &Chain;

    /// The tool pose at joint values `q`.
    fn forward(&self, q: &[f64]) -> Result<Isometry3<f64>, RobotError>;

    /// The pose of every frame: the base, each joint frame, and the tool (`dof() + 2` poses).
    fn frames(&self, q: &[f64]) -> Result<Vec<Isometry3<f64>>, RobotError>;

    /// Every solution within the joint limits, in the solver's order.
    fn inverse(&self, pose: &Isometry3<f64>) -> Result<Vec<Vec<f64>>, RobotError>;

    /// Writes the solution nearest to `current` into `out` (both of length `dof()`); allocates nothing.
    fn inverse_nearest(
        &self,
        pose: &Isometry3<f64>,
        current: &[f64],
        out: &mut [f64],
    ) -> Result<(), RobotError>;

    /// The simplified symbolic transforms (each link and the full chain) as plain text.
    fn symbolic_text(&self) -> &'static str;

    /// The same in LaTeX.
    fn symbolic_latex(&self) -> &'static str;

    /// The generated Rust source, formatted.
    fn generated_source(&self) -> &'static str;

    /// The robot's forward kinematics against its numeric chain at `samples` random joint vectors
    /// within limits drawn from `seed`.
    fn check_forward(&self, samples: usize, seed: u64) -> Result<ForwardCheck, RobotError>;

    /// The inverse-kinematics round trip at `samples` random joint vectors within limits drawn from
    /// `seed`, skipping vectors within [`WRIST_SINGULARITY`] of a 6R wrist singularity.
    fn check_inverse(&self, samples: usize, seed: u64) -> Result<InverseCheck, RobotError>;

    /// Number of joints.
    fn dof(&self) -> usize {
        self.description().dof()
    }

    /// The joint names, base to tip.
    fn joint_names(&self) -> Vec<&str> {
        self.description()
            .joints
            .iter()
            .map(|j| j.name.as_ref())
            .collect()
    }

    /// The joint limits, base to tip.
    fn limits(&self) -> Vec<Option<Limits>> {
        self.description().joints.iter().map(|j| j.limits).collect()
    }

    /// The wrist centre of a tool pose (where axes 4, 5, 6 meet), for a 6R arm with a spherical wrist.
    fn wrist_centre(&self, pose: &Isometry3<f64>) -> Option<Point3<f64>> {
        Some(pose * wrist_centre_in_tool(self)?)
    }

    /// The wrist centre of joint values `q`, from the joint axes of its frames.
    fn wrist_centre_at(&self, q: &[f64]) -> Result<Option<Point3<f64>>, RobotError> {
        let axes = joint_axes(self, q)?;
        Ok(spherical_wrist(self.description(), &axes))
    }

    /// The configuration branch of a solution, for a 6R arm with a spherical wrist.
    fn branch(&self, q: &[f64]) -> Result<Option<Branch>, RobotError> {
        branch_of(self, q)
    }
}

/// Round trips with |sin q5| below this are skipped by [`Robot::check_inverse`]: at the wrist
/// singularity only q4 + q6 (or q4 − q6) is determined, so the source vector cannot be recovered.
pub const WRIST_SINGULARITY: f64 = 1e-6;

/// The outcome of [`Robot::check_forward`] (see [`dh_runtime::check::forward`]).
#[derive(Debug, Clone, PartialEq)]
pub struct ForwardCheck {
    /// Joint vectors compared.
    pub samples: usize,
    /// Largest position difference, metres.
    pub worst_position: f64,
    /// Largest orientation difference, radians.
    pub worst_orientation: f64,
    /// The joint vector with the largest combined difference.
    pub worst_q: Vec<f64>,
}

impl ForwardCheck {
    /// Combines the checks of two batches.
    pub fn merge(self, other: ForwardCheck) -> ForwardCheck {
        let self_total = self.worst_position + self.worst_orientation;
        let other_total = other.worst_position + other.worst_orientation;
        ForwardCheck {
            samples: self.samples + other.samples,
            worst_position: self.worst_position.max(other.worst_position),
            worst_orientation: self.worst_orientation.max(other.worst_orientation),
            worst_q: if other_total > self_total {
                other.worst_q
            } else {
                self.worst_q
            },
        }
    }
}

/// The outcome of [`Robot::check_inverse`] (see [`dh_runtime::check::inverse`] for each count).
#[derive(Debug, Clone, PartialEq)]
pub struct InverseCheck {
    /// Joint vectors drawn.
    pub samples: usize,
    /// Of those, skipped near a wrist singularity.
    pub skipped: usize,
    /// Checked vectors not found among the solutions of their pose.
    pub misses: usize,
    /// The first such vector.
    pub first_miss: Option<Vec<f64>>,
    /// Checked vectors whose pose gave an error.
    pub errors: usize,
    /// The first error.
    pub first_error: Option<IkError>,
    /// Solutions returned in all.
    pub solutions: usize,
    /// Solutions outside a joint limit.
    pub outside_limits: usize,
    /// Largest pose error of any solution, metres.
    pub worst_position: f64,
    /// Largest pose error of any solution, radians.
    pub worst_orientation: f64,
    /// Checked vectors that `inverse_nearest`, seeded near them, did not return.
    pub nearest_misses: usize,
}

impl InverseCheck {
    /// Vectors actually checked.
    pub fn checked(&self) -> usize {
        self.samples - self.skipped
    }

    /// Combines the checks of two batches.
    pub fn merge(self, other: InverseCheck) -> InverseCheck {
        InverseCheck {
            samples: self.samples + other.samples,
            skipped: self.skipped + other.skipped,
            misses: self.misses + other.misses,
            first_miss: self.first_miss.or(other.first_miss),
            errors: self.errors + other.errors,
            first_error: self.first_error.or(other.first_error),
            solutions: self.solutions + other.solutions,
            outside_limits: self.outside_limits + other.outside_limits,
            worst_position: self.worst_position.max(other.worst_position),
            worst_orientation: self.worst_orientation.max(other.worst_orientation),
            nearest_misses: self.nearest_misses + other.nearest_misses,
        }
    }
}

impl<const N: usize> From<check::ForwardReport<N>> for ForwardCheck {
    fn from(r: check::ForwardReport<N>) -> Self {
        ForwardCheck {
            samples: r.samples,
            worst_position: r.worst_position,
            worst_orientation: r.worst_orientation,
            worst_q: r.worst_q.to_vec(),
        }
    }
}

impl<const N: usize> From<check::InverseReport<N>> for InverseCheck {
    fn from(r: check::InverseReport<N>) -> Self {
        InverseCheck {
            samples: r.samples,
            skipped: r.skipped,
            misses: r.misses,
            first_miss: r.first_miss.map(|q| q.to_vec()),
            errors: r.errors,
            first_error: r.first_error,
            solutions: r.solutions,
            outside_limits: r.outside_limits,
            worst_position: r.worst_position,
            worst_orientation: r.worst_orientation,
            nearest_misses: r.nearest_misses,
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
fn spherical_wrist(description: &Description, axes: &[Axis]) -> Option<Point3<f64>> {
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
fn wrist_centre_in_tool<R: Robot + ?Sized>(robot: &R) -> Option<Point3<f64>> {
    let zero = vec![0.0; robot.dof()];
    let centre = robot.wrist_centre_at(&zero).ok()??;
    let tool = robot.forward(&zero).ok()?;
    Some(tool.inverse_transform_point(&centre))
}

fn branch_of<R: Robot + ?Sized>(robot: &R, q: &[f64]) -> Result<Option<Branch>, RobotError> {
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

    let shoulder = axes[1].point;
    let elbow = axes[2].point;
    let reach = centre - shoulder;
    let to_elbow = elbow - shoulder;
    let off_line =
        to_elbow - reach * (to_elbow.dot(&reach) / reach.norm_squared().max(f64::MIN_POSITIVE));
    let elbow_up = off_line.z >= 0.0;

    Ok(Some(Branch {
        shoulder_front,
        elbow_up,
        wrist_flip: q[4] < 0.0,
    }))
}

/// Checks that `q` has `dof` finite values.
fn check_joints(q: &[f64], dof: usize) -> Result<(), RobotError> {
    if q.len() != dof {
        return Err(RobotError::WrongJointCount {
            expected: dof,
            found: q.len(),
        });
    }
    match q.iter().position(|v| !v.is_finite()) {
        Some(i) => Err(RobotError::NonFiniteJoint { joint: i + 1 }),
        None => Ok(()),
    }
}

fn to_array<const N: usize>(q: &[f64]) -> Result<[f64; N], RobotError> {
    check_joints(q, N)?;
    let mut array = [0.0; N];
    array.copy_from_slice(q);
    Ok(array)
}

/// The texts a generated robot carries.
#[derive(Debug, Clone, Copy)]
struct Texts {
    symbolic_text: &'static str,
    symbolic_latex: &'static str,
    generated_source: &'static str,
}

/// A generated `wrist_centre(pose)`.
type WristCentreFn = fn(&Isometry3<f64>) -> Point3<f64>;

/// An `N`-joint robot with inverse kinematics, adapted to [`Robot`].
struct Builtin<const N: usize> {
    name: &'static str,
    chain: Chain,
    kinematics: Box<dyn InverseKinematics<N> + Send + Sync>,
    frames: fn(&[f64; N]) -> Vec<Isometry3<f64>>,
    wrist_centre: Option<WristCentreFn>,
    texts: Texts,
}

impl<const N: usize> Robot for Builtin<N> {
    fn name(&self) -> &'static str {
        self.name
    }

    fn description(&self) -> &Description {
        self.chain.description()
    }

    fn chain(&self) -> &Chain {
        &self.chain
    }

    fn forward(&self, q: &[f64]) -> Result<Isometry3<f64>, RobotError> {
        Ok(self.kinematics.forward(&to_array::<N>(q)?))
    }

    fn frames(&self, q: &[f64]) -> Result<Vec<Isometry3<f64>>, RobotError> {
        Ok((self.frames)(&to_array::<N>(q)?))
    }

    fn inverse(&self, pose: &Isometry3<f64>) -> Result<Vec<Vec<f64>>, RobotError> {
        let solutions = self.kinematics.inverse(pose)?;
        Ok(solutions.iter().map(|q| q.to_vec()).collect())
    }

    fn inverse_nearest(
        &self,
        pose: &Isometry3<f64>,
        current: &[f64],
        out: &mut [f64],
    ) -> Result<(), RobotError> {
        let current = to_array::<N>(current)?;
        if out.len() != N {
            return Err(RobotError::WrongJointCount {
                expected: N,
                found: out.len(),
            });
        }
        out.copy_from_slice(&self.kinematics.inverse_nearest(pose, &current)?);
        Ok(())
    }

    fn wrist_centre(&self, pose: &Isometry3<f64>) -> Option<Point3<f64>> {
        match self.wrist_centre {
            Some(generated) => Some(generated(pose)),
            None => Some(pose * wrist_centre_in_tool(self)?),
        }
    }

    fn symbolic_text(&self) -> &'static str {
        self.texts.symbolic_text
    }

    fn symbolic_latex(&self) -> &'static str {
        self.texts.symbolic_latex
    }

    fn generated_source(&self) -> &'static str {
        self.texts.generated_source
    }

    fn check_forward(&self, samples: usize, seed: u64) -> Result<ForwardCheck, RobotError> {
        check::forward::<N, _>(self.kinematics.as_ref(), &self.chain, samples, seed)
            .map(ForwardCheck::from)
            .map_err(RobotError::from)
    }

    fn check_inverse(&self, samples: usize, seed: u64) -> Result<InverseCheck, RobotError> {
        let keep = |q: &[f64; N]| N != 6 || q[4].sin().abs() >= WRIST_SINGULARITY;
        check::inverse::<N, _>(self.kinematics.as_ref(), &self.chain, samples, seed, keep)
            .map(InverseCheck::from)
            .map_err(RobotError::from)
    }
}

/// Adapts a generated robot type (`robots::Kr210`, …) to [`Robot`].
macro_rules! generated {
    ($name:literal, $ty:ident, $n:literal, wrist_centre: $wrist:expr) => {
        Box::new(Builtin::<$n> {
            name: $name,
            chain: Chain::new(&crate::$ty::DESCRIPTION),
            kinematics: Box::new(crate::$ty),
            frames: |q| crate::$ty::frames(q).to_vec(),
            wrist_centre: $wrist,
            texts: Texts {
                symbolic_text: crate::$ty::SYMBOLIC_TEXT,
                symbolic_latex: crate::$ty::SYMBOLIC_LATEX,
                generated_source: crate::$ty::GENERATED_SOURCE,
            },
        })
    };
}

/// The command-line names of the built-in robots, in the order [`builtin`] lists them.
pub const NAMES: [&str; 7] = [
    "kr210", "puma560", "irb2400", "m20ia", "iiwa14", "stanford", "jaco2",
];

/// The built-in robot called `name` (case-insensitive).
pub fn find(name: &str) -> Result<Box<dyn Robot>, RobotError> {
    Ok(match name.to_ascii_lowercase().as_str() {
        "kr210" => generated!("kr210", Kr210, 6, wrist_centre: Some(crate::Kr210::wrist_centre)),
        "puma560" => {
            generated!("puma560", Puma560, 6, wrist_centre: Some(crate::Puma560::wrist_centre))
        }
        "irb2400" => generated!(
            "irb2400",
            AbbIrb2400,
            6,
            wrist_centre: Some(crate::AbbIrb2400::wrist_centre)
        ),
        "m20ia" => generated!(
            "m20ia",
            FanucM20ia,
            6,
            wrist_centre: Some(crate::FanucM20ia::wrist_centre)
        ),
        "iiwa14" => generated!("iiwa14", Iiwa14, 7, wrist_centre: None),
        "stanford" => generated!("stanford", StanfordArm, 6, wrist_centre: None),
        "jaco2" => generated!("jaco2", Jaco2, 6, wrist_centre: None),
        _ => {
            return Err(RobotError::UnknownRobot {
                name: name.to_string(),
                known: NAMES.to_vec(),
            })
        }
    })
}

/// Every built-in robot, in the order of [`NAMES`].
pub fn builtin() -> Vec<Box<dyn Robot>> {
    NAMES.iter().filter_map(|name| find(name).ok()).collect()
}
