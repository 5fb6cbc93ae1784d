//! From a located YAML tree to a [`Description`], collecting every independent problem.
//!
//! Each check reports a [`Diagnostic`] and carries on with what it can still use, so that one
//! run names every mistake of a file. A description is returned only when there are none.

use std::borrow::Cow;

use super::expr::{self, Affine, Variable};
use super::suggest::closest;
use super::yaml::{quoted, Entry, Mark, Node, Scalar};
use super::Diagnostic;
use crate::{Convention, Description, Elementary, IkMode, Joint, JointKind, Limits};

/// The most joints a description may have.
pub const MAX_JOINTS: usize = 64;

const TOP_KEYS: [&str; 6] = ["name", "convention", "ik", "joints", "base", "tool"];
const JOINT_KEYS: [&str; 8] = [
    "alpha", "a", "d", "theta", "name", "type", "limits", "velocity",
];
const TRANSFORM_KEYS: [&str; 6] = ["tx", "ty", "tz", "rx", "ry", "rz"];

/// Words people write for our keys, too far from them for a spelling suggestion.
const SYNONYMS: [(&str, &str); 12] = [
    ("length", "a"),
    ("lenght", "a"),
    ("link_length", "a"),
    ("twist", "alpha"),
    ("link_twist", "alpha"),
    ("offset", "d"),
    ("link_offset", "d"),
    ("angle", "theta"),
    ("kind", "type"),
    ("joint_type", "type"),
    ("speed", "velocity"),
    ("max_velocity", "velocity"),
];

/// What a value means, which decides the units it may use and how the message describes it.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Quantity {
    Angle,
    Length,
    /// θ of joint `row`, which may hold its variable.
    JointAngle(usize),
    /// d of joint `row`, which may hold its variable.
    JointLength(usize),
    Velocity(JointKind),
}

impl Quantity {
    fn expected(self) -> String {
        match self {
            Quantity::Angle => "expected an angle like `-pi/2` or `90deg`".into(),
            Quantity::Length => "expected a length in metres like `0.35` or `-0.054`".into(),
            Quantity::JointAngle(row) => {
                format!("expected an angle like `q{row} - pi/2`, `q{row}` or `90deg`")
            }
            Quantity::JointLength(row) => {
                format!("expected a length in metres like `0.75`, `q{row}` or `q{row} + 0.1`")
            }
            Quantity::Velocity(JointKind::Revolute) => {
                "expected a velocity in radians per second like `2.1` or `123deg`".into()
            }
            Quantity::Velocity(JointKind::Prismatic) => {
                "expected a velocity in metres per second like `0.5`".into()
            }
        }
    }

    fn is_length(self) -> bool {
        matches!(
            self,
            Quantity::Length | Quantity::JointLength(_) | Quantity::Velocity(JointKind::Prismatic)
        )
    }
}

/// Joins a key path: `joints[2]` + `alpha` gives `joints[2].alpha`.
fn path(parent: &str, key: &str) -> String {
    if parent.is_empty() {
        key.to_string()
    } else {
        format!("{parent}.{key}")
    }
}

/// Lists names as "`a`, `b` or `c`".
fn one_of(names: &[&str]) -> String {
    match names {
        [] => String::new(),
        [only] => format!("`{only}`"),
        [init @ .., last] => {
            let init: Vec<String> = init.iter().map(|n| format!("`{n}`")).collect();
            format!("{} or `{last}`", init.join(", "))
        }
    }
}

fn located(node: &Node, key: &str, message: impl Into<String>) -> Diagnostic {
    let mark = node.mark();
    Diagnostic::new(mark.line, mark.column, message)
        .with_width(node.width())
        .with_key(key)
}

/// Where `q<i>` was written inside a value.
fn variable_mark(node: &Node, variable: &Variable) -> (Mark, usize) {
    match node {
        Node::Scalar(scalar) if scalar.verbatim => {
            (scalar.mark_at(variable.offset), variable.width)
        }
        _ => (node.mark(), node.width()),
    }
}

fn at_variable(
    node: &Node,
    variable: &Variable,
    key: &str,
    message: impl Into<String>,
) -> Diagnostic {
    let (mark, width) = variable_mark(node, variable);
    Diagnostic::new(mark.line, mark.column, message)
        .with_width(width)
        .with_key(key)
}

/// Collects diagnostics while walking the tree.
#[derive(Default)]
pub(crate) struct Validator {
    pub diagnostics: Vec<Diagnostic>,
    /// How many values were rejected for holding a joint variable, so that a row whose variable
    /// is in the wrong field is not also told that it has none.
    misplaced_variables: usize,
}

