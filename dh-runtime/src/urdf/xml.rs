//! Reading URDF XML (with roxmltree) into links and joints that remember where they were written.
//!
//! Only the kinematic content is read: `<link name>`, and each `<joint>`'s name, type, `<origin xyz
//! rpy>`, `<parent link>`, `<child link>`, `<axis xyz>`, `<limit lower upper velocity>` and whether
//! it has a `<mimic>`. Everything else (visuals, inertia, transmissions, gazebo tags) is ignored. A
//! xacro file is refused with the advice to expand it first. Problems of the file as a whole (every
//! joint's numbers, names and links) are collected, each with its line and column.

use nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use roxmltree::{Document, Node};

use crate::loader::suggest::closest;
use crate::loader::{line_column, MAX_MAGNITUDE};
use crate::Diagnostic;

/// A place in the URDF text: 1-based line and column (in characters) and a width to underline.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct Place {
    pub line: usize,
    pub column: usize,
    pub width: usize,
}

impl Place {
    /// A diagnostic with `message` at this place.
    pub fn diagnostic(self, message: impl Into<String>) -> Diagnostic {
        Diagnostic::new(self.line, self.column, message).with_width(self.width)
    }
}

/// The type attribute of a joint.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum JointType {
    Revolute,
    Continuous,
    Prismatic,
    Fixed,
    Floating,
    Planar,
}

impl JointType {
    const NAMES: [&'static str; 6] = [
        "revolute",
        "continuous",
        "prismatic",
        "fixed",
        "floating",
        "planar",
    ];

    fn parse(text: &str) -> Option<JointType> {
        Some(match text {
            "revolute" => JointType::Revolute,
            "continuous" => JointType::Continuous,
            "prismatic" => JointType::Prismatic,
            "fixed" => JointType::Fixed,
            "floating" => JointType::Floating,
            "planar" => JointType::Planar,
            _ => return None,
        })
    }

    pub fn name(self) -> &'static str {
        match self {
            JointType::Revolute => "revolute",
            JointType::Continuous => "continuous",
            JointType::Prismatic => "prismatic",
            JointType::Fixed => "fixed",
            JointType::Floating => "floating",
            JointType::Planar => "planar",
        }
    }
}

/// A `<link>`.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Link {
    pub name: String,
}

/// A `<joint>`, with the places its parts were written at.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Joint {
    pub name: String,
    pub kind: JointType,
    /// The `<joint` tag.
    pub at: Place,
    /// The `type="..."` value.
    pub kind_at: Place,
    pub parent: String,
    pub child: String,
    /// The `<child link="...">` value (or the joint, when the child is missing).
    pub child_at: Place,
    /// Parent link frame to joint frame.
    pub origin: Isometry3<f64>,
    /// The `<origin>` element, or the joint when there is none.
    pub origin_at: Place,
    /// The axis as written (not normalised); URDF's default is x.
    pub axis: Vector3<f64>,
    /// The `xyz` value of `<axis>`, or the joint when there is none.
    pub axis_at: Place,
    /// `lower` and `upper` of `<limit>`, if it is there (URDF's defaults are 0).
    pub limits: Option<(f64, f64)>,
    /// `velocity` of `<limit>`, if given.
    pub velocity: Option<f64>,
    /// The `<limit>` element, or the joint.
    pub limit_at: Place,
    /// The `<mimic>` element, if the joint has one.
    pub mimic_at: Option<Place>,
}

/// The kinematic content of a URDF file.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Robot {
    /// `<robot name="...">`.
    pub name: String,
    /// The `<robot` tag.
    pub at: Place,
    pub links: Vec<Link>,
    pub joints: Vec<Joint>,
}

/// Namespaces xacro declares (ROS 1 and ROS 2 spellings).
const XACRO_NAMESPACES: [&str; 3] = [
    "http://www.ros.org/wiki/xacro",
    "http://wiki.ros.org/xacro",
    "https://wiki.ros.org/xacro",
];

const EXPAND_XACRO: &str =
    "expand it with xacro first (`xacro robot.urdf.xacro > robot.urdf`) and import the result";

