//! The built-in robots, and robots described at run time ([`runtime::from_file`]), behind one
//! object-safe interface, for tools that take a robot by name or file (the `dh` command-line tool).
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

mod builtin;
pub mod runtime;

use std::fmt;

use dh_runtime::ik::Plan;
use dh_runtime::nalgebra::{Isometry3, Point3};
use dh_runtime::{Chain, Description, IkError, JointCountMismatch, Limits, LoadError};

use builtin::{Builtin, RedundantFns, Texts};
/// The outcome of [`Robot::check_forward`] (see [`dh_runtime::check::forward`]).
pub use dh_runtime::check::ForwardReport as ForwardCheck;
/// The outcome of [`Robot::check_inverse`] (see [`dh_runtime::check::inverse`]).
pub use dh_runtime::check::InverseReport as InverseCheck;

/// Round trips with |sin q5| below this are skipped by [`Robot::check_inverse`]: at the wrist
/// singularity only q4 + q6 (or q4 − q6) is determined, so the source vector cannot be recovered.
pub const WRIST_SINGULARITY: f64 = 1e-6;

/// The configuration branch of one solution, named by its plan's family: shoulder, elbow and
/// wrist, each one of two sides (`front`/`back`, `up`/`down`, `no-flip`/`flip` for a spherical
/// wrist; `left`/`right`, `up`/`down`, `up`/`down` for three parallel axes). The first side of each
/// is the side of the reference configuration (the zero configuration, with joint 5 turned by
/// +0.3 rad off the wrist singularity), and the elbow is named as seen from the shoulder's side
/// (Paul's PUMA indicator: with the shoulder on the other side, the same bend is the other way up).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Branch {
    labels: [&'static str; 3],
}

impl Branch {
    /// The shoulder's side.
    pub fn shoulder(&self) -> &'static str {
        self.labels[0]
    }

    /// The elbow's side.
    pub fn elbow(&self) -> &'static str {
        self.labels[1]
    }

    /// The wrist's side.
    pub fn wrist(&self) -> &'static str {
        self.labels[2]
    }
}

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
    /// A description file given at run time could not be read (every problem, located).
    Description(LoadError),
    /// A request that does not fit the robot (e.g. URDF links for a YAML file).
    Usage(String),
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
            // The rendered diagnostics start with `error: `, which the tool prints itself.
            RobotError::Description(e) => {
                let text = e.to_string();
                f.write_str(
                    text.trim_end()
                        .strip_prefix("error: ")
                        .unwrap_or(text.trim_end()),
                )
            }
            RobotError::Usage(message) => f.write_str(message),
        }
    }
}

impl std::error::Error for RobotError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            RobotError::Ik(e) => Some(e),
            RobotError::Description(e) => Some(e),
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

/// The free parameter of a redundant arm's closed form.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Redundancy {
    /// The joint held at the parameter (0-based); `None` when the parameter is the arm angle of an
    /// S-R-S arm (`free: arm_angle`).
    pub joint: Option<usize>,
    /// The value `inverse` uses.
    pub reference: f64,
    /// The range the parameter may take.
    pub range: (f64, f64),
}

/// What computes a robot's kinematics, and what its forward kinematics is checked against, for
/// tools to say which answered.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Backends {
    /// Forward kinematics (`generated code`, `numeric chain (runtime description)`).
    pub forward: &'static str,
    /// Inverse kinematics (`closed form (generated)`, `numeric solver (runtime description)`).
    pub inverse: &'static str,
    /// What [`Robot::check_forward`] compares the forward kinematics with.
    pub reference: &'static str,
}

/// What [`Robot::velocity`] returns.
#[derive(Debug, Clone, PartialEq)]
pub struct Velocity {
    /// The 6 × N Jacobian, rows `[v; ω]`.
    pub jacobian: dh_runtime::nalgebra::DMatrix<f64>,
    /// The min(6, N) meaningful singular values, largest first.
    pub singular_values: Vec<f64>,
    /// Yoshikawa's manipulability (their product).
    pub manipulability: f64,
}

impl Velocity {
    /// The Jacobian of `robot` at `q` in the base frame, or in the tool frame with `tool`.
    pub fn of<const N: usize>(
        robot: &impl dh_runtime::Jacobian<N>,
        q: &[f64; N],
        tool: bool,
    ) -> Self {
        let jacobian = if tool {
            robot.jacobian_tool(q)
        } else {
            robot.jacobian(q)
        };
        // the singular values do not depend on the frame the Jacobian is written in
        let decomposition = dh_runtime::velocity::Decomposition::new(&jacobian);
        Velocity {
            jacobian: dh_runtime::nalgebra::DMatrix::from_column_slice(6, N, jacobian.as_slice()),
            singular_values: decomposition.singular_values()[..N.min(6)].to_vec(),
            manipulability: decomposition.manipulability(),
        }
    }
}

