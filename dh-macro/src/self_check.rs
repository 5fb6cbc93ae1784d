//! The compile-time self-checks: before any code is emitted, the emitted function bodies (run by a
//! small interpreter, [`interpret`]) and every documented matrix are evaluated at several joint
//! vectors and compared with the plain numeric product of the DH matrices ([`dh_runtime::Chain`]),
//! and the closed-form IK plan is run at sample joint vectors ([`inverse`]). A mismatch is a
//! compile error naming the entry or the step.

pub(crate) mod interpret;
mod inverse;
mod syntax;

pub use inverse::run as inverse;
pub use inverse::run_arm_angle as inverse_arm_angle;
pub use inverse::run_redundant as inverse_redundant;

use dh_runtime::nalgebra::{DMatrix, Isometry3, Matrix4, Vector3};
use dh_runtime::rng::SplitMix64;
use dh_runtime::{chain, Chain, Description};

use crate::symbolic::model::{Model, Reference};

use interpret::Compiled;
use proc_macro2::TokenStream;

/// The emitted function bodies, parsed once: everything a generated forward-kinematics function
/// computes, including the assembly of its entries into `Matrix3`, `Vector3` and `Isometry3`
/// (which `Isometry3` then turns into a quaternion; that conversion is nalgebra's, not emitted).
struct Programs {
    forward: Compiled,
    forward_sin_cos: Option<Compiled>,
    frames: Compiled,
    links: Compiled,
    jacobian: Compiled,
    jacobian_tool: Compiled,
    forward_with_jacobian: Compiled,
}

/// The bodies of the functions of the items' `impl` blocks, by name, as emitted (read only when
/// checked).
struct Bodies {
    functions: Vec<(String, TokenStream)>,
}

impl Bodies {
    fn find(items: &TokenStream) -> Self {
        Bodies {
            functions: syntax::functions(items),
        }
    }

    /// The body of the one function named `name`, if there is one, read and compiled.
    fn optional(&self, name: &str) -> Result<Option<Compiled>, String> {
        let mut found = self.functions.iter().filter(|(n, _)| n == name);
        match (found.next(), found.next()) {
            (Some((_, body)), None) => Ok(Some(Compiled::function(&syntax::block(body.clone())?)?)),
            (None, _) => Ok(None),
            (Some(_), Some(_)) => Err(format!(
                "dh-macro generated two functions `{name}`; this is a bug in dh-macro"
            )),
        }
    }

    /// The body of the one function named `name`, read and compiled.
    fn get(&self, name: &str) -> Result<Compiled, String> {
        self.optional(name)?.ok_or_else(|| {
            format!("dh-macro generated no function `{name}`; this is a bug in dh-macro")
        })
    }
}

/// Joint vectors checked: the zero vector, then random vectors within the limits.
const SAMPLES: usize = 8;

/// Largest accepted difference per entry, relative to `1 + |reference|`: far above rounding (1e-15),
/// far below any real mistake.
const TOLERANCE: f64 = 1e-9;

