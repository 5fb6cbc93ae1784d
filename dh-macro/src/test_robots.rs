//! Descriptions built in code for the unit tests (no YAML loader involved).

use std::borrow::Cow;
use std::f64::consts::{FRAC_PI_2, PI};

use dh_runtime::{Convention, Description, Elementary, IkMode, Joint, JointKind};

fn revolute(alpha: f64, a: f64, d: f64, theta: f64, limit: f64) -> Joint {
    Joint::revolute("joint", alpha, a, d, theta).with_limits(-limit, limit)
}

/// The KR210 of the write-up (modified convention, URDF gripper correction in the tool).
pub fn kr210() -> Description {
    let deg = PI / 180.0;
    Description {
        name: Cow::Borrowed("KUKA KR210"),
        convention: Convention::Modified,
        ik: IkMode::Closed,
        joints: Cow::Owned(vec![
            revolute(0.0, 0.0, 0.75, 0.0, 185.0 * deg),
            revolute(-FRAC_PI_2, 0.35, 0.0, -FRAC_PI_2, 85.0 * deg),
            revolute(0.0, 1.25, 0.0, 0.0, 210.0 * deg),
            revolute(-FRAC_PI_2, -0.054, 1.5, 0.0, 350.0 * deg),
            revolute(FRAC_PI_2, 0.0, 0.0, 0.0, 125.0 * deg),
            revolute(-FRAC_PI_2, 0.0, 0.0, 0.0, 350.0 * deg),
        ]),
        base: Cow::Borrowed(&[]),
        tool: Cow::Owned(vec![
            Elementary::Tz(0.303),
            Elementary::Rz(PI),
            Elementary::Ry(-FRAC_PI_2),
        ]),
    }
}

/// A standard-convention arm with a 60° twist, a joint offset, a negative sign, a prismatic joint,
/// and a base transform: every feature the engine handles in one small chain.
pub fn mixed() -> Description {
    let mut prismatic = revolute(PI / 3.0, 0.1, 0.2, 0.3, 1.0);
    prismatic.kind = JointKind::Prismatic;
    let mut negative = revolute(0.0, 0.4, 0.0, 0.25, 2.0);
    negative.sign = -1.0;
    Description {
        name: Cow::Borrowed("mixed"),
        convention: Convention::Standard,
        ik: IkMode::None,
        joints: Cow::Owned(vec![
            revolute(FRAC_PI_2, 0.0, 0.5, 0.0, 3.0),
            revolute(0.0, 0.6, 0.1, -FRAC_PI_2, 2.0),
            negative,
            prismatic,
            revolute(-PI / 3.0, 0.0, 0.1, 0.0, 3.0),
        ]),
        base: Cow::Owned(vec![Elementary::Tz(0.2), Elementary::Rx(0.1)]),
        tool: Cow::Owned(vec![Elementary::Tx(0.05), Elementary::Ry(0.2)]),
    }
}

/// `n` revolute joints whose twists alternate between ±π/2 and 0.7 rad: no parallel axes, so the
/// expanded frames grow quickly.
pub fn snake(n: usize) -> Description {
    let joints = (0..n)
        .map(|i| {
            let alpha = if i % 2 == 0 { FRAC_PI_2 } else { 0.7 };
            revolute(alpha, 0.1, 0.05 * i as f64, 0.0, 3.0)
        })
        .collect::<Vec<_>>();
    Description {
        name: Cow::Borrowed("snake"),
        convention: Convention::Standard,
        ik: IkMode::None,
        joints: Cow::Owned(joints),
        base: Cow::Borrowed(&[]),
        tool: Cow::Borrowed(&[]),
    }
}

/// A planar arm of `n` parallel revolute joints (modified convention, all twists 0).
pub fn planar(n: usize) -> Description {
    let joints = (0..n)
        .map(|i| revolute(0.0, 0.3 + 0.01 * i as f64, 0.0, 0.0, 3.0))
        .collect::<Vec<_>>();
    Description {
        name: Cow::Borrowed("planar"),
        convention: Convention::Modified,
        ik: IkMode::None,
        joints: Cow::Owned(joints),
        base: Cow::Borrowed(&[]),
        tool: Cow::Owned(vec![Elementary::Tx(0.1)]),
    }
}
