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

mod builtin;
mod checks;
mod geometry;

use std::fmt;

use dh_runtime::nalgebra::{Isometry3, Point3};
use dh_runtime::{Chain, Description, IkError, JointCountMismatch, Limits};

use builtin::{Builtin, Texts};
pub use checks::{ForwardCheck, InverseCheck, WRIST_SINGULARITY};
use geometry::{branch_of, spherical_wrist, wrist_centre_in_tool};
pub use geometry::{joint_axes, Axis, Branch};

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

    #[test]
    fn generated_wrist_centre_is_where_the_frames_put_axes_4_5_6() {
        let mut rng = SplitMix64::new(7);
        for name in ["kr210", "puma560", "irb2400", "m20ia"] {
            let robot = find(name).unwrap();
            for _ in 0..200 {
                let q: Vec<f64> = robot
                    .limits()
                    .iter()
                    .map(|l| l.map_or(0.0, |l| rng.uniform(l.lower, l.upper)))
                    .collect();
                let from_frames = robot.wrist_centre_at(&q).unwrap().unwrap();
                let from_pose = robot.wrist_centre(&robot.forward(&q).unwrap()).unwrap();
                assert!((from_frames - from_pose).norm() < 1e-12, "{name} at {q:?}");
            }
        }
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
