//! Stimulus for the FPU: the TestFloat-style grid, random and related-pair
//! generators, and the directed cases. Independent of the RTL (operation
//! codes are the contract's, SPEC §4).
//!
//! A case is `(op, a, b)` with operands as binary32 bits.
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};

pub type Case = (u8, u32, u32);

/// Operation codes 0‥4 (add, sub, mul, div, compare).
pub const OPS: [u8; 5] = [0, 1, 2, 3, 4];
pub const DIV: u8 = 3;

/// Biased exponents of the grid: the subnormal/normal boundary (0, 1, 2),
/// the alignment distance of add (near 23/24), around 1.0 (126‥128), the
/// top of the range (253, 254) and Inf/NaN (255).
pub const GRID_EXPONENTS: [u32; 13] = [0, 1, 2, 22, 23, 24, 25, 126, 127, 128, 253, 254, 255];

/// Fraction patterns of the grid (23 bits): 0, 1, 2, all ones, all ones but
/// the last, top bit only, the two alternating patterns; one random pattern
/// per (exponent, sign) is added by [`grid_operands`].
pub const GRID_FRACTIONS: [u32; 8] = [0, 1, 2, 0x7F_FFFF, 0x7F_FFFE, 0x40_0000, 0x55_5555, 0x2A_AAAA];

/// Seed of the grid's random fractions (fixed: the grid is reproducible).
pub const GRID_SEED: u64 = 0x6772_6964; // "grid"

/// The grid's operands: every exponent × every pattern (plus one random) × both signs.
pub fn grid_operands() -> Vec<u32> {
    let mut rng = StdRng::seed_from_u64(GRID_SEED);
    let mut v = Vec::new();
    for sign in [0u32, 1] {
        for &e in &GRID_EXPONENTS {
            for &f in GRID_FRACTIONS.iter() {
                v.push(sign << 31 | e << 23 | f);
            }
            v.push(sign << 31 | e << 23 | (rng.gen::<u32>() & 0x7F_FFFF));
        }
    }
    v
}

/// All pairs of grid operands for `op` (TestFloat level-1 style).
pub fn grid(op: u8) -> Vec<Case> {
    let ops = grid_operands();
    let mut v = Vec::with_capacity(ops.len() * ops.len());
    for &a in &ops {
        for &b in &ops {
            v.push((op, a, b));
        }
    }
    v
}

/// Kinds of random operand pairs.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PairKind {
    /// Both operands uniformly random bits.
    Uniform,
    /// Random sign/exponent/fraction fields with structured fractions (runs
    /// of ones and zeros, as TestFloat's random patterns).
    Structured,
    /// a = b.
    Equal,
    /// a = −b.
    Negated,
    /// b one or a few ulps from a (as bits).
    Ulp,
    /// Exponents a few apart (cancellation and alignment in add/sub).
    NearExponents,
    /// Products/quotients near the subnormal boundary (result exponent near 0).
    NearUnderflow,
    /// Products/quotients near the overflow boundary.
    NearOverflow,
    /// One or both operands subnormal.
    Subnormal,
    /// One operand a special value (±0, ±Inf, NaNs, extremes).
    Special,
}

pub const PAIR_KINDS: [PairKind; 10] = [
    PairKind::Uniform,
    PairKind::Structured,
    PairKind::Equal,
    PairKind::Negated,
    PairKind::Ulp,
    PairKind::NearExponents,
    PairKind::NearUnderflow,
    PairKind::NearOverflow,
    PairKind::Subnormal,
    PairKind::Special,
];

/// Special values: ±0, ±Inf, quiet and signaling NaNs, the extremes of the
/// normal and subnormal ranges, ±1.
pub const SPECIALS: [u32; 16] = [
    0x0000_0000, 0x8000_0000, 0x7F80_0000, 0xFF80_0000, 0x7FC0_0000, 0xFFC0_0001, 0x7F80_0001, 0xFFBF_FFFF,
    0x0000_0001, 0x807F_FFFF, 0x0080_0000, 0x8080_0000, 0x7F7F_FFFF, 0xFF7F_FFFF, 0x3F80_0000, 0xBF80_0000,
];

