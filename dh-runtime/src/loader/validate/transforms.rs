//! The `base:` and `tool:` lists of elementary transforms.

use super::{located, one_of, path, Quantity, Validator, TRANSFORM_KEYS};
use crate::loader::yaml::{quoted, Entry, Node};
use crate::Elementary;

impl Validator {
    /// A `base:` or `tool:` list of single-key elementary transforms.
    pub(super) fn transforms(&mut self, node: &Node, list: &str) -> Option<Vec<Elementary>> {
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
