//! The cost of the 6-joint closed-form solvers on the cases of `benches/inverse.rs` (same
//! generator, same 64 poses), for instruction counts under callgrind rather than wall time:
//!
//! `valgrind --tool=callgrind --toggle-collect='*inverse_cost*run*' \
//!     target/release/examples/inverse_cost ROBOT WHAT ROUNDS`
//!
//! with ROBOT `kr210`, `ur5`, `ur5_half_turn` or `stanford` and WHAT one of `inverse`, `branches`,
//! `nearest`; the instructions per call are the collected total / (64 · ROUNDS). ROBOT `rs_opw`
//! (WHAT `inverse`) runs the yardstick of the targets, rs-opw-kinematics' KR210 `inverse`,
//! on the KR210's poses, set up as in the bench: wall-time ratios on a shared machine swing by 2×
//! between runs (rs-opw allocates its result), instruction counts do not.

use std::hint::black_box;

use dh_runtime::nalgebra::Isometry3;
use dh_runtime::rng::SplitMix64;
use dh_runtime::{Description, ForwardKinematics, InverseKinematics};
use robots::{Kr210, StanfordArm, Ur5};
use rs_opw_kinematics::kinematic_traits::Kinematics;

#[allow(dead_code)]
#[path = "../benches/peers/mod.rs"]
mod peers;

/// The UR5 with every joint limited to ±180°, as in `benches/inverse.rs`.
#[derive(dh_macro::Kinematics)]
#[dh(file = "benches/ur5_half_turn.yaml")]
struct Ur5HalfTurn;

/// As `benches/inverse.rs`.
const POSES: usize = 64;
const SEED_OFFSET: f64 = 0.05;

struct Case {
    seed: [f64; 6],
    pose: Isometry3<f64>,
}

/// `benches/inverse.rs`'s cases: joints uniform within the limits, |sin q5| ≥ 0.05, seeds a
/// little off the source joints.
fn cases<K: ForwardKinematics<6>>(robot: &K, description: &Description) -> Vec<Case> {
    let mut rng = SplitMix64::new(0x1A7E_45E5);
    let mut cases = Vec::with_capacity(POSES);
    while cases.len() < POSES {
        let q: [f64; 6] = std::array::from_fn(|j| {
            let limits = description.joints[j].limits.expect("limited joints");
            rng.uniform(limits.lower, limits.upper)
        });
        if q[4].sin().abs() < 0.05 {
            continue;
        }
        let seed = q.map(|v| v + rng.uniform(-SEED_OFFSET, SEED_OFFSET));
        cases.push(Case {
            seed,
            pose: robot.forward(&q),
        });
    }
    cases
}

#[inline(never)]
fn run<K: InverseKinematics<6>>(robot: &K, cases: &[Case], what: &str, rounds: usize) {
    for _ in 0..rounds {
        for case in cases {
            match what {
                "inverse" => {
                    let _ = black_box(robot.inverse(black_box(&case.pose)));
                }
                "branches" => {
                    let _ = black_box(robot.inverse_branches(black_box(&case.pose)));
                }
                "nearest" => {
                    let _ = black_box(robot.inverse_nearest(black_box(&case.pose), &case.seed));
                }
                other => panic!("unknown WHAT `{other}`"),
            }
        }
    }
}

fn measure<K: InverseKinematics<6>>(
    robot: &K,
    description: &Description,
    what: &str,
    rounds: usize,
) {
    let cases = cases(robot, description);
    run(robot, &cases, what, rounds);
}

/// rs-opw's KR210 `inverse` on the KR210's cases (their flange poses), set up outside the
/// collected `run_rs_opw`.
fn measure_rs_opw(rounds: usize) {
    let opw = peers::OpwPeer::kr210();
    let poses: Vec<_> = cases(&Kr210, &Kr210::DESCRIPTION)
        .iter()
        .map(|case| opw.flange_pose(&case.pose))
        .collect();
    run_rs_opw(&opw, &poses, rounds);
}

#[inline(never)]
fn run_rs_opw(
    opw: &peers::OpwPeer,
    poses: &[rs_opw_kinematics::kinematic_traits::Pose],
    rounds: usize,
) {
    for _ in 0..rounds {
        for pose in poses {
            black_box(opw.kinematics.inverse(black_box(pose)));
        }
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let [_, robot, what, rounds] = &args[..] else {
        panic!("usage: inverse_cost ROBOT WHAT ROUNDS");
    };
    let rounds: usize = rounds.parse().expect("ROUNDS is a number");
    match robot.as_str() {
        "kr210" => measure(&Kr210, &Kr210::DESCRIPTION, what, rounds),
        "ur5" => measure(&Ur5, &Ur5::DESCRIPTION, what, rounds),
        "ur5_half_turn" => measure(&Ur5HalfTurn, &Ur5HalfTurn::DESCRIPTION, what, rounds),
        "stanford" => measure(&StanfordArm, &StanfordArm::DESCRIPTION, what, rounds),
        "rs_opw" if what == "inverse" => measure_rs_opw(rounds),
        other => panic!("unknown ROBOT `{other}`"),
    }
}
