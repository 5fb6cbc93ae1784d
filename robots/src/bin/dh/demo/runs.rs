//! `dh demo --runs N`: the simulator's whole task many times — a random shelf slot each run, the
//! four stages of Figure 5 — what the write-up could not quantify ("the performance of pick and
//! place operation was not quantified for more runs because the computer was slow").
//!
//! Slots are drawn in shuffled rounds of nine (each round a seeded permutation of the slots), so
//! that every slot is covered once `N ≥ 9` and no slot runs more than once more than another.
//! Each run starts with the arm at its start pose (the zero configuration), as the simulator resets
//! it, and is solved by every strategy compared (`inverse_nearest`, the naive first solution and,
//! with `--wrist hold`, the wrist-hold transport).

use std::fmt::Write as _;
use std::path::Path;
use std::process::ExitCode;
use std::time::{Duration, Instant};

use dh_runtime::rng::SplitMix64;
use robots::registry::Robot;
use serde_json::{json, Map, Value};

use super::single::ratio;
use super::solve::{self, Strategy, Trace};
use super::trajectory::{self, SHELF_SLOTS};
use crate::error::CliError;
use crate::output::{self, out, outln};
use crate::plot::{self, SlotCell};

/// One run: its slot and its trajectory solved by each strategy.
struct Run {
    /// 0-based index into [`SHELF_SLOTS`].
    slot: usize,
    /// Poses in the trajectory.
    poses: usize,
    /// The strategies compared, in table order (`Nearest` first).
    strategies: &'static [Strategy],
    /// One trace per entry of `strategies`.
    traces: Vec<Trace>,
    /// The indices of the grasp and the drop poses.
    grasp_and_drop: [usize; 2],
}

impl Run {
    fn trace(&self, strategy: Strategy) -> &Trace {
        let index = self
            .strategies
            .iter()
            .position(|s| *s == strategy)
            .expect("every strategy is solved");
        &self.traces[index]
    }

    fn failures(&self) -> usize {
        self.traces.iter().map(|t| t.failures.len()).sum()
    }
}

/// The slots of `runs` runs drawn from `seed`: shuffled rounds of the nine.
fn slot_schedule(runs: usize, seed: u64) -> Vec<usize> {
    let mut rng = SplitMix64::new(seed);
    let mut schedule = Vec::with_capacity(runs);
    while schedule.len() < runs {
        let mut round: [usize; 9] = std::array::from_fn(|i| i);
        for i in (1..round.len()).rev() {
            let j = (rng.next_u64() % (i as u64 + 1)) as usize;
            round.swap(i, j);
        }
        schedule.extend(round);
    }
    schedule.truncate(runs);
    schedule
}

/// Runs the task `runs` times and reports; writes `runs.csv` and `runs.svg` into `out`.
pub fn run(
    robot: &dyn Robot,
    runs: usize,
    seed: u64,
    out: &Path,
    json: bool,
    strategies: &'static [Strategy],
) -> Result<ExitCode, CliError> {
    let started = Instant::now();
    let start = vec![0.0; robot.dof()];
    let mut results = Vec::with_capacity(runs);
    for slot in slot_schedule(runs, seed) {
        let waypoints = trajectory::pick_and_place(SHELF_SLOTS[slot]);
        let traces = strategies
            .iter()
            .map(|&strategy| solve::solve(robot, &waypoints, strategy, &start))
            .collect::<Result<Vec<_>, _>>()?;
        let [_, (_, grasp), _, (_, drop)] = trajectory::snapshots(&waypoints);
        results.push(Run {
            slot,
            poses: waypoints.len(),
            strategies,
            traces,
            grasp_and_drop: [grasp, drop],
        });
    }
    let wall = started.elapsed();

    std::fs::create_dir_all(out).map_err(|e| CliError::io(out, e))?;
    let csv_path = out.join("runs.csv");
    let svg_path = out.join("runs.svg");
    std::fs::write(&csv_path, runs_csv(robot, &results, &start))
        .map_err(|e| CliError::io(&csv_path, e))?;
    draw_runs(&results, strategies, &svg_path)?;

    if json {
        output::print_json(&summary_json(
            robot, &results, &start, seed, wall, strategies,
        ));
    } else {
        out!(
            "{}",
            summary(robot, &results, &start, seed, wall, strategies)
        );
        outln!("wrote {} and {}", csv_path.display(), svg_path.display());
    }
    let failures: Vec<String> = results
        .iter()
        .enumerate()
        .flat_map(|(r, run)| {
            run.traces.iter().flat_map(move |trace| {
                trace.failures.iter().map(move |(_, why)| {
                    format!("run {} ({}): {why}", r + 1, trace.strategy.name())
                })
            })
        })
        .collect();
    if failures.is_empty() {
        return Ok(ExitCode::SUCCESS);
    }
    for f in &failures {
        eprintln!("{f}");
    }
    Err(CliError::Failed(format!(
        "{} IK failures in {runs} runs",
        failures.len()
    )))
}

