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
    for &(t, label) in stages {
        chart
            .draw_series(DashedLineSeries::new(
                [(t, low), (t, high)],
                4,
                4,
                BLACK.mix(0.4).stroke_width(1),
            ))
            .map_err(|e| fail(&e))?;
        chart
            .draw_series([Text::new(
                label.to_string(),
                (t, high),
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
        .position(SeriesLabelPosition::UpperRight)
        .background_style(WHITE.mix(0.85))
        .border_style(BLACK.mix(0.5))
        .draw()
        .map_err(|e| fail(&e))?;
    Ok(())
}

/// Draws `arm.svg`: side view (x–z) and top view (x–y) of every snapshot, the end-effector path in
/// grey, and the labelled `places` (shelf slot, bin).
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
    let all = snapshots
        .iter()
        .flat_map(|s| s.points.iter())
        .chain(end_effector)
        .chain(places.iter().map(|(_, p)| p));
    let (mut lo, mut hi) = (Point3::<f64>::origin(), Point3::<f64>::origin());
    for p in all {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    // One scale for both axes of a view, so the arm is not distorted.
    let span = (0..3).map(|k| hi[k] - lo[k]).fold(0.0, f64::max) + 0.4;
    let range = |k: usize| {
        let centre = 0.5 * (lo[k] + hi[k]);
        (centre - 0.5 * span)..(centre + 0.5 * span)
    };
    let views = [
        (&side, "side view (x–z)", 0usize, 2usize, "x (m)", "z (m)"),
        (&top, "top view (x–y)", 0, 1, "x (m)", "y (m)"),
    ];
    for (area, title, a, b, a_label, b_label) in views {
        let mut chart = ChartBuilder::on(area)
            .caption(title, ("sans-serif", 18))
            .margin(12)
            .x_label_area_size(36)
            .y_label_area_size(48)
            .build_cartesian_2d(range(a), range(b))
            .map_err(|e| fail(&e))?;
        chart
            .configure_mesh()
            .x_desc(a_label)
            .y_desc(b_label)
            .light_line_style(WHITE.mix(0.0))
            .draw()
            .map_err(|e| fail(&e))?;
        chart
            .draw_series(LineSeries::new(
                end_effector.iter().map(|p| (p[a], p[b])),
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
                    snapshot.points.iter().map(|p| (p[a], p[b])),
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
                        .map(|p| Circle::new((p[a], p[b]), 3, colour(i).filled())),
                )
                .map_err(|e| fail(&e))?;
        }
        for (label, p) in places {
            chart
                .draw_series([EmptyElement::at((p[a], p[b]))
                    + Cross::new((0, 0), 6, BLACK.stroke_width(2))
                    + Text::new(label.to_string(), (8, -4), ("sans-serif", 14).into_font())])
                .map_err(|e| fail(&e))?;
        }
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerRight)
            .background_style(WHITE.mix(0.85))
            .border_style(BLACK.mix(0.5))
            .draw()
            .map_err(|e| fail(&e))?;
    }
    root.present().map_err(|e| fail(&e))?;
    Ok(())
}