/// Reads the links and joints of `source`, or every problem found in it.
pub(crate) fn read(source: &str) -> Result<Robot, Vec<Diagnostic>> {
    let document = match Document::parse(source) {
        Ok(document) => document,
        Err(error) => {
            // roxmltree counts lines by `\n` only; place the error by the loader's rule.
            let position = error.pos();
            let offset = offset_of(source, position.row as usize, position.col as usize);
            let (line, column) = line_column(source, offset);
            let message = format!("malformed XML: {}", xml_message(&error));
            return Err(vec![Diagnostic::new(line, column, message)]);
        }
    };
    let mut reader = Reader {
        document: &document,
        diagnostics: Vec::new(),
    };
    let robot = reader.robot();
    reader.diagnostics.sort_by_key(|d| (d.line, d.column));
    match robot {
        Some(robot) if reader.diagnostics.is_empty() => Ok(robot),
        _ => Err(reader.diagnostics),
    }
}

/// The byte offset of 1-based `row` and character `column` as roxmltree counts them (lines end at
/// `\n` only); past the end of a line or of the text, its end.
fn offset_of(source: &str, row: usize, column: usize) -> usize {
    let mut start = 0;
    for _ in 1..row {
        match source[start..].find('\n') {
            Some(end) => start += end + 1,
            None => return source.len(),
        }
    }
    let line_end = source[start..]
        .find('\n')
        .map_or(source.len(), |end| start + end);
    source[start..line_end]
        .char_indices()
        .nth(column.saturating_sub(1))
        .map_or(line_end, |(i, _)| start + i)
}

/// roxmltree's message without its own ` at line:column` suffix (the rendering shows the place).
fn xml_message(error: &roxmltree::Error) -> String {
    let text = error.to_string();
    match text.rfind(" at ") {
        Some(cut) if text[cut + 4..].contains(':') => text[..cut].to_string(),
        _ => text,
    }
}

struct Reader<'a, 'input> {
    document: &'a Document<'input>,
    diagnostics: Vec<Diagnostic>,
}

