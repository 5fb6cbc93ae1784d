//! Shared formatting: angle units, poses as text and JSON, pose errors.

use dh_runtime::nalgebra::Isometry3;
use dh_runtime::pose::to_rpy;
use dh_runtime::JointKind;
use robots::registry::Robot;
use serde_json::{json, Value};

/// The unit angles are read and printed in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AngleUnit {
    /// Radians.
    Radians,
    /// Degrees.
    Degrees,
}

impl AngleUnit {
    /// `value` in this unit, converted to radians.
    pub fn to_radians(self, value: f64) -> f64 {
        match self {
            AngleUnit::Radians => value,
            AngleUnit::Degrees => value.to_radians(),
        }
    }

    /// `radians` converted to this unit.
    pub fn in_unit(self, radians: f64) -> f64 {
        match self {
            AngleUnit::Radians => radians,
            AngleUnit::Degrees => radians.to_degrees(),
        }
    }

    /// `rad` or `deg`.
    pub fn label(self) -> &'static str {
        match self {
            AngleUnit::Radians => "rad",
            AngleUnit::Degrees => "deg",
        }
    }
}

/// Joint values as given (revolute ones in `unit`), converted to radians and metres.
pub fn joints_from_unit(robot: &dyn Robot, q: &[f64], unit: AngleUnit) -> Vec<f64> {
    map_revolute(robot, q, |v| unit.to_radians(v))
}

/// Joint values in radians and metres, revolute ones converted to `unit`.
pub fn joints_to_unit(robot: &dyn Robot, q: &[f64], unit: AngleUnit) -> Vec<f64> {
    map_revolute(robot, q, |v| unit.in_unit(v))
}

/// `q` with `convert` applied to the revolute joints' values; prismatic values, and any values
/// beyond the robot's joints (left for the caller's length check), pass unchanged.
fn map_revolute(robot: &dyn Robot, q: &[f64], convert: impl Fn(f64) -> f64) -> Vec<f64> {
    let kinds = robot
        .description()
        .joints
        .iter()
        .map(|joint| Some(joint.kind));
    q.iter()
        .zip(kinds.chain(std::iter::repeat(None)))
        .map(|(&v, kind)| match kind {
            Some(JointKind::Revolute) => convert(v),
            _ => v,
        })
        .collect()
}

/// The pose as text: position, quaternion (x y z w), roll/pitch/yaw and the 4×4 matrix.
pub fn pose_text(pose: &Isometry3<f64>, unit: AngleUnit) -> String {
    let p = pose.translation.vector;
    let q = pose.rotation.coords; // x, y, z, w
    let (roll, pitch, yaw) = to_rpy(&pose.rotation);
    let m = pose.to_homogeneous();
    let mut text = format!(
        "position    x {:>10.6}  y {:>10.6}  z {:>10.6}  (m)\n\
         quaternion  x {:>10.6}  y {:>10.6}  z {:>10.6}  w {:>10.6}\n\
         rpy         roll {:>10.6}  pitch {:>10.6}  yaw {:>10.6}  ({})\n\
         matrix\n",
        p.x,
        p.y,
        p.z,
        q.x,
        q.y,
        q.z,
        q.w,
        unit.in_unit(roll),
        unit.in_unit(pitch),
        unit.in_unit(yaw),
        unit.label()
    );
    for row in 0..4 {
        text.push_str("  ");
        for col in 0..4 {
            text.push_str(&format!(" {:>10.6}", clean(m[(row, col)])));
        }
        text.push('\n');
    }
    text
}

/// The pose as JSON: position, quaternion, roll/pitch/yaw (radians) and the row-major matrix.
pub fn pose_json(pose: &Isometry3<f64>) -> Value {
    let p = pose.translation.vector;
    let q = pose.rotation.coords;
    let (roll, pitch, yaw) = to_rpy(&pose.rotation);
    let m = pose.to_homogeneous();
    let matrix: Vec<Vec<f64>> = (0..4)
        .map(|row| (0..4).map(|col| m[(row, col)]).collect())
        .collect();
    json!({
        "position": { "x": p.x, "y": p.y, "z": p.z },
        "quaternion": { "x": q.x, "y": q.y, "z": q.z, "w": q.w },
        "rpy": { "roll": roll, "pitch": pitch, "yaw": yaw },
        "matrix": matrix,
    })
}

/// Prints `value` as pretty JSON.
pub fn print_json(value: &Value) {
    // Serialising a `Value` cannot fail.
    outln!(
        "{}",
        serde_json::to_string_pretty(value).unwrap_or_default()
    );
}

/// `-0.000000` is noise: print it as `0`.
pub fn clean(v: f64) -> f64 {
    if v.abs() < 5e-13 {
        0.0
    } else {
        v
    }
}

/// Scientific notation for small errors, like `3.1e-15`.
pub fn sci(v: f64) -> String {
    format!("{v:.1e}")
}

/// A number for a CSV file: the shortest text that reads back to the same `f64`, in scientific
/// notation when it is tiny or huge (Rust's `{}` would spell out `0.000000000000000060`).
pub fn csv_number(v: f64) -> String {
    if v == 0.0 || (1e-4..1e15).contains(&v.abs()) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// A CSV table written to memory by the `csv` crate, which quotes and escapes fields as needed (a
/// message with a comma or a quote stays one field).
pub struct CsvTable(csv::Writer<Vec<u8>>);

impl CsvTable {
    /// An empty table.
    pub fn new() -> Self {
        CsvTable(csv::Writer::from_writer(Vec::new()))
    }

    /// Appends one row; every row must have as many fields as the first.
    pub fn row<I>(&mut self, fields: I)
    where
        I: IntoIterator,
        I::Item: AsRef<[u8]>,
    {
        self.0
            .write_record(fields)
            .expect("rows of one width, written to memory");
    }

    /// The table as text.
    pub fn into_string(self) -> String {
        let bytes = self.0.into_inner().expect("writing to memory cannot fail");
        String::from_utf8(bytes).expect("every field was a string")
    }
}

/// Writes to standard output; when the reader has gone (`dh show kr210 --format rust | head`) the
/// program ends quietly with success, as a tool killed by SIGPIPE would, instead of panicking the
/// way `print!` does.
pub fn write_stdout(args: std::fmt::Arguments<'_>, newline: bool) {
    use std::io::Write as _;
    let mut out = std::io::stdout().lock();
    let result = out
        .write_fmt(args)
        .and_then(|()| {
            if newline {
                out.write_all(b"\n")
            } else {
                Ok(())
            }
        })
        .and_then(|()| out.flush());
    match result {
        Ok(()) => {}
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => std::process::exit(0),
        Err(e) => {
            eprintln!("error: cannot write to standard output: {e}");
            std::process::exit(1);
        }
    }
}

/// `println!` through [`write_stdout`].
macro_rules! outln {
    ($($arg:tt)*) => {
        $crate::output::write_stdout(format_args!($($arg)*), true)
    };
}

/// `print!` through [`write_stdout`].
macro_rules! out {
    ($($arg:tt)*) => {
        $crate::output::write_stdout(format_args!($($arg)*), false)
    };
}

pub(crate) use {out, outln};
