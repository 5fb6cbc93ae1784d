//! The robot description model: what a YAML file says, after validation.
//!
//! Every field is `Cow<'static, _>` so that the same type serves a description loaded at run time
//! and the `const` table that generated code embeds.

use alloc::borrow::Cow;
use core::f64::consts::PI;

/// Which Denavit–Hartenberg convention the table is written in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Convention {
    /// Craig's modified convention (the write-up's): row i holds α_{i−1}, a_{i−1}, d_i, θ_i and the
    /// link transform is RotX(α_{i−1})·TransX(a_{i−1})·RotZ(θ_i)·TransZ(d_i).
    #[default]
    Modified,
    /// The classic (Paul) convention: RotZ(θ_i)·TransZ(d_i)·TransX(a_i)·RotX(α_i).
    Standard,
}

/// How inverse kinematics is provided for a robot.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum IkMode {
    /// Closed form, derived at compile time (the default).
    #[default]
    Closed,
    /// The runtime's numeric solver, seeded by the current joints.
    Numeric,
    /// No inverse kinematics.
    None,
}

/// Which parameter a 7-joint arm's closed-form inverse kinematics leaves free (the YAML's
/// `free:`): the one-parameter family of solutions of a pose is indexed by it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Free {
    /// Not written: the compiler picks a joint whose locking leaves a solvable 6-joint chain (the
    /// last joint, else the first) and the rustdoc and `dh show` say which.
    #[default]
    Auto,
    /// This joint (0-based index) is held at the parameter's value.
    Joint(usize),
    /// `free: arm_angle`: the arm angle of an S-R-S arm (shoulder axes 1–3 meeting in a point,
    /// wrist axes 5–7 meeting in a point): the rotation of the elbow about the shoulder–wrist
    /// line, from the arm plane of the solution with joint 3 at 0 (see
    /// [`ArmAngle`](crate::ik::plan::ArmAngle)).
    ArmAngle,
}

/// Whether a joint turns (its variable is in θ) or slides (its variable is in d).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JointKind {
    /// The variable is an angle in θ (radians).
    Revolute,
    /// The variable is a length in d (metres).
    Prismatic,
}

/// Joint limits, `lower < upper`, in radians or metres.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limits {
    /// Lowest allowed value.
    pub lower: f64,
    /// Highest allowed value.
    pub upper: f64,
}

impl Limits {
    /// Whether `value` lies within the limits, allowing `tolerance` beyond either end.
    pub fn contains(&self, value: f64, tolerance: f64) -> bool {
        value >= self.lower - tolerance && value <= self.upper + tolerance
    }
}

/// One row of the DH table.
///
/// The joint variable q enters as `sign * q + offset`: in θ for a revolute joint (then `d` is fixed),
/// in d for a prismatic one (then `theta` is fixed). In the modified convention `alpha` and `a` are
/// α_{i−1} and a_{i−1}; in the standard one α_i and a_i.
#[derive(Debug, Clone, PartialEq)]
pub struct Joint {
    /// The joint's name (defaults to `joint_<i>`).
    pub name: Cow<'static, str>,
    /// Revolute or prismatic.
    pub kind: JointKind,
    /// Link twist, radians.
    pub alpha: f64,
    /// Link length, metres.
    pub a: f64,
    /// Link offset: the fixed d of a revolute joint, or the constant added to `sign * q` of a prismatic one.
    pub d: f64,
    /// Joint angle: the constant added to `sign * q` of a revolute joint, or the fixed θ of a prismatic one.
    pub theta: f64,
    /// The coefficient of q: `1.0` or `-1.0`.
    pub sign: f64,
    /// Position limits, if given.
    pub limits: Option<Limits>,
    /// Velocity limit (rad/s or m/s), if given.
    pub velocity: Option<f64>,
}

