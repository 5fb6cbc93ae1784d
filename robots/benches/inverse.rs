//! Inverse kinematics of the KUKA KR210, every contender on the same 64 reachable poses in one run:
//! the generated closed-form `robots::Kr210::inverse` (all solutions within the limits, 2π-equivalents
//! included) and `inverse_nearest`, rs-opw-kinematics' closed-form `inverse` (all solutions; without and with the KR210's limits), the
//! runtime's numeric solver (`dh_runtime::numeric_ik`: nearest from a seed, and all solutions from its
//! deterministic seeds) and the `k` crate's `JacobianIkSolver` from the same seed.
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
use robots::Kr210;
use rs_opw_kinematics::constraints::{Constraints, BY_PREV};
use rs_opw_kinematics::kinematic_traits::Kinematics;
use rs_opw_kinematics::kinematics_impl::OPWKinematics;

#[allow(dead_code)]
mod peers;

/// How many poses each iteration cycles through.
const POSES: usize = 64;

/// Largest seed perturbation per joint for the seeded solvers, radians.
const SEED_OFFSET: f64 = 0.05;

/// Convergence tolerance of both seeded numeric solvers (metres and radians).
const NUMERIC_TOLERANCE: f64 = 1e-10;

fn kr210() -> Description {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/kr210.yaml");
    Description::from_file(path).unwrap_or_else(|e| panic!("{e}"))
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
