//! The `ladder` command-line tool.
fn main() {}
