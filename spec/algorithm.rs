//! What SPEC §2 names and every layer shares: the constant EPSILON and the
//! algorithm's exits. The golden model computes with them, the RTL's
//! program tests them, the cycle model keys its latencies by them.

/// EPSILON's bits: `1e-7` rounded to binary32 (SPEC §2).
pub const EPSILON_BITS: u32 = 0x33D6_BF95;

/// EPSILON of SPEC §2 as a float: `1e-7` rounded to binary32.
pub const EPSILON: f32 = f32::from_bits(EPSILON_BITS);

/// Which line of SPEC §2 ended the algorithm. Each exit has its own,
/// deterministic latency in the accelerator (the cycle model,
/// `raytri_golden::cycle`, gives it).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Exit {
    /// `a > -EPSILON and a < EPSILON`: the ray is parallel to the triangle's plane.
    Parallel,
    /// `u < 0.0 or u > 1.0`.
    U,
    /// `v < 0.0 or u + v > 1.0`.
    V,
    /// `t > EPSILON` is false: the plane is hit behind (or at) the origin, or `t` is NaN.
    T,
    /// The hit: `collision_o = 1`, `data_o = t` (decided with the same test as `T`).
    Hit,
}

impl Exit {
    /// Every exit, in the order of the algorithm.
    pub const ALL: [Exit; 5] = [Exit::Parallel, Exit::U, Exit::V, Exit::T, Exit::Hit];

    /// The exits that are misses, in the order of the algorithm.
    pub const MISSES: [Exit; 4] = [Exit::Parallel, Exit::U, Exit::V, Exit::T];

    /// A short lower-case name (`parallel`, `u`, `v`, `t`, `hit`).
    pub fn name(self) -> &'static str {
        match self {
            Exit::Parallel => "parallel",
            Exit::U => "u",
            Exit::V => "v",
            Exit::T => "t",
            Exit::Hit => "hit",
        }
    }
}

impl std::fmt::Display for Exit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn epsilon_is_1e_minus_7_rounded() {
        // Independent of the constant's bits: the nearest binary32 to 1e-7,
        // found by rounding the decimal literal.
        assert_eq!(EPSILON.to_bits(), 1e-7f32.to_bits());
        assert_eq!(EPSILON.to_bits(), 0x33D6_BF95);
    }
}
