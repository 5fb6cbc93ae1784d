//! What the integration tests in `tests/` share, so that each test says only what it checks.
//!
//! - The robots are the generated `DESCRIPTION` constants of the `robots` crate
//!   (`robots::Kr210::DESCRIPTION`, …): the same table the generated code was derived from, with its
//!   real limits, and no file to load. [`robot_file`] loads `robots/<file>` through the YAML loader,
//!   for the tests of the loader and of the constants themselves; [`parse`] reads a table a test
//!   writes out.
//! - Joint vectors are drawn by [`dh_runtime::check::random_joints`] (uniform within
//!   [`Joint::sample_range`](dh_runtime::Joint::sample_range)), poses compared by
//!   [`dh_runtime::pose::pose_error`]; [`worst_pose_error`] takes the worst over lists of frames.
//! - The checks of [`dh_runtime::check`] as assertions with a message that names the robot:
//!   [`assert_forward`] (generated or any forward kinematics against the numeric chain),
//!   [`assert_frames_and_links`] (the generated `frames` and `link_transforms`) and
//!   [`assert_round_trip`] (q → pose → `inverse`, every solution reproducing the pose within the
//!   limits, `inverse_nearest` returning q).
//!
//! The closed-form IK tests (`tests/tests/inverse_*.rs`) still bring their own helpers
//! (`tests/tests/inverse_support/`): their `load`, `random_joints`, `pose_error` and `round_trip`
//! are the ones here ([`assert_round_trip`] with the tolerances they assert, `|sin q5|` filter as
//! `keep`), ready for them to move to.

use dh_runtime::check::{self, ForwardReport, InverseReport};
use dh_runtime::nalgebra::Isometry3;
use dh_runtime::pose::pose_error;
use dh_runtime::rng::SplitMix64;
use dh_runtime::{Chain, Description, ForwardKinematics, InverseKinematics};

/// The description in `robots/<file>`, through the YAML loader (tests of the loader and of the
/// generated constants; everything else uses `robots::<Robot>::DESCRIPTION`).
pub fn robot_file(file: &str) -> Description {
    let path = format!("{}/../robots/{file}", env!("CARGO_MANIFEST_DIR"));
    Description::from_file(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The description a test writes out as YAML text; `origin` names it in errors.
pub fn parse(yaml: &str, origin: &str) -> Description {
    Description::from_yaml_str(yaml, origin).unwrap_or_else(|e| panic!("{e}"))
}

/// The largest position (m) and orientation (rad) errors between corresponding poses of `a` and
/// `b`, which must be as long.
pub fn worst_pose_error(a: &[Isometry3<f64>], b: &[Isometry3<f64>]) -> (f64, f64) {
    assert_eq!(a.len(), b.len(), "as many poses on both sides");
    a.iter().zip(b).fold((0.0, 0.0), |(p, o), (x, y)| {
        let (dp, dorient) = pose_error(x, y);
        (f64::max(p, dp), f64::max(o, dorient))
    })
}

/// [`check::forward`] of `fk` against the numeric chain of `description` over `samples` random
/// joint vectors from `seed`, asserting both worst errors within `(position, orientation)`.
pub fn assert_forward<const N: usize>(
    fk: &impl ForwardKinematics<N>,
    description: &Description,
    samples: usize,
    seed: u64,
    (position, orientation): (f64, f64),
) -> ForwardReport {
    let chain = Chain::new(description);
    let report = check::forward(fk, &chain, samples, seed)
        .unwrap_or_else(|e| panic!("{}: {e}", description.name));
    println!("{}: {report}", description.name);
    assert_eq!(report.samples, samples);
    assert!(
        report.within(position, orientation),
        "{}: {report}",
        description.name
    );
    report
}

/// The generated `frames` and `link_transforms` of a robot against the chain's frames and link
/// transforms of `description`, over `samples` random joint vectors from `seed`: every frame and
/// every link within `tolerance` (metres and radians). Returns the worst errors.
pub fn assert_frames_and_links<const N: usize, const F: usize>(
    description: &Description,
    frames: fn(&[f64; N]) -> [Isometry3<f64>; F],
    links: fn(&[f64; N]) -> [Isometry3<f64>; N],
    samples: usize,
    seed: u64,
    tolerance: f64,
) -> (f64, f64) {
    assert_eq!(F, N + 2, "frames are base, one per joint, tool");
    let chain = Chain::new(description);
    let mut rng = SplitMix64::new(seed);
    let mut worst = (0.0_f64, 0.0_f64);
    for _ in 0..samples {
        let q: [f64; N] = check::random_joints(&chain, &mut rng).unwrap();
        let reference_links: Vec<_> = (0..N)
            .map(|i| chain.link_transform(i, q[i]).unwrap())
            .collect();
        let (p1, o1) = worst_pose_error(&frames(&q), &chain.frames(&q).unwrap());
        let (p2, o2) = worst_pose_error(&links(&q), &reference_links);
        assert!(
            p1.max(p2) <= tolerance && o1.max(o2) <= tolerance,
            "{} at q = {q:?}: frames {p1:e} m, {o1:e} rad; links {p2:e} m, {o2:e} rad",
            description.name
        );
        worst = (worst.0.max(p1).max(p2), worst.1.max(o1).max(o2));
    }
    println!(
        "{}: frames/links worst {:.3e} m, {:.3e} rad",
        description.name, worst.0, worst.1
    );
    worst
}

/// [`check::inverse`] of `ik` against the numeric chain of `description` over `samples` random
/// joint vectors from `seed` that `keep` accepts, asserting that it passes: the source among the
/// solutions, `inverse_nearest` from near it returning it, no error, no solution outside the limits,
/// every solution reproducing the pose within `(position, orientation)`.
pub fn assert_round_trip<const N: usize>(
    ik: &impl InverseKinematics<N>,
    description: &Description,
    samples: usize,
    seed: u64,
    keep: impl FnMut(&[f64; N]) -> bool,
    (position, orientation): (f64, f64),
) -> InverseReport {
    let chain = Chain::new(description);
    let report = check::inverse(ik, &chain, samples, seed, keep)
        .unwrap_or_else(|e| panic!("{}: {e}", description.name));
    println!("{}: {report}", description.name);
    assert!(
        report.passes(position, orientation),
        "{}: {report}",
        description.name
    );
    report
}