impl<'input> Reader<'_, 'input> {
    fn place(&self, start: usize, width: usize) -> Place {
        let (line, column) = line_column(self.document.input_text(), start);
        Place {
            line,
            column,
            width: width.max(1),
        }
    }

    /// The tag name of an element (after its `<`).
    fn element_place(&self, node: Node) -> Place {
        let name = node.tag_name().name();
        let prefix = node
            .tag_name()
            .namespace()
            .and_then(|uri| node.lookup_prefix(uri))
            .map_or(0, |p| p.chars().count() + 1);
        self.place(node.range().start + 1, prefix + name.chars().count())
    }

    /// The value of attribute `name` of `node` and where it is.
    fn attribute(&self, node: Node<'_, 'input>, name: &str) -> Option<(&'input str, Place)> {
        let attribute = node.attribute_node(name)?;
        let range = attribute.range_value();
        let value: &'input str = match attribute.value_storage() {
            roxmltree::StringStorage::Borrowed(text) => text,
            roxmltree::StringStorage::Owned(_) => &self.document.input_text()[range.clone()],
        };
        let width = self.document.input_text()[range.clone()].chars().count();
        Some((value, self.place(range.start, width)))
    }

    fn push(&mut self, diagnostic: Diagnostic) {
        self.diagnostics.push(diagnostic);
    }

    fn robot(&mut self) -> Option<Robot> {
        let root = self.document.root_element();
        let at = self.element_place(root);
        self.refuse_xacro(root);
        if root.tag_name().name() != "robot" || root.tag_name().namespace().is_some() {
            self.push(
                at.diagnostic(format!(
                    "expected a URDF file, whose root element is `<robot>`, found `<{}>`",
                    root.tag_name().name()
                ))
                .with_label("expected `robot`"),
            );
            return None;
        }
        let name = root.attribute("name").unwrap_or("robot").to_string();
        let mut links: Vec<Link> = Vec::new();
        let mut link_elements: Vec<Node> = Vec::new();
        for node in root.children().filter(|n| n.has_tag_name("link")) {
            let Some((link, place)) = self.attribute(node, "name") else {
                self.push(
                    self.element_place(node)
                        .diagnostic("a `<link>` without a name")
                        .with_help("write `<link name=\"...\"/>`"),
                );
                continue;
            };
            if links.iter().any(|l| l.name == link) {
                self.push(
                    place
                        .diagnostic(format!("duplicate link name `{link}`"))
                        .with_help("link names must be unique"),
                );
                continue;
            }
            links.push(Link {
                name: link.to_string(),
            });
            link_elements.push(node);
        }
        let link_names: Vec<&str> = links.iter().map(|l| l.name.as_str()).collect();
        let mut joints: Vec<Joint> = Vec::new();
        for node in root.children().filter(|n| n.has_tag_name("joint")) {
            if let Some(joint) = self.joint(node, &link_names) {
                if joints.iter().any(|j| j.name == joint.name) {
                    self.push(
                        joint
                            .at
                            .diagnostic(format!("duplicate joint name `{}`", joint.name))
                            .with_help("joint names must be unique"),
                    );
                    continue;
                }
                if let Some(first) = joints.iter().find(|j| j.child == joint.child) {
                    self.push(
                        joint
                            .child_at
                            .diagnostic(format!(
                                "link `{}` has two parents: joint `{}` and joint `{}`",
                                joint.child, first.name, joint.name
                            ))
                            .with_help(
                                "a URDF is a tree: every link is the child of at most one joint",
                            ),
                    );
                    continue;
                }
                joints.push(joint);
            }
        }
        Some(Robot {
            name,
            at,
            links,
            joints,
        })
    }

    /// Refuses xacro elements and `${...}`/`$(...)` substitutions anywhere in the document.
    fn refuse_xacro(&mut self, root: Node) {
        for node in root.descendants().filter(|n| n.is_element()) {
            let in_xacro = node
                .tag_name()
                .namespace()
                .is_some_and(|uri| XACRO_NAMESPACES.contains(&uri))
                || node
                    .tag_name()
                    .namespace()
                    .and_then(|uri| node.lookup_prefix(uri))
                    == Some("xacro");
            if in_xacro {
                self.push(
                    self.element_place(node)
                        .diagnostic(format!(
                            "this is a xacro file (`<xacro:{}>`), not a URDF",
                            node.tag_name().name()
                        ))
                        .with_label("a xacro element")
                        .with_help(EXPAND_XACRO),
                );
                return;
            }
            for attribute in node.attributes() {
                let value = attribute.value();
                if value.contains("${") || value.contains("$(") {
                    let (_, place) = self
                        .attribute(node, attribute.name())
                        .unwrap_or((value, self.element_place(node)));
                    self.push(
                        place
                            .diagnostic(format!(
                                "this is a xacro file (the substitution `{value}`), not a URDF"
                            ))
                            .with_label("a xacro substitution")
                            .with_help(EXPAND_XACRO),
                    );
                    return;
                }
            }
        }
    }

    fn joint(&mut self, node: Node<'_, 'input>, links: &[&str]) -> Option<Joint> {
        let at = self.element_place(node);
        let before = self.diagnostics.len();
        let name = match self.attribute(node, "name") {
            Some((name, _)) => name.to_string(),
            None => {
                self.push(
                    at.diagnostic("a `<joint>` without a name")
                        .with_help("write `<joint name=\"...\" type=\"...\">`"),
                );
                String::new()
            }
        };
        let kind = match self.attribute(node, "type") {
            Some((text, place)) => match JointType::parse(text) {
                Some(kind) => Some((kind, place)),
                None => {
                    let mut diagnostic = place.diagnostic(format!(
                        "unknown joint type `{text}` of joint `{name}`, expected one of {}",
                        quoted(&JointType::NAMES)
                    ));
                    if let Some(close) = closest(text, &JointType::NAMES) {
                        diagnostic = diagnostic.with_label(format!("did you mean `{close}`?"));
                    }
                    self.push(diagnostic);
                    None
                }
            },
            None => {
                self.push(
                    at.diagnostic(format!("joint `{name}` has no type"))
                        .with_help(format!(
                            "write `type=\"...\"`, one of {}",
                            quoted(&JointType::NAMES)
                        )),
                );
                None
            }
        };
        let parent = self.link_reference(node, "parent", &name, at, links);
        let child = self.link_reference(node, "child", &name, at, links);
        let (origin, origin_at) = self.origin(node, at);
        let (axis, axis_at) = match child_element(node, "axis") {
            Some(axis) => match self.attribute(axis, "xyz") {
                Some((text, place)) => (
                    self.vector(text, place, "xyz").unwrap_or(Vector3::x()),
                    place,
                ),
                None => (Vector3::x(), self.element_place(axis)),
            },
            None => (Vector3::x(), at),
        };
        let (limits, velocity, limit_at) = match child_element(node, "limit") {
            Some(limit) => {
                let mut number = |key: &str| {
                    let (text, place) = self.attribute(limit, key)?;
                    self.number(text, place, key)
                };
                let lower = number("lower");
                let upper = number("upper");
                let velocity = number("velocity");
                let written = limit.has_attribute("lower") || limit.has_attribute("upper");
                (
                    written.then(|| (lower.unwrap_or(0.0), upper.unwrap_or(0.0))),
                    velocity,
                    self.element_place(limit),
                )
            }
            None => (None, None, at),
        };
        let mimic_at = child_element(node, "mimic").map(|m| self.element_place(m));
        if self.diagnostics.len() > before {
            return None;
        }
        let (kind, kind_at) = kind?;
        Some(Joint {
            name,
            kind,
            at,
            kind_at,
            parent: parent?.0,
            child: child.as_ref()?.0.clone(),
            child_at: child?.1,
            origin,
            origin_at,
            axis,
            axis_at,
            limits,
            velocity,
            limit_at,
            mimic_at,
        })
    }

    /// `<parent link="...">` or `<child link="...">`: the link's name, which must exist.
    fn link_reference(
        &mut self,
        joint: Node<'_, 'input>,
        role: &str,
        joint_name: &str,
        at: Place,
        links: &[&str],
    ) -> Option<(String, Place)> {
        let Some(element) = child_element(joint, role) else {
            self.push(
                at.diagnostic(format!("joint `{joint_name}` has no {role} link"))
                    .with_help(format!("write `<{role} link=\"...\"/>` inside the joint")),
            );
            return None;
        };
        let Some((link, place)) = self.attribute(element, "link") else {
            self.push(
                self.element_place(element)
                    .diagnostic(format!("the {role} of joint `{joint_name}` names no link"))
                    .with_help(format!("write `<{role} link=\"...\"/>`")),
            );
            return None;
        };
        if !links.contains(&link) {
            let mut diagnostic = place
                .diagnostic(format!(
                    "unknown link `{link}`: the file has no `<link name=\"{link}\">`"
                ))
                .with_label(format!("the {role} of joint `{joint_name}`"));
            if let Some(close) = closest(link, links) {
                diagnostic = diagnostic.with_help(format!("did you mean `{close}`?"));
            }
            self.push(diagnostic);
            return None;
        }
        Some((link.to_string(), place))
    }

    /// `<origin xyz rpy>`: translation, then the fixed-axis roll-pitch-yaw rotation
    /// Rz(yaw)·Ry(pitch)·Rx(roll). Both default to zero.
    fn origin(&mut self, joint: Node<'_, 'input>, at: Place) -> (Isometry3<f64>, Place) {
        let Some(origin) = child_element(joint, "origin") else {
            return (Isometry3::identity(), at);
        };
        let mut read = |key: &str| match self.attribute(origin, key) {
            Some((text, place)) => self.vector(text, place, key).unwrap_or_else(Vector3::zeros),
            None => Vector3::zeros(),
        };
        let xyz = read("xyz");
        let rpy = read("rpy");
        let rotation = UnitQuaternion::from_euler_angles(rpy.x, rpy.y, rpy.z);
        (
            Isometry3::from_parts(Translation3::from(xyz), rotation),
            self.element_place(origin),
        )
    }

    fn vector(&mut self, text: &str, place: Place, key: &str) -> Option<Vector3<f64>> {
        let values: Vec<&str> = text.split_whitespace().collect();
        let parsed: Result<Vec<f64>, &str> = values.iter().map(|v| parse_number(v)).collect();
        match parsed {
            Ok(v) if v.len() == 3 => Some(Vector3::new(v[0], v[1], v[2])),
            Err(why) if values.len() == 3 => {
                self.push(
                    place
                        .diagnostic(format!(
                            "`{key}` needs three numbers separated by spaces, like `{key}=\"0 0 0.5\"`, found `{text}`"
                        ))
                        .with_label(why),
                );
                None
            }
            _ => {
                self.push(
                    place
                        .diagnostic(format!(
                            "`{key}` needs three numbers separated by spaces, like `{key}=\"0 0 0.5\"`, found `{text}`"
                        ))
                        .with_label("expected three numbers"),
                );
                None
            }
        }
    }

    fn number(&mut self, text: &str, place: Place, key: &str) -> Option<f64> {
        match parse_number(text.trim()) {
            Ok(value) => Some(value),
            Err(why) => {
                self.push(
                    place
                        .diagnostic(format!("`{key}` needs a number, found `{text}`"))
                        .with_label(why),
                );
                None
            }
        }
    }
}

