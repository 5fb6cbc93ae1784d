//! [`Model`]: the symbolic kinematics of a description — simplified link transforms, parallel-axis
//! groups, the frames and the full chain — from which code and documentation are generated.

use std::ops::Range;

use dh_runtime::{Convention, Description, Elementary, JointKind};

use super::angle::shift;
use super::jacobian::SymbolicJacobian;
use super::matrix::Transform;

/// The most terms a shown frame may have in all its entries; longer frames are left out.
pub const SHOWN_TERMS: usize = 2000;

/// What a shown transform equals numerically, for the self-check.
#[derive(Debug, Clone, PartialEq)]
pub enum Reference {
    /// DH row `i`.
    Link(usize),
    /// The product of DH rows `0..k` (no base).
    Frame(usize),
    /// Base, every row, tool.
    Full,
    /// A product of fixed elementary transforms.
    Fixed(Vec<Elementary>),
}

/// A named, simplified transform, as shown in the documentation.
#[derive(Debug, Clone)]
pub struct Named {
    /// `T_0_1`, `T_6_G`, `T_0_3`, ...
    pub name: String,
    /// The matrix.
    pub transform: Transform,
    /// What it must equal.
    pub reference: Reference,
}

/// The symbolic model of one robot.
#[derive(Debug, Clone)]
pub struct Model {
    /// Number of joints.
    pub dof: usize,
    /// The DH convention: where each joint's axis lies (modified: z of frame i, after its link
    /// transform; standard: z of frame i − 1, before it).
    pub convention: Convention,
    /// Each joint's kind and the sign of its variable (`theta: -q1` turns against the axis).
    pub joints: Vec<(JointKind, f64)>,
    /// The fixed transform before the first joint.
    pub base: Transform,
    /// One transform per DH row, frame `i` to frame `i + 1`.
    pub links: Vec<Transform>,
    /// The fixed transform after the last joint.
    pub tool: Transform,
    /// Maximal runs of consecutive revolute joints with parallel axes (singletons included), in order;
    /// their rotations combine into one about the sum (or difference) of their angles.
    pub groups: Vec<Range<usize>>,
    /// The product of each group's links, with sum angles merged.
    pub group_transforms: Vec<Transform>,
    /// What the documentation shows: each link, the tool split into its DH part and its frame
    /// correction, the frames `T_0_i` (i ≥ 2), and the full chain (frames longer than
    /// [`SHOWN_TERMS`] and what follows them are left out).
    pub shown: Vec<Named>,
    /// The symbolic Jacobian, as shown in the documentation (`None` when it is too long to show).
    pub jacobian: Option<SymbolicJacobian>,
}

impl Model {
    /// Builds and simplifies the model of `description`.
    pub fn new(description: &Description) -> Self {
        let dof = description.dof();
        let convention = description.convention;
        let links: Vec<Transform> = description
            .joints
            .iter()
            .enumerate()
            .map(|(i, joint)| Transform::dh_row(convention, joint, i))
            .collect();
        let groups = parallel_groups(description);
        let group_transforms = groups
            .iter()
            .map(|range| product(&links[range.clone()]))
            .collect();
        let base = Transform::compose(&description.base);
        let tool = Transform::compose(&description.tool);
        let shown = shown_transforms(description, &links, &base);
        let mut model = Model {
            dof,
            convention,
            joints: description
                .joints
                .iter()
                .map(|j| (j.kind, j.sign))
                .collect(),
            base,
            links,
            tool,
            groups,
            group_transforms,
            shown,
            jacobian: None,
        };
        model.jacobian = SymbolicJacobian::new(&model);
        model
    }
}

impl Model {
    /// The full chain (base, links, tool) as shown, if it was short enough to show.
    pub fn full_chain(&self) -> Option<&Named> {
        let last_frame = format!("T_0_{}", self.dof);
        self.shown
            .iter()
            .find(|n| n.reference == Reference::Full)
            .or_else(|| self.shown.iter().find(|n| n.name == last_frame))
    }

    /// Whether some frames were too long to show.
    pub fn frames_omitted(&self) -> bool {
        self.full_chain().is_none()
    }
}