/// A robot, built in or described at run time, whatever its joint count.
pub trait Robot: Send + Sync {
    /// The short name a tool takes on its command line (`kr210`), or the file's name.
    fn name(&self) -> &str;

    /// The robot's validated description (full name, DH table, limits).
    fn description(&self) -> &Description;

    /// The numeric reference chain of the same description.
    fn chain(&self) -> &Chain;

    /// The tool pose at joint values `q`.
    fn forward(&self, q: &[f64]) -> Result<Isometry3<f64>, RobotError>;

    /// The geometric Jacobian at `q` (base frame, or the tool frame with `tool`) with its singular
    /// values and manipulability (see [`dh_runtime::Jacobian`]).
    fn velocity(&self, q: &[f64], tool: bool) -> Result<Velocity, RobotError>;

    /// The pose of every frame: the base, each joint frame, and the tool (`dof() + 2` poses).
    fn frames(&self, q: &[f64]) -> Result<Vec<Isometry3<f64>>, RobotError>;

    /// Every solution within the joint limits, in the solver's order.
    fn inverse(&self, pose: &Isometry3<f64>) -> Result<Vec<Vec<f64>>, RobotError>;

    /// One solution per configuration branch, each joint wrapped into its limits nearest 0 (see
    /// [`InverseKinematics::inverse_branches`](dh_runtime::InverseKinematics::inverse_branches)).
    fn inverse_branches(&self, pose: &Isometry3<f64>) -> Result<Vec<Vec<f64>>, RobotError>;

    /// The closed-form plan, for a robot with `ik: closed`.
    fn plan(&self) -> Option<&Plan>;

    /// The most solutions one pose can have (the capacity of the generated solution set).
    fn most_solutions(&self) -> usize;

    /// Writes the solution nearest to `current` into `out` (both of length `dof()`); allocates nothing.
    fn inverse_nearest(
        &self,
        pose: &Isometry3<f64>,
        current: &[f64],
        out: &mut [f64],
    ) -> Result<(), RobotError>;

    /// Writes into `out` the solution nearest to `current` that puts the tool point at `position`
    /// with joints 4–6 held at `current`'s, moving joints 1–3 only (the position-only inverse
    /// kinematics with the wrist held, see
    /// [`InversePositionKinematics`](dh_runtime::InversePositionKinematics)); allocates nothing.
    /// A robot it does not apply to answers [`IkError::NotSupported`].
    fn inverse_position_nearest(
        &self,
        position: &Point3<f64>,
        current: &[f64],
        out: &mut [f64],
    ) -> Result<(), RobotError>;

    /// What computes the kinematics.
    fn backends(&self) -> Backends;

    /// The free parameter of a redundant arm's closed form (which joint is held, its reference
    /// value and range); `None` for other robots.
    fn redundancy(&self) -> Option<Redundancy> {
        None
    }

    /// The free parameter of the configuration `q` (see
    /// [`RedundantInverseKinematics::free_of`](dh_runtime::RedundantInverseKinematics::free_of));
    /// `None` for a robot without [`redundancy`](Self::redundancy) or a `q` of the wrong length.
    fn free_of(&self, _q: &[f64]) -> Option<f64> {
        None
    }

    /// Every solution within the joint limits with the free parameter at `free` (see
    /// [`RedundantInverseKinematics::inverse_at`](dh_runtime::RedundantInverseKinematics::inverse_at));
    /// [`IkError::NotSupported`] for a robot without [`redundancy`](Self::redundancy).
    fn inverse_at(&self, _pose: &Isometry3<f64>, _free: f64) -> Result<Vec<Vec<f64>>, RobotError> {
        Err(RobotError::Ik(IkError::NotSupported {
            reason: "a free parameter belongs to a 7-joint arm with closed-form inverse kinematics"
                .into(),
        }))
    }

    /// Why a description that asks for the closed form (`ik: closed`) is answered by the numeric
    /// solver, if it is: a description loaded at run time whose arm is in no closed-form family.
    /// (A derive refuses such an arm at compile time.)
    fn ik_fallback(&self) -> Option<&str> {
        None
    }

