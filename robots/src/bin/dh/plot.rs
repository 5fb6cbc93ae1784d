//! The demo's pictures, drawn with plotters' SVG backend: joint angles over time, and the arm as a
//! stick figure in side and top view.

use std::path::Path;

use dh_runtime::nalgebra::Point3;
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::error::CliError;

/// One panel of the joint plot: a title and the joint vectors (radians), one per time.
pub struct JointPanel<'a> {
    /// The panel's caption.
    pub title: &'a str,
    /// One joint vector per sample time.
    pub joints: &'a [Vec<f64>],
}

/// One stick figure of the arm: a label and the frame origins, base to tool.
pub struct ArmSnapshot {
    /// The figure's label (`A start`).
    pub label: String,
    /// The frame origins, base to tool.
    pub points: Vec<Point3<f64>>,
}

fn plot_error(path: &Path) -> impl Fn(&dyn std::fmt::Display) -> CliError + '_ {
    move |e| CliError::Plot {
        path: path.to_path_buf(),
        message: e.to_string(),
    }
}

/// The colour of series `i`.
fn colour(i: usize) -> RGBColor {
    const COLOURS: [RGBColor; 7] = [
        RGBColor(31, 119, 180),
        RGBColor(255, 127, 14),
        RGBColor(44, 160, 44),
        RGBColor(214, 39, 40),
        RGBColor(148, 103, 189),
        RGBColor(140, 86, 75),
        RGBColor(227, 119, 194),
    ];
    COLOURS[i % COLOURS.len()]
}

/// Draws `joints.svg`: one panel per entry of `panels`, each joint's angle (degrees) over `times`,
/// with the stage boundaries `stages` (start time and label) marked.
pub fn joints_svg(
    path: &Path,
    names: &[&str],
    times: &[f64],
    stages: &[(f64, &str)],
    panels: &[JointPanel<'_>],
) -> Result<(), CliError> {
    let fail = plot_error(path);
    let height = 380 * panels.len() as u32;
    let root = SVGBackend::new(path, (1100, height)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| fail(&e))?;
    let t_end = times.last().copied().unwrap_or(1.0).max(1e-3);
    let (low, high) = panels
        .iter()
        .flat_map(|p| p.joints.iter().flatten())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
            (lo.min(v.to_degrees()), hi.max(v.to_degrees()))
        });
    let (low, high) = if low.is_finite() && high.is_finite() {
        ((low / 45.0).floor() * 45.0, (high / 45.0).ceil() * 45.0)
    } else {
        (-180.0, 180.0)
    };
    for (area, panel) in root.split_evenly((panels.len(), 1)).iter().zip(panels) {
        draw_joint_panel(area, panel, names, times, stages, t_end, (low, high), &fail)?;
    }
    root.present().map_err(|e| fail(&e))?;
    Ok(())
}

#[allow(clippy::too_many_arguments)] // one panel's data and its shared axes
fn draw_joint_panel(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    panel: &JointPanel<'_>,
    names: &[&str],
    times: &[f64],
    stages: &[(f64, &str)],
    t_end: f64,
    (low, high): (f64, f64),
    fail: &impl Fn(&dyn std::fmt::Display) -> CliError,
) -> Result<(), CliError> {
    let mut chart = ChartBuilder::on(area)
        .caption(panel.title, ("sans-serif", 18))
        .margin(12)
        .x_label_area_size(36)
        .y_label_area_size(56)
        .build_cartesian_2d(0.0..t_end, low..high)
        .map_err(|e| fail(&e))?;
    chart
        .configure_mesh()
        .x_desc("time (s)")
        .y_desc("joint angle (deg)")
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(|e| fail(&e))?;
    for (i, &(t, label)) in stages.iter().enumerate() {
        if t > 0.0 {
            chart
                .draw_series(DashedLineSeries::new(
                    [(t, low), (t, high)],
                    4,
                    4,
                    BLACK.mix(0.4).stroke_width(1),
                ))
                .map_err(|e| fail(&e))?;
        }
        // The label sits in the middle of its stage (stage A is a single pose: at its left edge).
        let end = stages.get(i + 1).map_or(t_end, |s| s.0);
        let middle = if end - t < 0.05 * t_end {
            t
        } else {
            0.5 * (t + end)
        };
        chart
            .draw_series([Text::new(
                format!("stage {label}"),
                (middle, high),
                ("sans-serif", 14).into_font(),
            )])
            .map_err(|e| fail(&e))?;
    }
    for (j, name) in names.iter().enumerate() {
        let style = colour(j).stroke_width(2);
        let points = times
            .iter()
            .zip(panel.joints)
            .filter_map(|(&t, q)| q.get(j).map(|v| (t, v.to_degrees())));
        chart
            .draw_series(LineSeries::new(points, style))
            .map_err(|e| fail(&e))?
            .label(name.to_string())
            .legend(move |(x, y)| PathElement::new([(x, y), (x + 18, y)], style));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::Coordinate(70, 110))
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.5))
        .draw()
        .map_err(|e| fail(&e))?;
    Ok(())
}