/// The product of `links`, sum angles merged after every factor (so a long run of parallel axes
/// stays one sum angle instead of growing to 2ⁿ terms first).
pub fn product(links: &[Transform]) -> Transform {
    links.iter().fold(Transform::identity(), |acc, link| {
        let mut t = acc.mul(link);
        t.merge_sum_angles();
        t
    })
}

/// Whether the axes of joints `i` and `i + 1` are parallel (the twist between them is 0 or π).
fn parallel_to_next(description: &Description, i: usize) -> bool {
    let twist = match description.convention {
        Convention::Modified => description.joints[i + 1].alpha,
        Convention::Standard => description.joints[i].alpha,
    };
    let (quarter_turns, rest) = shift(twist);
    rest == 0.0 && quarter_turns % 2 == 0
}

fn parallel_groups(description: &Description) -> Vec<Range<usize>> {
    let joints = &description.joints;
    let mut groups: Vec<Range<usize>> = Vec::new();
    for i in 0..joints.len() {
        let extends = i > 0
            && joints[i - 1].kind == JointKind::Revolute
            && joints[i].kind == JointKind::Revolute
            && parallel_to_next(description, i - 1);
        match groups.last_mut() {
            Some(last) if extends => last.end = i + 1,
            _ => groups.push(i..i + 1),
        }
    }
    groups
}

fn shown_transforms(
    description: &Description,
    links: &[Transform],
    base: &Transform,
) -> Vec<Named> {
    let dof = links.len();
    let mut shown = Vec::new();
    if !description.base.is_empty() {
        shown.push(Named {
            name: "T_base_0".into(),
            transform: base.clone(),
            reference: Reference::Fixed(description.base.to_vec()),
        });
    }
    for (i, link) in links.iter().enumerate() {
        shown.push(Named {
            name: format!("T_{}_{}", i, i + 1),
            transform: link.clone(),
            reference: Reference::Link(i),
        });
    }
    // The tool list up to its last translation is the DH gripper row (`T_6_G`); the rotations after it
    // only re-orient the gripper frame (the write-up's correction matrix).
    let split = description
        .tool
        .iter()
        .rposition(|e| matches!(e, Elementary::Tx(_) | Elementary::Ty(_) | Elementary::Tz(_)))
        .map_or(0, |n| n + 1);
    let (gripper, correction) = description.tool.split_at(split);
    if !gripper.is_empty() {
        shown.push(Named {
            name: format!("T_{dof}_G"),
            transform: Transform::compose(gripper),
            reference: Reference::Fixed(gripper.to_vec()),
        });
    }
    if !correction.is_empty() {
        let from = if gripper.is_empty() {
            dof.to_string()
        } else {
            "G".into()
        };
        shown.push(Named {
            name: format!("T_{from}_tool"),
            transform: Transform::compose(correction),
            reference: Reference::Fixed(correction.to_vec()),
        });
    }
    // Expanded frames grow with every joint; stop showing them (and the full chain) past a budget so
    // that a long chain neither floods the docs nor stalls the build.
    let mut frame = links[0].clone();
    let mut complete = true;
    for (end, link) in links.iter().enumerate().skip(1).map(|(i, l)| (i + 1, l)) {
        frame = frame.mul(link);
        frame.merge_sum_angles();
        if frame.term_count() > SHOWN_TERMS {
            complete = false;
            break;
        }
        shown.push(Named {
            name: format!("T_0_{end}"),
            transform: frame.clone(),
            reference: Reference::Frame(end),
        });
    }
    let start = if description.base.is_empty() {
        "0"
    } else {
        "base"
    };
    let end = if !correction.is_empty() {
        "tool".to_string()
    } else if !gripper.is_empty() {
        "G".to_string()
    } else {
        dof.to_string()
    };
    // Without base and tool the full chain is `T_0_N`, already shown.
    if complete && (!description.base.is_empty() || !description.tool.is_empty()) {
        let mut full = base.mul(&frame).mul(&Transform::compose(&description.tool));
        full.merge_sum_angles();
        shown.push(Named {
            name: format!("T_{start}_{end}"),
            transform: full,
            reference: Reference::Full,
        });
    }
    shown
}
