//! Importing a serial chain of a URDF file as a [`Description`], exactly: the forward kinematics of
//! the result equals the URDF chain's for every joint vector.
//!
//! [`import`] reads the URDF (`xml.rs`, with roxmltree, every element located by line and column),
//! finds the chain from the base link to the tip link (`tree.rs`), takes its moving joints' axes as
//! lines in the base link's frame at q = 0 (`chain.rs`), turns consecutive lines into DH rows through
//! their common normals (`dh.rs`, which says how parallel, intersecting and skew axes, negative axes,
//! fixed joints and the base and tool transforms are handled), writes exact constants (`literal.rs`),
//! checks the result against the URDF chain at [`CHECK_SAMPLES`] random joint vectors within limits
//! (`check.rs`) and writes the commented YAML (`yaml.rs`).
//!
//! Refused, each with the reason and the URDF line: malformed XML, xacro (expand it first), unknown
//! links, joints without parent or child, a tip not below the base, a branching tree without a tip,
//! mimic, planar and floating joints on the chain, a moving joint whose axis has zero length (a
//! fixed joint may have `axis 0 0 0`), and a chain the table cannot hold to [`CHECK_TOLERANCE`]
//! (nearly but not exactly parallel axes put the common normal far away).
//!
//! Joint names, limits and velocities carry over; `continuous` joints have no limits. `ik` is
//! `closed` when the closed-form plan builder ([`crate::ik::Plan::build`]) accepts the arm, else
//! `numeric`.
//!
//! ```
//! use dh_runtime::urdf::{import, ImportOptions};
//! let urdf = r#"<robot name="arm">
//!   <link name="base"/> <link name="upper"/> <link name="tool"/>
//!   <joint name="shoulder" type="revolute">
//!     <parent link="base"/> <child link="upper"/>
//!     <origin xyz="0 0 0.4"/> <axis xyz="0 1 0"/>
//!     <limit lower="-1.5" upper="1.5" velocity="2"/>
//!   </joint>
//!   <joint name="flange" type="fixed">
//!     <parent link="upper"/> <child link="tool"/> <origin xyz="0 0 0.3"/>
//!   </joint>
//! </robot>"#;
//! let imported = import(urdf, "arm.urdf", &ImportOptions::default())?;
//! assert_eq!(imported.description.joints[0].name, "shoulder");
//! assert!(imported.check.passes());
//! assert!(imported.yaml.contains("limits: [-1.5, 1.5]"));
//! let again = dh_runtime::Description::from_yaml_str(&imported.yaml, "arm.yaml")?;
//! assert_eq!(again, imported.description);
//! # Ok::<(), dh_runtime::LoadError>(())
//! ```

mod chain;
mod check;
mod dh;
mod literal;
mod tree;
mod xml;
mod yaml;

use std::path::Path;

use nalgebra::Isometry3;

pub use check::{ImportCheck, CHECK_SAMPLES, CHECK_SEED, CHECK_TOLERANCE};

use crate::loader::{attach_source_lines, MAX_JOINTS};
use crate::{Convention, Description, Diagnostic, IkMode, Limits, LoadError};
use chain::UrdfChain;
use dh::Relation;
use literal::number;

/// What to import: the chain's ends, the convention and the name.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ImportOptions {
    /// The base link (default: the tree's root).
    pub base: Option<String>,
    /// The tip link (default: the only leaf below the base).
    pub tip: Option<String>,
    /// The DH convention of the table (default: modified).
    pub convention: Convention,
    /// The description's name (default: the URDF's robot name).
    pub name: Option<String>,
}

/// An imported chain: the description, its YAML text and the check that holds it to the URDF.
#[derive(Debug, Clone)]
pub struct Imported {
    /// The description; [`Description::from_yaml_str`] of [`yaml`](Self::yaml) gives it back.
    pub description: Description,
    /// The commented YAML file.
    pub yaml: String,
    /// The FK comparison with the URDF chain that the import passed.
    pub check: ImportCheck,
    /// The base link.
    pub base: String,
    /// The tip link.
    pub tip: String,
    /// Why the closed form does not apply, when the description's `ik` is numeric.
    pub ik_reason: Option<String>,
    urdf: UrdfChain,
}