/// A mapping's entries for each allowed key, and the allowed keys that unknown ones were taken for.
struct Fields<'n, const N: usize> {
    found: [Option<&'n Entry>; N],
    suggested: Vec<&'static str>,
}

/// A joint's value that may hold the joint variable, with the node it came from.
struct Term<'n> {
    value: Affine,
    node: &'n Node,
}

impl Validator {
    fn push(&mut self, diagnostic: Diagnostic) {
        self.diagnostics.push(diagnostic);
    }

    /// Validates a whole document. `None` root means an empty file.
    pub fn description(&mut self, root: Option<&Node>) -> Option<Description> {
        let Some(root) = root else {
            self.push(
                Diagnostic::new(1, 1, "the description is empty")
                    .with_help("a description is a mapping with at least `name` and `joints`"),
            );
            return None;
        };
        let Node::Mapping { entries, .. } = root else {
            if !matches!(root, Node::Invalid { .. }) {
                self.push(
                    located(
                        root,
                        "",
                        format!(
                            "expected a mapping with `name` and `joints`, found {}",
                            root.found()
                        ),
                    )
                    .with_label("a description starts with `name:` and `joints:` keys"),
                );
            }
            return None;
        };
        let fields = self.fields(entries, "", TOP_KEYS);
        let [name, convention, ik, joints, base, tool] = fields.found;
        let required = [("name", name), ("joints", joints)];
        let name = self.required(root, "", &required, &fields.suggested);
        let name = name.and_then(|entry| self.text(&entry.value, "name"));
        let convention = match convention {
            Some(entry) => self.choice(
                &entry.value,
                "convention",
                "convention",
                &[
                    ("modified", Convention::Modified),
                    ("standard", Convention::Standard),
                ],
            ),
            None => Some(Convention::default()),
        };
        let ik = match ik {
            Some(entry) => self.choice(
                &entry.value,
                "ik",
                "inverse kinematics mode",
                &[
                    ("closed", IkMode::Closed),
                    ("numeric", IkMode::Numeric),
                    ("none", IkMode::None),
                ],
            ),
            None => Some(IkMode::default()),
        };
        let joints = joints.and_then(|entry| self.joints(&entry.value));
        let base = base.map_or(Some(Vec::new()), |entry| {
            self.transforms(&entry.value, "base")
        });
        let tool = tool.map_or(Some(Vec::new()), |entry| {
            self.transforms(&entry.value, "tool")
        });
        if !self.diagnostics.is_empty() {
            return None;
        }
        Some(Description {
            name: Cow::Owned(name?),
            convention: convention?,
            ik: ik?,
            joints: Cow::Owned(joints?),
            base: Cow::Owned(base?),
            tool: Cow::Owned(tool?),
        })
    }

    /// Splits a mapping's entries by the allowed keys, reporting unknown, duplicated and
    /// non-name keys. The result holds each allowed key's first entry, in `allowed` order.
    fn fields<'n, const N: usize>(
        &mut self,
        entries: &'n [Entry],
        parent: &str,
        allowed: [&'static str; N],
    ) -> Fields<'n, N> {
        let mut found: [Option<&'n Entry>; N] = [None; N];
        let mut suggested = Vec::new();
        for entry in entries {
            let Node::Scalar(Scalar { text, .. }) = &entry.key else {
                if !matches!(entry.key, Node::Invalid { .. }) {
                    self.push(
                        located(
                            &entry.key,
                            parent,
                            format!("expected a key name, found {}", entry.key.found()),
                        )
                        .with_label("keys are plain names like `alpha`"),
                    );
                }
                continue;
            };
            match allowed.iter().position(|key| key == text) {
                Some(index) => match found[index] {
                    None => found[index] = Some(entry),
                    Some(first) => self.push(
                        located(
                            &entry.key,
                            &path(parent, text),
                            format!("duplicate key `{text}`"),
                        )
                        .with_label(format!(
                            "`{text}` is already given on line {}",
                            first.key.mark().line
                        )),
                    ),
                },
                None => {
                    let synonym = SYNONYMS
                        .iter()
                        .find(|(word, key)| {
                            text.eq_ignore_ascii_case(word) && allowed.contains(key)
                        })
                        .map(|(_, key)| *key);
                    let label = match synonym.or_else(|| closest(text, &allowed)) {
                        Some(suggestion) => {
                            suggested.push(suggestion);
                            format!("did you mean `{suggestion}`?")
                        }
                        None => "unknown key".into(),
                    };
                    let list: Vec<String> = allowed.iter().map(|key| format!("`{key}`")).collect();
                    self.push(
                        located(
                            &entry.key,
                            &path(parent, text),
                            format!(
                                "unknown key {}, expected one of {}",
                                quoted(text),
                                list.join(", ")
                            ),
                        )
                        .with_label(label),
                    );
                }
            }
        }
        Fields { found, suggested }
    }

