//! `dh`: the command-line tool over the built-in robots and any description file (`--file`) — forward
//! and inverse kinematics, a pose-file IK service, the generated code, checks against the numeric
//! chain, URDF import, and the KR210 pick-and-place demo.

mod check;
mod demo;
mod error;
mod fk;
mod ik;
mod import;
mod jacobian;
mod list;
mod output;
mod plot;
mod poses;
mod robot_arg;
mod show;
mod solve;

use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

use error::CliError;
use robot_arg::FileArgs;

#[derive(Parser)]
#[command(
    name = "dh",
    version,
    about = "Kinematics of robot arms: the built-in ones, generated at compile time from their DH tables, or any description file given with --file"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// List the built-in robots.
    Robots,
    /// The KR210 pick and place: solve a planner's trajectory pose by pose, measure, and plot it;
    /// with --runs, the simulator's whole task many times over the shelf's nine slots.
    Demo {
        /// Where to write the CSV files and the pictures (trajectory.csv, joints.svg and arm.svg
        /// for one run; runs.csv and runs.svg with --runs).
        #[arg(long, default_value = "dh-demo")]
        out: PathBuf,
        /// Run the whole task N times, a random shelf slot each run (every slot once N ≥ 9).
        #[arg(long, value_name = "N")]
        runs: Option<usize>,
        /// The seed of the slot schedule of --runs.
        #[arg(long, default_value_t = 1)]
        seed: u64,
        /// Print the summary of --runs as one JSON object.
        #[arg(long)]
        json: bool,
        /// `hold`: also command only the gripper's position between the grasp and the drop, the
        /// wrist held, and compare (naive first solution, inverse_nearest, wrist-hold).
        #[arg(long, value_enum, default_value = "follow")]
        wrist: demo::Wrist,
    },
    /// Forward kinematics: joint values to the tool pose.
    Fk {
        /// A built-in robot (`dh robots` lists them); leave it out with --file.
        #[arg(allow_negative_numbers = true)]
        robot: Option<String>,
        #[command(flatten)]
        file: FileArgs,
        /// One value per joint: radians (or degrees with --deg) for revolute joints, metres for prismatic.
        #[arg(allow_negative_numbers = true, value_name = "Q")]
        q: Vec<f64>,
        /// Read revolute joint values in degrees.
        #[arg(long)]
        deg: bool,
        /// Print JSON instead of text.
        #[arg(long)]
        json: bool,
    },
    /// The geometric Jacobian at joint values, with its singular values and the manipulability.
    Jacobian {
        /// A built-in robot (`dh robots` lists them); leave it out with --file.
        #[arg(allow_negative_numbers = true)]
        robot: Option<String>,
        #[command(flatten)]
        file: FileArgs,
        /// One value per joint: radians (or degrees with --deg) for revolute joints, metres for prismatic.
        #[arg(allow_negative_numbers = true, value_name = "Q")]
        q: Vec<f64>,
        /// The Jacobian in the tool frame instead of the base frame.
        #[arg(long)]
        tool: bool,
        /// Read revolute joint values in degrees.
        #[arg(long)]
        deg: bool,
        /// Print JSON instead of text.
        #[arg(long)]
        json: bool,
    },
    /// Inverse kinematics: every solution of one tool pose, with its branch and FK error.
    Ik {
        /// A built-in robot (`dh robots` lists them); leave it out with --file.
        #[arg(allow_negative_numbers = true)]
        robot: Option<String>,
        #[command(flatten)]
        file: FileArgs,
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
        /// One solution per configuration branch (each joint nearest 0 within its limits) instead
        /// of every 2π-equivalent.
        #[arg(long)]
        branches: bool,
        /// For a 7-joint closed-form robot: the solutions with the free parameter (the held
        /// joint's value, `dh show` names the joint) at this value instead of its reference.
        #[arg(
            long,
            allow_negative_numbers = true,
            value_name = "VALUE",
            conflicts_with = "branches"
        )]
        free: Option<f64>,
        /// Print JSON instead of text.
        #[arg(long)]
        json: bool,
    },
    /// The IK-service job over a file of poses (x, y, z, qx, qy, qz, qw per line; header optional).
    Solve {
        /// A built-in robot (`dh robots` lists them); leave it out with --file.
        #[arg(allow_negative_numbers = true)]
        robot: Option<String>,
        #[command(flatten)]
        file: FileArgs,
        /// The pose file (CSV).
        poses: Option<PathBuf>,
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
        /// A built-in robot (`dh robots` lists them); leave it out with --file.
        #[arg(allow_negative_numbers = true)]
        robot: Option<String>,
        #[command(flatten)]
        file: FileArgs,
        /// What to print.
        #[arg(long, value_enum, default_value_t = show::Format::Text)]
        format: show::Format,
    },
    /// Import a chain of a URDF as a commented YAML description, checked against the URDF.
    Import {
        /// The URDF file (xacro expanded).
        urdf: PathBuf,
        /// The chain's base link (default: the root link).
        #[arg(long, value_name = "LINK")]
        base: Option<String>,
        /// The chain's tip link (default: the only leaf below the base).
        #[arg(long, value_name = "LINK")]
        tip: Option<String>,
        /// The DH convention of the table.
        #[arg(long, value_enum, default_value_t = import::ConventionArg::Modified)]
        convention: import::ConventionArg,
        /// The description's name (default: the URDF's robot name).
        #[arg(long)]
        name: Option<String>,
        /// Write the YAML here instead of to standard output (the check then goes to standard output).
        #[arg(short = 'o', long = "output", value_name = "ROBOT.yaml")]
        output: Option<PathBuf>,
    },
    /// Hold the robot's kinematics against the numeric chain: FK error and IK round trips.
    Check {
        /// A built-in robot (`dh robots` lists them); leave it out with --file.
        #[arg(allow_negative_numbers = true)]
        robot: Option<String>,
        #[command(flatten)]
        file: FileArgs,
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
        Command::Demo {
            out,
            runs,
            seed,
            json,
            wrist,
        } => demo::run(&demo::Options {
            out: &out,
            runs,
            seed,
            json,
            wrist,
        }),
        Command::Fk {
            robot,
            file,
            q,
            deg,
            json,
        } => {
            let (robot, values) = joint_values(robot, &file, q)?;
            fk::run(robot.as_ref(), &values, angle_unit(deg), json)
        }
        Command::Jacobian {
            robot,
            file,
            q,
            tool,
            deg,
            json,
        } => {
            let (robot, values) = joint_values(robot, &file, q)?;
            jacobian::run(robot.as_ref(), &values, angle_unit(deg), tool, json)
        }
        Command::Ik {
            robot,
            file,
            pose,
            rpy,
            nearest,
            deg,
            branches,
            free,
            json,
        } => {
            let request = match (pose, rpy) {
                (Some(p), _) => ik::PoseRequest::Quaternion(p),
                (None, Some(r)) => ik::PoseRequest::Rpy(r),
                (None, None) => return Err(CliError::Usage("give --pose or --rpy".into())),
            };
            let robot = robot_arg::select(robot.as_deref(), &file)?;
            let which = if branches {
                ik::Which::Branches
            } else {
                ik::Which::Every
            };
            let which = match free {
                Some(value) => ik::Which::At(value),
                None => which,
            };
            ik::run(
                robot.as_ref(),
                &request,
                nearest.as_deref(),
                which,
                angle_unit(deg),
                json,
            )
        }
        Command::Solve {
            robot,
            file,
            poses,
            out,
            start,
        } => {
            let (robot, first) = robot_arg::first_positional(robot, &file);
            let poses = match (first, poses) {
                (Some(first), None) => PathBuf::from(first),
                (None, Some(poses)) => poses,
                _ => {
                    return Err(CliError::Usage(
                        "give the robot (or --file) and one pose file".into(),
                    ))
                }
            };
            let robot = robot_arg::select(robot.as_deref(), &file)?;
            solve::run(robot.as_ref(), &poses, out.as_deref(), start.as_deref())
        }
        Command::Show {
            robot,
            file,
            format,
        } => show::run(robot_arg::select(robot.as_deref(), &file)?.as_ref(), format),
        Command::Import {
            urdf,
            base,
            tip,
            convention,
            name,
            output,
        } => import::run(import::Request {
            urdf: &urdf,
            base,
            tip,
            convention,
            name,
            out: output.as_deref(),
        }),
        Command::Check {
            robot,
            file,
            samples,
            seed,
            json,
        } => check::run(
            robot_arg::select(robot.as_deref(), &file)?.as_ref(),
            samples,
            seed,
            json,
        ),
    }
}

/// The robot and the joint values of a command that takes `ROBOT Q1 … QN` (with --file, the first
/// positional is a joint value).
fn joint_values(
    robot: Option<String>,
    file: &FileArgs,
    q: Vec<f64>,
) -> Result<(Box<dyn robots::registry::Robot>, Vec<f64>), CliError> {
    let (robot, first) = robot_arg::first_positional(robot, file);
    let mut values = Vec::with_capacity(q.len() + 1);
    if let Some(word) = first {
        values.push(word.parse::<f64>().map_err(|_| {
            CliError::Usage(format!(
                "with --file, give no robot name: `{word}` is not a joint value"
            ))
        })?);
    }
    values.extend(q);
    if values.is_empty() {
        return Err(CliError::Usage("give one joint value per joint".into()));
    }
    Ok((robot_arg::select(robot.as_deref(), file)?, values))
}

fn angle_unit(deg: bool) -> output::AngleUnit {
    if deg {
        output::AngleUnit::Degrees
    } else {
        output::AngleUnit::Radians
    }
}
