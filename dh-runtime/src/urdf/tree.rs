//! The kinematic tree of a URDF: which link is the base, which the tip, and the joints between them.

use super::xml::{quoted, Robot};
use crate::Diagnostic;

/// The joints from `base` down to `tip`, as indices into [`Robot::joints`], base first.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Path {
    pub base: String,
    pub tip: String,
    pub joints: Vec<usize>,
}

/// Finds the path from `base` (default: the tree's root) to `tip` (default: the only leaf below the
/// base), or says why there is none.
pub(crate) fn path(
    robot: &Robot,
    base: Option<&str>,
    tip: Option<&str>,
) -> Result<Path, Vec<Diagnostic>> {
    find_path(robot, base, tip).map_err(|d| vec![d])
}

/// [`path`] with its one problem (built at most once per import, so its size does not matter).
#[allow(clippy::result_large_err)]
fn find_path(robot: &Robot, base: Option<&str>, tip: Option<&str>) -> Result<Path, Diagnostic> {
    let links: Vec<&str> = robot.links.iter().map(|l| l.name.as_str()).collect();
    let unknown = |role: &str, name: &str| {
        let mut diagnostic = robot
            .at
            .diagnostic(format!("the {role} link `{name}` is not in the file"))
            .with_label(format!("no `<link name=\"{name}\">` in this robot"));
        diagnostic = match crate::loader::suggest::closest(name, &links) {
            Some(close) => diagnostic.with_help(format!("did you mean `{close}`?")),
            None => diagnostic.with_help(format!("the links are {}", quoted(&links))),
        };
        diagnostic
    };
    let parent_joint = |link: &str| robot.joints.iter().position(|j| j.child == link);
    let base = match base {
        Some(name) if links.contains(&name) => name.to_string(),
        Some(name) => return Err(unknown("base", name)),
        None => {
            let roots: Vec<&str> = links
                .iter()
                .copied()
                .filter(|l| parent_joint(l).is_none())
                .collect();
            match roots.as_slice() {
                [root] => root.to_string(),
                [] => {
                    return Err(robot
                        .at
                        .diagnostic("the links form no tree: every link has a parent")
                        .with_help("a URDF is a tree with one root link"))
                }
                several => return Err(robot
                    .at
                    .diagnostic(format!(
                        "the file has {} root links: {}",
                        several.len(),
                        quoted(several)
                    ))
                    .with_help(
                        "name the base link (`--base LINK`, or `base = \"LINK\"` in the derive)",
                    )),
            }
        }
    };
    let tip =
        match tip {
            Some(name) if links.contains(&name) => name.to_string(),
            Some(name) => return Err(unknown("tip", name)),
            None => {
                let leaves = leaves_below(robot, &base);
                match leaves.as_slice() {
                    [leaf] => leaf.to_string(),
                    [] => {
                        return Err(robot
                            .at
                            .diagnostic(format!("no link is below the base link `{base}`"))
                            .with_help("choose a base link that has a chain of joints below it"))
                    }
                    several => return Err(robot
                        .at
                        .diagnostic(format!(
                            "the tree branches below `{base}`: it has {} leaves, {}",
                            several.len(),
                            quoted(several)
                        ))
                        .with_label("which chain?")
                        .with_help(
                            "name the tip link (`--tip LINK`, or `tip = \"LINK\"` in the derive)",
                        )),
                }
            }
        };
    // Walk up from the tip; a tree has no cycles, but a file can, so count the steps.
    let mut joints = Vec::new();
    let mut link = tip.as_str();
    while link != base {
        let Some(index) = parent_joint(link).filter(|_| joints.len() <= robot.joints.len()) else {
            return Err(robot
                .at
                .diagnostic(format!(
                    "the tip link `{tip}` is not below the base link `{base}`: going up from \
                     `{tip}` ends at `{link}`"
                ))
                .with_help(format!(
                    "choose a tip in the subtree of `{base}` (its leaves are {})",
                    quoted(&leaves_below(robot, &base))
                )));
        };
        joints.push(index);
        link = &robot.joints[index].parent;
    }
    joints.reverse();
    Ok(Path { base, tip, joints })
}

/// The leaf links of the subtree of `base`, in file order.
pub(crate) fn leaves_below<'a>(robot: &'a Robot, base: &'a str) -> Vec<&'a str> {
    let mut below = vec![base];
    let mut leaves = Vec::new();
    let mut visited = 0;
    while let Some(link) = below.pop() {
        visited += 1;
        if visited > robot.links.len() + 1 {
            break;
        }
        let children: Vec<&str> = robot
            .joints
            .iter()
            .filter(|j| j.parent == link)
            .map(|j| j.child.as_str())
            .collect();
        if children.is_empty() && link != base {
            leaves.push(link);
        }
        below.extend(children.into_iter().rev());
    }
    let order = |name: &str| robot.links.iter().position(|l| l.name == name);
    leaves.sort_by_key(|l| order(l));
    leaves
}

#[cfg(test)]
mod tests {
    use super::super::xml::read;
    use super::*;

    fn robot() -> Robot {
        let joint = |name: &str, parent: &str, child: &str| {
            format!(
                "<joint name=\"{name}\" type=\"revolute\"><parent link=\"{parent}\"/><child link=\"{child}\"/>\
                 <limit lower=\"-1\" upper=\"1\" velocity=\"1\"/></joint>\n"
            )
        };
        let mut text = String::from("<robot name=\"y\">\n");
        for link in ["root", "a", "b", "left", "right"] {
            text.push_str(&format!("<link name=\"{link}\"/>\n"));
        }
        text += &joint("j1", "root", "a");
        text += &joint("j2", "a", "b");
        text += &joint("jl", "b", "left");
        text += &joint("jr", "b", "right");
        text.push_str("</robot>\n");
        read(&text).unwrap()
    }

    #[test]
    fn finds_the_path_to_a_named_tip() {
        let robot = robot();
        let path = path(&robot, None, Some("right")).unwrap();
        assert_eq!(path.base, "root");
        let names: Vec<&str> = path
            .joints
            .iter()
            .map(|&i| robot.joints[i].name.as_str())
            .collect();
        assert_eq!(names, ["j1", "j2", "jr"]);
        let path = super::path(&robot, Some("a"), Some("b")).unwrap();
        assert_eq!(path.joints.len(), 1);
    }

    #[test]
    fn a_branching_tree_lists_its_leaves() {
        let error = find_path(&robot(), None, None).unwrap_err();
        assert!(
            error.message.contains("2 leaves, `left`, `right`"),
            "{error:?}"
        );
        assert_eq!(error.line, 1);
    }

    #[test]
    fn a_tip_above_the_base_or_unknown_is_refused() {
        let error = find_path(&robot(), Some("b"), Some("a")).unwrap_err();
        assert!(
            error.message.contains("is not below the base link `b`"),
            "{error:?}"
        );
        let error = find_path(&robot(), None, Some("lfet")).unwrap_err();
        assert!(error
            .message
            .contains("the tip link `lfet` is not in the file"));
        assert_eq!(error.help.as_deref(), Some("did you mean `left`?"));
    }
}
