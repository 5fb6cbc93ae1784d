//! `dh`: the command-line tool.
// PLACEHOLDER: being written (issue 6).
fn main() {}