impl Joint {
    /// A revolute row `theta = q + theta`, named `name`, without limits or velocity.
    ///
    /// ```
    /// use dh_runtime::{Joint, JointKind, Limits};
    /// let j = Joint::revolute("joint_2", -core::f64::consts::FRAC_PI_2, 0.35, 0.0, 0.0)
    ///     .with_limits(-0.5, 1.5);
    /// assert_eq!(j.kind, JointKind::Revolute);
    /// assert_eq!(j.limits, Some(Limits { lower: -0.5, upper: 1.5 }));
    /// ```
    pub const fn revolute(name: &'static str, alpha: f64, a: f64, d: f64, theta: f64) -> Joint {
        Joint {
            name: Cow::Borrowed(name),
            kind: JointKind::Revolute,
            alpha,
            a,
            d,
            theta,
            sign: 1.0,
            limits: None,
            velocity: None,
        }
    }

    /// This joint with limits `[lower, upper]`.
    pub const fn with_limits(mut self, lower: f64, upper: f64) -> Joint {
        self.limits = Some(Limits { lower, upper });
        self
    }

    /// Where a revolute joint without limits takes its values when they are drawn at random:
    /// [−π, π] radians.
    pub const UNLIMITED_REVOLUTE_RANGE: (f64, f64) = (-PI, PI);

    /// Where a prismatic joint without limits takes its values when they are drawn at random:
    /// [0, 1] metres.
    pub const UNLIMITED_PRISMATIC_RANGE: (f64, f64) = (0.0, 1.0);

    /// The interval this joint's values are drawn from where they are chosen at random: its
    /// limits, or [`Joint::UNLIMITED_REVOLUTE_RANGE`] / [`Joint::UNLIMITED_PRISMATIC_RANGE`] when it
    /// has none. The checks ([`check`](crate::check)), the seeds of the numeric solver and the
    /// macro's self-check all sample here.
    ///
    /// ```
    /// use dh_runtime::Joint;
    /// let free = Joint::revolute("joint_1", 0.0, 0.0, 0.75, 0.0);
    /// assert_eq!(free.sample_range(), Joint::UNLIMITED_REVOLUTE_RANGE);
    /// assert_eq!(free.with_limits(-1.0, 2.0).sample_range(), (-1.0, 2.0));
    /// ```
    pub fn sample_range(&self) -> (f64, f64) {
        match (self.limits, self.kind) {
            (Some(limits), _) => (limits.lower, limits.upper),
            (None, JointKind::Revolute) => Self::UNLIMITED_REVOLUTE_RANGE,
            (None, JointKind::Prismatic) => Self::UNLIMITED_PRISMATIC_RANGE,
        }
    }

    /// The DH parameters `(alpha, a, d, theta)` of this row at joint value `q`.
    pub fn parameters(&self, q: f64) -> (f64, f64, f64, f64) {
        match self.kind {
            JointKind::Revolute => (self.alpha, self.a, self.d, self.sign * q + self.theta),
            JointKind::Prismatic => (self.alpha, self.a, self.sign * q + self.d, self.theta),
        }
    }
}

/// An elementary fixed transform of a `base:` or `tool:` list.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Elementary {
    /// Translation along x, metres.
    Tx(f64),
    /// Translation along y, metres.
    Ty(f64),
    /// Translation along z, metres.
    Tz(f64),
    /// Rotation about x, radians.
    Rx(f64),
    /// Rotation about y, radians.
    Ry(f64),
    /// Rotation about z, radians.
    Rz(f64),
}

/// A validated robot description.
#[derive(Debug, Clone, PartialEq)]
pub struct Description {
    /// Human-readable name (`KUKA KR210`).
    pub name: Cow<'static, str>,
    /// DH convention of the table.
    pub convention: Convention,
    /// Which inverse kinematics to provide.
    pub ik: IkMode,
    /// What a 7-joint arm's closed form leaves free (ignored otherwise).
    pub free: Free,
    /// The DH rows, base to tip; never empty.
    pub joints: Cow<'static, [Joint]>,
    /// Fixed transforms before the first joint, applied left to right.
    pub base: Cow<'static, [Elementary]>,
    /// Fixed transforms after the last joint, applied left to right.
    pub tool: Cow<'static, [Elementary]>,
}

impl Description {
    /// Number of joints.
    pub fn dof(&self) -> usize {
        self.joints.len()
    }
}