/// Worst end-effector position, orientation and wrist-centre errors over `traces`.
fn worst_of<'a>(traces: impl Iterator<Item = &'a Trace> + Clone) -> (f64, f64, f64) {
    let worst = |f: fn(&solve::Step) -> f64| traces.clone().map(|t| t.worst(f)).fold(0.0, f64::max);
    (
        worst(|s| s.position_error),
        worst(|s| s.orientation_error),
        worst(|s| s.wrist_error),
    )
}

/// Total joint travel per joint of `strategy` over all runs.
fn total_travel(results: &[Run], strategy: Strategy, start: &[f64]) -> Vec<f64> {
    let mut total = vec![0.0; start.len()];
    for run in results {
        let (travel, _) = run.trace(strategy).travel(start);
        for (t, v) in total.iter_mut().zip(travel) {
            *t += v;
        }
    }
    total
}

/// Median and mean IK time per pose (µs) of `strategy` over all runs.
fn times(results: &[Run], strategy: Strategy) -> (f64, f64) {
    let mut all: Vec<f64> = results
        .iter()
        .flat_map(|r| r.trace(strategy).sorted_micros())
        .collect();
    all.sort_by(f64::total_cmp);
    let mean = all.iter().sum::<f64>() / all.len().max(1) as f64;
    (all.get(all.len() / 2).copied().unwrap_or(0.0), mean)
}

/// The wrist-hold strategy's goals over all runs: the worst distance of the gripper from its
/// commanded position at any pose, and the worst orientation error at the grasp and at the drop.
fn hold_goals(results: &[Run]) -> (f64, f64, f64) {
    let mut worst = (0.0f64, 0.0f64, 0.0f64);
    for run in results {
        let trace = run.trace(Strategy::WristHold);
        let [grasp, drop] = run.grasp_and_drop;
        worst.0 = worst.0.max(trace.worst(|s| s.position_error));
        worst.1 = worst.1.max(trace.steps[grasp].orientation_error);
        worst.2 = worst.2.max(trace.steps[drop].orientation_error);
    }
    worst
}

/// The least wrist travel (joints 4–6, rad) that reaches the wrist-hold strategy's own grasp and
/// drop configurations, summed over the runs: each joint straight from the start to the grasp and
/// from there to the drop. What no strategy reaching those two configurations can go below.
fn direct_wrist_travel(results: &[Run], start: &[f64]) -> f64 {
    let mut total = 0.0;
    for run in results {
        let trace = run.trace(Strategy::WristHold);
        let [grasp, drop] = run.grasp_and_drop;
        let (g, d) = (&trace.steps[grasp].joints, &trace.steps[drop].joints);
        total += (3..6)
            .map(|j| (g[j] - start[j]).abs() + (d[j] - g[j]).abs())
            .sum::<f64>();
    }
    total
}

