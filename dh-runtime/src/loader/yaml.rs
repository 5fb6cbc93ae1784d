//! A located YAML tree built from yaml-rust2's parser events.
//!
//! yaml-rust2 parses; this module only assembles its events into nodes that remember where they
//! were written. It drives the event iterator itself (the parser's own `load` recurses once per
//! nesting level) and refuses nesting deeper than [`MAX_NESTING`], so no input can overflow the
//! stack. Mappings keep every entry in file order, duplicates included, so that the validator can
//! report them.
//!
//! Why not marked-yaml, which gives nodes with spans: it builds them through yaml-rust2's
//! recursive `Parser::load`, which overflows the stack (an abort, not a catchable panic) on
//! 100 000 nested `- `; its scalars carry only a start mark; and its mappings keep one entry per
//! key, so a duplicated key could not be reported.

use yaml_rust2::parser::{Event, Parser};
use yaml_rust2::scanner::{Marker, TScalarStyle};

/// Deepest nesting of sequences and mappings accepted; a description needs four levels.
pub(crate) const MAX_NESTING: usize = 32;

/// A place in the source: 1-based line and column, counted in characters.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub(crate) struct Mark {
    pub line: usize,
    pub column: usize,
}

impl Mark {
    fn from_marker(marker: Marker) -> Self {
        Mark {
            line: marker.line().max(1),
            column: marker.col() + 1,
        }
    }
}

/// A scalar: its text, where it starts, and how wide it is on its line.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Scalar {
    pub text: String,
    /// Where the content starts (inside the quotes of a quoted scalar).
    pub mark: Mark,
    /// Width of the content on its line, in characters (at least 1).
    pub width: usize,
    /// Whether character `k` of `text` is at column `mark.column + k` (the content is written
    /// verbatim on one line), so that an error inside the value can point at its character.
    pub verbatim: bool,
    /// Whether the scalar was quoted or a block scalar, i.e. is certainly a string.
    pub quoted: bool,
}

impl Scalar {
    /// The mark of character `offset` of the text, falling back to the start of the value.
    pub fn mark_at(&self, offset: usize) -> Mark {
        if self.verbatim && offset <= self.width {
            Mark {
                line: self.mark.line,
                column: self.mark.column + offset,
            }
        } else {
            self.mark
        }
    }
}

/// A mapping entry, keeping the key's own node for its location.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct Entry {
    pub key: Node,
    pub value: Node,
}

/// A located YAML node.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Node {
    Scalar(Scalar),
    Sequence {
        mark: Mark,
        items: Vec<Node>,
    },
    Mapping {
        mark: Mark,
        entries: Vec<Entry>,
    },
    /// Something already reported while building the tree (an alias); validation skips it.
    Invalid {
        mark: Mark,
    },
}

impl Node {
    /// Where the node starts.
    pub fn mark(&self) -> Mark {
        match self {
            Node::Scalar(scalar) => scalar.mark,
            Node::Sequence { mark, .. } | Node::Mapping { mark, .. } | Node::Invalid { mark } => {
                *mark
            }
        }
    }

    /// Width of the node's first token, for the caret.
    pub fn width(&self) -> usize {
        match self {
            Node::Scalar(scalar) => scalar.width,
            _ => 1,
        }
    }

    /// What was found instead of the expected, for "found ..." messages: a scalar's text, or
    /// the kind of node.
    pub fn found(&self) -> String {
        match self {
            Node::Scalar(scalar) if scalar.text.trim().is_empty() => "nothing".into(),
            Node::Scalar(scalar) => quoted(&scalar.text),
            Node::Sequence { .. } => "a list".into(),
            Node::Mapping { .. } => "a mapping".into(),
            Node::Invalid { .. } => "an alias".into(),
        }
    }
}

