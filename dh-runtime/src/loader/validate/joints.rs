//! The DH rows: each joint's fields, its joint variable, its limits, and unique names.

use std::borrow::Cow;

use super::{at_variable, located, path, Quantity, Validator, JOINT_KEYS, MAX_JOINTS};
use crate::loader::expr::Affine;
use crate::loader::yaml::{Mark, Node};
use crate::loader::Diagnostic;
use crate::{Joint, JointKind, Limits};

/// A joint's value that may hold the joint variable, with the node it came from.
struct Term<'n> {
    value: Affine,
    node: &'n Node,
}

impl Validator {
    pub(super) fn joints(&mut self, node: &Node) -> Option<Vec<Joint>> {
        let items = match node {
            Node::Sequence { items, .. } => items,
            Node::Invalid { .. } => return None,
            other => {
                self.push(
                    located(
                        other,
                        "joints",
                        format!(
                            "expected a list of joints for `joints`, found {}",
                            other.found()
                        ),
                    )
                    .with_help(
                        "write one joint per line: `- { alpha: 0, a: 0, d: 0.75, theta: q1 }`",
                    ),
                );
                return None;
            }
        };
        if items.is_empty() {
            self.push(
                located(node, "joints", "the robot has no joints: `joints` is empty").with_help(
                    "list the DH rows base to tip, e.g. `- { alpha: 0, a: 0, d: 0.75, theta: q1 }`",
                ),
            );
            return None;
        }
        if items.len() > MAX_JOINTS {
            self.push(located(
                &items[MAX_JOINTS],
                "joints",
                format!(
                    "at most {MAX_JOINTS} joints are supported, found {}",
                    items.len()
                ),
            ));
            return None;
        }
        let mut joints = Vec::with_capacity(items.len());
        let mut names: Vec<(String, usize, Mark)> = Vec::new();
        for (index, item) in items.iter().enumerate() {
            let row = index + 1;
            self.rows.push(item.mark());
            if let Some(joint) = self.joint(item, row) {
                let name_mark = name_mark(item).unwrap_or_else(|| item.mark());
                if let Some((_, first_row, first_mark)) =
                    names.iter().find(|(name, _, _)| *name == joint.name)
                {
                    self.push(
                        Diagnostic::new(
                            name_mark.line,
                            name_mark.column,
                            format!("duplicate joint name `{}`", joint.name),
                        )
                        .with_width(joint.name.chars().count().max(1))
                        .with_key(format!("joints[{row}].name"))
                        .with_label(format!(
                            "joint {first_row} (line {}) has the same name",
                            first_mark.line
                        ))
                        .with_help("joint names must be unique"),
                    );
                } else {
                    names.push((joint.name.to_string(), row, name_mark));
                }
                joints.push(joint);
            }
        }
        (joints.len() == items.len()).then_some(joints)
    }

