//! Inverse kinematics, every contender on the same 64 reachable poses per robot in one run:
//! - KR210: the generated closed-form `robots::Kr210::inverse` (all solutions within the limits,
//!   2π-equivalents included), `inverse_branches` and `inverse_nearest`, rs-opw-kinematics'
//!   closed-form `inverse` (all solutions; without and with the KR210's limits), the `ik-geo`
//!   crate's `spherical_two_parallel`, the runtime's numeric solver (`dh_runtime::numeric_ik`:
//!   nearest from a seed, and all solutions from its deterministic seeds) and the `k` crate's
//!   `JacobianIkSolver` from the same seed;
//! - UR5: the generated `inverse` (±360° on every joint: every turn), `inverse_branches` (its 8
//!   configurations), `inverse` of a UR5 limited to ±180° (one value per angle), `ik-geo`'s
//!   `three_parallel_two_intersecting` and the numeric solver from a nearby seed;
//! - Stanford arm: the generated `inverse` and the numeric solver.
//!
//! Run with `cargo bench -p robots --bench inverse`. One iteration solves all 64 poses, so the time
//! per pose is the reported time / 64 (criterion also prints it as throughput).
//!
//! Not the same work, and stated so in `robots/README-benchmarks.md`: rs-opw reports each joint
//! wrapped into [-π, π] (no 2π-equivalents) and, without constraints, ignores the limits; the seeded
//! solvers return one solution near the seed.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use dh_runtime::nalgebra::Isometry3;
use dh_runtime::numeric_ik::{self, NumericIkOptions};
use dh_runtime::rng::SplitMix64;
use dh_runtime::{Chain, Description, InverseKinematics};
use robots::{Kr210, StanfordArm, Ur5};
use rs_opw_kinematics::constraints::{Constraints, BY_PREV};
use rs_opw_kinematics::kinematic_traits::Kinematics;
use rs_opw_kinematics::kinematics_impl::OPWKinematics;

#[allow(dead_code)]
mod peers;

/// The UR5 with every joint limited to ±180°.
#[derive(dh_macro::Kinematics)]
#[dh(file = "benches/ur5_half_turn.yaml")]
struct Ur5HalfTurn;

/// How many poses each iteration cycles through.
const POSES: usize = 64;

/// Largest seed perturbation per joint for the seeded solvers, radians.
const SEED_OFFSET: f64 = 0.05;

/// Convergence tolerance of both seeded numeric solvers (metres and radians).
const NUMERIC_TOLERANCE: f64 = 1e-10;

fn load(file: &str) -> Description {
    let path = format!("{}/{file}", env!("CARGO_MANIFEST_DIR"));
    Description::from_file(&path).unwrap_or_else(|e| panic!("{e}"))
}

fn kr210() -> Description {
    load("kr210.yaml")
}

/// One benchmark case: the source joints, a seed near them and the pose they reach.
struct Case {
    seed: [f64; 6],
    pose: Isometry3<f64>,
}

/// A fixed set of reachable poses from joint vectors uniform within the limits, away from the
/// wrist singularity (|sin q5| ≥ 0.05), with seeds a little off the source joints.
fn cases(description: &Description, chain: &Chain) -> Vec<Case> {
    let mut rng = SplitMix64::new(0x1A7E_45E5);
    let mut cases = Vec::with_capacity(POSES);
    while cases.len() < POSES {
        let mut q = [0.0; 6];
        for (value, joint) in q.iter_mut().zip(description.joints.iter()) {
            let limits = joint.limits.expect("the KR210 has limits on every joint");
            *value = rng.uniform(limits.lower, limits.upper);
        }
        if q[4].sin().abs() < 0.05 {
            continue;
        }
        let seed = q.map(|v| v + rng.uniform(-SEED_OFFSET, SEED_OFFSET));
        let pose = chain.end_pose(&q).expect("six joints");
        cases.push(Case { seed, pose });
    }
    cases
}

/// rs-opw constrained to the KR210's limits (it checks them modulo 2π).
fn opw_with_limits(description: &Description) -> OPWKinematics {
    let mut from = [0.0; 6];
    let mut to = [0.0; 6];
    for (i, joint) in description.joints.iter().enumerate() {
        let limits = joint.limits.expect("the KR210 has limits on every joint");
        from[i] = limits.lower;
        to[i] = limits.upper;
    }
    let parameters = peers::OpwPeer::kr210().parameters;
    OPWKinematics::new_with_constraints(parameters, Constraints::new(from, to, BY_PREV))
}