/// A value quoted in a message, shortened if long.
/// Line breaks and other control characters are shown escaped, so that a message stays one line.
pub(crate) fn quoted(text: &str) -> String {
    const LONGEST: usize = 40;
    let text = text.trim();
    let shown: String = text
        .chars()
        .take(LONGEST)
        .map(|c| {
            if c.is_control() {
                c.escape_default().to_string()
            } else {
                c.to_string()
            }
        })
        .collect();
    let ellipsis = if text.chars().count() > LONGEST {
        "…"
    } else {
        ""
    };
    format!("`{shown}{ellipsis}`")
}

/// A problem found while building the tree.
#[derive(Debug, Clone, PartialEq)]
pub(crate) struct TreeProblem {
    pub mark: Mark,
    pub width: usize,
    pub message: String,
    pub label: String,
}

/// The result of parsing: the document's root node (absent for an empty stream or a syntax error),
/// and the problems met on the way, in file order.
#[derive(Debug, Default)]
pub(crate) struct Tree {
    pub root: Option<Node>,
    pub problems: Vec<TreeProblem>,
    /// Set when the YAML itself is malformed, so that another parser may word it better.
    pub syntax_error: bool,
    /// Set when parsing stopped before the end of the document (then `root` is `None` and there
    /// is nothing to validate).
    pub stopped: bool,
}

/// A container being filled.
enum Open {
    Sequence(Mark, Vec<Node>),
    Mapping(Mark, Vec<Entry>, Option<Node>),
}

/// Parses `source` into a located tree.
pub(crate) fn parse(source: &str) -> Tree {
    let mut lines = Lines::new(source);
    let mut tree = Tree::default();
    let mut parser = Parser::new_from_str(source);
    let mut stack: Vec<Open> = Vec::new();
    let mut documents = 0usize;
    loop {
        let (event, marker) = match parser.next_token() {
            Ok(next) => next,
            Err(error) => {
                let mark = Mark::from_marker(*error.marker());
                // yaml-rust2 stops at 255 levels of flow nesting, with this message.
                if error.info() == "recursion limit exceeded" {
                    tree.problems.push(too_deep(mark));
                } else if error.info().starts_with("tabs disallowed") {
                    // Clearer than libyaml's "found character that cannot start any token".
                    tree.problems.push(TreeProblem {
                        mark: Mark {
                            column: mark.column.saturating_sub(1).max(1),
                            ..mark
                        },
                        width: 1,
                        message: "invalid YAML: a tab indents this line; YAML indents with spaces"
                            .into(),
                        label: "replace the tab with spaces".into(),
                    });
                } else {
                    tree.problems.push(TreeProblem {
                        mark,
                        width: 1,
                        message: format!("invalid YAML: {}", error.info()),
                        label: "the YAML parser stopped here".into(),
                    });
                    tree.syntax_error = true;
                }
                tree.stopped = true;
                tree.root = None;
                return tree;
            }
        };
        let mark = Mark::from_marker(marker);
        let complete = match event {
            Event::StreamEnd => return tree,
            Event::StreamStart | Event::Nothing | Event::DocumentEnd => None,
            Event::DocumentStart => {
                documents += 1;
                if documents > 1 {
                    tree.problems.push(TreeProblem {
                        mark,
                        width: 3,
                        message: "a description is one YAML document, found a second one".into(),
                        label: "the second document starts here".into(),
                    });
                    return tree;
                }
                None
            }
            Event::Scalar(text, style, anchor, tag) => {
                note_anchor_and_tag(&mut tree, mark, anchor, tag.is_some());
                Some(Node::Scalar(scalar(&mut lines, text, style, marker)))
            }
            Event::Alias(_) => {
                tree.problems.push(TreeProblem {
                    mark,
                    width: 1,
                    message: "aliases (`*name`) are not supported in a robot description".into(),
                    label: "write the value out here".into(),
                });
                Some(Node::Invalid { mark })
            }
            Event::SequenceStart(anchor, ref tag) | Event::MappingStart(anchor, ref tag) => {
                note_anchor_and_tag(&mut tree, mark, anchor, tag.is_some());
                if stack.len() >= MAX_NESTING {
                    tree.problems.push(too_deep(mark));
                    tree.stopped = true;
                    tree.root = None;
                    return tree;
                }
                stack.push(if matches!(event, Event::SequenceStart(..)) {
                    Open::Sequence(mark, Vec::new())
                } else {
                    Open::Mapping(mark, Vec::new(), None)
                });
                None
            }
            Event::SequenceEnd | Event::MappingEnd => match stack.pop() {
                Some(Open::Sequence(mark, items)) => Some(Node::Sequence { mark, items }),
                Some(Open::Mapping(mark, entries, _)) => {
                    // A block mapping's start event is placed after its first key; start at the key.
                    let first_key = entries.first().map(|entry| entry.key.mark());
                    let mark = first_key.map_or(mark, |key| key.min(mark));
                    Some(Node::Mapping { mark, entries })
                }
                None => None,
            },
        };
        if let Some(node) = complete {
            match stack.last_mut() {
                Some(Open::Sequence(_, items)) => items.push(node),
                Some(Open::Mapping(_, entries, pending)) => match pending.take() {
                    Some(key) => entries.push(Entry { key, value: node }),
                    None => *pending = Some(node),
                },
                None => tree.root = Some(node),
            }
        }
    }
}