    /// One DH row.
    fn joint(&mut self, node: &Node, row: usize) -> Option<Joint> {
        let parent = format!("joints[{row}]");
        let Node::Mapping { entries, .. } = node else {
            if !matches!(node, Node::Invalid { .. }) {
                self.push(
                    located(
                        node,
                        &parent,
                        format!("expected joint {row} as a mapping, found {}", node.found()),
                    )
                    .with_help(format!(
                        "write `- {{ alpha: 0, a: 0, d: 0, theta: q{row} }}`"
                    )),
                );
            }
            return None;
        };
        let fields = self.fields(entries, &parent, JOINT_KEYS);
        let [alpha, a, d, theta, name, kind, limits, velocity] = fields.found;
        let required = [("alpha", alpha), ("a", a), ("d", d), ("theta", theta)];
        self.required(node, &parent, &required, &fields.suggested);
        let name = match name {
            Some(entry) => self.text(&entry.value, &path(&parent, "name")),
            None => Some(format!("joint_{row}")),
        };
        let declared = match kind {
            Some(entry) => self
                .choice(
                    &entry.value,
                    &path(&parent, "type"),
                    "joint type",
                    &[
                        ("revolute", JointKind::Revolute),
                        ("prismatic", JointKind::Prismatic),
                    ],
                )
                .map(|kind| Some((kind, &entry.value))),
            None => Some(None),
        };
        let variable_help =
            "only `theta` (revolute joint) or `d` (prismatic joint) holds the joint variable";
        let misplaced_before = self.misplaced_variables;
        let alpha = alpha.and_then(|e| {
            self.constant(
                &e.value,
                &path(&parent, "alpha"),
                Quantity::Angle,
                variable_help,
            )
        });
        let a = a.and_then(|e| {
            self.constant(
                &e.value,
                &path(&parent, "a"),
                Quantity::Length,
                variable_help,
            )
        });
        let d = d.and_then(|e| {
            let value = self.value(&e.value, &path(&parent, "d"), Quantity::JointLength(row))?;
            Some(Term {
                value,
                node: &e.value,
            })
        });
        let theta = theta.and_then(|e| {
            let value = self.value(&e.value, &path(&parent, "theta"), Quantity::JointAngle(row))?;
            Some(Term {
                value,
                node: &e.value,
            })
        });
        let misplaced = self.misplaced_variables > misplaced_before;
        let (place, valid) = self.joint_variable(
            row,
            &parent,
            [theta.as_ref(), d.as_ref()],
            declared.flatten(),
            misplaced,
        );
        let kind = place.filter(|_| valid);
        // The units of the limits follow where the variable is, else the declared type.
        let limit_kind = place
            .or(declared.flatten().map(|(k, _)| k))
            .unwrap_or(JointKind::Revolute);
        let limits = match limits {
            Some(entry) => self
                .limits(&entry.value, &path(&parent, "limits"), limit_kind)
                .map(Some),
            None => Some(None),
        };
        let velocity = match velocity {
            Some(entry) => self
                .velocity(&entry.value, &path(&parent, "velocity"), limit_kind)
                .map(Some),
            None => Some(None),
        };
        let (theta, d) = (theta?, d?);
        let kind = kind?;
        let sign = match kind {
            JointKind::Revolute => theta.value.variable?.coefficient,
            JointKind::Prismatic => d.value.variable?.coefficient,
        };
        Some(Joint {
            name: Cow::Owned(name?),
            kind,
            alpha: alpha?,
            a: a?,
            d: d.value.constant,
            theta: theta.value.constant,
            sign,
            limits: limits?,
            velocity: velocity?,
        })
    }

