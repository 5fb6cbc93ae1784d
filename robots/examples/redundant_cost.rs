//! The cost of the 7-joint solvers on the cases of `benches/redundant.rs` (same generator, same
//! 64 poses and seeds), for instruction counts under callgrind rather than wall time:
//!
//! `valgrind --tool=callgrind --toggle-collect='*redundant_cost*run*' \
//!     target/release/examples/redundant_cost ARM WHAT ROUNDS`
//!
//! with ARM `iiwa14` or `panda` and WHAT one of `nearest`, `numeric`, `at`, `jacobian`; the
//! instructions per call are the collected total / (64 · ROUNDS).

use std::hint::black_box;

use dh_runtime::ik::plan::{nearest_on_family, FreeParameter, Redundant};
use dh_runtime::numeric_ik::{inverse_nearest_generated, NumericIkOptions};
use dh_runtime::rng::SplitMix64;
use dh_runtime::{Description, Jacobian, RedundantInverseKinematics, Solutions};
use robots::{Iiwa14, Panda};

#[path = "../benches/redundant_cases/mod.rs"]
mod redundant_cases;

use redundant_cases::{cases, Case};

#[inline(never)]
fn run<K>(robot: &K, description: &Description, cases: &[Case], what: &str, rounds: usize)
where
    K: RedundantInverseKinematics<7> + Jacobian<7>,
{
    let options = NumericIkOptions::DEFAULT;
    for _ in 0..rounds {
        for case in cases {
            match what {
                "nearest" => {
                    let _ = black_box(robot.inverse_nearest(black_box(&case.pose), &case.seed));
                }
                "numeric" => {
                    let _ = black_box(inverse_nearest_generated(
                        robot,
                        &description.joints,
                        black_box(&case.pose),
                        &case.seed,
                        &options,
                    ));
                }
                "at" => {
                    let free = robot.free_of(&case.source);
                    let _ = black_box(robot.inverse_at(black_box(&case.pose), black_box(free)));
                }
                "jacobian" => {
                    let _ = black_box(robot.jacobian(black_box(&case.seed)));
                }
                other => panic!("unknown WHAT `{other}`"),
            }
        }
    }
}

/// Over `samples` random sources (the test's sampling, seeds ±0.05 rad): how often
/// `inverse_nearest` is farther than the parameter search (`FreeParameter::nearest`) and than the numeric
/// solver, and how often the joint-space start was not used.
fn compare<K>(robot: &K, description: &Description, plan: &Redundant, samples: usize)
where
    K: RedundantInverseKinematics<7> + Jacobian<7>,
{
    let mut rng = SplitMix64::new(71);
    let options = NumericIkOptions::DEFAULT;
    let distance = |a: &[f64; 7], b: &[f64; 7]| -> f64 {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y) * (x - y))
            .sum::<f64>()
            .sqrt()
    };
    let (mut worse_than_search, mut better_than_search, mut worse_than_numeric) = (0, 0, 0);
    let (mut search_worse_than_numeric, mut fell_back, mut compared) = (0, 0, 0);
    for _ in 0..samples {
        let source: [f64; 7] = std::array::from_fn(|j| {
            let (lower, upper) = description.joints[j].sample_range();
            rng.uniform(lower, upper)
        });
        let pose = robot.forward(&source);
        let seed: [f64; 7] = std::array::from_fn(|j| source[j] + rng.uniform(-0.05, 0.05));
        let Ok(ours) = robot.inverse_nearest(&pose, &seed) else {
            continue;
        };
        let solve = |v: f64, set: &mut Solutions<7, 64>| -> Result<(), dh_runtime::IkError> {
            for q in robot.inverse_at(&pose, v)?.iter() {
                set.push(*q);
            }
            Ok(())
        };
        let searched = FreeParameter::nearest(plan, &seed, solve, |q: &[f64; 7]| robot.jacobian(q))
            .unwrap_or([f64::INFINITY; 7]);
        let limits: [Option<dh_runtime::Limits>; 7] =
            std::array::from_fn(|j| description.joints[j].limits);
        let fast = nearest_on_family(&seed, &seed, &pose, &limits, |q: &[f64; 7]| {
            robot.forward_with_jacobian(q)
        });
        if fast.is_none_or(|p| distance(&p.point, &ours) > 1e-7) {
            fell_back += 1;
        }
        let (d_ours, d_search) = (distance(&ours, &seed), distance(&searched, &seed));
        if d_ours > d_search + 1e-9 {
            worse_than_search += 1;
        }
        if d_ours + 1e-9 < d_search {
            better_than_search += 1;
        }
        if let Ok(numeric) =
            inverse_nearest_generated(robot, &description.joints, &pose, &seed, &options)
        {
            compared += 1;
            let d_numeric = distance(&numeric, &seed);
            if d_ours > d_numeric + 1e-9 {
                worse_than_numeric += 1;
                if worse_than_numeric <= 5 {
                    println!("farther than numeric: seed {seed:?}: ours {ours:?} ({d_ours}), numeric {numeric:?} ({d_numeric}), search ({d_search})");
                }
            }
            if d_search > d_numeric + 1e-9 {
                search_worse_than_numeric += 1;
            }
        }
    }
    println!(
        "{}: {samples} seeds: the joint-space start not used {fell_back}; inverse_nearest farther \
         than the search {worse_than_search}, nearer {better_than_search}; of {compared} compared \
         with the numeric solver, inverse_nearest farther {worse_than_numeric}, the search farther \
         {search_worse_than_numeric}",
        description.name
    );
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let [_, arm, what, rounds] = &args[..] else {
        panic!("usage: redundant_cost ARM WHAT ROUNDS");
    };
    let rounds: usize = rounds.parse().expect("ROUNDS is a number");
    if what == "compare" {
        match arm.as_str() {
            "iiwa14" => compare(&Iiwa14, &Iiwa14::DESCRIPTION, &Iiwa14::IK_PLAN, rounds),
            _ => compare(&Panda, &Panda::DESCRIPTION, &Panda::IK_PLAN, rounds),
        }
        return;
    }
    match arm.as_str() {
        "iiwa14" => {
            let cases = cases(&Iiwa14, &Iiwa14::DESCRIPTION);
            run(&Iiwa14, &Iiwa14::DESCRIPTION, &cases, what, rounds);
        }
        "panda" => {
            let cases = cases(&Panda, &Panda::DESCRIPTION);
            run(&Panda, &Panda::DESCRIPTION, &cases, what, rounds);
        }
        other => panic!("unknown ARM `{other}`"),
    }
}