fn too_deep(mark: Mark) -> TreeProblem {
    TreeProblem {
        mark,
        width: 1,
        message: format!("lists and mappings nest more than {MAX_NESTING} levels deep"),
        label: "too deep for a robot description".into(),
    }
}

fn note_anchor_and_tag(tree: &mut Tree, mark: Mark, anchor: usize, tagged: bool) {
    if anchor != 0 {
        tree.problems.push(TreeProblem {
            mark,
            width: 1,
            message: "anchors (`&name`) are not supported in a robot description".into(),
            label: "remove the anchor".into(),
        });
    }
    if tagged {
        tree.problems.push(TreeProblem {
            mark,
            width: 1,
            message: "YAML tags (`!name`) are not supported in a robot description".into(),
            label: "remove the tag".into(),
        });
    }
}

/// The source's lines as characters, one line at a time: scalars arrive in file order, so keeping
/// the last line keeps locating them linear in the length of the file.
struct Lines<'s> {
    lines: Vec<&'s str>,
    current: Option<(usize, Vec<char>)>,
}

impl<'s> Lines<'s> {
    fn new(source: &'s str) -> Self {
        Lines {
            lines: super::source_lines(source),
            current: None,
        }
    }

    /// The characters of 1-based line `number` (empty past the end).
    fn get(&mut self, number: usize) -> &[char] {
        if self.current.as_ref().is_none_or(|(n, _)| *n != number) {
            let chars = self
                .lines
                .get(number.wrapping_sub(1))
                .map(|line| line.chars().collect())
                .unwrap_or_default();
            self.current = Some((number, chars));
        }
        self.current.as_ref().map_or(&[], |(_, chars)| chars)
    }
}

