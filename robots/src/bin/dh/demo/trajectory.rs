//! The demo's pick-and-place task for the KR210: end-effector poses as a motion planner would hand
//! them to an IK service, following the write-up's Figure 5, for any of the shelf's nine slots.
//!
//! - A: the arm at its start pose (the zero configuration, gripper at x 2.153 m, z 1.946 m);
//! - B: approach a pre-grasp pose in front of the slot, reach in, grasp, retreat;
//! - C: transport: swing round to the bin at the robot's left;
//! - D: drop: lower and tilt the gripper down over the bin, release.
//!
//! The geometry is the write-up's simulator's (Udacity's RoboND pick-and-place project,
//! `kuka_arm/config/target_spawn_locations.yaml` and `target_spawn.py`): the target spawns at one
//! of nine shelf locations, x = 2.6 m, columns y = 0.9, 0 and −0.9 m, rows z = 0.911, 1.681 and
//! 2.445 m, and the bin's drop location is (0, 2.5, 0). The gripper grasps a target with its
//! approach axis along +x (the shelf faces the robot), waiting [`REACH_IN`] in front of it first;
//! it releases [`DROP_HEIGHT`] above the bin's floor point, pointing straight down (the heights
//! over the bin are assumptions: the simulator's planner chooses its own).
//!
//! Each segment runs from rest to rest with a minimum-jerk profile, sampled at a fixed rate, so the
//! poses crowd at the ends of each segment the way a time-parametrised plan does. Transit segments
//! move on a cylinder around axis 1 (radius, azimuth and height interpolated), never through the
//! robot; the reach-in, retreat and drop are straight lines. Orientation is slerped.

use std::f64::consts::FRAC_PI_2;

use dh_runtime::nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};

/// The stage of Figure 5 a pose belongs to.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stage {
    /// At the start pose.
    A,
    /// To the shelf, in, grasp, out.
    B,
    /// To the bin.
    C,
    /// Over the bin, drop.
    D,
}

impl Stage {
    /// `A` … `D`.
    pub fn label(self) -> &'static str {
        match self {
            Stage::A => "A",
            Stage::B => "B",
            Stage::C => "C",
            Stage::D => "D",
        }
    }

    /// What happens in this stage (the caption of Figure 5).
    pub fn caption(self) -> &'static str {
        match self {
            Stage::A => "start",
            Stage::B => "grasp on the shelf",
            Stage::C => "over the bin",
            Stage::D => "drop",
        }
    }
}

/// One pose of the trajectory.
#[derive(Debug, Clone)]
pub struct Waypoint {
    /// Its stage.
    pub stage: Stage,
    /// The segment it lies on (`reach in`, …).
    pub segment: &'static str,
    /// Time since the start, seconds.
    pub time: f64,
    /// The requested end-effector pose.
    pub pose: Isometry3<f64>,
    /// How far along its segment, 0 to 1 (the minimum-jerk progress; 1 at the segment's last pose).
    pub progress: f64,
    /// Whether the orientation matters here: the final approach to the grasp and to the drop, and
    /// holding still at each ([`ORIENTED_SEGMENTS`]). Elsewhere (the start, the moves to the shelf
    /// and to the bin, the retreat with the target) a service may command the position only.
    pub oriented: bool,
}

/// The segments whose orientation the task needs: reaching into the slot (the gripper must enter
/// along +x), the grasp, lowering and tilting over the bin (it must point down at the release), the
/// release. The moves between — swinging to the shelf, retreating with the target, swinging to the
/// bin — only need the gripper's position; the first segment of each oriented run ("reach in",
/// "lower and tilt") is the final approach, where a wrist held until then turns.
pub const ORIENTED_SEGMENTS: [&str; 4] = ["reach in", "grasp", "lower and tilt", "release"];

/// The planner's sampling interval, seconds.
pub const SAMPLE_INTERVAL: f64 = 0.01;

/// The shelf's nine target locations (gripper position at the grasp), metres: row by row from the
/// bottom, each row from the robot's left (+y) to its right.
pub const SHELF_SLOTS: [[f64; 3]; 9] = {
    let (x, columns, rows) = (2.6, [0.9, 0.0, -0.9], [0.911, 1.681, 2.445]);
    let mut slots = [[0.0; 3]; 9];
    let mut i = 0;
    while i < 9 {
        slots[i] = [x, columns[i % 3], rows[i / 3]];
        i += 1;
    }
    slots
};

/// The slot a single run uses: the middle of the shelf (slot 5).
pub const MIDDLE_SLOT: usize = 4;

/// How far in front of the slot the gripper waits before reaching in, metres.
pub const REACH_IN: f64 = 0.45;

/// The bin's drop location on the floor (the simulator's `target_drop_location`).
pub const BIN: [f64; 3] = [0.0, 2.5, 0.0];

/// The gripper over the bin, before lowering, metres above the bin's floor point.
pub const OVER_BIN_HEIGHT: f64 = 1.8;

/// The gripper at the release, metres above the bin's floor point.
pub const DROP_HEIGHT: f64 = 1.45;

/// The gripper at the release.
pub const DROP: [f64; 3] = [BIN[0], BIN[1], BIN[2] + DROP_HEIGHT];

/// How a segment moves between its end poses.
#[derive(Clone, Copy)]
enum Path {
    /// Straight line.
    Line,
    /// On the cylinder around the base's z axis.
    AroundBase,
}

struct Segment {
    stage: Stage,
    name: &'static str,
    duration: f64,
    path: Path,
    to: Isometry3<f64>,
}

fn pose(position: [f64; 3], roll: f64, pitch: f64, yaw: f64) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::new(position[0], position[1], position[2]),
        UnitQuaternion::from_euler_angles(roll, pitch, yaw),
    )
}

