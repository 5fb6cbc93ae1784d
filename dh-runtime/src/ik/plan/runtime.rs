//! [`ClosedForm`]: a plan built at run time with the numeric chain for its verification — the
//! closed-form inverse kinematics of a description loaded at run time (the `dh` tool's
//! `--file`), and the interpreter that tests and the macro's self-check hold generated code against.

use alloc::borrow::Cow;
use alloc::string::ToString;
use alloc::vec::Vec;

use nalgebra::{Isometry3, Point3};

use super::{most_solutions, Mode, NotClosedForm, Plan, MAX_SOLUTIONS};
use crate::{
    Chain, Description, FixedChain, ForwardKinematics, IkError, InverseKinematics,
    InversePositionKinematics, Solutions,
};

/// A description's closed-form inverse kinematics, interpreted at run time.
///
/// ```
/// use dh_runtime::ik::plan::ClosedForm;
/// use dh_runtime::{Description, ForwardKinematics, InverseKinematics};
/// let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/kr210.yaml");
/// let kr210 = ClosedForm::new(&Description::from_file(path)?)?;
/// let q = [0.1, 0.2, -0.3, 0.4, 0.5, 0.6];
/// let solutions = kr210.inverse(&kr210.forward(&q))?;
/// assert!(solutions.iter().any(|s| s.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-9)));
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
#[derive(Debug, Clone)]
pub struct ClosedForm {
    plan: Plan,
    chain: FixedChain<6>,
    names: Vec<Cow<'static, str>>,
    most: usize,
}

impl ClosedForm {
    /// Builds the plan of `description` (see [`Plan::build`]).
    pub fn new(description: &Description) -> Result<Self, NotClosedForm> {
        let plan = Plan::build(description)?;
        let chain =
            FixedChain::new(Chain::new(description)).map_err(|_| NotClosedForm::NotSixJoints {
                found: description.dof(),
            })?;
        Ok(ClosedForm {
            most: most_solutions(&plan),
            plan,
            chain,
            names: description
                .joints
                .iter()
                .map(|j| Cow::Owned(j.name.to_string()))
                .collect(),
        })
    }

    /// The plan.
    pub fn plan(&self) -> &Plan {
        &self.plan
    }

    /// The most solutions one pose can have within the limits.
    pub fn most_solutions(&self) -> usize {
        self.most
    }

    /// Every solution (or one per branch) of `pose` into `out`; `seed` supplies the joints kept at
    /// singularities.
    pub fn solve(
        &self,
        pose: &Isometry3<f64>,
        seed: &[f64; 6],
        mode: Mode,
        out: &mut Solutions<6, MAX_SOLUTIONS>,
    ) -> Result<(), IkError> {
        out.clear();
        let chain = &self.chain;
        self.plan.solve_into(
            pose,
            seed,
            mode,
            out,
            |_, q: &[f64; 6]| {
                let pose = chain.forward(q);
                (
                    pose.rotation.to_rotation_matrix().into_inner(),
                    pose.translation.vector,
                )
            },
            |j| self.names[j].clone(),
        )
    }

    /// Every solution of joints 1–3 placing the tool point at `position` with joints 4–6 held at
    /// `wrist` into `out` (see [`Plan::solve_position_into`]); `seed` supplies joints 1–3 where a
    /// singular position leaves them free.
    pub fn solve_position(
        &self,
        position: &Point3<f64>,
        wrist: &[f64; 3],
        seed: &[f64; 3],
        out: &mut Solutions<6, MAX_SOLUTIONS>,
    ) -> Result<(), IkError> {
        out.clear();
        let chain = &self.chain;
        self.plan.solve_position_into(
            position,
            wrist,
            seed,
            out,
            |q: &[f64; 6]| chain.forward(q).translation.vector,
            |j| self.names[j].clone(),
        )
    }
}

impl InversePositionKinematics for ClosedForm {
    type PositionSolutions = Solutions<6, MAX_SOLUTIONS>;

    fn inverse_position_with_wrist(
        &self,
        position: &Point3<f64>,
        wrist: &[f64; 3],
    ) -> Result<Self::PositionSolutions, IkError> {
        let mut out = Solutions::new();
        self.solve_position(position, wrist, &[0.0; 3], &mut out)?;
        Ok(out)
    }

    fn inverse_position_nearest(
        &self,
        position: &Point3<f64>,
        current: &[f64; 6],
    ) -> Result<[f64; 6], IkError> {
        let [q1, q2, q3, q4, q5, q6] = *current;
        let mut out = Solutions::new();
        self.solve_position(position, &[q4, q5, q6], &[q1, q2, q3], &mut out)?;
        out.nearest(current, &[1.0; 6])
            .ok_or(IkError::Unreachable { distance: 0.0 })
    }
}

impl ForwardKinematics<6> for ClosedForm {
    fn forward(&self, q: &[f64; 6]) -> Isometry3<f64> {
        self.chain.forward(q)
    }
}

impl InverseKinematics<6> for ClosedForm {
    type Solutions = Solutions<6, MAX_SOLUTIONS>;
    type Branches = Solutions<6, MAX_SOLUTIONS>;

    fn inverse(&self, pose: &Isometry3<f64>) -> Result<Self::Solutions, IkError> {
        let mut out = Solutions::new();
        self.solve(pose, &[0.0; 6], Mode::Every, &mut out)?;
        Ok(out)
    }

    fn inverse_branches(&self, pose: &Isometry3<f64>) -> Result<Self::Branches, IkError> {
        let mut out = Solutions::new();
        self.solve(pose, &[0.0; 6], Mode::Branches, &mut out)?;
        Ok(out)
    }

    fn inverse_nearest(
        &self,
        pose: &Isometry3<f64>,
        current: &[f64; 6],
    ) -> Result<[f64; 6], IkError> {
        if !current.iter().all(|x| x.is_finite()) {
            return Err(IkError::InvalidJoints {
                reason: "`current` has a non-finite value".into(),
            });
        }
        let mut out = Solutions::new();
        self.solve(pose, current, Mode::Every, &mut out)?;
        out.nearest(current, &[1.0; 6])
            .ok_or(IkError::Unreachable { distance: 0.0 })
    }
}