/// Locates a scalar's content on its source line.
fn scalar(lines: &mut Lines<'_>, text: String, style: TScalarStyle, marker: Marker) -> Scalar {
    let mut mark = Mark::from_marker(marker);
    let quoted = !matches!(style, TScalarStyle::Plain);
    let line = lines.get(mark.line);
    let mut start = mark.column - 1;
    if matches!(
        style,
        TScalarStyle::SingleQuoted | TScalarStyle::DoubleQuoted
    ) && matches!(line.get(start), Some('\'' | '"'))
    {
        start += 1;
        mark.column += 1;
    }
    let content: Vec<char> = text.chars().collect();
    let verbatim = !matches!(style, TScalarStyle::Literal | TScalarStyle::Folded)
        && line.len() >= start + content.len()
        && line[start..start + content.len()] == content[..];
    let width = if verbatim {
        content.len()
    } else {
        // Folded or escaped text: underline what is on the first line.
        line.len().saturating_sub(start).min(content.len())
    };
    Scalar {
        text,
        mark,
        width: width.max(1),
        verbatim,
        quoted,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn root(source: &str) -> Node {
        let tree = parse(source);
        assert!(tree.problems.is_empty(), "{:?}", tree.problems);
        tree.root.expect("a root node")
    }

    #[test]
    fn scalars_know_their_place() {
        let node = root("a: 1\nbb: [x, 'yy', \"z z\"]\n");
        let Node::Mapping { entries, .. } = node else {
            panic!("not a mapping")
        };
        assert_eq!(entries.len(), 2);
        let Node::Sequence { items, mark } = &entries[1].value else {
            panic!("not a list")
        };
        assert_eq!(*mark, Mark { line: 2, column: 5 });
        let columns: Vec<(usize, usize, bool)> = items
            .iter()
            .map(|item| match item {
                Node::Scalar(s) => (s.mark.column, s.width, s.quoted),
                _ => panic!("not a scalar"),
            })
            .collect();
        assert_eq!(columns, [(6, 1, false), (10, 2, true), (16, 3, true)]);
    }

    #[test]
    fn duplicate_keys_are_kept_in_order() {
        let Node::Mapping { entries, .. } = root("a: 1\na: 2\n") else {
            panic!("not a mapping")
        };
        let values: Vec<Mark> = entries.iter().map(|e| e.key.mark()).collect();
        assert_eq!(
            values,
            [Mark { line: 1, column: 1 }, Mark { line: 2, column: 1 }]
        );
    }

    #[test]
    fn syntax_errors_are_located() {
        let tree = parse("a: [1, 2\nb: 3\n");
        assert!(tree.syntax_error && tree.stopped);
        assert!(tree.root.is_none());
        assert!(tree.problems[0].message.starts_with("invalid YAML"));
        assert!(tree.problems[0].mark.line >= 1);
    }

    #[test]
    fn tab_indentation_gets_its_own_message() {
        let tree = parse("a:\n\t- b\n");
        assert!(tree.stopped && !tree.syntax_error);
        assert_eq!(tree.problems[0].mark, Mark { line: 2, column: 1 });
        assert!(tree.problems[0]
            .message
            .contains("YAML indents with spaces"));
    }

    #[test]
    fn deep_nesting_stops_at_the_limit() {
        for source in [
            "[".repeat(100_000),
            "- ".repeat(100_000),
            "{a: ".repeat(100_000),
        ] {
            let tree = parse(&source);
            assert!(tree.root.is_none() && tree.stopped && !tree.syntax_error);
            assert!(tree.problems[0].message.contains("nest more than"));
            assert_eq!(tree.problems.len(), 1, "{:?}", tree.problems);
        }
        let block = "- ".repeat(100_000) + "x\n";
        assert!(parse(&block).problems[0].message.contains("nest more than"));
    }

    #[test]
    fn anchors_aliases_tags_and_second_documents_are_reported() {
        assert_eq!(parse("a: &x 1\nb: *x\n").problems.len(), 2);
        assert_eq!(parse("a: !!float 1\n").problems.len(), 1);
        let tree = parse("a: 1\n---\nb: 2\n");
        assert!(tree.problems[0].message.contains("second"));
    }

    #[test]
    fn quoting_keeps_messages_on_one_line() {
        assert_eq!(quoted(" pi//2 "), "`pi//2`");
        assert_eq!(quoted("a\nb\t"), "`a\\nb`");
        assert_eq!(quoted(&"x".repeat(50)), format!("`{}…`", "x".repeat(40)));
    }

    #[test]
    fn empty_input_has_no_root() {
        let tree = parse("");
        assert!(tree.root.is_none());
        assert!(tree.problems.is_empty());
    }
}
