//! [`Builtin`]: a generated `N`-joint robot adapted to [`Robot`].

use dh_runtime::ik::Plan;
use dh_runtime::nalgebra::{Isometry3, Point3};
use dh_runtime::{
    check, Chain, Description, IkError, IkMode, InverseKinematics, Jacobian, JointCountMismatch,
};

use super::{
    Backends, ForwardCheck, InverseCheck, Redundancy, Robot, RobotError, Velocity,
    WRIST_SINGULARITY,
};

/// Checks that `q` has `dof` finite values.
pub(super) fn check_joints(q: &[f64], dof: usize) -> Result<(), RobotError> {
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

/// `q` as an array, once [`check_joints`] accepts it.
pub(super) fn to_array<const N: usize>(q: &[f64]) -> Result<[f64; N], RobotError> {
    check_joints(q, N)?;
    let mut array = [0.0; N];
    array.copy_from_slice(q);
    Ok(array)
}

/// The arguments of [`Robot::inverse_nearest`] checked: `current` as an array and `out` of the
/// same length.
pub(super) fn nearest_arguments<const N: usize>(
    current: &[f64],
    out: &[f64],
) -> Result<[f64; N], RobotError> {
    let current = to_array::<N>(current)?;
    if out.len() != N {
        return Err(RobotError::WrongJointCount {
            expected: N,
            found: out.len(),
        });
    }
    Ok(current)
}

/// The texts a generated robot carries.
#[derive(Debug, Clone, Copy)]
pub(super) struct Texts {
    pub(super) symbolic_text: &'static str,
    pub(super) symbolic_latex: &'static str,
    pub(super) symbolic_jacobian_text: &'static str,
    pub(super) symbolic_jacobian_latex: &'static str,
    pub(super) generated_source: &'static str,
}

/// A generated robot's position-only inverse kinematics with the wrist held (nearest to `current`).
pub(super) type PositionNearest = fn(&Point3<f64>, &[f64; 6]) -> Result<[f64; 6], IkError>;

/// Round trips of a 7-joint arm whose six non-held joints have a Jacobian with a smallest singular
/// value below this are skipped by `check_inverse` (at the stretched elbow or a wrist singularity
/// the source is recovered only to about the square root of the rounding).
pub(super) const SIX_JOINTS_SINGULAR: f64 = 1e-4;

/// Whether the six joints other than `held` are away from their singularities at `q`
/// ([`SIX_JOINTS_SINGULAR`]).
pub(super) fn six_joints_regular(robot: &impl Jacobian<7>, held: usize, q: &[f64; 7]) -> bool {
    let jacobian = robot.jacobian(q);
    let six = dh_runtime::nalgebra::Matrix6::from_fn(|r, c| {
        jacobian[(r, if c < held { c } else { c + 1 })]
    });
    six.singular_values().min() >= SIX_JOINTS_SINGULAR
}

/// Whether an S-R-S arm with the arm angle free is away from its singularities at `q`: its
/// Jacobian's smallest singular value (the stretched elbow) and the volumes spanned by the
/// shoulder's and the wrist's axes (axes 1 and 3, or 5 and 7, in line) are at least
/// [`SIX_JOINTS_SINGULAR`]; there the source is recovered only to about the square root of the
/// rounding, or a joint is left to the seed.
pub(super) fn arm_regular(robot: &impl Jacobian<7>, q: &[f64; 7]) -> bool {
    let jacobian = robot.jacobian(q);
    let axis = |j: usize| {
        dh_runtime::nalgebra::Vector3::new(jacobian[(3, j)], jacobian[(4, j)], jacobian[(5, j)])
    };
    let spanned = |a: usize| axis(a).dot(&axis(a + 1).cross(&axis(a + 2))).abs();
    let square = jacobian * jacobian.transpose();
    spanned(0) >= SIX_JOINTS_SINGULAR
        && spanned(4) >= SIX_JOINTS_SINGULAR
        && square.symmetric_eigenvalues().min() >= SIX_JOINTS_SINGULAR * SIX_JOINTS_SINGULAR
}

/// A generated 7-joint robot's `inverse_at`, its solutions as vectors.
pub(super) type InverseAt = fn(&Isometry3<f64>, f64) -> Result<Vec<Vec<f64>>, IkError>;

/// A generated 7-joint closed-form robot's free parameter and what uses it.
pub(super) struct RedundantFns {
    pub(super) redundancy: Redundancy,
    /// `RedundantInverseKinematics::inverse_at`.
    pub(super) at: InverseAt,
    /// `RedundantInverseKinematics::free_of`.
    pub(super) free_of: fn(&[f64; 7]) -> f64,
    /// `check::inverse_redundant` on the robot.
    pub(super) check: fn(&Chain, usize, u64) -> Result<InverseCheck, JointCountMismatch>,
}

/// An `N`-joint robot `K` with inverse kinematics, adapted to [`Robot`].
pub(super) struct Builtin<const N: usize, K> {
    pub(super) name: &'static str,
    pub(super) chain: Chain,
    pub(super) kinematics: K,
    pub(super) frames: fn(&[f64; N]) -> Vec<Isometry3<f64>>,
    pub(super) plan: Option<Plan>,
    pub(super) most_solutions: usize,
    /// `InversePositionKinematics::inverse_position_nearest` of a closed-form robot.
    pub(super) position_nearest: Option<PositionNearest>,
    /// The free parameter of a 7-joint closed form.
    pub(super) redundant: Option<RedundantFns>,
    pub(super) texts: Texts,
}

impl<const N: usize, K: InverseKinematics<N> + Jacobian<N> + Send + Sync> Robot for Builtin<N, K> {
    fn symbolic_jacobian(&self) -> Option<(&str, &str)> {
        Some((
            self.texts.symbolic_jacobian_text,
            self.texts.symbolic_jacobian_latex,
        ))
    }

    fn velocity(&self, q: &[f64], tool: bool) -> Result<Velocity, RobotError> {
        Ok(Velocity::of(&self.kinematics, &to_array::<N>(q)?, tool))
    }

    fn name(&self) -> &str {
        self.name
    }

    fn backends(&self) -> Backends {
        Backends {
            forward: "generated forward kinematics",
            inverse: match self.chain.description().ik {
                IkMode::Closed => "closed form (generated)",
                IkMode::Numeric => "numeric solver (generated)",
                IkMode::None => "none",
            },
            reference: "the numeric chain",
        }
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

    fn inverse_branches(&self, pose: &Isometry3<f64>) -> Result<Vec<Vec<f64>>, RobotError> {
        let solutions = self.kinematics.inverse_branches(pose)?;
        Ok(solutions.iter().map(|q| q.to_vec()).collect())
    }

    fn plan(&self) -> Option<&Plan> {
        self.plan.as_ref()
    }

    fn most_solutions(&self) -> usize {
        self.most_solutions
    }

    fn inverse_nearest(
        &self,
        pose: &Isometry3<f64>,
        current: &[f64],
        out: &mut [f64],
    ) -> Result<(), RobotError> {
        let current = nearest_arguments::<N>(current, out)?;
        out.copy_from_slice(&self.kinematics.inverse_nearest(pose, &current)?);
        Ok(())
    }

    fn inverse_position_nearest(
        &self,
        position: &Point3<f64>,
        current: &[f64],
        out: &mut [f64],
    ) -> Result<(), RobotError> {
        let current = nearest_arguments::<N>(current, out)?;
        let Some(solve) = self.position_nearest else {
            return Err(RobotError::Ik(IkError::NotSupported {
                reason: "the position-only inverse kinematics with the wrist held is closed form \
                         only; this robot's inverse kinematics is numeric"
                    .into(),
            }));
        };
        out.copy_from_slice(&solve(position, &to_array::<6>(&current)?)?);
        Ok(())
    }

    fn symbolic_text(&self) -> Option<&str> {
        Some(self.texts.symbolic_text)
    }

    fn symbolic_latex(&self) -> Option<&str> {
        Some(self.texts.symbolic_latex)
    }

    fn generated_source(&self) -> Option<&str> {
        Some(self.texts.generated_source)
    }

    fn check_forward(&self, samples: usize, seed: u64) -> Result<ForwardCheck, RobotError> {
        check::forward::<N, _>(&self.kinematics, &self.chain, samples, seed)
            .map_err(RobotError::from)
    }

    fn redundancy(&self) -> Option<Redundancy> {
        self.redundant.as_ref().map(|r| r.redundancy)
    }

    fn free_of(&self, q: &[f64]) -> Option<f64> {
        let redundant = self.redundant.as_ref()?;
        let q: &[f64; 7] = q.try_into().ok()?;
        Some((redundant.free_of)(q))
    }

    fn inverse_at(&self, pose: &Isometry3<f64>, free: f64) -> Result<Vec<Vec<f64>>, RobotError> {
        match &self.redundant {
            Some(redundant) => Ok((redundant.at)(pose, free)?),
            None => Err(RobotError::Ik(IkError::NotSupported {
                reason: "a free parameter belongs to a 7-joint arm with closed-form inverse \
                         kinematics"
                    .into(),
            })),
        }
    }

    fn check_inverse(&self, samples: usize, seed: u64) -> Result<InverseCheck, RobotError> {
        if let Some(redundant) = &self.redundant {
            return (redundant.check)(&self.chain, samples, seed).map_err(RobotError::from);
        }
        let keep = |q: &[f64; N]| N != 6 || q[4].sin().abs() >= WRIST_SINGULARITY;
        check::inverse::<N, _>(&self.kinematics, &self.chain, samples, seed, keep)
            .map_err(RobotError::from)
    }
}
