//! The compile-time self-check: before any code is emitted, the emitted function bodies (run by a
//! small interpreter, [`interpret`]) and every documented matrix are evaluated at several joint
//! vectors and compared with the plain numeric product of the DH matrices ([`dh_runtime::Chain`]).
//! A mismatch is a compile error naming the entry.

pub(crate) mod interpret;

use dh_runtime::check::sample_range;
use dh_runtime::nalgebra::{Isometry3, Matrix4};
use dh_runtime::rng::SplitMix64;
use dh_runtime::{chain, Chain, Description};

use crate::codegen::{Bodies, Body};
use crate::symbolic::model::{Model, Reference};

use interpret::Compiled;

/// The three bodies, parsed once.
struct Programs {
    forward: Compiled,
    frames: Compiled,
    links: Compiled,
}

/// Joint vectors checked: the zero vector, then random vectors within the limits.
const SAMPLES: usize = 8;

/// Largest accepted difference per entry, relative to `1 + |reference|`: far above rounding (1e-15),
/// far below any real mistake.
const TOLERANCE: f64 = 1e-9;

/// Checks the emitted `bodies` and the shown matrices of `model` against the numeric chain of
/// `description`.
pub fn run(description: &Description, model: &Model, bodies: &Bodies) -> Result<(), String> {
    let compile = |body: &Body| Compiled::new(&body.statements, &body.entries);
    let programs = Programs {
        forward: compile(&bodies.forward)?,
        frames: compile(&bodies.frames)?,
        links: compile(&bodies.links)?,
    };
    let chain = Chain::new(description);
    let mut rng = SplitMix64::new(0x5e1f_c8ec);
    for sample in 0..SAMPLES {
        let q: Vec<f64> = description
            .joints
            .iter()
            .map(|joint| {
                let (lower, upper) = sample_range(joint);
                if sample == 0 {
                    0.0_f64.clamp(lower, upper)
                } else {
                    rng.uniform(lower, upper)
                }
            })
            .collect();
        check_at(&chain, model, &programs, &q)?;
    }
    Ok(())
}

fn check_at(chain: &Chain, model: &Model, programs: &Programs, q: &[f64]) -> Result<(), String> {
    let links: Vec<Isometry3<f64>> = (0..q.len())
        .map(|i| chain.link_transform(i, q[i]).expect("index below dof"))
        .collect();
    let end = chain.end_pose(q).map_err(|e| e.to_string())?;
    let frames = chain.frames(q).map_err(|e| e.to_string())?;
    let product = |k: usize| {
        links[..k]
            .iter()
            .fold(Isometry3::identity(), |acc, l| acc * l)
    };

    compare_program("the tool pose (`forward`)", &programs.forward, &[end], q)?;
    compare_program("frame (`frames`)", &programs.frames, &frames, q)?;
    compare_program(
        "link transform (`link_transforms`)",
        &programs.links,
        &links,
        q,
    )?;
    for shown in &model.shown {
        let reference = match &shown.reference {
            Reference::Link(i) => links[*i],
            Reference::Frame(k) => product(*k),
            Reference::Full => end,
            Reference::Fixed(list) => chain::compose(list),
        };
        compare(
            &shown.name,
            &shown.transform.eval(q),
            &reference.to_homogeneous(),
            q,
        )?;
    }
    Ok(())
}

fn compare_program(
    what: &str,
    program: &Compiled,
    references: &[Isometry3<f64>],
    q: &[f64],
) -> Result<(), String> {
    let outputs = program.run(q)?;
    for (n, (generated, reference)) in outputs.iter().zip(references).enumerate() {
        let name = if references.len() > 1 {
            format!("{what} {n}")
        } else {
            what.to_string()
        };
        compare(&name, generated, &reference.to_homogeneous(), q)?;
    }
    Ok(())
}

fn compare(
    name: &str,
    generated: &[[f64; 4]; 3],
    reference: &Matrix4<f64>,
    q: &[f64],
) -> Result<(), String> {
    for (i, row) in generated.iter().enumerate() {
        for (j, &value) in row.iter().enumerate() {
            let expected = reference[(i, j)];
            let difference = (value - expected).abs();
            let within = difference <= TOLERANCE * (1.0 + expected.abs());
            // a NaN on either side is a mismatch too
            if !within || difference.is_nan() {
                return Err(format!(
                    "dh-macro self-check failed: entry (row {}, column {}) of {name} at q = {q:?} \
                     evaluates to {value:e}, but the product of the DH matrices gives {expected:e}; \
                     no code was generated. This is a bug in dh-macro: please report it with the \
                     YAML file.",
                    i + 1,
                    j + 1
                ));
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::symbolic::plan::Plan;
    use crate::test_robots;

    #[test]
    fn generated_expressions_agree_with_the_chain() {
        for description in [
            test_robots::kr210(),
            test_robots::mixed(),
            test_robots::planar(5),
            test_robots::snake(9),
            test_robots::snake(64),
        ] {
            let model = Model::new(&description);
            let plan = Plan::new(&model);
            run(&description, &model, &Bodies::new(&plan)).unwrap();
        }
    }

    #[test]
    fn a_wrong_expression_is_reported_by_entry() {
        let description = test_robots::kr210();
        let model = Model::new(&description);
        let mut plan = Plan::new(&model);
        // corrupt one entry of the tool pose: replace r12 by r11
        let output = &mut plan.forward.outputs[0];
        output.rotation[0][1] = output.rotation[0][0];
        let message = run(&description, &model, &Bodies::new(&plan)).unwrap_err();
        assert!(
            message.contains("entry (row 1, column 2) of the tool pose"),
            "{message}"
        );
    }
}