    /// Reports the required keys that are missing from a mapping, in one diagnostic, and passes
    /// the first one through. A key that a misspelt one was taken for is not reported again.
    fn required<'n>(
        &mut self,
        mapping: &Node,
        parent: &str,
        keys: &[(&str, Option<&'n Entry>)],
        suggested: &[&str],
    ) -> Option<&'n Entry> {
        let missing: Vec<String> = keys
            .iter()
            .filter(|(key, entry)| entry.is_none() && !suggested.contains(key))
            .map(|(k, _)| format!("`{k}`"))
            .collect();
        if let Some((last, init)) = missing.split_last() {
            let what = if parent.is_empty() {
                "the description".to_string()
            } else {
                format!("`{parent}`")
            };
            let (noun, list) = if init.is_empty() {
                ("key", last.clone())
            } else {
                ("keys", format!("{} and {last}", init.join(", ")))
            };
            self.push(
                located(
                    mapping,
                    parent,
                    format!("{what} is missing the required {noun} {list}"),
                )
                .with_width(1)
                .with_label(format!("add {list} here")),
            );
        }
        keys.first().and_then(|(_, entry)| *entry)
    }

    /// A non-empty text value.
    fn text(&mut self, node: &Node, key: &str) -> Option<String> {
        match node {
            Node::Scalar(scalar) if !scalar.text.trim().is_empty() => Some(scalar.text.clone()),
            Node::Invalid { .. } => None,
            _ => {
                let found = match node {
                    Node::Scalar(_) => "nothing".to_string(),
                    other => other.found().to_string(),
                };
                self.push(located(
                    node,
                    key,
                    format!("expected a name for `{key}`, found {found}"),
                ));
                None
            }
        }
    }

    /// One of a fixed set of words.
    fn choice<T: Copy>(
        &mut self,
        node: &Node,
        key: &str,
        what: &str,
        options: &[(&str, T)],
    ) -> Option<T> {
        let names: Vec<&str> = options.iter().map(|(name, _)| *name).collect();
        match node {
            Node::Scalar(scalar) => {
                if let Some((_, value)) = options.iter().find(|(name, _)| *name == scalar.text) {
                    return Some(*value);
                }
                let mut diagnostic = located(
                    node,
                    key,
                    format!(
                        "unknown {what} {}, expected {}",
                        quoted(&scalar.text),
                        one_of(&names)
                    ),
                );
                if let Some(suggestion) = closest(&scalar.text, &names) {
                    diagnostic = diagnostic.with_label(format!("did you mean `{suggestion}`?"));
                }
                self.push(diagnostic);
            }
            Node::Invalid { .. } => {}
            other => self.push(located(
                other,
                key,
                format!(
                    "expected {} for `{key}`, found {}",
                    one_of(&names),
                    other.found()
                ),
            )),
        }
        None
    }

    /// Evaluates a value, which may still contain a joint variable.
    fn value(&mut self, node: &Node, key: &str, quantity: Quantity) -> Option<Affine> {
        let scalar = match node {
            Node::Scalar(scalar) => scalar,
            Node::Invalid { .. } => return None,
            other => {
                self.push(located(
                    other,
                    key,
                    format!("{}, found {}", quantity.expected(), other.found()),
                ));
                return None;
            }
        };
        let text = scalar.text.trim();
        let lowered = text.to_ascii_lowercase();
        if matches!(lowered.as_str(), ".nan" | ".inf" | "+.inf" | "-.inf") {
            self.push(
                located(
                    node,
                    key,
                    format!("{}, found {}", quantity.expected(), quoted(text)),
                )
                .with_label("not a finite number"),
            );
            return None;
        }
        // Offsets from the evaluator count from the start of the untrimmed text.
        let value = match expr::evaluate(&scalar.text) {
            Ok(value) => value,
            Err(error) => {
                let mark = scalar.mark_at(error.offset);
                let width = if scalar.verbatim {
                    error.width
                } else {
                    scalar.width
                };
                self.push(
                    Diagnostic::new(
                        mark.line,
                        mark.column,
                        format!("{}, found {}", quantity.expected(), quoted(text)),
                    )
                    .with_width(width)
                    .with_key(key)
                    .with_label(error.message),
                );
                return None;
            }
        };
        if value.uses_deg && quantity.is_length() {
            self.push(
                located(
                    node,
                    key,
                    format!("{}, found the angle {}", quantity.expected(), quoted(text)),
                )
                .with_label("`deg` makes an angle; lengths are plain numbers in metres"),
            );
            return None;
        }
        Some(value)
    }