impl Imported {
    /// The URDF chain's tip pose in the base link's frame at `q` (one value per moving joint),
    /// computed from the URDF's origins and axes directly.
    pub fn urdf_pose(&self, q: &[f64]) -> Isometry3<f64> {
        self.urdf.pose(q)
    }

    /// Compares the description's chain with the URDF chain again, at `samples` random joint
    /// vectors within limits drawn from `seed`.
    pub fn check(&self, samples: usize, seed: u64) -> ImportCheck {
        check::compare(&self.description, &self.urdf, samples, seed)
    }
}

/// Imports the chain of the URDF text `source` (`origin` names it in errors) chosen by `options`.
pub fn import(source: &str, origin: &str, options: &ImportOptions) -> Result<Imported, LoadError> {
    let source = source.strip_prefix('\u{feff}').unwrap_or(source);
    import_diagnosed(source, origin, options).map_err(|diagnostics| LoadError {
        origin: origin.to_string(),
        diagnostics: attach_source_lines(source, diagnostics),
    })
}

/// Reads the URDF file at `path` and imports it; errors name the file by `path` as given.
pub fn import_file(path: impl AsRef<Path>, options: &ImportOptions) -> Result<Imported, LoadError> {
    let path = path.as_ref();
    let origin = path.display().to_string();
    let source = std::fs::read_to_string(path).map_err(|error| {
        LoadError::unlocated(
            &origin,
            format!("cannot read the URDF file `{origin}`: {error}"),
        )
    })?;
    import(&source, &origin, options)
}

fn import_diagnosed(
    source: &str,
    origin: &str,
    options: &ImportOptions,
) -> Result<Imported, Vec<Diagnostic>> {
    let robot = xml::read(source)?;
    let path = tree::path(&robot, options.base.as_deref(), options.tip.as_deref())?;
    let urdf = UrdfChain::new(&robot, &path)?;
    if urdf.moving.is_empty() {
        return Err(vec![robot
            .at
            .diagnostic(format!(
                "no moving joint between the base link `{}` and the tip link `{}`",
                path.base, path.tip
            ))
            .with_help("choose a base and a tip with revolute, continuous or prismatic joints between them")]);
    }
    if urdf.moving.len() > MAX_JOINTS {
        return Err(vec![urdf.moving[MAX_JOINTS].at.diagnostic(format!(
            "at most {MAX_JOINTS} joints are supported, the chain has {}",
            urdf.moving.len()
        ))]);
    }
    let lines = urdf.lines_at_zero();
    let tip = urdf.pose(&[]);
    let table = dh::table(&lines, &tip, options.convention);
    let name = options.name.clone().unwrap_or_else(|| robot.name.clone());
    let mut description = table.description(&name, options.convention);
    let mut rows = Vec::with_capacity(table.rows.len());
    let mut joints = description.joints.to_vec();
    for ((joint, moving), row) in joints.iter_mut().zip(&urdf.moving).zip(&table.rows) {
        joint.name = moving.name.clone().into();
        let mut remarks = Vec::new();
        let limits = match (moving.kind, moving.limits) {
            (xml::JointType::Continuous, _) => {
                remarks.push("continuous: no limits".to_string());
                None
            }
            (_, Some((lower, upper))) if lower < upper => Some((number(lower), number(upper))),
            (_, Some((lower, upper))) => {
                remarks.push(format!(
                    "the URDF's limits [{lower}, {upper}] are no range: left out"
                ));
                None
            }
            (_, None) => {
                remarks.push("no limits in the URDF".to_string());
                None
            }
        };
        joint.limits = limits.as_ref().map(|(lower, upper)| Limits {
            lower: lower.value,
            upper: upper.value,
        });
        let velocity = match moving.velocity {
            Some(v) if v > 0.0 => Some(number(v)),
            Some(v) => {
                remarks.push(format!("the URDF's velocity {v} is not positive: left out"));
                None
            }
            None => None,
        };
        joint.velocity = velocity.as_ref().map(|v| v.value);
        rows.push(yaml::RowText {
            row,
            name: &moving.name,
            limits,
            velocity,
            remarks,
        });
    }
    description.joints = joints.into();
    let ik_reason = match crate::ik::Plan::build(&description) {
        Ok(_) => {
            description.ik = IkMode::Closed;
            None
        }
        Err(reason) => {
            description.ik = IkMode::Numeric;
            Some(reason.to_string())
        }
    };
    let check = check::compare(&description, &urdf, CHECK_SAMPLES, CHECK_SEED);
    if !check.passes() {
        return Err(vec![check_failure(&robot, &urdf, &table, &check)]);
    }
    let fixed = urdf.fixed_joints();
    let yaml = yaml::write(&yaml::Document {
        origin: file_name(origin),
        name: &name,
        urdf_name: &robot.name,
        base_link: &path.base,
        tip_link: &path.tip,
        convention: options.convention,
        ik: description.ik,
        ik_reason: ik_reason.as_deref(),
        rows,
        base: &table.base,
        tool: &table.tool,
        fixed,
        check: &check,
    });
    // The file must load back to this description: a table whose values are beyond what a
    // description may hold (a common normal far away) would give a YAML that does not.
    match Description::from_yaml_str(&yaml, "the imported YAML") {
        Ok(reloaded) if reloaded == description => {}
        Ok(_) => return Err(vec![robot.at.diagnostic(
            "the importer wrote a YAML that loads to another table; this is a bug: please report it with the URDF",
        )]),
        Err(error) => {
            let why = error
                .diagnostics
                .iter()
                .map(|d| d.label.clone().unwrap_or_else(|| d.message.clone()))
                .collect::<Vec<_>>()
                .join("; ");
            return Err(vec![robot
                .at
                .diagnostic(format!("the DH table of this chain cannot be written as a description: {why}"))
                .with_help("a value beyond 1e6 (metres or radians) usually means nearly parallel axes whose common normal lies far away")]);
        }
    }
    Ok(Imported {
        description,
        yaml,
        check,
        base: path.base,
        tip: path.tip,
        ik_reason,
        urdf,
    })
}

