//! Criterion benchmark: 16 cars, 13 s at 1 ms communication steps, rigid track (placeholder until filled).
fn main() {}