/// A finite number of at most [`MAX_MAGNITUDE`] in size, the bound descriptions have (so that the
/// imported YAML loads and its forward kinematics stays finite), or what is wrong with `text`.
fn parse_number(text: &str) -> Result<f64, &'static str> {
    match text.parse::<f64>() {
        Ok(value) if value.is_finite() && value.abs() <= MAX_MAGNITUDE => Ok(value),
        Ok(value) if value.is_finite() => {
            Err("beyond any arm: values are at most 1e6 in size (metres, radians, per second)")
        }
        _ => Err("expected a number"),
    }
}

fn child_element<'a, 'input>(node: Node<'a, 'input>, name: &str) -> Option<Node<'a, 'input>> {
    node.children().find(|n| n.has_tag_name(name))
}

/// The names in backquotes, comma-separated: how the errors list links, leaves and joint types.
pub(super) fn quoted(names: &[&str]) -> String {
    names
        .iter()
        .map(|n| format!("`{n}`"))
        .collect::<Vec<_>>()
        .join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    const TWO_LINKS: &str = r#"<?xml version="1.0"?>
<robot name="two">
  <link name="base"/>
  <link name="arm"/>
  <joint name="j1" type="revolute">
    <origin xyz="0 0 0.5" rpy="0 0 1.5707963267948966"/>
    <parent link="base"/>
    <child link="arm"/>
    <axis xyz="0 0 1"/>
    <limit lower="-1" upper="2" velocity="3" effort="10"/>
  </joint>
</robot>
"#;

    #[test]
    fn reads_links_and_joints() {
        let robot = read(TWO_LINKS).unwrap();
        assert_eq!(robot.name, "two");
        assert_eq!(robot.links.len(), 2);
        let joint = &robot.joints[0];
        assert_eq!(joint.kind, JointType::Revolute);
        assert_eq!(
            (joint.parent.as_str(), joint.child.as_str()),
            ("base", "arm")
        );
        assert_eq!(joint.limits, Some((-1.0, 2.0)));
        assert_eq!(joint.velocity, Some(3.0));
        assert_eq!(joint.origin.translation.vector.z, 0.5);
        let x = joint.origin.rotation * Vector3::x();
        assert!((x - Vector3::y()).norm() < 1e-15);
        assert_eq!((joint.at.line, joint.at.column, joint.at.width), (5, 4, 5));
    }

    #[test]
    fn malformed_xml_is_located() {
        let error = read("<robot name=\"x\">\n  <link name=\"a\">\n</robot>\n").unwrap_err();
        assert_eq!(error.len(), 1);
        assert!(
            error[0].message.starts_with("malformed XML"),
            "{:?}",
            error[0]
        );
        assert_eq!(error[0].line, 3);
    }

    #[test]
    fn problems_are_collected_with_their_places() {
        let source = TWO_LINKS
            .replace("parent link=\"base\"", "parent link=\"bsae\"")
            .replace("0 0 0.5", "0 0 x");
        let error = read(&source).unwrap_err();
        assert_eq!(error.len(), 2, "{error:#?}");
        assert!(error[0].message.contains("`xyz` needs three numbers"));
        assert_eq!((error[0].line, error[0].column), (6, 18));
        assert!(error[1].message.contains("unknown link `bsae`"));
        assert_eq!(error[1].help.as_deref(), Some("did you mean `base`?"));
    }

    #[test]
    fn xacro_is_refused_but_its_namespace_alone_is_not() {
        let declared = TWO_LINKS.replace(
            "<robot name=\"two\">",
            "<robot name=\"two\" xmlns:xacro=\"http://wiki.ros.org/xacro\">",
        );
        assert!(read(&declared).is_ok());
        let macro_use = declared.replace(
            "<link name=\"arm\"/>",
            "<link name=\"arm\"/><xacro:include filename=\"x\"/>",
        );
        let error = read(&macro_use).unwrap_err();
        assert!(error[0].message.contains("xacro file"), "{error:#?}");
        let substitution = TWO_LINKS.replace("0 0 0.5", "0 0 ${h}");
        let error = read(&substitution).unwrap_err();
        assert!(error[0]
            .help
            .as_deref()
            .unwrap()
            .contains("expand it with xacro"));
    }
}