fn structured_fraction(rng: &mut impl Rng) -> u32 {
    // Runs of ones and zeros of random lengths.
    let mut f = 0u32;
    let mut pos = 0;
    let mut bit = rng.gen::<bool>();
    while pos < 23 {
        let run = rng.gen_range(1..=12).min(23 - pos);
        if bit {
            f |= ((1u32 << run) - 1) << pos;
        }
        pos += run;
        bit = !bit;
    }
    f
}

fn fraction(rng: &mut impl Rng) -> u32 {
    match rng.gen_range(0..4) {
        0 => rng.gen::<u32>() & 0x7F_FFFF,
        1 => structured_fraction(rng),
        2 => [0, 1, 0x7F_FFFF, 0x40_0000, 0x3F_FFFF][rng.gen_range(0..5)],
        _ => rng.gen::<u32>() & 0x7F_FFFF & !(rng.gen::<u32>() | rng.gen::<u32>()), // sparse
    }
}

fn pack(sign: u32, exp: i64, frac: u32) -> u32 {
    (sign & 1) << 31 | (exp.clamp(0, 255) as u32) << 23 | (frac & 0x7F_FFFF)
}

fn sign(rng: &mut impl Rng) -> u32 {
    rng.gen::<u32>() & 1
}

/// A random operand pair of `kind` for `op`.
pub fn pair(rng: &mut impl Rng, op: u8, kind: PairKind) -> (u32, u32) {
    match kind {
        PairKind::Uniform => (rng.gen(), rng.gen()),
        PairKind::Structured => {
            let ea = rng.gen_range(0..=255);
            let eb = rng.gen_range(0..=255);
            (pack(sign(rng), ea, fraction(rng)), pack(sign(rng), eb, fraction(rng)))
        }
        PairKind::Equal => {
            let a = pack(sign(rng), rng.gen_range(0..=255), fraction(rng));
            (a, a)
        }
        PairKind::Negated => {
            let a = pack(sign(rng), rng.gen_range(0..=255), fraction(rng));
            (a, a ^ 0x8000_0000)
        }
        PairKind::Ulp => {
            let a = pack(sign(rng), rng.gen_range(0..=255), fraction(rng));
            let d = rng.gen_range(1..=3u32);
            let b = if rng.gen() { a.wrapping_add(d) } else { a.wrapping_sub(d) };
            let b = if rng.gen_range(0..4) == 0 { b ^ 0x8000_0000 } else { b };
            if rng.gen() {
                (a, b)
            } else {
                (b, a)
            }
        }
        PairKind::NearExponents => {
            let ea: i64 = rng.gen_range(0..=254);
            let eb = ea + rng.gen_range(-28..=28);
            (pack(sign(rng), ea, fraction(rng)), pack(sign(rng), eb.clamp(0, 254), fraction(rng)))
        }
        PairKind::NearUnderflow | PairKind::NearOverflow => {
            // Target biased result exponent near 0 (underflow) or 254 (overflow).
            let target: i64 = if kind == PairKind::NearUnderflow { rng.gen_range(-26..=3) } else { rng.gen_range(252..=256) };
            let ea: i64 = rng.gen_range(1..=254);
            // mul: e = ea + eb - 127; div: e = ea - eb + 127.
            let eb = if op == DIV { ea + 127 - target } else { target - ea + 127 };
            let eb = if (1..=254).contains(&eb) { eb } else { rng.gen_range(0..=254) };
            let (a, b) = (pack(sign(rng), ea, fraction(rng)), pack(sign(rng), eb, fraction(rng)));
            if rng.gen() || op == DIV {
                (a, b)
            } else {
                (b, a)
            }
        }
        PairKind::Subnormal => {
            let a = pack(sign(rng), 0, fraction(rng) | 1);
            let b = match rng.gen_range(0..3) {
                0 => pack(sign(rng), 0, fraction(rng)),
                1 => pack(sign(rng), rng.gen_range(1..=40), fraction(rng)),
                _ => pack(sign(rng), rng.gen_range(100..=254), fraction(rng)),
            };
            if rng.gen() {
                (a, b)
            } else {
                (b, a)
            }
        }
        PairKind::Special => {
            let s = SPECIALS[rng.gen_range(0..SPECIALS.len())];
            let o = if rng.gen_range(0..3) == 0 {
                SPECIALS[rng.gen_range(0..SPECIALS.len())]
            } else {
                pack(sign(rng), rng.gen_range(0..=255), fraction(rng))
            };
            if rng.gen() {
                (s, o)
            } else {
                (o, s)
            }
        }
    }
}