/// Draws `arm.svg`: side view and top view (x–y) of every snapshot, the end-effector path in grey,
/// and the labelled `places` (shelf slot, bin).
///
/// The side view looks at each figure in its own vertical plane, the one through axis 1 and the
/// tool: horizontal distance from axis 1 against height. An x–z projection would flatten the arm
/// once joint 1 has turned it towards the bin.
pub fn arm_svg(
    path: &Path,
    snapshots: &[ArmSnapshot],
    end_effector: &[Point3<f64>],
    places: &[(&str, Point3<f64>)],
) -> Result<(), CliError> {
    let fail = plot_error(path);
    let root = SVGBackend::new(path, (1200, 560)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| fail(&e))?;
    let (side, top) = root.split_horizontally(600);
    // The direction of each figure's vertical plane: the azimuth of its tool point.
    let planes: Vec<(f64, f64)> = snapshots
        .iter()
        .map(|s| {
            let tool = s.points.last().copied().unwrap_or_else(Point3::origin);
            tool.y.atan2(tool.x).sin_cos()
        })
        .collect();
    let views = [
        View {
            area: &side,
            title: "side view, each figure in its own vertical plane through axis 1",
            x_label: "horizontal distance from axis 1 (m)",
            y_label: "z (m)",
            legend: SeriesLabelPosition::UpperLeft,
        },
        View {
            area: &top,
            title: "top view",
            x_label: "x (m)",
            y_label: "y (m)",
            legend: SeriesLabelPosition::Coordinate(170, 190),
        },
    ];
    for (v, view) in views.into_iter().enumerate() {
        // Figure i in its plane; the path and the places by their distance from axis 1.
        let project = |i: Option<usize>, p: &Point3<f64>| match (v, i) {
            (0, Some(i)) => (p.x * planes[i].1 + p.y * planes[i].0, p.z),
            (0, None) => (p.x.hypot(p.y), p.z),
            _ => (p.x, p.y),
        };
        let points: Vec<(f64, f64)> = snapshots
            .iter()
            .enumerate()
            .flat_map(|(i, s)| s.points.iter().map(move |p| (i, p)))
            .map(|(i, p)| project(Some(i), p))
            .chain(end_effector.iter().map(|p| project(None, p)))
            .chain(places.iter().map(|(_, p)| project(None, p)))
            .collect();
        let (x_range, y_range) = square_ranges(&points);
        let mut chart = ChartBuilder::on(view.area)
            .caption(view.title, ("sans-serif", 16))
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(48)
            .build_cartesian_2d(x_range, y_range)
            .map_err(|e| fail(&e))?;
        chart
            .configure_mesh()
            .x_desc(view.x_label)
            .y_desc(view.y_label)
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(|e| fail(&e))?;
        chart
            .draw_series(LineSeries::new(
                end_effector.iter().map(|p| project(None, p)),
                RGBColor(150, 150, 150).stroke_width(1),
            ))
            .map_err(|e| fail(&e))?
            .label("end-effector path")
            .legend(|(x, y)| {
                PathElement::new(
                    [(x, y), (x + 18, y)],
                    RGBColor(150, 150, 150).stroke_width(1),
                )
            });
        for (i, snapshot) in snapshots.iter().enumerate() {
            let style = colour(i).stroke_width(3);
            chart
                .draw_series(LineSeries::new(
                    snapshot.points.iter().map(|p| project(Some(i), p)),
                    style,
                ))
                .map_err(|e| fail(&e))?
                .label(snapshot.label.clone())
                .legend(move |(x, y)| PathElement::new([(x, y), (x + 18, y)], style));
            chart
                .draw_series(
                    snapshot
                        .points
                        .iter()
                        .map(|p| Circle::new(project(Some(i), p), 3, colour(i).filled())),
                )
                .map_err(|e| fail(&e))?;
        }
        for (label, p) in places {
            chart
                .draw_series([EmptyElement::at(project(None, p))
                    + Cross::new((0, 0), 6, BLACK.stroke_width(2))
                    + Text::new(label.to_string(), (8, -4), ("sans-serif", 14).into_font())])
                .map_err(|e| fail(&e))?;
        }
        chart
            .configure_series_labels()
            .position(view.legend)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK.mix(0.5))
            .draw()
            .map_err(|e| fail(&e))?;
    }
    root.present().map_err(|e| fail(&e))?;
    Ok(())
}

/// One panel of `arm.svg`.
struct View<'a, 'b> {
    area: &'a DrawingArea<SVGBackend<'b>, Shift>,
    title: &'static str,
    x_label: &'static str,
    y_label: &'static str,
    legend: SeriesLabelPosition,
}