    /// The simplified symbolic transforms (each link and the full chain) as plain text; `None`
    /// without generated code (a description given at run time).
    fn symbolic_text(&self) -> Option<&str>;

    /// The same in LaTeX.
    fn symbolic_latex(&self) -> Option<&str>;

    /// The symbolic Jacobian (base frame, column by column) as plain text and as LaTeX; `None`
    /// without generated code.
    fn symbolic_jacobian(&self) -> Option<(&str, &str)> {
        None
    }

    /// The generated Rust source, formatted.
    fn generated_source(&self) -> Option<&str>;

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

    /// The wrist centre of a tool pose (where axes 4, 5, 6 meet), for an arm whose closed-form
    /// plan has a spherical wrist at the end.
    fn wrist_centre(&self, pose: &Isometry3<f64>) -> Option<Point3<f64>> {
        self.plan()?.wrist_centre(pose)
    }

    /// The wrist centre of joint values `q`.
    fn wrist_centre_at(&self, q: &[f64]) -> Result<Option<Point3<f64>>, RobotError> {
        Ok(self.wrist_centre(&self.forward(q)?))
    }

    /// The configuration branch of a solution `q` (from the plan's steps: which of each two-way
    /// step's outputs it is), for a robot with a closed-form plan; `None` otherwise, or where the
    /// plan does not produce `q`.
    fn branch(&self, q: &[f64]) -> Result<Option<Branch>, RobotError> {
        let Some(plan) = self.plan() else {
            return Ok(None);
        };
        let pose = self.forward(q)?;
        let q: [f64; 6] = q.try_into().map_err(|_| RobotError::WrongJointCount {
            expected: 6,
            found: q.len(),
        })?;
        let mut reference = [0.0; 6];
        reference[4] = 0.3;
        let reference_pose = self.forward(&reference)?;
        let (Some(at), Some(zero)) = (
            plan.branch_indices(&pose, &q),
            plan.branch_indices(&reference_pose, &reference),
        ) else {
            return Ok(None);
        };
        let names = plan.branch_labels();
        let shoulder_first = at[0] == zero[0];
        let elbow_first = (at[1] == zero[1]) == shoulder_first;
        let wrist_first = at[2] == zero[2];
        let pick = |first: bool, (a, b): (&'static str, &'static str)| if first { a } else { b };
        Ok(Some(Branch {
            labels: [
                pick(shoulder_first, names[0]),
                pick(elbow_first, names[1]),
                pick(wrist_first, names[2]),
            ],
        }))
    }
}

/// Adapts a generated robot type (`robots::Kr210`, …) to [`Robot`].
macro_rules! generated {
    ($name:literal, $ty:ident, $n:literal, plan: $plan:expr, most: $most:expr) => {
        generated!($name, $ty, $n, plan: $plan, most: $most, position: None)
    };
    ($name:literal, $ty:ident, $n:literal, plan: $plan:expr, most: $most:expr, position: $position:expr) => {
        Box::new(Builtin::<$n, crate::$ty> {
            name: $name,
            chain: Chain::new(&crate::$ty::DESCRIPTION),
            kinematics: crate::$ty,
            frames: |q| crate::$ty::frames(q).to_vec(),
            plan: $plan,
            most_solutions: $most,
            position_nearest: $position,
            redundant: None,
            texts: Texts {
                symbolic_text: crate::$ty::SYMBOLIC_TEXT,
                symbolic_latex: crate::$ty::SYMBOLIC_LATEX,
                symbolic_jacobian_text: crate::$ty::SYMBOLIC_JACOBIAN_TEXT,
                symbolic_jacobian_latex: crate::$ty::SYMBOLIC_JACOBIAN_LATEX,
                generated_source: crate::$ty::GENERATED_SOURCE,
            },
        })
    };
}

/// A closed-form robot's plan and bound.
macro_rules! closed {
    ($name:literal, $ty:ident) => {
        generated!(
            $name, $ty, 6,
            plan: Some(crate::$ty::IK_PLAN),
            most: crate::$ty::MOST_SOLUTIONS,
            position: Some(|position, current| {
                dh_runtime::InversePositionKinematics::inverse_position_nearest(
                    &crate::$ty,
                    position,
                    current,
                )
            })
        )
    };
}

