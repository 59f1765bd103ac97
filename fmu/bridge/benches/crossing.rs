//! Placeholder: the crossing benchmark follows in the next commit.
fn main() {}
