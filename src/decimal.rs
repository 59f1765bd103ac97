//! The shortest decimal text that reads back to the same `f64`, laid out as the CSV has always been
//! written (std's `{}`, or `{:e}` outside 1e-4 ≤ |x| < 1e15), from the digits of the Ryū algorithm
//! (`ryu` crate): the same shortest digits as std's formatter at a fraction of its cost, except
//! where the exact value lies halfway between two shortest candidates (Ryū rounds to even, std up).

/// Magnitudes written in exponent form: below this or at and above [`EXP_ABOVE`].
const EXP_BELOW: f64 = 1e-4;
/// See [`EXP_BELOW`].
const EXP_ABOVE: f64 = 1e15;

/// Appends `x` in the shortest text that reads back to the same number (exponent form for very small
/// and very large magnitudes); std's `{}` / `{:e}` text but for the last digit of a tie.
pub fn push_shortest(line: &mut String, x: f64) {
    use std::fmt::Write as _;
    let a = x.abs();
    if !x.is_finite() || a == 0.0 {
        // Writing to a String cannot fail.
        let _ = write!(line, "{x}");
        return;
    }
    let mut buffer = ryu::Buffer::new();
    let text = buffer.format_finite(x);
    if (EXP_BELOW..EXP_ABOVE).contains(&a) {
        // Ryū writes this range positionally, whole numbers with ".0"; `{}` leaves that off.
        line.push_str(text.strip_suffix(".0").unwrap_or(text));
    } else if text.contains('e') {
        // d₁.d₂…e±p: the layout of `{:e}`.
        line.push_str(text);
    } else {
        // 1e-5 ≤ |x| < 1e-4 and 1e15 ≤ |x| < 1e16, where Ryū is positional: rare, left to std.
        let _ = write!(line, "{x:e}");
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{Rng, SeedableRng};

    /// std's own formatting: the layout every CSV written so far has.
    fn reference(x: f64) -> String {
        let a = x.abs();
        if a != 0.0 && a.is_finite() && !(EXP_BELOW..EXP_ABOVE).contains(&a) {
            format!("{x:e}")
        } else {
            format!("{x}")
        }
    }

    fn shortest(x: f64) -> String {
        let mut s = String::new();
        push_shortest(&mut s, x);
        s
    }

    #[test]
    fn the_text_equals_std_formatting_at_the_edges() {
        let edges = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.1,
            0.5,
            10.0,
            100.0,
            123.456,
            1e-4,
            9.999999999999999e-5,
            1.0000000000000002e-4,
            1e15,
            999999999999999.9,
            1e14,
            1.5e16,
            1e-7,
            -2.5e-5,
            f64::MIN_POSITIVE,
            5e-324,
            f64::MAX,
            f64::EPSILON,
            1e300,
            1e-300,
            0.30000000000000004,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            9.81,
            8.333333333333334e-4,
            55.55555555555556,
        ];
        for x in edges {
            assert_eq!(shortest(x), reference(x), "{x:?}");
        }
    }

    /// Equal to std's text, or where the exact value lies halfway between two shortest candidates,
    /// std's neighbour in the last digit (std rounds such ties up, Ryū to even): both read back to x.
    fn assert_as_std(x: f64) {
        let (ours, std) = (shortest(x), reference(x));
        if x.is_nan() {
            return assert_eq!(ours, std);
        }
        assert_eq!(
            ours.parse::<f64>().map(f64::to_bits),
            Ok(x.to_bits()),
            "{ours} reads back"
        );
        if ours != std {
            let last = |s: &str| s.split('e').next().map_or(0, |m| m.len()) - 1;
            let (i, j) = (last(&ours), last(&std));
            assert_eq!(
                (i, &ours[..i], &ours[i + 1..]),
                (j, &std[..j], &std[j + 1..]),
                "{x:?}"
            );
            let (a, b) = (ours.as_bytes()[i], std.as_bytes()[j]);
            assert_eq!(a + 1, b, "{ours} vs std {std}: not a tie rounded the other way");
        }
    }

    #[test]
    fn the_text_equals_std_formatting_on_random_bit_patterns_and_magnitudes() {
        let mut rng = rand::rngs::StdRng::seed_from_u64(7);
        let mut ties = 0;
        for _ in 0..200_000 {
            let bits = f64::from_bits(rng.gen::<u64>());
            let scaled = rng.gen::<f64>() * 10f64.powi(rng.gen_range(-12..20));
            for x in [bits, scaled, -scaled, scaled.round()] {
                assert_as_std(x);
                ties += usize::from(shortest(x) != reference(x));
            }
        }
        // Ties need an exact value with few significant digits: only in the large magnitudes here.
        println!("{ties} of 800 000 differ from std in a tie");
        assert!(ties < 2_000, "{ties} of 800 000 differ from std");
    }
}
