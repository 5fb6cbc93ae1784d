//! [`Runtime`]: a robot described at run time (a YAML file, or a chain imported from a URDF),
//! adapted to [`Robot`]. There is no derive at run time, so forward kinematics comes from the numeric
//! [`Chain`] and inverse kinematics from the backend [`RuntimeIk`] names.

use std::path::Path;

use dh_runtime::ik::plan::ClosedForm;
use dh_runtime::nalgebra::{Isometry3, Point3};
use dh_runtime::urdf::{self, ImportOptions, Imported};
use dh_runtime::{
    check, Chain, Description, FixedChain, IkError, IkMode, InverseKinematics,
    InversePositionKinematics,
};

use super::builtin::{check_joints, nearest_arguments, to_array};
use super::{Backends, ForwardCheck, InverseCheck, Robot, RobotError, WRIST_SINGULARITY};

/// Which inverse kinematics answers for a robot described at run time: the one place the backend is
/// chosen.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum RuntimeIk {
    /// The closed-form plan of the description, built and interpreted at run time
    /// ([`dh_runtime::ik::plan::ClosedForm`]): the same plan and the same steps a derive would
    /// compile, verified by the numeric chain instead of generated forward kinematics.
    Closed,
    /// The numeric solver (damped least squares on the description's chain, see
    /// [`dh_runtime::numeric_ik`]): for `ik: numeric` files, and for `ik: closed` ones whose arm is in
    /// no closed-form family (the tool says so).
    Numeric,
}

impl RuntimeIk {
    /// What the tool prints about it.
    pub fn label(self) -> &'static str {
        match self {
            RuntimeIk::Closed => "closed form (the plan interpreted at run time)",
            RuntimeIk::Numeric => "numeric solver (runtime description)",
        }
    }
}

/// The backend of `description` and, for the closed form, its plan: `ik: closed` (the default) with
/// six joints in a family of the plan gets the closed form; every other description the numeric
/// solver, with the reason when the file asked for the closed form.
fn choose(description: &Description) -> (Option<Box<ClosedForm>>, Option<String>) {
    if description.ik != IkMode::Closed {
        return (None, None);
    }
    match ClosedForm::new(description) {
        Ok(closed) => (Some(Box::new(closed)), None),
        Err(refusal) => (None, Some(refusal.to_string())),
    }
}

/// The most joints a description given at run time may have (the adapter is instantiated per joint
/// count).
pub const MAX_RUNTIME_JOINTS: usize = 12;

/// Where a runtime description came from.
enum Origin {
    Yaml,
    Urdf(Box<Imported>),
}

/// An `N`-joint robot described at run time.
struct Runtime<const N: usize> {
    name: String,
    chain: FixedChain<N>,
    /// The closed form, when [`RuntimeIk::Closed`] answers (then `N` is 6).
    closed: Option<Box<ClosedForm>>,
    /// Why the file's `ik: closed` fell back to the numeric solver, if it did.
    fallback: Option<String>,
    origin: Origin,
}

impl<const N: usize> Runtime<N> {
    fn ik(&self) -> RuntimeIk {
        if self.closed.is_some() {
            RuntimeIk::Closed
        } else {
            RuntimeIk::Numeric
        }
    }
}

/// `q` as six joint values (the closed form is for six-joint arms; `N` is 6 whenever it answers).
fn six(q: &[f64]) -> Result<[f64; 6], RobotError> {
    to_array::<6>(q)
}

/// The robot described by the file at `path`: a YAML description, or (for `.urdf`, `.xml`) the
/// chain of a URDF from `base` to `tip` (defaults: the root link and the only leaf).
pub fn from_file(
    path: &Path,
    base: Option<&str>,
    tip: Option<&str>,
) -> Result<Box<dyn Robot>, RobotError> {
    let is_urdf = path
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("urdf") || e.eq_ignore_ascii_case("xml"));
    let name = path.file_name().map_or_else(
        || path.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    );
    let (description, origin) = if is_urdf {
        let options = ImportOptions {
            base: base.map(str::to_string),
            tip: tip.map(str::to_string),
            ..ImportOptions::default()
        };
        let imported = urdf::import_file(path, &options).map_err(RobotError::Description)?;
        (
            imported.description.clone(),
            Origin::Urdf(Box::new(imported)),
        )
    } else {
        if base.is_some() || tip.is_some() {
            return Err(RobotError::Usage(
                "--base and --tip name links of a URDF; a YAML description has none".into(),
            ));
        }
        let description = Description::from_file(path).map_err(RobotError::Description)?;
        (description, Origin::Yaml)
    };
    build(name, description, origin)
}

macro_rules! by_joint_count {
    ($n:expr, $make:ident, $($count:literal)*) => {
        match $n {
            $($count => Some($make::<$count> as Make),)*
            _ => None,
        }
    };
}

/// The adapter's constructor for one joint count.
type Make = fn(String, Description, Origin) -> Result<Box<dyn Robot>, RobotError>;

fn build(
    name: String,
    description: Description,
    origin: Origin,
) -> Result<Box<dyn Robot>, RobotError> {
    fn make<const N: usize>(
        name: String,
        description: Description,
        origin: Origin,
    ) -> Result<Box<dyn Robot>, RobotError> {
        let (closed, fallback) = choose(&description);
        Ok(Box::new(Runtime::<N> {
            name,
            chain: FixedChain::<N>::from_description(&description)?,
            closed,
            fallback,
            origin,
        }))
    }
    let dof = description.dof();
    let make = by_joint_count!(dof, make, 1 2 3 4 5 6 7 8 9 10 11 12).ok_or_else(|| {
        RobotError::Usage(format!(
            "`{name}` has {dof} joints; a description given at run time may have at most \
             {MAX_RUNTIME_JOINTS} (derive it with `#[dh(file = ...)]` for more)"
        ))
    })?;
    make(name, description, origin)
}