    /// Checks that `q<row>` appears exactly once, as `±q<row>`, in `theta` or `d`, agreeing with a
    /// declared `type` (`misplaced`: the row's variable was already reported in another field).
    /// Returns the kind that the variable's place gives, if it has exactly one
    /// place, and whether everything about the variable is right.
    fn joint_variable(
        &mut self,
        row: usize,
        parent: &str,
        [theta, d]: [Option<&Term<'_>>; 2],
        declared: Option<(JointKind, &Node)>,
        misplaced: bool,
    ) -> (Option<JointKind>, bool) {
        let in_theta = theta.and_then(|t| t.value.variable.map(|v| (v, t.node)));
        let in_d = d.and_then(|t| t.value.variable.map(|v| (v, t.node)));
        let (kind, variable, node, field) = match (in_theta, in_d) {
            (Some((_, theta_node)), Some((variable, d_node))) => {
                let (later, field) = if d_node.mark() > theta_node.mark() {
                    (d_node, "d")
                } else {
                    (theta_node, "theta")
                };
                let later_variable = match in_theta {
                    Some((theta_variable, _)) if field == "theta" => theta_variable,
                    _ => variable,
                };
                self.push(
                    at_variable(later, &later_variable, &path(parent, field), format!("joint {row} has its joint variable in both `theta` and `d`"))
                        .with_label("second occurrence")
                        .with_help(format!("a revolute joint has `q{row}` in `theta`, a prismatic one in `d`; the other is a constant")),
                );
                return (None, false);
            }
            (Some((variable, node)), None) => (JointKind::Revolute, variable, node, "theta"),
            (None, Some((variable, node))) => (JointKind::Prismatic, variable, node, "d"),
            (None, None) => {
                // Say how to write the variable, unless it was reported in another field or a
                // value is unreadable (reported already; it may have held the variable).
                if let (Some(theta), Some(d), false) = (theta, d, misplaced) {
                    let (field, node) = match declared {
                        Some((JointKind::Prismatic, _)) => ("d", d.node),
                        _ => ("theta", theta.node),
                    };
                    self.push(
                        located(node, &path(parent, field), format!("joint {row} has no joint variable `q{row}`"))
                            .with_label(format!("expected `q{row}` here"))
                            .with_help(format!(
                                "write `theta: q{row}` (plus a constant offset, e.g. `q{row} - pi/2`) for a revolute joint, or `d: q{row}` for a prismatic one"
                            )),
                    );
                }
                return (None, false);
            }
        };
        let key = path(parent, field);
        let mut valid = true;
        if variable.index != row as u64 {
            self.push(
                at_variable(
                    node,
                    &variable,
                    &key,
                    format!(
                        "joint {row} uses the wrong joint variable `q{}`",
                        variable.index
                    ),
                )
                .with_label(format!("expected `q{row}`"))
                .with_help(format!(
                    "joint variables are numbered from 1, base to tip; row {row} uses `q{row}`"
                )),
            );
            valid = false;
        }
        if variable.coefficient.abs() != 1.0 {
            self.push(
                at_variable(node, &variable, &key, format!("the joint variable must enter `{field}` as `q{row}` or `-q{row}`, plus or minus a constant"))
                    .with_label(format!("multiplied by {}", variable.coefficient))
                    .with_help(format!("a DH row cannot scale its joint variable; write e.g. `{field}: q{row} - pi/2`")),
            );
            valid = false;
        }
        if let Some((declared_kind, type_node)) = declared {
            if declared_kind != kind {
                let (declared_name, actual_field, actual_name) = match declared_kind {
                    JointKind::Revolute => ("revolute", "d", "prismatic"),
                    JointKind::Prismatic => ("prismatic", "theta", "revolute"),
                };
                self.push(
                    located(type_node, &path(parent, "type"), format!("joint {row} is declared `{declared_name}`, but its joint variable is in `{actual_field}`"))
                        .with_label(format!("the variable's place makes it {actual_name}"))
                        .with_help("a revolute joint has its variable in `theta`, a prismatic joint in `d`"),
                );
                valid = false;
            }
        }
        (Some(kind), valid)
    }

    fn limits(&mut self, node: &Node, key: &str, kind: JointKind) -> Option<Limits> {
        let quantity = match kind {
            JointKind::Revolute => Quantity::Angle,
            JointKind::Prismatic => Quantity::Length,
        };
        let example = match kind {
            JointKind::Revolute => "`limits: [-185deg, 185deg]`",
            JointKind::Prismatic => "`limits: [0, 0.5]`",
        };
        let items = match node {
            Node::Sequence { items, .. } if items.len() == 2 => items,
            Node::Invalid { .. } => return None,
            other => {
                let found = match other {
                    Node::Sequence { items, .. } => format!("a list of {}", items.len()),
                    other => other.found().to_string(),
                };
                self.push(
                    located(
                        other,
                        key,
                        format!("expected `[lower, upper]`, found {found}"),
                    )
                    .with_help(format!(
                        "write the limits as a list of two values, e.g. {example}"
                    )),
                );
                return None;
            }
        };
        let help = "limits are constants";
        let lower = self.constant(&items[0], key, quantity, help);
        let upper = self.constant(&items[1], key, quantity, help);
        let (lower, upper) = (lower?, upper?);
        if lower >= upper {
            let text = |node: &Node| match node {
                Node::Scalar(scalar) => scalar.text.trim().to_string(),
                _ => String::new(),
            };
            self.push(
                located(
                    &items[0],
                    key,
                    format!(
                        "the lower limit must be below the upper limit, found [{}, {}]",
                        text(&items[0]),
                        text(&items[1])
                    ),
                )
                .with_label("not below the upper limit")
                .with_help(format!("limits are `[lower, upper]`, e.g. {example}")),
            );
            return None;
        }
        Some(Limits { lower, upper })
    }

    fn velocity(&mut self, node: &Node, key: &str, kind: JointKind) -> Option<f64> {
        let velocity = self.constant(
            node,
            key,
            Quantity::Velocity(kind),
            "a velocity limit is a constant",
        )?;
        if velocity <= 0.0 {
            self.push(
                located(node, key, "a velocity limit must be positive").with_label("not positive"),
            );
            return None;
        }
        Some(velocity)
    }
}

/// Where a joint's `name:` value is, if it has one.
fn name_mark(joint: &Node) -> Option<Mark> {
    let Node::Mapping { entries, .. } = joint else {
        return None;
    };
    entries
        .iter()
        .find(|e| matches!(&e.key, Node::Scalar(s) if s.text == "name"))
        .map(|e| e.value.mark())
}