/// The last part of a path, for the YAML header (the same on every machine).
fn file_name(origin: &str) -> &str {
    origin.rsplit(['/', '\\']).next().unwrap_or(origin)
}

/// Axes this much (radians) or less from parallel, but not parallel, are the likely cause of a
/// failed check: their common normal is far away.
const NEARLY_PARALLEL: f64 = 1e-4;

/// The diagnostic of a failed check, at the joint whose axis is nearly parallel to the previous
/// one if there is such a pair, else at the robot.
fn check_failure(
    robot: &xml::Robot,
    urdf: &UrdfChain,
    table: &dh::Table,
    check: &ImportCheck,
) -> Diagnostic {
    let message = format!(
        "the DH table cannot hold this chain to {CHECK_TOLERANCE:e}: {check} (worst at q = {:?})",
        check.worst_q
    );
    let nearly_parallel = table
        .rows
        .iter()
        .enumerate()
        .find_map(|(i, row)| match row.relation {
            Some(Relation::Skew { angle, .. } | Relation::Intersecting { angle })
                if angle.min(std::f64::consts::PI - angle) < NEARLY_PARALLEL =>
            {
                Some((i, angle.min(std::f64::consts::PI - angle)))
            }
            _ => None,
        });
    match nearly_parallel {
        Some((i, angle)) => {
            let far = table.rows[i + 1]
                .d
                .value
                .abs()
                .max(table.rows[i].d.value.abs());
            urdf.moving[i + 1]
                .origin_at
                .diagnostic(message)
                .with_label(format!(
                    "axes {} and {} are {angle:.1e} rad from parallel",
                    i + 1,
                    i + 2
                ))
                .with_help(format!(
                    "their common normal lies about {far:.1e} m away, too far for double precision; \
                     if the axes are meant to be parallel, write the URDF's angles exactly (e.g. \
                     1.5707963267948966 for pi/2)"
                ))
        }
        None => robot.at.diagnostic(message),
    }
}
