//! `dh check ROBOT`: the robot's kinematics held against the numeric chain of its own description.

use std::process::ExitCode;

use dh_runtime::IkMode;
use indicatif::{ProgressBar, ProgressStyle};
use robots::registry::{ForwardCheck, InverseCheck, Robot};
use serde_json::{json, Value};

use crate::error::CliError;
use crate::output::{self, outln};

/// Samples per batch: the bar moves between batches, each batch drawn from its own seed.
const BATCH: usize = 500;

/// Runs the forward and inverse checks of `robot` over `samples` random joint vectors.
pub fn run(robot: &dyn Robot, samples: usize, seed: u64, json: bool) -> Result<ExitCode, CliError> {
    if samples == 0 {
        return Err(CliError::Usage("--samples must be at least 1".into()));
    }
    let batches = samples.div_ceil(BATCH);
    let total = 2 * samples;
    let bar = ProgressBar::new(total as u64);
    bar.set_style(
        ProgressStyle::with_template("{msg:>8} {bar:40} {pos}/{len} samples {elapsed_precise}")
            .unwrap_or_else(|_| ProgressStyle::default_bar()),
    );
    let batch_size = |b: usize| BATCH.min(samples - b * BATCH);
    let batch_seed = |b: usize| seed.wrapping_mul(1_000_003).wrapping_add(b as u64);

    bar.set_message("forward");
    let mut forward: Option<ForwardCheck> = None;
    for b in 0..batches {
        let report = robot.check_forward(batch_size(b), batch_seed(b))?;
        forward = Some(match forward {
            Some(f) => f.merge(report),
            None => report,
        });
        bar.inc(batch_size(b) as u64);
    }
    bar.set_message("inverse");
    let mut inverse: Option<InverseCheck> = None;
    for b in 0..batches {
        let report = robot.check_inverse(batch_size(b), batch_seed(b))?;
        inverse = Some(match inverse {
            Some(i) => i.merge(report),
            None => report,
        });
        bar.inc(batch_size(b) as u64);
    }
    bar.finish_and_clear();

    if json {
        output::print_json(&report_json(robot, forward.as_ref(), inverse.as_ref()));
    } else {
        print_text(robot, forward.as_ref(), inverse.as_ref());
    }
    if let Some(problem) = problem(robot, forward.as_ref(), inverse.as_ref()) {
        return Err(CliError::Failed(format!("`{}`: {problem}", robot.name())));
    }
    Ok(ExitCode::SUCCESS)
}

fn print_text(robot: &dyn Robot, forward: Option<&ForwardCheck>, inverse: Option<&InverseCheck>) {
    let backends = robot.backends();
    if robot.generated_source().is_some() {
        outln!(
            "{} ({}): generated forward kinematics and {} inverse kinematics against the numeric chain",
            robot.description().name,
            robot.name(),
            ik_kind(robot)
        );
    } else {
        outln!(
            "{} ({}): FK: {}, against {}; IK: {}",
            robot.description().name,
            robot.name(),
            backends.forward,
            backends.reference,
            backends.inverse
        );
    }
    if let Some(f) = forward {
        outln!(
            "forward: {} samples, worst error {} m, {} rad",
            f.samples,
            output::sci(f.worst_position),
            output::sci(f.worst_orientation)
        );
    }
    match inverse {
        Some(i) => {
            let checked = i.checked();
            let found = checked - i.misses;
            let skipped = if robot.dof() == 6 {
                format!(" ({} skipped near the wrist singularity)", i.skipped)
            } else {
                String::new()
            };
            outln!(
                "inverse: {checked} round trips{skipped}: source found in {found} ({:.3}%), \
                 nearest returned it in {} ({:.3}%)",
                percent(found, checked),
                checked - i.nearest_misses,
                percent(checked - i.nearest_misses, checked)
            );
            outln!(
                "         {} solutions ({:.2} per pose), {} outside limits, {} errors; \
                 worst error {} m, {} rad",
                i.solutions,
                i.solutions as f64 / checked.max(1) as f64,
                i.outside_limits,
                i.errors,
                output::sci(i.worst_position),
                output::sci(i.worst_orientation)
            );
            if let Some(q) = &i.first_miss {
                outln!("         first miss at q = {q:?}");
            }
            if let Some(e) = &i.first_error {
                outln!("         first error: {e}");
            }
        }
        None => outln!("inverse: not checked"),
    }
}

/// Bound on the forward and reproduction errors for the check to pass (metres, radians).
const TOLERANCE: f64 = 1e-9;

/// What makes the check fail: an error beyond [`TOLERANCE`], a solution outside the limits, or, for
/// closed-form IK (which must find every solution), a missed source vector or an error.
fn problem(
    robot: &dyn Robot,
    forward: Option<&ForwardCheck>,
    inverse: Option<&InverseCheck>,
) -> Option<&'static str> {
    if forward.is_some_and(|f| f.worst_position.max(f.worst_orientation) > TOLERANCE) {
        return Some("forward kinematics differ from the reference (see above)");
    }
    let i = inverse?;
    if i.worst_position.max(i.worst_orientation) > TOLERANCE || i.outside_limits > 0 {
        return Some("some IK solutions do not reproduce their pose or break a limit (see above)");
    }
    // Only generated closed-form IK promises every solution. A redundant arm's `inverse_nearest`
    // is a local search over the family (it can stop at a farther point near singularities of
    // the six joints): its misses are printed, not a failure.
    let closed = robot.description().ik == IkMode::Closed && robot.generated_source().is_some();
    let nearest_misses = if robot.redundancy().is_some() {
        0
    } else {
        i.nearest_misses
    };
    (closed && (i.misses > 0 || i.errors > 0 || nearest_misses > 0))
        .then_some("closed-form IK missed solutions of reachable poses (see above)")
}

/// `closed-form` or `numeric`.
fn ik_kind(robot: &dyn Robot) -> &'static str {
    match robot.description().ik {
        IkMode::Closed => "closed-form",
        IkMode::Numeric => "numeric",
        IkMode::None => "no",
    }
}

fn percent(part: usize, whole: usize) -> f64 {
    if whole == 0 {
        100.0
    } else {
        100.0 * part as f64 / whole as f64
    }
}

fn report_json(
    robot: &dyn Robot,
    forward: Option<&ForwardCheck>,
    inverse: Option<&InverseCheck>,
) -> Value {
    json!({
        "robot": robot.name(),
        "ik": ik_kind(robot),
        "backends": {
            "forward": robot.backends().forward,
            "inverse": robot.backends().inverse,
            "reference": robot.backends().reference,
        },
        "forward": forward.map(|f| json!({
            "samples": f.samples,
            "worst_position": f.worst_position,
            "worst_orientation": f.worst_orientation,
            "worst_q": &*f.worst_q,
        })),
        "inverse": inverse.map(|i| json!({
            "samples": i.samples,
            "skipped": i.skipped,
            "checked": i.checked(),
            "misses": i.misses,
            "nearest_misses": i.nearest_misses,
            "errors": i.errors,
            "solutions": i.solutions,
            "outside_limits": i.outside_limits,
            "worst_position": i.worst_position,
            "worst_orientation": i.worst_orientation,
            "first_miss": i.first_miss.as_deref(),
            "first_error": i.first_error.as_ref().map(|e| e.to_string()),
        })),
    })
}
