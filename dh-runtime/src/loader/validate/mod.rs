//! From a located YAML tree to a [`Description`], collecting every independent problem.
//!
//! Each check reports a [`Diagnostic`] and carries on with what it can still use, so that one
//! run names every mistake of a file. A description is returned only when there are none.

mod joints;
mod transforms;

use std::borrow::Cow;

use super::expr::{self, Affine, Variable};
use super::suggest::closest;
use super::yaml::{quoted, Entry, Mark, Node, Scalar};
use super::Diagnostic;
use crate::{Convention, Description, Free, IkMode, Joint, JointKind};

/// The most joints a description may have.
pub const MAX_JOINTS: usize = 64;

const TOP_KEYS: [&str; 7] = ["name", "convention", "ik", "free", "joints", "base", "tool"];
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

/// The largest magnitude a value may have (metres, radians, per second): far beyond any arm, and
/// small enough that forward kinematics of 64 joints at finite joint values stays finite.
pub const MAX_MAGNITUDE: f64 = 1e6;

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
    /// Where each joint's row starts, in order.
    pub rows: Vec<Mark>,
    /// Where the `ik` value is written, if it is.
    pub ik: Option<Mark>,
    /// Where the `free` value is written, if it is.
    pub free: Option<Mark>,
    /// How many values were rejected for holding a joint variable, so that a row whose variable
    /// is in the wrong field is not also told that it has none.
    misplaced_variables: usize,
}

/// A mapping's entries for each allowed key, and the allowed keys that unknown ones were taken for.
struct Fields<'n, const N: usize> {
    found: [Option<&'n Entry>; N],
    suggested: Vec<&'static str>,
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
        let [name, convention, ik, free, joints, base, tool] = fields.found;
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
        self.ik = ik.map(|entry| entry.value.mark());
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
        self.free = free.map(|entry| entry.value.mark());
        let free = match (free, &joints) {
            (None, _) => Some(Free::Auto),
            (Some(entry), Some(joints)) => self.free(&entry.value, joints),
            // The joints' own problems are reported.
            (Some(_), None) => None,
        };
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
            free: free?,
            joints: Cow::Owned(joints?),
            base: Cow::Owned(base?),
            tool: Cow::Owned(tool?),
        })
    }

    /// The `free:` value: the name of one of the joints, or `arm_angle`, on a 7-joint arm (a joint
    /// named `arm_angle` is that joint).
    fn free(&mut self, node: &Node, joints: &[Joint]) -> Option<Free> {
        let options: Vec<(&str, Free)> = joints
            .iter()
            .enumerate()
            .map(|(i, joint)| (&*joint.name, Free::Joint(i)))
            .chain(core::iter::once(("arm_angle", Free::ArmAngle)))
            .collect();
        let free = self.choice(node, "free", "joint name", &options)?;
        if joints.len() != 7 {
            self.push(
                located(
                    node,
                    "free",
                    format!(
                        "`free:` names the joint a 7-joint arm's closed form leaves free; this arm \
                         has {} joints",
                        joints.len()
                    ),
                )
                .with_label("only a 7-joint arm has a free parameter"),
            );
            return None;
        }
        Some(free)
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
                    let label = match synonym.or_else(|| closest(text, &allowed).copied()) {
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
            Node::Scalar(scalar) if scalar.text.chars().any(char::is_control) => {
                self.push(located(
                    node,
                    key,
                    format!(
                        "expected a name on one line for `{key}`, found {}",
                        node.found()
                    ),
                ));
                None
            }
            Node::Scalar(scalar) if !scalar.text.trim().is_empty() => Some(scalar.text.clone()),
            Node::Invalid { .. } => None,
            _ => {
                self.push(located(
                    node,
                    key,
                    format!("expected a name for `{key}`, found {}", node.found()),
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
        let largest = value
            .constant
            .abs()
            .max(value.variable.map_or(0.0, |v| v.coefficient.abs()));
        if largest > MAX_MAGNITUDE {
            self.push(
                located(
                    node,
                    key,
                    format!("{}, found {}", quantity.expected(), quoted(text)),
                )
                .with_label(format!(
                    "{largest:e} is beyond any arm: values here are at most {MAX_MAGNITUDE:e} \
                     in size (metres, radians, per second)"
                )),
            );
            return None;
        }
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
}
