//! The `tlp-surge` command-line tool.

fn main() {}
