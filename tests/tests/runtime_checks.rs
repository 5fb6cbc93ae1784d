//! The checks themselves: they pass on correct kinematics and catch each kind of fault, so a green
//! check on generated code means something.

use dh_runtime::check::{self, random_joints, ROUND_TRIP_TOLERANCE};
use dh_runtime::nalgebra::{Isometry3, Translation3};
use dh_runtime::rng::SplitMix64;
use dh_runtime::{
    Chain, Description, FixedChain, ForwardKinematics, IkError, InverseKinematics, Joint, Solutions,
};
use robots::{Kr210, StanfordArm};

const PLANAR: &str = "
name: planar three-link arm
convention: standard
ik: none
joints:
  - { alpha: 0, a: 1.0, d: 0, theta: q1, limits: [-180deg, 180deg] }
  - { alpha: 0, a: 0.8, d: 0, theta: q2, limits: [-180deg, 180deg] }
  - { alpha: 0, a: 0.3, d: 0, theta: q3, limits: [-180deg, 180deg] }
";

fn planar() -> Chain {
    Chain::new(&Description::from_yaml_str(PLANAR, "PLANAR").unwrap_or_else(|e| panic!("{e}")))
}

/// What a hand-written closed-form solver of the planar arm may get wrong.
#[derive(Clone, Copy, PartialEq)]
enum Fault {
    None,
    /// Returns only the elbow-up branch.
    OneBranch,
    /// Returns q1 off by 1e-6 rad.
    Offset,
    /// Adds a 2π-equivalent of q1 that lies outside the limits.
    OutsideLimits,
    /// Picks the farther solution in `inverse_nearest`.
    Farthest,
}

struct Planar {
    chain: FixedChain<3>,
    fault: Fault,
}

impl ForwardKinematics<3> for Planar {
    fn forward(&self, q: &[f64; 3]) -> Isometry3<f64> {
        self.chain.forward(q)
    }
}

impl InverseKinematics<3> for Planar {
    type Solutions = Solutions<3, 8>;
    type Branches = Solutions<3, 8>;

    fn inverse_branches(&self, pose: &Isometry3<f64>) -> Result<Self::Branches, IkError> {
        self.inverse(pose)
    }

    fn inverse(&self, pose: &Isometry3<f64>) -> Result<Self::Solutions, IkError> {
        use std::f64::consts::{PI, TAU};
        let wrap = |angle: f64| (angle + PI).rem_euclid(TAU) - PI;
        let (a1, a2, a3) = (1.0, 0.8, 0.3);
        // Orientation φ = q1 + q2 + q3 in the plane; the wrist point is a3 back along the last link.
        let x_axis = pose.rotation * dh_runtime::nalgebra::Vector3::x();
        let phi = x_axis.y.atan2(x_axis.x);
        let p = pose.translation.vector - a3 * x_axis;
        let cos_q2 =
            ((p.x * p.x + p.y * p.y - a1 * a1 - a2 * a2) / (2.0 * a1 * a2)).clamp(-1.0, 1.0);
        let mut solutions = Solutions::new();
        for sign in [1.0, -1.0] {
            if sign < 0.0 && self.fault == Fault::OneBranch {
                continue;
            }
            let q2 = sign * cos_q2.acos();
            let mut q1 = wrap(p.y.atan2(p.x) - (a2 * q2.sin()).atan2(a1 + a2 * q2.cos()));
            let q3 = wrap(phi - q1 - q2);
            if self.fault == Fault::Offset {
                q1 += 1e-6;
            }
            solutions.push([q1, q2, q3]);
            if self.fault == Fault::OutsideLimits {
                solutions.push([q1 + TAU, q2, q3]);
            }
        }
        Ok(solutions)
    }

    fn inverse_nearest(
        &self,
        pose: &Isometry3<f64>,
        current: &[f64; 3],
    ) -> Result<[f64; 3], IkError> {
        let solutions = self.inverse(pose)?;
        let distance = |q: &[f64; 3]| (0..3).map(|j| (q[j] - current[j]).powi(2)).sum::<f64>();
        let pick = if self.fault == Fault::Farthest {
            solutions
                .iter()
                .max_by(|a, b| distance(a).total_cmp(&distance(b)))
        } else {
            solutions
                .iter()
                .min_by(|a, b| distance(a).total_cmp(&distance(b)))
        };
        pick.copied().ok_or(IkError::NoConvergence {
            iterations: 0,
            residual: f64::INFINITY,
        })
    }
}

/// acos loses digits near a stretched or folded elbow, and there the two branches are too close to
/// tell which one a seed is nearest to; the round trip skips those samples.
fn away_from_elbow_singularity(q: &[f64; 3]) -> bool {
    q[1].sin().abs() > 0.05
}

fn round_trip(fault: Fault) -> check::InverseReport {
    let chain = planar();
    let solver = Planar {
        chain: FixedChain::new(chain.clone()).unwrap(),
        fault,
    };
    check::inverse(&solver, &chain, 2000, 5, away_from_elbow_singularity).unwrap()
}

#[test]
fn a_correct_solver_passes_the_round_trip() {
    let report = round_trip(Fault::None);
    assert!(report.passes(1e-12, 1e-12), "{report}");
    assert!(report.skipped > 0 && report.skipped < 100, "{report}");
    assert_eq!(report.solutions, 2 * report.checked());
    println!("{report}");
}

