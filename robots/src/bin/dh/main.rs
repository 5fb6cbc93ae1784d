//! `dh`: the command-line tool over the built-in robots — forward and inverse kinematics, a pose-file
//! IK service, the generated code, checks against the numeric chain, and the KR210 pick-and-place demo.

mod check;
mod demo;
mod error;
mod fk;
mod ik;
mod list;
mod output;
mod plot;
mod poses;
mod show;
mod solve;
mod trajectory;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

use error::CliError;

#[derive(Parser)]
#[command(
    name = "dh",
    version,
    about = "Kinematics of the built-in robot arms, generated at compile time from their DH tables"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// List the built-in robots.
    Robots,
    /// The KR210 pick-and-place run: solve a planner's trajectory pose by pose, measure, and plot it.
    Demo {
        /// Where to write trajectory.csv, joints.svg and arm.svg.
        #[arg(long, default_value = "dh-demo")]
        out: PathBuf,
    },
    /// Forward kinematics: joint values to the tool pose.
    Fk {
        /// A built-in robot (`dh robots` lists them).
        robot: String,
        /// One value per joint: radians (or degrees with --deg) for revolute joints, metres for prismatic.
        #[arg(required = true, allow_negative_numbers = true, value_name = "Q")]
        q: Vec<f64>,
        /// Read revolute joint values in degrees.
        #[arg(long)]
        deg: bool,
        /// Print JSON instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Inverse kinematics: every solution of one tool pose, with its branch and FK error.
    Ik {
        /// A built-in robot (`dh robots` lists them).
        robot: String,
        /// The pose as position and quaternion, in ROS order.
        #[arg(
            long,
            num_args = 7,
            allow_negative_numbers = true,
            value_names = ["X", "Y", "Z", "QX", "QY", "QZ", "QW"],
            required_unless_present = "rpy",
            conflicts_with = "rpy"
        )]
        pose: Option<Vec<f64>>,
        /// The pose as position and roll, pitch, yaw (R = Rz(yaw)·Ry(pitch)·Rx(roll)).
        #[arg(
            long,
            num_args = 6,
            allow_negative_numbers = true,
            value_names = ["X", "Y", "Z", "ROLL", "PITCH", "YAW"]
        )]
        rpy: Option<Vec<f64>>,
        /// Pick the solution nearest to these joint values.
        #[arg(long, num_args = 1.., allow_negative_numbers = true, value_name = "Q")]
        nearest: Option<Vec<f64>>,
        /// Angles (roll, pitch, yaw, --nearest, the printed solutions) in degrees.
        #[arg(long)]
        deg: bool,
        /// Print JSON instead of text.
        #[arg(long)]
        json: bool,
    },
    /// The IK-service job over a file of poses (x, y, z, qx, qy, qz, qw per line; header optional).
    Solve {
        /// A built-in robot (`dh robots` lists them).
        robot: String,
        /// The pose file (CSV).
        poses: PathBuf,
        /// Write the joints here (CSV) instead of to standard output.
        #[arg(long, value_name = "JOINTS.csv")]
        out: Option<PathBuf>,
        /// The joints the arm starts from (radians and metres; default all zero): the first pose is
        /// solved nearest to them.
        #[arg(long, num_args = 1.., allow_negative_numbers = true, value_name = "Q")]
        start: Option<Vec<f64>>,
    },
    /// The DH table and the simplified transforms, or the generated Rust.
    Show {
        /// A built-in robot (`dh robots` lists them).
        robot: String,
        /// What to print.
        #[arg(long, value_enum, default_value_t = show::Format::Text)]
        format: show::Format,
    },
    /// Hold the robot's kinematics against the numeric chain: FK error and IK round trips.
    Check {
        /// A built-in robot (`dh robots` lists them).
        robot: String,
        /// Random joint vectors within limits.
        #[arg(long, default_value_t = 10_000)]
        samples: usize,
        /// Seed of the random joint vectors.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Print JSON instead of text.
        #[arg(long)]
        json: bool,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli.command) {
        Ok(code) => code,
        Err(error) => {
            eprintln!("error: {error}");
            ExitCode::FAILURE
        }
    }
}

fn run(command: Command) -> Result<ExitCode, CliError> {
    match command {
        Command::Robots => list::run(),
        Command::Demo { out } => demo::run(&out),
        Command::Fk {
            robot,
            q,
            deg,
            json,
        } => fk::run(&robot, &q, angle_unit(deg), json),
        Command::Ik {
            robot,
            pose,
            rpy,
            nearest,
            deg,
            json,
        } => {
            let request = match (pose, rpy) {
                (Some(p), _) => ik::PoseRequest::Quaternion(p),
                (None, Some(r)) => ik::PoseRequest::Rpy(r),
                (None, None) => return Err(CliError::Usage("give --pose or --rpy".into())),
            };
            ik::run(&robot, &request, nearest.as_deref(), angle_unit(deg), json)
        }
        Command::Solve {
            robot,
            poses,
            out,
            start,
        } => solve::run(&robot, &poses, out.as_deref(), start.as_deref()),
        Command::Show { robot, format } => show::run(&robot, format),
        Command::Check {
            robot,
            samples,
            seed,
            json,
        } => check::run(&robot, samples, seed, json),
    }
}

fn angle_unit(deg: bool) -> output::AngleUnit {
    if deg {
        output::AngleUnit::Degrees
    } else {
        output::AngleUnit::Radians
    }
}
