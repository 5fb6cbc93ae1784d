//! Forward kinematics of the KUKA KR210, every contender on the same 64 joint vectors in one run:
//! the generated `robots::Kr210::forward` (via `ForwardKinematics<6>`), the numeric reference
//! `Chain::end_pose`, rs-opw-kinematics' `forward` (closed-form OPW model) and
//! the `k` crate's serial chain, all proven equal to each other by `tests/tests/peers_agree.rs`.
//!
//! `floor_six_trig_sin_cos` and `floor_six_std_sin_cos` are no contenders: they time only the six
//! `sin_cos` calls a pose needs, with the runtime's `trig::sin_cos` that generated code calls, and
//! with std's (the floor under a closed form that uses the standard library's trigonometry).
//!
//! Run with `cargo bench -p robots --bench forward`, or `robots/benches/report forward` for the
//! table of `robots/README-benchmarks.md`. One iteration evaluates all 64 vectors, so the time per
//! pose is the reported time / 64 (criterion also prints it as throughput).

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use dh_runtime::rng::SplitMix64;
use dh_runtime::{check, trig, Chain, ForwardKinematics};
use robots::Kr210;

#[allow(dead_code)]
mod peers;

/// How many joint vectors each iteration cycles through.
const POSES: usize = 64;

/// A fixed set of joint vectors, uniform within the KR210's limits.
fn joint_vectors(chain: &Chain) -> Vec<[f64; 6]> {
    let mut rng = SplitMix64::new(0x00F0_4A4D);
    (0..POSES)
        .map(|_| check::random_joints(chain, &mut rng).expect("six joints"))
        .collect()
}

fn forward(c: &mut Criterion) {
    let description = Kr210::DESCRIPTION;
    let chain = Chain::new(&description);
    let joints = joint_vectors(&chain);
    let opw = peers::OpwPeer::kr210();
    let k_chain = peers::k_kr210(&description);

    let mut group = c.benchmark_group("kr210_forward");
    group.throughput(Throughput::Elements(POSES as u64));
    group.bench_function("generated_forward", |b| {
        b.iter(|| {
            for q in &joints {
                black_box(Kr210.forward(black_box(q)));
            }
        })
    });
    group.bench_function("generated_forward_parts", |b| {
        // The same pose as a rotation matrix and a translation: no conversion to a quaternion.
        b.iter(|| {
            for q in &joints {
                black_box(Kr210::forward_parts(black_box(q)));
            }
        })
    });
    group.bench_function("floor_six_trig_sin_cos", |b| {
        // Not a contender: the six `dh_runtime::trig::sin_cos` calls the generated pose makes, and
        // nothing else.
        b.iter(|| {
            for q in &joints {
                let q = black_box(q);
                black_box(q.map(trig::sin_cos));
            }
        })
    });
    group.bench_function("floor_six_std_sin_cos", |b| {
        // Not a contender: the same six calls with std's `f64::sin_cos` (two libm calls each).
        b.iter(|| {
            for q in &joints {
                let q = black_box(q);
                black_box(q.map(f64::sin_cos));
            }
        })
    });
    group.bench_function("chain_end_pose", |b| {
        b.iter(|| {
            for q in &joints {
                black_box(chain.end_pose(black_box(q)).expect("six joints"));
            }
        })
    });
    group.bench_function("rs_opw_forward", |b| {
        // rs-opw's own pose type: no conversion is timed.
        b.iter(|| {
            for q in &joints {
                black_box(rs_opw_kinematics::kinematic_traits::Kinematics::forward(
                    &opw.kinematics,
                    black_box(q),
                ));
            }
        })
    });
    group.bench_function("k_forward", |b| {
        // Setting the joints and composing the local transforms; k's pose type, no conversion.
        b.iter(|| {
            for q in &joints {
                k_chain.set_joint_positions_unchecked(black_box(q));
                black_box(k_chain.end_transform());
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
    targets = forward
}
criterion_main!(benches);