    /// Evaluates a value that must not contain a joint variable.
    fn constant(&mut self, node: &Node, key: &str, quantity: Quantity, help: &str) -> Option<f64> {
        let value = self.value(node, key, quantity)?;
        if let Some(variable) = value.variable {
            self.push(
                at_variable(
                    node,
                    &variable,
                    key,
                    format!(
                        "the joint variable `q{}` cannot appear in `{key}`",
                        variable.index
                    ),
                )
                .with_label("not allowed here")
                .with_help(help),
            );
            self.misplaced_variables += 1;
            return None;
        }
        Some(value.constant)
    }

    fn joints(&mut self, node: &Node) -> Option<Vec<Joint>> {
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

    /// A `base:` or `tool:` list of single-key elementary transforms.
    fn transforms(&mut self, node: &Node, list: &str) -> Option<Vec<Elementary>> {
        let items = match node {
            Node::Sequence { items, .. } => items,
            Node::Invalid { .. } => return None,
            other => {
                self.push(
                    located(other, list, format!("expected a list of transforms for `{list}`, found {}", other.found()))
                        .with_help(format!("write e.g. `{list}: [{{ tz: 0.303 }}, {{ rz: pi }}]`, one transform per item")),
                );
                return None;
            }
        };
        let mut transforms = Vec::with_capacity(items.len());
        for (index, item) in items.iter().enumerate() {
            if let Some(transform) = self.transform(item, &format!("{list}[{}]", index + 1)) {
                transforms.push(transform);
            }
        }
        (transforms.len() == items.len()).then_some(transforms)
    }

    fn transform(&mut self, node: &Node, parent: &str) -> Option<Elementary> {
        let expected = format!(
            "expected a transform {} with one value, e.g. `tz: 0.303`",
            one_of(&TRANSFORM_KEYS)
        );
        let entries = match node {
            Node::Mapping { entries, .. } => entries,
            Node::Invalid { .. } => return None,
            Node::Scalar(scalar) => {
                self.push(located(
                    node,
                    parent,
                    format!("{expected}, found {}", quoted(&scalar.text)),
                ));
                return None;
            }
            other => {
                self.push(located(
                    other,
                    parent,
                    format!("{expected}, found {}", other.found()),
                ));
                return None;
            }
        };
        let found = self.fields(entries, parent, TRANSFORM_KEYS).found;
        let mut given: Vec<(usize, &Entry)> = found
            .iter()
            .enumerate()
            .filter_map(|(i, e)| e.map(|e| (i, e)))
            .collect();
        given.sort_by_key(|(_, entry)| entry.key.mark());
        match given.as_slice() {
            [] => {
                if entries.is_empty() {
                    self.push(located(
                        node,
                        parent,
                        format!("{expected}, found an empty mapping"),
                    ));
                }
                None
            }
            [(index, entry)] => {
                let key = path(parent, TRANSFORM_KEYS[*index]);
                let help = "fixed transforms are constants";
                let (value, make): (Option<f64>, fn(f64) -> Elementary) = match *index {
                    0 => (
                        self.constant(&entry.value, &key, Quantity::Length, help),
                        Elementary::Tx,
                    ),
                    1 => (
                        self.constant(&entry.value, &key, Quantity::Length, help),
                        Elementary::Ty,
                    ),
                    2 => (
                        self.constant(&entry.value, &key, Quantity::Length, help),
                        Elementary::Tz,
                    ),
                    3 => (
                        self.constant(&entry.value, &key, Quantity::Angle, help),
                        Elementary::Rx,
                    ),
                    4 => (
                        self.constant(&entry.value, &key, Quantity::Angle, help),
                        Elementary::Ry,
                    ),
                    _ => (
                        self.constant(&entry.value, &key, Quantity::Angle, help),
                        Elementary::Rz,
                    ),
                };
                // Unknown keys beside a valid one were reported by `fields`.
                (entries.len() == 1).then_some(make(value?))
            }
            [(first, _), rest @ ..] => {
                let names: Vec<&str> = given.iter().map(|(i, _)| TRANSFORM_KEYS[*i]).collect();
                for (index, entry) in rest {
                    self.push(
                        located(
                            &entry.key,
                            &path(parent, TRANSFORM_KEYS[*index]),
                            format!(
                                "one transform per list item, found `{}` together with `{}`",
                                TRANSFORM_KEYS[*index], TRANSFORM_KEYS[*first]
                            ),
                        )
                        .with_label("second transform in the same item")
                        .with_help(format!(
                            "write each as its own item, in order: {}",
                            names
                                .iter()
                                .map(|n| format!("`- {n}: ...`"))
                                .collect::<Vec<_>>()
                                .join(", ")
                        )),
                    );
                }
                None
            }
        }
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
