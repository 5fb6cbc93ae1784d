//! `dh`: the command-line tool.
fn main() {}
