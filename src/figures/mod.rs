//! The project's published figures, each made by a command anyone can rerun
//! (issue 4 §2):
//!
//! - [`throughput`] — `raytri throughput`: intersections/s = Fmax / cycles,
//!   per exit of the algorithm, best, worst and the mean over a scene's
//!   ray–triangle tests, beside the thesis' accelerator and its Table 11;
//! - [`bench`] — `raytri bench`: simulation speed of the golden model, the
//!   native Rust-HDL simulation, Icarus and Verilator on the same vectors,
//!   with a bit-for-bit check of every engine's answers against the golden
//!   model;
//! - [`machine`] — what a report says about where it was made: date,
//!   machine, tool versions, commit.
//!
//! `raytri report` (src/cli/report.rs) runs them all and writes the results
//! page the README's figures are taken from.
pub mod bench;
pub mod machine;
pub mod throughput;

/// 1234567 → "1.23 M": a rate with an SI prefix and three significant digits.
pub fn si(x: f64) -> String {
    let a = x.abs();
    let (v, p) = if a >= 1e9 {
        (x / 1e9, " G")
    } else if a >= 1e6 {
        (x / 1e6, " M")
    } else if a >= 1e3 {
        (x / 1e3, " k")
    } else {
        (x, " ")
    };
    let digits = if v.abs() >= 100.0 {
        0
    } else if v.abs() >= 10.0 {
        1
    } else {
        2
    };
    format!("{v:.digits$}{p}").trim_end().to_string()
}

/// A duration in seconds as "12.3 ms", "4.56 s", "789 µs".
pub fn secs(s: f64) -> String {
    if s >= 100.0 {
        format!("{s:.0} s")
    } else if s >= 1.0 {
        format!("{s:.2} s")
    } else if s >= 1e-3 {
        format!("{:.1} ms", s * 1e3)
    } else {
        format!("{:.1} µs", s * 1e6)
    }
}

/// Median of `v` (the mean of the two middle values for an even count).
/// `None` for an empty slice.
pub fn median(v: &[f64]) -> Option<f64> {
    if v.is_empty() {
        return None;
    }
    let mut s = v.to_vec();
    s.sort_by(f64::total_cmp);
    let n = s.len();
    Some(if n % 2 == 1 { s[n / 2] } else { (s[n / 2 - 1] + s[n / 2]) / 2.0 })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn median_of_odd_and_even_counts() {
        assert_eq!(median(&[3.0, 1.0, 2.0]), Some(2.0));
        assert_eq!(median(&[4.0, 1.0, 3.0, 2.0]), Some(2.5));
        assert_eq!(median(&[]), None);
    }

    #[test]
    fn si_prefixes() {
        assert_eq!(si(537_800.0), "538 k");
        assert_eq!(si(1_360_000.0), "1.36 M");
        assert_eq!(si(10e9), "10.0 G");
        assert_eq!(si(42.0), "42.0");
    }
}
