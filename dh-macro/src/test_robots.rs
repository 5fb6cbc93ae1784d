//! The robots of the unit tests: the KR210 from its YAML file, and arms built in code that exercise
//! one feature each (twists, signs, prismatic joints, long chains, parallel axes).

use std::borrow::Cow;
use std::f64::consts::{FRAC_PI_2, PI};

use dh_runtime::{Convention, Description, Elementary, Free, IkMode, Joint, JointKind};

fn revolute(alpha: f64, a: f64, d: f64, theta: f64, limit: f64) -> Joint {
    Joint::revolute("joint", alpha, a, d, theta).with_limits(-limit, limit)
}

/// The description in `robots/<file>`, through the loader the derive uses: the robots that the
/// `robots` crate derives, here without a dependency on it.
pub fn load(file: &str) -> Description {
    let path = format!("{}/../robots/{file}", env!("CARGO_MANIFEST_DIR"));
    Description::from_file(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The KR210 of the write-up, `robots/kr210.yaml` (the same table and limits as
/// `robots::Kr210::DESCRIPTION`).
pub fn kr210() -> Description {
    load("kr210.yaml")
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
        free: Free::Auto,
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
        free: Free::Auto,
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
        free: Free::Auto,
        joints: Cow::Owned(joints),
        base: Cow::Borrowed(&[]),
        tool: Cow::Owned(vec![Elementary::Tx(0.1)]),
    }
}