/// Axis ranges around `points` with the same length per metre on both axes (the views are square),
/// so the arm is not distorted.
fn square_ranges(points: &[(f64, f64)]) -> (std::ops::Range<f64>, std::ops::Range<f64>) {
    let (mut lo, mut hi) = ((0.0f64, 0.0f64), (0.0f64, 0.0f64));
    for &(x, y) in points {
        lo = (lo.0.min(x), lo.1.min(y));
        hi = (hi.0.max(x), hi.1.max(y));
    }
    // Room around the figures for the place labels.
    let span = (hi.0 - lo.0).max(hi.1 - lo.1) + 0.8;
    let around = |a: f64, b: f64| {
        let centre = 0.5 * (a + b);
        (centre - 0.5 * span)..(centre + 0.5 * span)
    };
    (around(lo.0, hi.0), around(lo.1, hi.1))
}

/// One shelf slot of `runs.svg`: where it is and how its runs went.
pub struct SlotCell {
    /// 1-based slot number.
    pub slot: usize,
    /// The target position, metres.
    pub position: [f64; 3],
    /// Runs that went to this slot.
    pub runs: usize,
    /// IK failures over those runs (all strategies).
    pub failures: usize,
    /// Worst end-effector position error over those runs, metres.
    pub worst_position: f64,
}

/// Draws `runs.svg`: the shelf as seen by the robot, one cell per slot with its runs, failures and
/// worst end-effector error (green without failures, red with); and beside it the worst
/// end-effector position error of every run for each strategy, on a log scale.
pub fn runs_svg(
    path: &Path,
    cells: &[SlotCell],
    per_run: &[(&str, Vec<f64>)],
) -> Result<(), CliError> {
    let fail = plot_error(path);
    let root = SVGBackend::new(path, (1200, 520)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| fail(&e))?;
    let (shelf, errors) = root.split_horizontally(520);

    // The shelf from the robot's side: +y (the robot's left) on the left.
    let mut chart = ChartBuilder::on(&shelf)
        .caption(
            "shelf slots: runs, IK failures, worst error",
            ("sans-serif", 16),
        )
        .margin(12)
        .x_label_area_size(36)
        .y_label_area_size(48)
        .build_cartesian_2d(-1.35..1.35, 0.5..2.85)
        .map_err(|e| fail(&e))?;
    chart
        .configure_mesh()
        .x_desc("−y (m), the robot's left on the left")
        .y_desc("z (m)")
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(|e| fail(&e))?;
    for cell in cells {
        let (x, z) = (-cell.position[1], cell.position[2]);
        let fill = if cell.runs == 0 {
            RGBColor(220, 220, 220)
        } else if cell.failures == 0 {
            RGBColor(200, 235, 200)
        } else {
            RGBColor(245, 190, 190)
        };
        chart
            .draw_series([Rectangle::new(
                [(x - 0.42, z - 0.36), (x + 0.42, z + 0.36)],
                fill.filled(),
            )])
            .map_err(|e| fail(&e))?;
        let worst = if cell.runs == 0 {
            "-".to_string()
        } else {
            format!("{:.1e} m", cell.worst_position)
        };
        let lines = [
            format!("slot {}", cell.slot),
            format!("{} runs, {} failed", cell.runs, cell.failures),
            worst,
        ];
        for (k, line) in lines.iter().enumerate() {
            chart
                .draw_series([Text::new(
                    line.clone(),
                    (x - 0.38, z + 0.25 - 0.18 * k as f64),
                    ("sans-serif", 14).into_font(),
                )])
                .map_err(|e| fail(&e))?;
        }
    }

    let runs = per_run.first().map_or(0, |(_, v)| v.len()).max(1);
    let smallest = per_run
        .iter()
        .flat_map(|(_, v)| v.iter().copied())
        .filter(|e| *e > 0.0)
        .fold(1e-15, f64::min);
    let largest = per_run
        .iter()
        .flat_map(|(_, v)| v.iter().copied())
        .fold(1e-12, f64::max);
    let mut chart = ChartBuilder::on(&errors)
        .caption(
            "worst end-effector position error of each run",
            ("sans-serif", 16),
        )
        .margin(12)
        .x_label_area_size(36)
        .y_label_area_size(64)
        .build_cartesian_2d(
            0.5..runs as f64 + 0.5,
            (smallest * 0.5..largest * 2.0).log_scale(),
        )
        .map_err(|e| fail(&e))?;
    chart
        .configure_mesh()
        .x_desc("run")
        .y_desc("error (m)")
        .x_label_formatter(&|v| format!("{v:.0}"))
        .y_label_formatter(&|v| format!("{v:.0e}"))
        .light_line_style(WHITE.mix(0.0))
        .draw()
        .map_err(|e| fail(&e))?;
    for (i, (name, worst)) in per_run.iter().enumerate() {
        let style = colour(i).filled();
        chart
            .draw_series(
                worst
                    .iter()
                    .enumerate()
                    .map(|(r, e)| Circle::new(((r + 1) as f64, e.max(smallest * 0.5)), 3, style)),
            )
            .map_err(|e| fail(&e))?
            .label(name.to_string())
            .legend(move |(x, y)| Circle::new((x + 8, y), 3, style));
    }
    chart
        .configure_series_labels()
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.5))
        .draw()
        .map_err(|e| fail(&e))?;
    root.present().map_err(|e| fail(&e))?;
    Ok(())
}
