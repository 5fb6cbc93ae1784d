//! Velocity kinematics, every contender on the same 64 joint vectors in one run: the generated
//! `jacobian`, `jacobian_tool` and `forward_with_jacobian` (via `dh_runtime::Jacobian`), the
//! generated `forward` for scale, the numeric `FixedChain::jacobian`, `k`'s `jacobian` on its
//! serial chain and rs-opw-kinematics' `Jacobian::new` (finite differences: one extra pose per
//! joint) for the KR210; the same generated and numeric contenders for the 7-joint KUKA iiwa 14
//! (neither peer models it: rs-opw is 6-joint OPW only, and `robots/benches/peers` builds `k` for
//! the KR210 alone). `iiwa14_numeric_ik` times the numeric solver of `ik: numeric` robots on the
//! generated pose and Jacobian (now) and on the numeric chain (before), from the same seeds.
//!
//! Run with `cargo bench -p robots --bench jacobian`, or `robots/benches/report jacobian` for the
//! table of `robots/README-benchmarks.md`. One iteration evaluates all 64 vectors.

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, BenchmarkGroup, Criterion, Throughput};
use dh_runtime::numeric_ik::{self, NumericIkOptions};
use dh_runtime::rng::SplitMix64;
use dh_runtime::{check, Chain, Description, FixedChain, ForwardKinematics, Jacobian};
use robots::{Iiwa14, Kr210};

#[allow(dead_code)]
mod peers;

/// How many joint vectors each iteration cycles through.
const POSES: usize = 64;

/// A fixed set of joint vectors, uniform within the limits of `description`.
fn joint_vectors<const N: usize>(description: &Description) -> Vec<[f64; N]> {
    let chain = Chain::new(description);
    let mut rng = SplitMix64::new(0x00F0_4A4D);
    (0..POSES)
        .map(|_| check::random_joints(&chain, &mut rng).expect("the robot's joint count"))
        .collect()
}

/// The contenders every robot has: generated forward, jacobian, jacobian_tool,
/// forward_with_jacobian, and the numeric chain's Jacobian.
fn common<const N: usize, R: Jacobian<N>>(
    group: &mut BenchmarkGroup<'_, criterion::measurement::WallTime>,
    robot: &R,
    description: &Description,
    joints: &[[f64; N]],
) {
    let fixed = FixedChain::<N>::from_description(description).expect("the robot's joint count");
    group.bench_function("generated_jacobian", |b| {
        b.iter(|| {
            for q in joints {
                black_box(robot.jacobian(black_box(q)));
            }
        })
    });
    group.bench_function("generated_forward", |b| {
        b.iter(|| {
            for q in joints {
                black_box(robot.forward(black_box(q)));
            }
        })
    });
    group.bench_function("generated_forward_with_jacobian", |b| {
        b.iter(|| {
            for q in joints {
                black_box(robot.forward_with_jacobian(black_box(q)));
            }
        })
    });
    group.bench_function("generated_jacobian_tool", |b| {
        b.iter(|| {
            for q in joints {
                black_box(robot.jacobian_tool(black_box(q)));
            }
        })
    });
    group.bench_function("fixed_chain_jacobian", |b| {
        b.iter(|| {
            for q in joints {
                black_box(fixed.jacobian(black_box(q)));
            }
        })
    });
}

fn kr210(c: &mut Criterion) {
    let description = Kr210::DESCRIPTION;
    let joints = joint_vectors::<6>(&description);
    let opw = peers::OpwPeer::kr210();
    let k_chain = peers::k_kr210(&description);
    let mut group = c.benchmark_group("kr210_jacobian");
    group.throughput(Throughput::Elements(POSES as u64));
    common(&mut group, &Kr210, &description, &joints);
    group.bench_function("k_jacobian", |b| {
        // Setting the joints, then k's Jacobian from its frames (a 6 × 6 `DMatrix`).
        b.iter(|| {
            for q in &joints {
                k_chain.set_joint_positions_unchecked(black_box(q));
                black_box(k::jacobian(&k_chain));
            }
        })
    });
    group.bench_function("rs_opw_jacobian", |b| {
        // Forward differences of rs-opw's own forward kinematics (its flange frame, the step
        // rs-opw's documentation uses).
        b.iter(|| {
            for q in &joints {
                black_box(rs_opw_kinematics::jacobian::Jacobian::new(
                    &opw.kinematics,
                    black_box(q),
                    1e-6,
                ));
            }
        })
    });
    group.finish();
}

fn iiwa14(c: &mut Criterion) {
    let description = Iiwa14::DESCRIPTION;
    let joints = joint_vectors::<7>(&description);
    let mut group = c.benchmark_group("iiwa14_jacobian");
    group.throughput(Throughput::Elements(POSES as u64));
    common(&mut group, &Iiwa14, &description, &joints);
    group.finish();

    // The numeric solver of `ik: numeric` robots, before (on the chain's products) and after (on the
    // generated pose and Jacobian): the same Levenberg–Marquardt iteration from the same seeds, up to
    // 0.05 rad off the joints that reached each pose.
    let chain = Chain::new(&description);
    let poses: Vec<_> = joints.iter().map(|q| Iiwa14.forward(q)).collect();
    let mut rng = SplitMix64::new(0x5EED);
    let seeds: Vec<[f64; 7]> = joints
        .iter()
        .map(|q| q.map(|v| v + rng.uniform(-0.05, 0.05)))
        .collect();
    let options = NumericIkOptions::DEFAULT;
    let mut group = c.benchmark_group("iiwa14_numeric_ik");
    group.throughput(Throughput::Elements(POSES as u64));
    group.bench_function("generated_inverse_nearest", |b| {
        // what an `ik: numeric` robot's `inverse_nearest` runs
        b.iter(|| {
            for (pose, seed) in poses.iter().zip(&seeds) {
                let _ = black_box(numeric_ik::inverse_nearest_generated(
                    &Iiwa14,
                    &description.joints,
                    black_box(pose),
                    black_box(seed),
                    &options,
                ));
            }
        })
    });
    group.bench_function("chain_inverse_nearest", |b| {
        // what it ran before: the same solver on the numeric chain
        b.iter(|| {
            for (pose, seed) in poses.iter().zip(&seeds) {
                let _ = black_box(numeric_ik::inverse_nearest(
                    &chain,
                    black_box(pose),
                    black_box(seed),
                    &options,
                ));
            }
        })
    });
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3))
        .sample_size(50);
    targets = kr210, iiwa14
}
criterion_main!(benches);