/// Adapts a generated 7-joint closed-form robot type to [`Robot`], with its free parameter:
/// `redundant!("iiwa14", Iiwa14)` for a held joint (`robots::Iiwa14`, …), `redundant!(arm_angle
/// "iiwa14_arm_angle", Iiwa14ArmAngle)` for an S-R-S arm with the arm angle free.
macro_rules! redundant {
    ($name:literal, $ty:ident) => {
        redundant!(@ $name, $ty,
            joint: Some(crate::$ty::FREE_JOINT),
            reference: crate::$ty::IK_PLAN.reference,
            regular: |q| builtin::six_joints_regular(&crate::$ty, crate::$ty::FREE_JOINT, q))
    };
    (arm_angle $name:literal, $ty:ident) => {
        redundant!(@ $name, $ty,
            joint: None,
            reference: dh_runtime::RedundantInverseKinematics::reference(&crate::$ty),
            regular: |q| builtin::arm_regular(&crate::$ty, q))
    };
    (@ $name:literal, $ty:ident, joint: $joint:expr, reference: $reference:expr,
        regular: $regular:expr) => {
        Box::new(Builtin::<7, crate::$ty> {
            name: $name,
            chain: Chain::new(&crate::$ty::DESCRIPTION),
            kinematics: crate::$ty,
            frames: |q| crate::$ty::frames(q).to_vec(),
            plan: None,
            most_solutions: crate::$ty::MOST_SOLUTIONS,
            position_nearest: None,
            redundant: Some(RedundantFns {
                redundancy: Redundancy {
                    joint: $joint,
                    reference: $reference,
                    range: crate::$ty::IK_PLAN.range(),
                },
                free_of: |q| dh_runtime::RedundantInverseKinematics::free_of(&crate::$ty, q),
                at: |pose, free| {
                    let solutions = dh_runtime::RedundantInverseKinematics::inverse_at(
                        &crate::$ty,
                        pose,
                        free,
                    )?;
                    Ok(solutions.iter().map(|q| q.to_vec()).collect())
                },
                check: |chain, samples, seed| {
                    dh_runtime::check::inverse_redundant::<7, _>(
                        &crate::$ty,
                        chain,
                        samples,
                        seed,
                        $regular,
                    )
                },
            }),
            texts: Texts {
                symbolic_text: crate::$ty::SYMBOLIC_TEXT,
                symbolic_latex: crate::$ty::SYMBOLIC_LATEX,
                symbolic_jacobian_text: crate::$ty::SYMBOLIC_JACOBIAN_TEXT,
                symbolic_jacobian_latex: crate::$ty::SYMBOLIC_JACOBIAN_LATEX,
                generated_source: crate::$ty::GENERATED_SOURCE,
            },
        })
    };
}

/// The command-line names of the built-in robots, in the order [`builtin`] lists them. New robots
/// go at the end: the IK fuzz target picks a robot by its index here, so that its committed inputs
/// keep their robot.
pub const NAMES: [&str; 11] = [
    "kr210",
    "puma560",
    "irb2400",
    "m20ia",
    "ur5",
    "ur10e",
    "stanford",
    "iiwa14",
    "panda",
    "jaco2",
    "iiwa14_arm_angle",
];