#[test]
fn a_missing_branch_is_counted() {
    let report = round_trip(Fault::OneBranch);
    let fraction = report.misses as f64 / report.checked() as f64;
    assert!((0.4..0.6).contains(&fraction), "{report}");
    assert_eq!(report.nearest_misses, report.misses, "{report}");
    assert_eq!(report.outside_limits, 0);
    assert!(report.first_miss.is_some() && !report.passes(1e-12, 1e-12));
}

#[test]
fn an_offset_below_the_pose_tolerance_still_misses_the_source() {
    let report = round_trip(Fault::Offset);
    assert_eq!(
        report.misses,
        report.checked(),
        "1e-6 rad is far above {ROUND_TRIP_TOLERANCE:e}"
    );
    assert!(
        report.worst_position > 1e-7 && report.worst_position < 1e-5,
        "{report}"
    );
}

#[test]
fn solutions_outside_limits_are_counted() {
    let report = round_trip(Fault::OutsideLimits);
    assert_eq!(report.misses, 0);
    assert_eq!(report.outside_limits, 2 * report.checked(), "{report}");
}

#[test]
fn a_wrong_nearest_choice_is_counted() {
    let report = round_trip(Fault::Farthest);
    assert_eq!((report.misses, report.outside_limits), (0, 0));
    assert_eq!(report.nearest_misses, report.checked(), "{report}");
}

#[test]
fn the_numeric_chain_passes_its_own_nearest_round_trip() {
    let chain = Chain::new(&Kr210::DESCRIPTION);
    let fixed = FixedChain::<6>::new(chain.clone()).unwrap();
    let away_from_wrist_singularity = |q: &[f64; 6]| q[4].sin().abs() > 1e-3;
    let report = check::inverse(&fixed, &chain, 50, 8, away_from_wrist_singularity).unwrap();
    println!("{report}");
    // Seeded descents find the solutions whose basins the seeds fall in, so the numeric `inverse`
    // may miss the source (and, for a folded arm with small basins, fail); `inverse_nearest` from a
    // nearby seed must still return it.
    assert_eq!(
        (report.nearest_misses, report.outside_limits),
        (0, 0),
        "{report}"
    );
    assert!(
        report.worst_position <= 1e-10 && report.worst_orientation <= 1e-10,
        "{report}"
    );
}

struct Shifted<'a>(&'a FixedChain<6>, f64);

impl ForwardKinematics<6> for Shifted<'_> {
    fn forward(&self, q: &[f64; 6]) -> Isometry3<f64> {
        Translation3::new(self.1, 0.0, 0.0) * self.0.forward(q)
    }
}

#[test]
fn forward_check_reports_the_worst_error_and_where() {
    let chain = Chain::new(&Kr210::DESCRIPTION);
    let fixed = FixedChain::<6>::new(chain.clone()).unwrap();
    let exact = check::forward(&fixed, &chain, 1000, 1).unwrap();
    // Identical arithmetic; only the quaternion product inside `pose_error` rounds.
    assert!(exact.within(0.0, 1e-15), "{exact}");

    let shifted = check::forward(&Shifted(&fixed, 1e-9), &chain, 1000, 1).unwrap();
    assert!((shifted.worst_position - 1e-9).abs() < 1e-15, "{shifted}");
    assert!(!shifted.within(1e-10, 1e-10));
    assert!(shifted.to_string().contains("1.000e-9 m"), "{shifted}");

    let broken = check::forward(&Shifted(&fixed, f64::NAN), &chain, 10, 1).unwrap();
    assert_eq!(
        broken.worst_position,
        f64::INFINITY,
        "NaN must not hide behind max"
    );

    assert!(
        check::forward::<5, _>(&planar_fk(), &chain, 1, 1).is_err(),
        "wrong joint count"
    );
}

fn planar_fk() -> impl ForwardKinematics<5> {
    struct Zero;
    impl ForwardKinematics<5> for Zero {
        fn forward(&self, _: &[f64; 5]) -> Isometry3<f64> {
            Isometry3::identity()
        }
    }
    Zero
}

#[test]
fn random_joints_are_within_limits_and_reproducible() {
    let chain = Chain::new(&StanfordArm::DESCRIPTION);
    let (mut a, mut b) = (SplitMix64::new(11), SplitMix64::new(11));
    for _ in 0..1000 {
        let q: [f64; 6] = random_joints(&chain, &mut a).unwrap();
        assert_eq!(q, random_joints::<6>(&chain, &mut b).unwrap());
        for (value, joint) in q.iter().zip(chain.description().joints.iter()) {
            let (lower, upper) = joint.sample_range();
            assert!(*value >= lower && *value < upper);
        }
    }
    assert!(random_joints::<7>(&chain, &mut a).is_err());
    let unlimited = planar_without_limits();
    let range = unlimited.description().joints[0].sample_range();
    assert_eq!(range, Joint::UNLIMITED_REVOLUTE_RANGE);
}

fn planar_without_limits() -> Chain {
    let source = PLANAR.replace(", limits: [-180deg, 180deg]", "");
    Chain::new(&Description::from_yaml_str(&source, "PLANAR without limits").unwrap())
}
