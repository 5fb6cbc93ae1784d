//! Inverse kinematics of the 7-joint arms (the iiwa 14 and the Panda, closed form with joint 7
//! held at the free parameter), on the same 64 reachable poses per arm in one run:
//! - `inverse_at`: every solution at the source's own parameter value;
//! - `inverse_nearest`: the closest solution over the whole family to a seed up to 0.05 rad off
//!   the source (the search over the parameter);
//! - the runtime's numeric solver (`numeric_ik::inverse_nearest_generated`, what `ik: numeric`
//!   ran for these arms before) from the same seed, one solution;
//! - rs-opw-kinematics' KR210 `inverse` on the KR210 poses of `benches/inverse.rs`, the yardstick
//!   the targets are relative to.
//!
//! Run with `cargo bench -p robots --bench redundant`. One iteration solves all 64 poses, so the
//! time per pose is the reported time / 64 (criterion also prints it as throughput).

use std::hint::black_box;
use std::time::Duration;

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use dh_runtime::numeric_ik::{inverse_nearest_generated, NumericIkOptions};
use dh_runtime::rng::SplitMix64;
use dh_runtime::{Description, ForwardKinematics, Jacobian, RedundantInverseKinematics};
use robots::{Iiwa14, Panda};
use rs_opw_kinematics::kinematic_traits::Kinematics;

#[allow(dead_code)]
mod peers;
mod redundant_cases;

use redundant_cases::{cases, POSES};

fn arm<K>(c: &mut Criterion, name: &str, robot: &K, description: &Description)
where
    K: RedundantInverseKinematics<7> + Jacobian<7>,
{
    let cases = cases(robot, description);
    let options = NumericIkOptions::DEFAULT;
    let mut group = c.benchmark_group(format!("{name}_redundant"));
    group.throughput(Throughput::Elements(POSES as u64));
    group.bench_function("inverse_at", |b| {
        b.iter(|| {
            for case in &cases {
                let free = robot.free_of(&case.source);
                let _ = black_box(robot.inverse_at(black_box(&case.pose), black_box(free)));
            }
        })
    });
    group.bench_function("inverse_nearest", |b| {
        b.iter(|| {
            for case in &cases {
                let _ = black_box(robot.inverse_nearest(black_box(&case.pose), &case.seed));
            }
        })
    });
    group.bench_function("numeric_inverse_nearest", |b| {
        b.iter(|| {
            for case in &cases {
                let _ = black_box(inverse_nearest_generated(
                    robot,
                    &description.joints,
                    black_box(&case.pose),
                    &case.seed,
                    &options,
                ));
            }
        })
    });
    group.finish();
}

fn redundant(c: &mut Criterion) {
    arm(c, "iiwa14", &Iiwa14, &Iiwa14::DESCRIPTION);
    arm(c, "panda", &Panda, &Panda::DESCRIPTION);

    // The yardstick: rs-opw's KR210 `inverse` on 64 KR210 poses, in the same run.
    let opw = peers::OpwPeer::kr210();
    let mut rng = SplitMix64::new(0x1A7E_45E5);
    let description = robots::Kr210::DESCRIPTION;
    let poses: Vec<_> = (0..POSES)
        .map(|_| {
            let q: [f64; 6] = std::array::from_fn(|j| {
                let (lower, upper) = description.joints[j].sample_range();
                rng.uniform(lower, upper)
            });
            opw.flange_pose(&robots::Kr210.forward(&q))
        })
        .collect();
    let mut group = c.benchmark_group("kr210_rs_opw_yardstick");
    group.throughput(Throughput::Elements(POSES as u64));
    group.bench_function("rs_opw_inverse", |b| {
        b.iter(|| {
            for pose in &poses {
                black_box(opw.kinematics.inverse(black_box(pose)));
            }
        })
    });
    group.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .warm_up_time(Duration::from_secs(1))
        .measurement_time(Duration::from_secs(3));
    targets = redundant
}
criterion_main!(benches);
