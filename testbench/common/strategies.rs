//! proptest strategies for FPU operands: random bit patterns and related
//! pairs (a = b, a = −b, b a few ulps from a, exponents a few apart,
//! products and quotients near the subnormal boundary, subnormals,
//! special values). They shrink towards small bit patterns.
use proptest::prelude::*;

fn field(sign: u32, exp: i64, frac: u32) -> u32 {
    (sign & 1) << 31 | (exp.clamp(0, 255) as u32) << 23 | (frac & 0x7F_FFFF)
}

/// A fraction: uniform, or sparse / dense (runs of ones), or a boundary pattern.
pub fn fraction() -> impl Strategy<Value = u32> {
    prop_oneof![
        any::<u32>().prop_map(|f| f & 0x7F_FFFF),
        (any::<u32>(), any::<u32>()).prop_map(|(x, y)| x & y & 0x7F_FFFF),
        (any::<u32>(), any::<u32>()).prop_map(|(x, y)| (x | y) & 0x7F_FFFF),
        prop::sample::select(vec![0u32, 1, 2, 0x7F_FFFF, 0x7F_FFFE, 0x40_0000, 0x3F_FFFF]),
    ]
}

/// Special values: ±0, ±Inf, NaNs (quiet and signaling), extremes.
pub fn special() -> impl Strategy<Value = u32> {
    prop::sample::select(raytri_sim::fpu_cases::SPECIALS.to_vec())
}

/// An operand pair for `op` (codes as in SPEC §4).
pub fn related_pair(op: u8) -> impl Strategy<Value = (u32, u32)> {
    let div = op == 3;
    prop_oneof![
        // Uniformly random bits.
        (any::<u32>(), any::<u32>()),
        // a = b.
        any::<u32>().prop_map(|a| (a, a)),
        // a = -b.
        any::<u32>().prop_map(|a| (a, a ^ 0x8000_0000)),
        // b a few ulps from a (as bits), either order.
        (any::<u32>(), 1u32..4, any::<bool>(), any::<bool>()).prop_map(|(a, d, up, swap)| {
            let b = if up { a.wrapping_add(d) } else { a.wrapping_sub(d) };
            if swap {
                (b, a)
            } else {
                (a, b)
            }
        }),
        // Exponents a few apart.
        (0u32..2, 0i64..=254, fraction(), 0u32..2, -28i64..=28, fraction())
            .prop_map(|(sa, ea, fa, sb, d, fb)| (field(sa, ea, fa), field(sb, (ea + d).clamp(0, 254), fb))),
        // Product (or quotient) with a biased exponent near 0: the subnormal boundary.
        (0u32..2, 1i64..=254, fraction(), 0u32..2, -26i64..=3, fraction()).prop_map(move |(sa, ea, fa, sb, t, fb)| {
            let eb = if div { ea + 127 - t } else { t - ea + 127 };
            (field(sa, ea, fa), field(sb, eb.clamp(0, 254), fb))
        }),
        // Subnormal operands.
        (0u32..2, fraction(), 0u32..2, 0i64..=40, fraction())
            .prop_map(|(sa, fa, sb, eb, fb)| (field(sa, 0, fa | 1), field(sb, eb, fb))),
        // A special value against anything.
        (special(), any::<u32>(), any::<bool>()).prop_map(|(s, o, swap)| if swap { (o, s) } else { (s, o) }),
    ]
}

/// A case `(op, a, b)` of one of the five operations.
pub fn case() -> impl Strategy<Value = (u8, u32, u32)> {
    (0u8..5).prop_flat_map(|op| related_pair(op).prop_map(move |(a, b)| (op, a, b)))
}