/// A random case for `op`: half uniformly random bits, half one of the
/// related-pair kinds (chosen uniformly).
pub fn random_case(rng: &mut impl Rng, op: u8) -> Case {
    let kind = if rng.gen() { PairKind::Uniform } else { PAIR_KINDS[rng.gen_range(1..PAIR_KINDS.len())] };
    let (a, b) = pair(rng, op, kind);
    (op, a, b)
}

/// `n` random cases of each op in `ops`, interleaved in random order.
pub fn random_mix(seed: u64, ops: &[u8], n: usize) -> Vec<Case> {
    let mut rng = StdRng::seed_from_u64(seed);
    let mut v: Vec<Case> = ops.iter().flat_map(|&op| std::iter::repeat_n((op, 0, 0), n)).collect();
    // Fisher–Yates on the op order, then fill in operands.
    for i in (1..v.len()).rev() {
        let j = rng.gen_range(0..=i);
        v.swap(i, j);
    }
    for c in v.iter_mut() {
        *c = random_case(&mut rng, c.0);
    }
    v
}

/// A directed case with what it is about.
#[derive(Clone, Copy, Debug)]
pub struct Directed {
    pub op: u8,
    pub a: u32,
    pub b: u32,
    pub why: &'static str,
}

const fn d(op: u8, a: u32, b: u32, why: &'static str) -> Directed {
    Directed { op, a, b, why }
}

const P0: u32 = 0x0000_0000;
const N0: u32 = 0x8000_0000;
const PINF: u32 = 0x7F80_0000;
const NINF: u32 = 0xFF80_0000;
const QNAN: u32 = 0x7FC0_0000;
const SNAN: u32 = 0x7F80_0001;
const ONE: u32 = 0x3F80_0000;
const X: u32 = 0x4049_0FDB; // pi