fn inverse(c: &mut Criterion) {
    let description = kr210();
    let chain = Chain::new(&description);
    let cases = cases(&description, &chain);
    let opw = peers::OpwPeer::kr210();
    let opw_limited = opw_with_limits(&description);
    let flange_poses: Vec<_> = cases.iter().map(|c| opw.flange_pose(&c.pose)).collect();
    let k_arm = peers::k_kr210(&description);
    let k_solver = k::JacobianIkSolver::new(NUMERIC_TOLERANCE, NUMERIC_TOLERANCE, 0.5, 100);
    let k_targets: Vec<_> = cases.iter().map(|c| peers::to_k(&c.pose)).collect();
    let options = NumericIkOptions {
        position_tolerance: NUMERIC_TOLERANCE,
        orientation_tolerance: NUMERIC_TOLERANCE,
        ..NumericIkOptions::DEFAULT
    };
    report_convergence(&cases, &chain, &options, &k_arm, &k_solver, &k_targets);
    report_solution_counts(&cases, &opw, &opw_limited, &flange_poses);

    let mut group = c.benchmark_group("kr210_inverse");
    group.throughput(Throughput::Elements(POSES as u64));
    group.bench_function("generated_inverse", |b| {
        b.iter(|| {
            for case in &cases {
                let _ = black_box(Kr210.inverse(black_box(&case.pose)));
            }
        })
    });
    group.bench_function("generated_inverse_branches", |b| {
        b.iter(|| {
            for case in &cases {
                let _ = black_box(Kr210.inverse_branches(black_box(&case.pose)));
            }
        })
    });
    let ik_geo = peers::IkGeoPeer::new(&description);
    let ik_geo_targets: Vec<_> = cases.iter().map(|c| ik_geo.target(&c.pose)).collect();
    group.bench_function("ik_geo_inverse", |b| {
        b.iter(|| {
            for target in &ik_geo_targets {
                black_box(ik_geo.solve(black_box(target)));
            }
        })
    });
    group.bench_function("generated_inverse_nearest", |b| {
        b.iter(|| {
            for case in &cases {
                let _ = black_box(Kr210.inverse_nearest(black_box(&case.pose), &case.seed));
            }
        })
    });
    group.bench_function("rs_opw_inverse", |b| {
        b.iter(|| {
            for pose in &flange_poses {
                black_box(opw.kinematics.inverse(black_box(pose)));
            }
        })
    });
    group.bench_function("rs_opw_inverse_with_limits", |b| {
        b.iter(|| {
            for pose in &flange_poses {
                black_box(opw_limited.inverse(black_box(pose)));
            }
        })
    });
    group.bench_function("numeric_inverse_nearest", |b| {
        b.iter(|| {
            for case in &cases {
                let q = numeric_ik::inverse_nearest(
                    &chain,
                    black_box(&case.pose),
                    &case.seed,
                    &options,
                );
                let _ = black_box(q);
            }
        })
    });
    group.bench_function("k_jacobian_ik", |b| {
        b.iter(|| {
            for (case, target) in cases.iter().zip(&k_targets) {
                let _ = black_box(peers::k_inverse(
                    &k_solver,
                    &k_arm,
                    black_box(target),
                    &case.seed,
                ));
            }
        })
    });
    group.finish();

    other_robots(c, &options);

    // Tens of LM solves per pose: its own group, so its long iterations do not slow the one above.
    let mut group = c.benchmark_group("kr210_inverse_all_numeric");
    group.throughput(Throughput::Elements(POSES as u64));
    group.sample_size(10);
    group.bench_function("numeric_inverse_all", |b| {
        b.iter(|| {
            for case in &cases {
                let _ = black_box(numeric_ik::inverse::<6>(
                    &chain,
                    black_box(&case.pose),
                    &options,
                ));
            }
        })
    });
    group.finish();
}