/// Checks the emitted function bodies (`forward_parts`, `forward_parts_sin_cos`, `frames`,
/// `link_transforms`, the three Jacobian functions, each as emitted, result assembly included),
/// found in `items`, the generated forward-kinematics items as emitted, and the shown matrices of
/// `model` against the numeric chain of `description`.
pub fn run(description: &Description, model: &Model, items: &TokenStream) -> Result<(), String> {
    let bodies = Bodies::find(items);
    let programs = Programs {
        forward: bodies.get("forward_parts")?,
        forward_sin_cos: bodies.optional("forward_parts_sin_cos")?,
        frames: bodies.get("frames")?,
        links: bodies.get("link_transforms")?,
        jacobian: bodies.get("jacobian")?,
        jacobian_tool: bodies.get("jacobian_tool")?,
        forward_with_jacobian: bodies.get("forward_with_jacobian")?,
    };
    let chain = Chain::new(description);
    let mut rng = SplitMix64::new(0x5e1f_c8ec);
    for sample in 0..SAMPLES {
        let q: Vec<f64> = description
            .joints
            .iter()
            .map(|joint| {
                let (lower, upper) = joint.sample_range();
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
    let frames = chain.frames(q).map_err(|e| e.to_string())?;
    // the last frame is the end pose, computed as `Chain::end_pose` computes it
    let end = *frames.last().expect("frames end with the tool");
    // products[k]: the product of DH rows 0..k, left to right from the identity
    let mut products = vec![Isometry3::identity()];
    for link in &links {
        products.push(products.last().expect("starts with the identity") * link);
    }
    let jacobian = chain.jacobian(q).map_err(|e| e.to_string())?;

    let pose = compare_program("the tool pose (`forward`)", &programs.forward, &[end], q)?;
    if let Some(program) = &programs.forward_sin_cos {
        let sin_cos: Vec<(f64, f64)> = q.iter().map(|&x| dh_runtime::trig::sin_cos(x)).collect();
        let outputs = program.run_sin_cos(&sin_cos)?;
        compare(
            "the tool pose from sines and cosines (`forward_parts_sin_cos`)",
            &outputs[0],
            &end.to_homogeneous(),
            q,
        )?;
    }
    compare_program("frame (`frames`)", &programs.frames, &frames, q)?;
    compare_program(
        "link transform (`link_transforms`)",
        &programs.links,
        &links,
        q,
    )?;
    check_jacobians(programs, &pose[0], &jacobian, &end, q)?;
    if let Some(symbolic) = &model.jacobian {
        compare_jacobian(
            "the symbolic Jacobian (`SYMBOLIC_JACOBIAN_TEXT`)",
            &symbolic.eval(q),
            &jacobian,
            q,
        )?;
    }
    for shown in &model.shown {
        let reference = match &shown.reference {
            Reference::Link(i) => links[*i],
            Reference::Frame(k) => products[*k],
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

/// The emitted Jacobians against the chain's, `base` (the tool-frame one rotated by the chain's
/// tool rotation, from `end`), and `forward_with_jacobian` against `pose` (what `forward_parts`
/// returned at `q`) and `jacobian`: the same entries, bit for bit, since they are the same nodes
/// of one graph.
fn check_jacobians(
    programs: &Programs,
    pose: &[[f64; 4]; 3],
    base: &DMatrix<f64>,
    end: &Isometry3<f64>,
    q: &[f64],
) -> Result<(), String> {
    let inverse = end.rotation.inverse();
    let mut tool = base.clone();
    for mut column in tool.column_iter_mut() {
        let linear = inverse * Vector3::new(column[0], column[1], column[2]);
        let angular = inverse * Vector3::new(column[3], column[4], column[5]);
        for k in 0..3 {
            column[k] = linear[k];
            column[k + 3] = angular[k];
        }
    }
    let jacobian = programs.jacobian.run_values(q)?;
    compare_jacobian("the Jacobian (`jacobian`)", &jacobian[0], base, q)?;
    let jacobian_tool = programs.jacobian_tool.run_values(q)?;
    compare_jacobian(
        "the tool-frame Jacobian (`jacobian_tool`)",
        &jacobian_tool[0],
        &tool,
        q,
    )?;
    let both = programs.forward_with_jacobian.run_values(q)?;
    let pose: Vec<f64> = pose.iter().flatten().copied().collect();
    let bitwise = |a: &[f64], b: &[f64]| {
        a.len() == b.len() && a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
    };
    if both.len() != 2 || !bitwise(&both[0], &pose) || !bitwise(&both[1], &jacobian[0]) {
        return Err(format!(
            "dh-macro self-check failed: `forward_with_jacobian` at q = {q:?} differs from \
             `forward_parts` and `jacobian`; no code was generated. This is a bug in dh-macro: \
             please report it with the YAML file."
        ));
    }
    Ok(())
}

/// Column-major `generated` against `reference`, entry by entry.
fn compare_jacobian(
    what: &str,
    generated: &[f64],
    reference: &DMatrix<f64>,
    q: &[f64],
) -> Result<(), String> {
    if generated.len() != reference.len() {
        return Err(format!(
            "dh-macro self-check failed: {what} has {} entries, the chain's {}; this is a bug in \
             dh-macro",
            generated.len(),
            reference.len()
        ));
    }
    for (n, (&value, &expected)) in generated.iter().zip(reference.iter()).enumerate() {
        let difference = (value - expected).abs();
        // written so that a NaN fails the check too
        let agrees = difference <= TOLERANCE * (1.0 + expected.abs());
        if !agrees {
            return Err(format!(
                "dh-macro self-check failed: entry (row {}, column {}) of {what} at q = {q:?} \
                 evaluates to {value:e}, but the numeric chain's Jacobian gives {expected:e}; no \
                 code was generated. This is a bug in dh-macro: please report it with the YAML \
                 file.",
                n % 6 + 1,
                n / 6 + 1
            ));
        }
    }
    Ok(())
}

/// Runs `program` at `q` and compares its outputs with `references`; returns the outputs.
fn compare_program(
    what: &str,
    program: &Compiled,
    references: &[Isometry3<f64>],
    q: &[f64],
) -> Result<Vec<[[f64; 4]; 3]>, String> {
    let outputs = program.run(q)?;
    for (n, (generated, reference)) in outputs.iter().zip(references).enumerate() {
        let name = if references.len() > 1 {
            format!("{what} {n}")
        } else {
            what.to_string()
        };
        compare(&name, generated, &reference.to_homogeneous(), q)?;
    }
    Ok(outputs)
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
    use crate::codegen::{self, Functions};
    use crate::symbolic::plan::Plan;
    use crate::test_robots;

    fn functions(plan: &Plan) -> Functions {
        Functions::new(&codegen::Bodies::new(plan))
    }

    /// The self-check of the items emitted from `functions`, parsed as the derive parses them.
    fn check(
        description: &Description,
        model: &Model,
        plan: &Plan,
        functions: &Functions,
    ) -> Result<(), String> {
        let ident: syn::Ident = syn::parse_quote!(Robot);
        let forward = codegen::forward(description, model, plan, functions, &ident, "robot.yaml");
        run(description, model, &forward.code)
    }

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
            check(&description, &model, &plan, &functions(&plan)).unwrap();
        }
    }

    #[test]
    fn a_missing_function_is_reported() {
        let description = test_robots::kr210();
        let model = Model::new(&description);
        let items = quote::quote! { impl Robot { fn frames() {} } };
        let message = run(&description, &model, &items).unwrap_err();
        assert!(message.contains("no function `forward_parts`"), "{message}");
    }

    #[test]
    fn a_wrong_expression_is_reported_by_entry() {
        let description = test_robots::kr210();
        let model = Model::new(&description);
        let mut plan = Plan::new(&model);
        // corrupt one entry of the tool pose: replace r12 by r11
        let output = &mut plan.forward.outputs[0];
        output.rotation[0][1] = output.rotation[0][0];
        let message = check(&description, &model, &plan, &functions(&plan)).unwrap_err();
        assert!(
            message.contains("entry (row 1, column 2) of the tool pose"),
            "{message}"
        );
    }

    /// A wrong Jacobian node is reported with its entry, and so is a wrong assembly of each of the
    /// three Jacobian functions.
    #[test]
    fn a_wrong_jacobian_is_reported() {
        let description = test_robots::kr210();
        let model = Model::new(&description);
        let mut plan = Plan::new(&model);
        // column 2's angular z entry takes column 1's
        plan.velocity.base[1][5] = plan.velocity.base[0][5];
        let message = check(&description, &model, &plan, &functions(&plan)).unwrap_err();
        assert!(
            message.contains("entry (row 6, column 2) of the Jacobian (`jacobian`)"),
            "{message}"
        );

        let plan = Plan::new(&model);
        type Corruption = fn(&mut Functions);
        let cases: [(&str, Corruption); 3] = [
            ("of the Jacobian (`jacobian`)", |f| {
                f.velocity.jacobian = swap(&f.velocity.jacobian)
            }),
            ("of the tool-frame Jacobian (`jacobian_tool`)", |f| {
                f.velocity.jacobian_tool = swap(&f.velocity.jacobian_tool)
            }),
            ("`forward_with_jacobian`", |f| {
                f.velocity.forward_with_jacobian = swap(&f.velocity.forward_with_jacobian)
            }),
        ];
        for (what, corrupt) in cases {
            let mut corrupted = functions(&plan);
            corrupt(&mut corrupted);
            let message = check(&description, &model, &plan, &corrupted).unwrap_err();
            assert!(message.contains(what), "{what}: {message}");
        }
    }

    /// Swaps the first two entries of the first Jacobian column in `body`.
    fn swap(body: &proc_macro2::TokenStream) -> proc_macro2::TokenStream {
        let text = body.to_string();
        let at = text.find("ArrayStorage ([[").expect("a Jacobian") + "ArrayStorage ([[".len();
        let rest = &text[at..];
        let first = rest.find(',').unwrap();
        let second = rest[first + 1..].find(',').unwrap() + first + 1;
        format!(
            "{}{},{},{}",
            &text[..at],
            &rest[first + 1..second],
            &rest[..first],
            &rest[second + 1..]
        )
        .parse()
        .unwrap()
    }

    /// Swaps the first two arguments of the first `Matrix3::new` in `body`: a wrong assembly.
    fn swap_first_two_matrix_entries(body: &proc_macro2::TokenStream) -> proc_macro2::TokenStream {
        let text = body.to_string();
        let at = text.find("Matrix3 :: new (").expect("a Matrix3") + "Matrix3 :: new (".len();
        let rest = &text[at..];
        let first = rest.find(',').unwrap();
        let second = rest[first + 1..].find(',').unwrap() + first + 1;
        let swapped = format!(
            "{}{},{},{}",
            &text[..at],
            &rest[first + 1..second],
            &rest[..first],
            &rest[second + 1..]
        );
        swapped.parse().unwrap()
    }

    /// Fault injection into each emitted function body's assembly: every one is checked.
    #[test]
    fn a_wrong_assembly_is_reported_in_every_function() {
        let description = test_robots::kr210();
        let model = Model::new(&description);
        let plan = Plan::new(&model);
        type Corruption = fn(&mut Functions);
        let cases: [(&str, Corruption); 4] = [
            ("of the tool pose (`forward`)", |f| {
                f.forward_parts = swap_first_two_matrix_entries(&f.forward_parts)
            }),
            ("`forward_parts_sin_cos`", |f| {
                let body = f.forward_parts_sin_cos.as_ref().unwrap();
                f.forward_parts_sin_cos = Some(swap_first_two_matrix_entries(body));
            }),
            ("of frame (`frames`) 0", |f| {
                f.frames = swap_first_two_matrix_entries(&f.frames)
            }),
            ("of link transform (`link_transforms`) 0", |f| {
                f.link_transforms = swap_first_two_matrix_entries(&f.link_transforms)
            }),
        ];
        for (what, corrupt) in cases {
            let mut corrupted = functions(&plan);
            corrupt(&mut corrupted);
            let message = check(&description, &model, &plan, &corrupted).unwrap_err();
            assert!(message.contains(what), "{what}: {message}");
        }
    }
}