/// The built-in robot called `name` (case-insensitive).
pub fn find(name: &str) -> Result<Box<dyn Robot>, RobotError> {
    let numeric = dh_runtime::numeric_ik::NUMERIC_CAPACITY;
    Ok(match name.to_ascii_lowercase().as_str() {
        "kr210" => closed!("kr210", Kr210),
        "puma560" => closed!("puma560", Puma560),
        "irb2400" => closed!("irb2400", AbbIrb2400),
        "m20ia" => closed!("m20ia", FanucM20ia),
        "ur5" => closed!("ur5", Ur5),
        "ur10e" => closed!("ur10e", Ur10e),
        "stanford" => closed!("stanford", StanfordArm),
        "iiwa14" => redundant!("iiwa14", Iiwa14),
        "iiwa14_arm_angle" => redundant!(arm_angle "iiwa14_arm_angle", Iiwa14ArmAngle),
        "panda" => redundant!("panda", Panda),
        "jaco2" => generated!("jaco2", Jaco2, 6, plan: None, most: numeric),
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

#[cfg(test)]
mod tests {
    use dh_runtime::rng::SplitMix64;

    use super::*;

    #[test]
    fn every_name_finds_its_robot() {
        for name in NAMES {
            let robot = find(name).unwrap();
            assert_eq!(robot.name(), name);
            assert_eq!(
                robot.frames(&vec![0.0; robot.dof()]).unwrap().len(),
                robot.dof() + 2
            );
        }
        assert_eq!(builtin().len(), NAMES.len());
        assert!(find("KR210").is_ok());
        assert!(matches!(find("r2d2"), Err(RobotError::UnknownRobot { .. })));
    }

    /// Where axes 4 and 5 meet in the frames at `q` (modified convention: axis i is z of frame i;
    /// standard: of frame i − 1).
    fn axes_4_5_meet(robot: &dyn Robot, q: &[f64]) -> Point3<f64> {
        let frames = robot.frames(q).unwrap();
        let carrier = |i: usize| match robot.description().convention {
            dh_runtime::Convention::Modified => i + 1,
            dh_runtime::Convention::Standard => i,
        };
        let line = |i: usize| {
            let frame = &frames[carrier(i)];
            (
                frame.translation.vector,
                frame.rotation * dh_runtime::nalgebra::Vector3::z(),
            )
        };
        let ((p, u), (r, v)) = (line(3), line(4));
        let w = p - r;
        let (b, d, e) = (u.dot(&v), u.dot(&w), v.dot(&w));
        let s = (b * e - d) / (1.0 - b * b);
        Point3::from(p + u * s)
    }

    #[test]
    fn generated_wrist_centre_is_where_the_frames_put_axes_4_5_6() {
        let mut rng = SplitMix64::new(7);
        for name in ["kr210", "puma560", "irb2400", "m20ia", "stanford"] {
            let robot = find(name).unwrap();
            for _ in 0..200 {
                let q: Vec<f64> = robot
                    .limits()
                    .iter()
                    .map(|l| l.map_or(0.0, |l| rng.uniform(l.lower, l.upper)))
                    .collect();
                let from_frames = axes_4_5_meet(robot.as_ref(), &q);
                let from_pose = robot.wrist_centre(&robot.forward(&q).unwrap()).unwrap();
                assert!((from_frames - from_pose).norm() < 1e-12, "{name} at {q:?}");
            }
        }
        assert!(find("ur5")
            .unwrap()
            .wrist_centre(&Isometry3::identity())
            .is_none());
    }

    #[test]
    fn branches_are_named_by_the_plan() {
        let kr210 = find("kr210").unwrap();
        let mut reference = [0.0; 6];
        reference[4] = 0.3;
        let branch = kr210.branch(&reference).unwrap().unwrap();
        assert_eq!(
            (branch.shoulder(), branch.elbow(), branch.wrist()),
            ("front", "up", "no-flip")
        );
        let flipped = kr210
            .branch(&[0.0, 0.0, 0.0, 0.0, -0.3, 0.0])
            .unwrap()
            .unwrap();
        assert_eq!(flipped.wrist(), "flip");
        // Every branch of one pose gets its own labels.
        let pose = kr210.forward(&[0.2, 0.1, -0.4, 0.3, 0.6, 0.2]).unwrap();
        let mut seen = std::collections::HashSet::new();
        for q in kr210.inverse_branches(&pose).unwrap() {
            let b = kr210.branch(&q).unwrap().unwrap();
            seen.insert((b.shoulder(), b.elbow(), b.wrist()));
        }
        assert_eq!(seen.len(), kr210.inverse_branches(&pose).unwrap().len());
        let ur5 = find("ur5").unwrap();
        let pose = ur5.forward(&[0.2, -1.1, 1.4, -0.3, 0.6, 0.2]).unwrap();
        let mut seen = std::collections::HashSet::new();
        for q in ur5.inverse_branches(&pose).unwrap() {
            let b = ur5.branch(&q).unwrap().unwrap();
            assert!(["left", "right"].contains(&b.shoulder()), "{b:?}");
            seen.insert((b.shoulder(), b.elbow(), b.wrist()));
        }
        assert_eq!(seen.len(), 8);
    }

    #[test]
    fn wrong_joint_vectors_are_errors() {
        let kr210 = find("kr210").unwrap();
        assert_eq!(
            kr210.forward(&[0.0; 5]),
            Err(RobotError::WrongJointCount {
                expected: 6,
                found: 5
            })
        );
        assert_eq!(
            kr210.frames(&[0.0, 0.0, f64::INFINITY, 0.0, 0.0, 0.0]),
            Err(RobotError::NonFiniteJoint { joint: 3 })
        );
        let pose = kr210.forward(&[0.0; 6]).unwrap();
        let mut out = [0.0; 6];
        assert!(kr210.inverse_nearest(&pose, &[0.0; 7], &mut out).is_err());
        assert!(kr210
            .inverse_nearest(&pose, &[0.0; 6], &mut out[..5])
            .is_err());
        assert!(find("iiwa14").unwrap().branch(&[0.0; 7]).unwrap().is_none());
    }
}