/// The UR5 and the Stanford arm: their own poses (64 each, from joints within the limits).
fn other_robots(c: &mut Criterion, options: &NumericIkOptions) {
    let ur5 = load("ur5.yaml");
    let ur5_chain = Chain::new(&ur5);
    let ur5_cases = cases(&ur5, &ur5_chain);
    let ik_geo = peers::IkGeoPeer::new(&ur5);
    let targets: Vec<_> = ur5_cases.iter().map(|c| ik_geo.target(&c.pose)).collect();
    let counts = |f: &dyn Fn(&Isometry3<f64>) -> usize| -> usize {
        ur5_cases.iter().map(|c| f(&c.pose)).sum()
    };
    eprintln!(
        "UR5 solutions over {} poses: inverse (±360°) {}, inverse_branches {}, inverse (±180°) {}, ik-geo {}",
        ur5_cases.len(),
        counts(&|p| Ur5.inverse(p).map_or(0, |s| s.len())),
        counts(&|p| Ur5.inverse_branches(p).map_or(0, |s| s.len())),
        counts(&|p| Ur5HalfTurn.inverse(p).map_or(0, |s| s.len())),
        counts(&|p| ik_geo.inverse(p).len()),
    );
    let mut group = c.benchmark_group("ur5_inverse");
    group.throughput(Throughput::Elements(POSES as u64));
    group.bench_function("generated_inverse_every_turn", |b| {
        b.iter(|| {
            for case in &ur5_cases {
                let _ = black_box(Ur5.inverse(black_box(&case.pose)));
            }
        })
    });
    group.bench_function("generated_inverse_branches", |b| {
        b.iter(|| {
            for case in &ur5_cases {
                let _ = black_box(Ur5.inverse_branches(black_box(&case.pose)));
            }
        })
    });
    group.bench_function("generated_inverse_half_turn_limits", |b| {
        b.iter(|| {
            for case in &ur5_cases {
                let _ = black_box(Ur5HalfTurn.inverse(black_box(&case.pose)));
            }
        })
    });
    group.bench_function("ik_geo_inverse", |b| {
        b.iter(|| {
            for target in &targets {
                black_box(ik_geo.solve(black_box(target)));
            }
        })
    });
    group.bench_function("numeric_inverse_nearest", |b| {
        b.iter(|| {
            for case in &ur5_cases {
                let _ = black_box(numeric_ik::inverse_nearest(
                    &ur5_chain,
                    black_box(&case.pose),
                    &case.seed,
                    options,
                ));
            }
        })
    });
    group.finish();

    let stanford = load("stanford.yaml");
    let stanford_chain = Chain::new(&stanford);
    let stanford_cases = cases(&stanford, &stanford_chain);
    let mut group = c.benchmark_group("stanford_inverse");
    group.throughput(Throughput::Elements(POSES as u64));
    group.bench_function("generated_inverse", |b| {
        b.iter(|| {
            for case in &stanford_cases {
                let _ = black_box(StanfordArm.inverse(black_box(&case.pose)));
            }
        })
    });
    group.bench_function("numeric_inverse_nearest", |b| {
        b.iter(|| {
            for case in &stanford_cases {
                let _ = black_box(numeric_ik::inverse_nearest(
                    &stanford_chain,
                    black_box(&case.pose),
                    &case.seed,
                    options,
                ));
            }
        })
    });
    group.finish();
}

/// Prints how often the seeded numeric solvers reach the tolerance on the benchmark's cases, so
/// their times are read with their success rates.
fn report_convergence(
    cases: &[Case],
    chain: &Chain,
    options: &NumericIkOptions,
    k_arm: &k::SerialChain<f64>,
    k_solver: &k::JacobianIkSolver<f64>,
    k_targets: &[k::Isometry3<f64>],
) {
    let ours = cases
        .iter()
        .filter(|c| numeric_ik::inverse_nearest(chain, &c.pose, &c.seed, options).is_ok())
        .count();
    let theirs = cases
        .iter()
        .zip(k_targets)
        .filter(|(c, t)| peers::k_inverse(k_solver, k_arm, t, &c.seed).is_ok())
        .count();
    eprintln!(
        "seeded numeric IK converged to {NUMERIC_TOLERANCE:e}: dh_runtime {ours}/{}, k {theirs}/{}",
        cases.len(),
        cases.len()
    );
}

/// Prints how many solutions each closed-form solver returns over the cases: the generated solver
/// lists 2π-equivalents within the limits, rs-opw one representative in [-π, π] per branch.
fn report_solution_counts(
    cases: &[Case],
    opw: &peers::OpwPeer,
    opw_limited: &OPWKinematics,
    flange_poses: &[rs_opw_kinematics::kinematic_traits::Pose],
) {
    let generated: usize = cases
        .iter()
        .map(|c| Kr210.inverse(&c.pose).map_or(0, |s| s.len()))
        .sum();
    let unlimited: usize = flange_poses
        .iter()
        .map(|p| opw.kinematics.inverse(p).len())
        .sum();
    let limited: usize = flange_poses
        .iter()
        .map(|p| opw_limited.inverse(p).len())
        .sum();
    eprintln!(
        "solutions over {} poses: generated {generated}, rs-opw {unlimited}, rs-opw with limits {limited}",
        cases.len()
    );
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3))
        .sample_size(30);
    targets = inverse
}
criterion_main!(benches);
