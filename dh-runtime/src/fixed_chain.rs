//! [`FixedChain`]: a [`Chain`] whose joint count is checked once, so that it can take `[f64; N]` and
//! implement [`ForwardKinematics`] and [`InverseKinematics`] (numerically).

use nalgebra::{Isometry3, SMatrix, Vector6};

use crate::traits::Jacobian;

use crate::chain::JointCountMismatch;
use crate::numeric_ik::{self, NumericIkOptions};
use crate::{Chain, Description, ForwardKinematics, IkError, InverseKinematics, Solutions};

/// A [`Chain`] of exactly `N` joints, with the options of its numeric inverse kinematics.
///
/// ```
/// use dh_runtime::{Chain, Convention, Description, FixedChain, ForwardKinematics, Free, IkMode, Joint, JointKind};
/// let joint = Joint {
///     name: "slide".into(), kind: JointKind::Prismatic,
///     alpha: 0.0, a: 0.0, d: 0.0, theta: 0.0, sign: 1.0, limits: None, velocity: None,
/// };
/// let description = Description {
///     name: "one slide".into(), convention: Convention::Modified, ik: IkMode::Numeric, free: Free::Auto,
///     joints: vec![joint].into(), base: (&[][..]).into(), tool: (&[][..]).into(),
/// };
/// let slide = FixedChain::<1>::from_description(&description).unwrap();
/// assert_eq!(slide.forward(&[0.25]).translation.vector.z, 0.25);
/// assert!(FixedChain::<2>::from_description(&description).is_err());
/// ```
#[derive(Debug, Clone)]
pub struct FixedChain<const N: usize> {
    chain: Chain,
    options: NumericIkOptions,
}

impl<const N: usize> FixedChain<N> {
    /// Wraps `chain`; fails unless it has exactly `N` joints.
    pub fn new(chain: Chain) -> Result<Self, JointCountMismatch> {
        if chain.dof() != N {
            return Err(JointCountMismatch {
                expected: chain.dof(),
                found: N,
            });
        }
        Ok(FixedChain {
            chain,
            options: NumericIkOptions::DEFAULT,
        })
    }

    /// The chain of `description`; fails unless it has exactly `N` joints.
    pub fn from_description(description: &Description) -> Result<Self, JointCountMismatch> {
        Self::new(Chain::new(description))
    }

    /// The same chain with other numeric IK options.
    pub fn with_options(mut self, options: NumericIkOptions) -> Self {
        self.options = options;
        self
    }

    /// The options of the numeric inverse kinematics.
    pub fn options(&self) -> &NumericIkOptions {
        &self.options
    }

    /// The underlying chain.
    pub fn chain(&self) -> &Chain {
        &self.chain
    }

    /// The geometric Jacobian at `q` (see [`Chain::jacobian`]), on the stack.
    pub fn jacobian(&self, q: &[f64; N]) -> SMatrix<f64, 6, N> {
        self.forward_with_jacobian(q).1
    }
}

impl<const N: usize> Jacobian<N> for FixedChain<N> {
    fn jacobian(&self, q: &[f64; N]) -> SMatrix<f64, 6, N> {
        FixedChain::jacobian(self, q)
    }

    fn jacobian_tool(&self, q: &[f64; N]) -> SMatrix<f64, 6, N> {
        let (pose, base) = self.forward_with_jacobian(q);
        to_tool_frame(&pose, &base)
    }

    /// The tool pose is the Jacobian pass's own product of the link transforms, the same product
    /// [`forward`](ForwardKinematics::forward) takes.
    fn forward_with_jacobian(&self, q: &[f64; N]) -> (Isometry3<f64>, SMatrix<f64, 6, N>) {
        let mut columns = [Vector6::zeros(); N];
        let pose = self.chain.jacobian_columns_unchecked(q, &mut columns);
        (pose, SMatrix::from_fn(|row, col| columns[col][row]))
    }
}

/// `base` (a base-frame Jacobian at `pose`) in the tool frame: each half of each column rotated by
/// the transpose of the pose's rotation.
pub(crate) fn to_tool_frame<const N: usize>(
    pose: &Isometry3<f64>,
    base: &SMatrix<f64, 6, N>,
) -> SMatrix<f64, 6, N> {
    let inverse = pose.rotation.inverse();
    let mut tool = *base;
    for mut column in tool.column_iter_mut() {
        let linear = inverse * column.fixed_rows::<3>(0).into_owned();
        let angular = inverse * column.fixed_rows::<3>(3).into_owned();
        column.fixed_rows_mut::<3>(0).copy_from(&linear);
        column.fixed_rows_mut::<3>(3).copy_from(&angular);
    }
    tool
}

impl<const N: usize> ForwardKinematics<N> for FixedChain<N> {
    fn forward(&self, q: &[f64; N]) -> Isometry3<f64> {
        self.chain.end_pose_unchecked(q)
    }
}

impl<const N: usize> InverseKinematics<N> for FixedChain<N> {
    /// Up to [`NUMERIC_CAPACITY`](numeric_ik::NUMERIC_CAPACITY) distinct solutions.
    type Solutions = Solutions<N, { numeric_ik::NUMERIC_CAPACITY }>;
    type Branches = Self::Solutions;

    /// The distinct solutions reached from deterministic seeds (see [`numeric_ik::inverse`]).
    fn inverse(&self, pose: &Isometry3<f64>) -> Result<Self::Solutions, IkError> {
        numeric_ik::inverse(&self.chain, pose, &self.options)
    }

    /// The same as [`inverse`](Self::inverse): the numeric solver knows no branches, and reports
    /// joints without limits in [−π, π] already.
    fn inverse_branches(&self, pose: &Isometry3<f64>) -> Result<Self::Branches, IkError> {
        numeric_ik::inverse(&self.chain, pose, &self.options)
    }

    /// The solution the solver reaches from `current` (see [`numeric_ik::inverse_nearest`]).
    fn inverse_nearest(
        &self,
        pose: &Isometry3<f64>,
        current: &[f64; N],
    ) -> Result<[f64; N], IkError> {
        numeric_ik::inverse_nearest(&self.chain, pose, current, &self.options)
    }
}