/// The KR210's start pose: its zero configuration.
pub fn start_pose() -> Isometry3<f64> {
    pose([2.153, 0.0, 1.946], 0.0, 0.0, 0.0)
}

/// The whole trajectory, stage A to D, for the target at `slot` (a position, e.g. one of
/// [`SHELF_SLOTS`]).
pub fn pick_and_place(slot: [f64; 3]) -> Vec<Waypoint> {
    let [sx, sy, sz] = slot;
    let pre_grasp = pose([sx - REACH_IN, sy, sz], 0.0, 0.0, 0.0);
    let grasp = pose(slot, 0.0, 0.0, 0.0);
    let over_bin = pose(
        [BIN[0], BIN[1], BIN[2] + OVER_BIN_HEIGHT],
        0.0,
        0.0,
        FRAC_PI_2,
    );
    let drop = pose(DROP, 0.0, FRAC_PI_2, FRAC_PI_2);
    let segments = [
        (Stage::B, "to the shelf", 2.5, Path::AroundBase, pre_grasp),
        (Stage::B, "reach in", 1.5, Path::Line, grasp),
        (Stage::B, "grasp", 0.5, Path::Line, grasp),
        (Stage::B, "retreat", 1.5, Path::Line, pre_grasp),
        (Stage::C, "to the bin", 4.0, Path::AroundBase, over_bin),
        (Stage::D, "lower and tilt", 1.5, Path::Line, drop),
        (Stage::D, "release", 0.5, Path::Line, drop),
    ]
    .map(|(stage, name, duration, path, to)| Segment {
        stage,
        name,
        duration,
        path,
        to,
    });

    let mut waypoints = vec![Waypoint {
        stage: Stage::A,
        segment: "start",
        time: 0.0,
        pose: start_pose(),
        progress: 1.0,
        oriented: false,
    }];
    let mut from = start_pose();
    let mut t0 = 0.0;
    for segment in &segments {
        let steps = (segment.duration / SAMPLE_INTERVAL).round() as usize;
        for step in 1..=steps {
            let s = minimum_jerk(step as f64 / steps as f64);
            waypoints.push(Waypoint {
                stage: segment.stage,
                segment: segment.name,
                time: t0 + step as f64 * SAMPLE_INTERVAL,
                pose: interpolate(&from, &segment.to, s, segment.path),
                progress: if step == steps { 1.0 } else { s },
                oriented: ORIENTED_SEGMENTS.contains(&segment.name),
            });
        }
        t0 += steps as f64 * SAMPLE_INTERVAL;
        from = segment.to;
    }
    waypoints
}

/// The indices of the four poses Figure 5 shows: the start, the grasp, over the bin, the drop.
pub fn snapshots(waypoints: &[Waypoint]) -> [(Stage, usize); 4] {
    let last_of = |segment: &str| {
        waypoints
            .iter()
            .rposition(|w| w.segment == segment)
            .unwrap_or(0)
    };
    [
        (Stage::A, 0),
        (Stage::B, last_of("grasp")),
        (Stage::C, last_of("to the bin")),
        (Stage::D, waypoints.len().saturating_sub(1)),
    ]
}

/// Rest-to-rest progress: zero velocity and acceleration at both ends.
fn minimum_jerk(t: f64) -> f64 {
    t * t * t * (10.0 - 15.0 * t + 6.0 * t * t)
}

fn interpolate(from: &Isometry3<f64>, to: &Isometry3<f64>, s: f64, path: Path) -> Isometry3<f64> {
    let (a, b) = (from.translation.vector, to.translation.vector);
    let position = match path {
        Path::Line => a.lerp(&b, s),
        Path::AroundBase => {
            let (ra, rb) = (a.xy().norm(), b.xy().norm());
            let (pa, pb) = (a.y.atan2(a.x), b.y.atan2(b.x));
            let radius = ra + (rb - ra) * s;
            let azimuth = pa + (pb - pa) * s;
            Vector3::new(
                radius * azimuth.cos(),
                radius * azimuth.sin(),
                a.z + (b.z - a.z) * s,
            )
        }
    };
    let rotation = from
        .rotation
        .try_slerp(&to.rotation, s, 1e-12)
        .unwrap_or(to.rotation);
    Isometry3::from_parts(Translation3::from(position), rotation)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_shelf_has_the_simulators_nine_slots() {
        assert_eq!(SHELF_SLOTS[0], [2.6, 0.9, 0.911]);
        assert_eq!(SHELF_SLOTS[MIDDLE_SLOT], [2.6, 0.0, 1.681]);
        assert_eq!(SHELF_SLOTS[8], [2.6, -0.9, 2.445]);
    }

    #[test]
    fn trajectory_is_smooth_and_ends_where_it_should() {
        let w = pick_and_place(SHELF_SLOTS[MIDDLE_SLOT]);
        assert!(w.len() > 1000);
        for pair in w.windows(2) {
            let step = (pair[1].pose.translation.vector - pair[0].pose.translation.vector).norm();
            assert!(step < 0.02, "step of {step} m at t = {}", pair[1].time);
        }
        let last = &w[w.len() - 1].pose;
        assert!((last.translation.vector - Vector3::from(DROP)).norm() < 1e-12);
        let down = last.rotation * Vector3::x();
        assert!((down - Vector3::new(0.0, 0.0, -1.0)).norm() < 1e-12);
        let [a, b, c, d] = snapshots(&w);
        assert_eq!((a.1, d.1), (0, w.len() - 1));
        assert!(a.1 < b.1 && b.1 < c.1 && c.1 < d.1);
    }
}