/// The directed cases: hand-picked corner cases, each with why it is
/// there (expected values come from the oracles).
pub fn directed() -> Vec<Directed> {
    let mut v = vec![
        d(2, 0xC180_0300, 0x0003_4000, "subnormal product the thesis' FPU (fpu100) rounded wrongly; = 0x80340138"),
        d(2, 0x3F80_0001, 0x007F_FFFF, "product just below 2^-126 rounding up to 0x00800000: not tiny after rounding"),
        d(2, 0x3F7F_FFFF, 0x0080_0000, "product 2^-126(1-2^-24): tie rounds up to 0x00800000, tiny: UF|NX"),
        d(2, 0x3F00_0000, 0x0080_0000, "2^-126 / 2: exact subnormal, no flags"),
        d(2, 0x3F00_0000, 0x0080_0001, "halving 0x00800001: tie to even at the boundary"),
        d(2, 0x3F00_0000, 0x0080_0003, "halving 0x00800003: tie rounds up"),
        d(3, 0x0080_0000, 0x4000_0000, "2^-126 / 2 = 0x00400000 exact"),
        d(3, 0x0080_0001, 0x3F80_0001, "just above 2^-126 divided by 1+ulp: lands on the boundary"),
        d(0, 0x0080_0000, 0x807F_FFFF, "2^-126 - (2^-126 - 2^-149) = min subnormal"),
        d(1, 0x0080_0000, 0x0000_0001, "0x00800000 - min subnormal = 0x007FFFFF"),
        d(0, 0x007F_FFFF, 0x0000_0001, "max subnormal + min subnormal = 0x00800000"),
        d(0, P0, N0, "(+0) + (-0) = +0"),
        d(0, N0, N0, "(-0) + (-0) = -0"),
        d(1, N0, P0, "(-0) - (+0) = -0"),
        d(1, P0, P0, "(+0) - (+0) = +0"),
        d(1, X, X, "x - x = +0"),
        d(1, 0x0000_0001, 0x0000_0001, "subnormal x - x = +0"),
        d(0, X, X ^ 0x8000_0000, "x + (-x) = +0"),
        d(1, PINF, PINF, "Inf - Inf = NaN, NV"),
        d(0, PINF, NINF, "Inf + (-Inf) = NaN, NV"),
        d(0, PINF, PINF, "Inf + Inf = Inf"),
        d(2, P0, PINF, "0 * Inf = NaN, NV"),
        d(2, NINF, N0, "-Inf * -0 = NaN, NV"),
        d(3, X, P0, "x / +0 = +Inf, DZ"),
        d(3, X, N0, "x / -0 = -Inf, DZ"),
        d(3, 0x8000_0001, P0, "-subnormal / 0 = -Inf, DZ"),
        d(3, P0, P0, "0 / 0 = NaN, NV"),
        d(3, PINF, NINF, "Inf / -Inf = NaN, NV"),
        d(3, PINF, P0, "Inf / 0 = Inf, no DZ"),
        d(3, P0, PINF, "0 / Inf = 0"),
        d(3, ONE, 0x4040_0000, "1/3 rounds, NX"),
        d(3, 0x7F7F_FFFF, 0x0000_0001, "max / min subnormal overflows: Inf, OF|NX"),
        d(3, 0x0000_0001, 0x7F7F_FFFF, "min subnormal / max underflows to 0: UF|NX"),
        d(2, 0x7F7F_FFFF, 0x4000_0000, "max * 2 overflows: OF|NX"),
        d(0, 0x7F7F_FFFF, 0x7F7F_FFFF, "max + max overflows"),
        d(0, 0x7F7F_FFFF, 0x7300_0000, "max + half ulp: a tie, to even = 2^128: overflows to Inf"),
        d(0, 0x7F7F_FFFF, 0x7300_0001, "max + just over half ulp overflows"),
        d(2, 0x0000_0001, 0x3F00_0000, "min subnormal / 2: tie to even gives +0, UF|NX"),
        d(2, 0x0000_0001, 0x3F40_0000, "min subnormal * 0.75 rounds up to min subnormal"),
    ];
    // Signaling and quiet NaN operands on every operation.
    for op in 0..5u8 {
        v.push(d(op, SNAN, ONE, "signaling NaN a: qNaN (compare: unordered), NV"));
        v.push(d(op, ONE, 0xFFBF_FFFF, "signaling NaN b: NV"));
        v.push(d(op, QNAN, ONE, "quiet NaN a: no NV"));
        v.push(d(op, 0xFFC1_2345, 0x7FC0_0001, "two quiet NaNs with payloads: canonical NaN"));
        v.push(d(op, SNAN, QNAN, "signaling and quiet NaN: NV"));
        v.push(d(op, PINF, SNAN, "Inf and signaling NaN: NV"));
    }
    v.extend([
        d(4, P0, N0, "compare +0, -0: equal"),
        d(4, N0, P0, "compare -0, +0: equal"),
        d(4, N0, 0x0000_0001, "compare -0 < min subnormal"),
        d(4, QNAN, QNAN, "compare NaN, NaN: unordered, no NV"),
        d(4, PINF, PINF, "compare Inf, Inf: equal"),
        d(4, NINF, PINF, "compare -Inf < Inf"),
        d(4, 0xBF80_0000, 0xBF80_0001, "compare negatives: -1 > -1-ulp"),
        d(4, 0x8000_0001, 0x0000_0001, "compare -min < +min"),
        d(4, 0x7F7F_FFFF, PINF, "compare max < Inf"),
        d(4, X, X, "compare x = x"),
    ]);
    // Reserved op codes: qNaN, NV.
    for op in 5..8u8 {
        v.push(d(op, ONE, ONE, "reserved op: qNaN, NV"));
    }
    v
}