impl<const N: usize> Robot for Runtime<N> {
    fn name(&self) -> &str {
        &self.name
    }

    fn description(&self) -> &Description {
        self.chain.chain().description()
    }

    fn chain(&self) -> &Chain {
        self.chain.chain()
    }

    fn backends(&self) -> Backends {
        Backends {
            forward: "numeric chain (runtime description)",
            inverse: self.ik().label(),
            reference: match self.origin {
                Origin::Yaml => "the same numeric chain (no generated code at run time)",
                Origin::Urdf(_) => "the URDF chain",
            },
        }
    }

    fn velocity(&self, q: &[f64], tool: bool) -> Result<super::Velocity, RobotError> {
        Ok(super::Velocity::of(&self.chain, &to_array::<N>(q)?, tool))
    }

    fn forward(&self, q: &[f64]) -> Result<Isometry3<f64>, RobotError> {
        Ok(dh_runtime::ForwardKinematics::forward(
            &self.chain,
            &to_array::<N>(q)?,
        ))
    }

    fn frames(&self, q: &[f64]) -> Result<Vec<Isometry3<f64>>, RobotError> {
        check_joints(q, N)?;
        Ok(self.chain.chain().frames(q)?)
    }

    fn inverse(&self, pose: &Isometry3<f64>) -> Result<Vec<Vec<f64>>, RobotError> {
        Ok(match &self.closed {
            Some(closed) => closed.inverse(pose)?.iter().map(|q| q.to_vec()).collect(),
            None => self
                .chain
                .inverse(pose)?
                .iter()
                .map(|q| q.to_vec())
                .collect(),
        })
    }

    fn inverse_branches(&self, pose: &Isometry3<f64>) -> Result<Vec<Vec<f64>>, RobotError> {
        Ok(match &self.closed {
            Some(closed) => closed
                .inverse_branches(pose)?
                .iter()
                .map(|q| q.to_vec())
                .collect(),
            None => self
                .chain
                .inverse_branches(pose)?
                .iter()
                .map(|q| q.to_vec())
                .collect(),
        })
    }

    fn plan(&self) -> Option<&dh_runtime::ik::Plan> {
        self.closed.as_deref().map(ClosedForm::plan)
    }

    fn most_solutions(&self) -> usize {
        match &self.closed {
            Some(closed) => closed.most_solutions(),
            None => dh_runtime::numeric_ik::NUMERIC_CAPACITY,
        }
    }

    fn ik_fallback(&self) -> Option<&str> {
        self.fallback.as_deref()
    }

    fn inverse_nearest(
        &self,
        pose: &Isometry3<f64>,
        current: &[f64],
        out: &mut [f64],
    ) -> Result<(), RobotError> {
        let current = nearest_arguments::<N>(current, out)?;
        match &self.closed {
            Some(closed) => out.copy_from_slice(&closed.inverse_nearest(pose, &six(&current)?)?),
            None => out.copy_from_slice(&self.chain.inverse_nearest(pose, &current)?),
        }
        Ok(())
    }

    fn inverse_position_nearest(
        &self,
        position: &Point3<f64>,
        current: &[f64],
        out: &mut [f64],
    ) -> Result<(), RobotError> {
        let current = nearest_arguments::<N>(current, out)?;
        match &self.closed {
            Some(closed) => {
                out.copy_from_slice(&closed.inverse_position_nearest(position, &six(&current)?)?)
            }
            None => {
                return Err(RobotError::Ik(IkError::NotSupported {
                    reason: "the position-only inverse kinematics with the wrist held is closed \
                             form only; this description is answered by the numeric solver"
                        .into(),
                }))
            }
        }
        Ok(())
    }

    fn symbolic_text(&self) -> Option<&str> {
        None
    }

    fn symbolic_latex(&self) -> Option<&str> {
        None
    }

    fn generated_source(&self) -> Option<&str> {
        None
    }

    fn check_forward(&self, samples: usize, seed: u64) -> Result<ForwardCheck, RobotError> {
        match &self.origin {
            Origin::Urdf(imported) => {
                let c = imported.check(samples, seed);
                Ok(ForwardCheck {
                    samples: c.samples,
                    worst_position: c.worst_position,
                    worst_orientation: c.worst_orientation,
                    worst_q: check::JointVector::new(&c.worst_q),
                })
            }
            Origin::Yaml => check::forward::<N, _>(&self.chain, self.chain.chain(), samples, seed)
                .map_err(RobotError::from),
        }
    }

    fn check_inverse(&self, samples: usize, seed: u64) -> Result<InverseCheck, RobotError> {
        match &self.closed {
            // The closed form is exact at the wrist singularity: nothing is skipped.
            Some(closed) => {
                check::inverse::<6, _>(closed.as_ref(), self.chain.chain(), samples, seed, |_| true)
                    .map_err(RobotError::from)
            }
            None => {
                let keep = |q: &[f64; N]| N != 6 || q[4].sin().abs() >= WRIST_SINGULARITY;
                check::inverse::<N, _>(&self.chain, self.chain.chain(), samples, seed, keep)
                    .map_err(RobotError::from)
            }
        }
    }
}