fn summary(
    robot: &dyn Robot,
    results: &[Run],
    start: &[f64],
    seed: u64,
    wall: Duration,
    strategies: &[Strategy],
) -> String {
    let mut text = String::new();
    let poses: usize = results.iter().map(|r| r.poses).sum();
    let _ = writeln!(
        text,
        "{}: pick and place, {} runs (seed {seed}), {poses} poses; every pose solved by {}; \
         {:.2} s in all",
        robot.description().name,
        results.len(),
        strategies
            .iter()
            .map(|s| s.name())
            .collect::<Vec<_>>()
            .join(", "),
        wall.as_secs_f64()
    );
    let _ = writeln!(
        text,
        "\nrun  slot  position (m)          poses  failures  worst end effector (m, rad)  \
         wrist centre (m)  nearest µs (median)"
    );
    for (r, run) in results.iter().enumerate() {
        let (position, orientation, wrist) = worst_of(run.traces.iter());
        let [x, y, z] = SHELF_SLOTS[run.slot];
        let micros = run.trace(Strategy::Nearest).sorted_micros();
        let _ = writeln!(
            text,
            "{:>3}  {:>4}  ({x:.2}, {y:>5.2}, {z:.3})  {:>5}  {:>8}  {:>9} {:>9}          {:>9}  {:>8.2}",
            r + 1,
            run.slot + 1,
            run.poses,
            run.failures(),
            output::sci(position),
            output::sci(orientation),
            output::sci(wrist),
            micros.get(micros.len() / 2).copied().unwrap_or(0.0),
        );
    }

    let _ = writeln!(
        text,
        "\nslot  position (m)           runs  failures  worst end effector (m)"
    );
    for (slot, [x, y, z]) in SHELF_SLOTS.iter().enumerate() {
        let of_slot: Vec<&Run> = results.iter().filter(|r| r.slot == slot).collect();
        let (position, _, _) = worst_of(of_slot.iter().flat_map(|r| r.traces.iter()));
        let _ = writeln!(
            text,
            "{:>4}  ({x:.2}, {y:>5.2}, {z:.3})  {:>5}  {:>8}  {:>9}",
            slot + 1,
            of_slot.len(),
            of_slot.iter().map(|r| r.failures()).sum::<usize>(),
            if of_slot.is_empty() {
                "-".to_string()
            } else {
                output::sci(position)
            }
        );
    }

    let (position, orientation, wrist) = worst_of(results.iter().flat_map(|r| r.traces.iter()));
    let failures: usize = results.iter().map(Run::failures).sum();
    let _ = writeln!(
        text,
        "\nin all: {poses} poses per strategy, {failures} IK failures; worst end effector {} m, \
         {} rad; worst wrist centre {} m",
        output::sci(position),
        output::sci(orientation),
        output::sci(wrist)
    );
    for &strategy in strategies {
        let (median, mean) = times(results, strategy);
        let _ = writeln!(
            text,
            "time per pose, {:<10} median {median:.2} µs, mean {mean:.2} µs",
            strategy.name()
        );
    }

    let travel: Vec<Vec<f64>> = strategies
        .iter()
        .map(|&s| total_travel(results, s, start))
        .collect();
    let _ = writeln!(
        text,
        "\njoint travel over all runs (rad), each run from the start configuration"
    );
    let mut header = format!("{:<10}", "joint");
    for strategy in strategies {
        let _ = write!(header, " {:>12}", strategy.name());
    }
    // Every other strategy against inverse_nearest (the first column).
    for strategy in &strategies[1..] {
        let _ = write!(header, " {:>19}", format!("{}/nearest", strategy.name()));
    }
    let _ = writeln!(text, "{header}");
    let mut row = |label: &str, pick: &dyn Fn(&[f64]) -> f64| {
        let mut line = format!("{label:<10}");
        for t in &travel {
            let _ = write!(line, " {:>12.3}", pick(t));
        }
        for t in &travel[1..] {
            let _ = write!(line, " {:>19}", ratio(pick(t), pick(&travel[0])));
        }
        let _ = writeln!(text, "{line}");
    };
    for (j, name) in robot.joint_names().iter().enumerate() {
        row(name, &|t| t[j]);
    }
    row("all", &|t| t.iter().sum());
    if robot.dof() == 6 {
        row("wrist 4-6", &|t| t[3..6].iter().sum());
    }
    if let Some(hold) = strategies.iter().position(|s| *s == Strategy::WristHold) {
        let wrist = |t: &[f64]| t[3..6].iter().sum::<f64>();
        let share = wrist(&travel[hold]) / wrist(&travel[0]).max(f64::MIN_POSITIVE);
        let (path, grasp, drop) = hold_goals(results);
        let _ = writeln!(
            text,
            "\nwrist-hold: wrist travel {:.1}% of inverse_nearest's (goal at most 25%); gripper \
             within {} m of its commanded path (goal 1e-12); orientation error at the grasp {} rad, \
             at the drop {} rad",
            100.0 * share,
            output::sci(path),
            output::sci(grasp),
            output::sci(drop)
        );
        let _ = writeln!(
            text,
            "the wrist configurations the grasp and the drop need, joint by joint straight from the \
             start to the grasp to the drop: {:.3} rad ({:.1}% of inverse_nearest's wrist travel)",
            direct_wrist_travel(results, start),
            100.0 * direct_wrist_travel(results, start) / wrist(&travel[0]).max(f64::MIN_POSITIVE)
        );
    }
    text
}

fn summary_json(
    robot: &dyn Robot,
    results: &[Run],
    start: &[f64],
    seed: u64,
    wall: Duration,
    strategies: &[Strategy],
) -> Value {
    let names = robot.joint_names();
    let (position, orientation, wrist) = worst_of(results.iter().flat_map(|r| r.traces.iter()));
    let mut failures = Map::new();
    let mut travel = Map::new();
    let mut time = Map::new();
    for &strategy in strategies {
        failures.insert(
            strategy.name().into(),
            json!(results
                .iter()
                .map(|r| r.trace(strategy).failures.len())
                .sum::<usize>()),
        );
        let per_joint: Map<String, Value> = names
            .iter()
            .zip(total_travel(results, strategy, start))
            .map(|(name, t)| (name.to_string(), json!(t)))
            .collect();
        travel.insert(strategy.name().into(), Value::Object(per_joint));
        let (median, mean) = times(results, strategy);
        time.insert(
            strategy.name().into(),
            json!({ "median": median, "mean": mean }),
        );
    }
    let slots: Vec<Value> = SHELF_SLOTS
        .iter()
        .enumerate()
        .map(|(slot, position)| {
            let of_slot: Vec<&Run> = results.iter().filter(|r| r.slot == slot).collect();
            json!({
                "slot": slot + 1,
                "position": position,
                "runs": of_slot.len(),
                "failures": of_slot.iter().map(|r| r.failures()).sum::<usize>(),
            })
        })
        .collect();
    let wrist_hold = strategies.contains(&Strategy::WristHold).then(|| {
        let (path, grasp, drop) = hold_goals(results);
        json!({
            "direct_wrist_travel": direct_wrist_travel(results, start),
            "worst_path_position": path,
            "worst_grasp_orientation": grasp,
            "worst_drop_orientation": drop,
        })
    });
    json!({
        "robot": robot.name(),
        "strategies": strategies.iter().map(|s| s.name()).collect::<Vec<_>>(),
        "wrist_hold": wrist_hold,
        "runs": results.len(),
        "seed": seed,
        "poses": results.iter().map(|r| r.poses).sum::<usize>(),
        "failures": failures,
        "worst": {
            "end_effector_position": position,
            "end_effector_orientation": orientation,
            "wrist_centre": wrist,
        },
        "time_per_pose_us": time,
        "travel": travel,
        "slots": slots,
        "wall_seconds": wall.as_secs_f64(),
    })
}

fn runs_csv(robot: &dyn Robot, results: &[Run], start: &[f64]) -> String {
    let strategies = results.first().map_or(&[][..], |r| r.strategies);
    let names = robot.joint_names();
    let mut table = output::CsvTable::new();
    let mut header: Vec<String> = [
        "run",
        "slot",
        "x",
        "y",
        "z",
        "poses",
        "failures",
        "worst_position",
        "worst_orientation",
        "worst_wrist_centre",
        "median_us_nearest",
    ]
    .map(String::from)
    .to_vec();
    for strategy in strategies {
        header.extend(
            names
                .iter()
                .map(|name| format!("travel_{}_{name}", strategy.name())),
        );
    }
    table.row(&header);
    for (r, run) in results.iter().enumerate() {
        let (position, orientation, wrist) = worst_of(run.traces.iter());
        let [x, y, z] = SHELF_SLOTS[run.slot];
        let micros = run.trace(Strategy::Nearest).sorted_micros();
        let mut row = vec![
            (r + 1).to_string(),
            (run.slot + 1).to_string(),
            x.to_string(),
            y.to_string(),
            z.to_string(),
            run.poses.to_string(),
            run.failures().to_string(),
            format!("{position:e}"),
            format!("{orientation:e}"),
            format!("{wrist:e}"),
            micros
                .get(micros.len() / 2)
                .copied()
                .unwrap_or(0.0)
                .to_string(),
        ];
        for trace in &run.traces {
            row.extend(trace.travel(start).0.into_iter().map(output::csv_number));
        }
        table.row(&row);
    }
    table.into_string()
}

fn draw_runs(results: &[Run], strategies: &[Strategy], path: &Path) -> Result<(), CliError> {
    let cells: Vec<SlotCell> = SHELF_SLOTS
        .iter()
        .enumerate()
        .map(|(slot, position)| {
            let of_slot: Vec<&Run> = results.iter().filter(|r| r.slot == slot).collect();
            let (worst, _, _) = worst_of(of_slot.iter().flat_map(|r| r.traces.iter()));
            SlotCell {
                slot: slot + 1,
                position: *position,
                runs: of_slot.len(),
                failures: of_slot.iter().map(|r| r.failures()).sum(),
                worst_position: worst,
            }
        })
        .collect();
    let per_run: Vec<(&str, Vec<f64>)> = strategies
        .iter()
        .map(|&s| {
            (
                s.name(),
                results
                    .iter()
                    .map(|r| r.trace(s).worst(|step| step.position_error))
                    .collect(),
            )
        })
        .collect();
    plot::runs_svg(path, &cells, &per_run)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_round_of_nine_covers_every_slot() {
        let schedule = slot_schedule(27, 3);
        for round in schedule.chunks(9) {
            let mut sorted = round.to_vec();
            sorted.sort_unstable();
            assert_eq!(sorted, (0..9).collect::<Vec<_>>());
        }
        assert_eq!(slot_schedule(5, 3), schedule[..5]);
        assert_ne!(slot_schedule(9, 4), schedule[..9]);
    }
}
