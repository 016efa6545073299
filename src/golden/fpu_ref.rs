//! Reference models of the FPU (SPEC §4), independent of the RTL.
//!
//! Two oracles:
//! - [`softfloat`] — Berkeley SoftFloat 3 (through `softfloat-wrapper`),
//!   round to nearest even, tininess detected after rounding: result bits
//!   and the IEEE flags `{NV, DZ, OF, UF, NX}`;
//! - [`cpu`] — the host CPU's own binary32 arithmetic (Rust `f32`, SSE on
//!   x86-64, no flush-to-zero): result bits only.
//!
//! Both return the canonical quiet NaN `0x7FC00000` for every NaN result
//! (SoftFloat and the CPU propagate payloads; the contract does not).
//!
//! Operation codes (`op_i` of the Verilog module `fpu`):
//!
//! | op | operation | result                                   | flags |
//! |----|-----------|------------------------------------------|-------|
//! | 0  | a + b     | binary32                                 | IEEE |
//! | 1  | a − b     | binary32                                 | IEEE |
//! | 2  | a × b     | binary32                                 | IEEE |
//! | 3  | a / b     | binary32                                 | IEEE |
//! | 4  | compare   | `{28'b0, unordered, gt, eq, lt}`, one bit set | NV only for a signaling NaN |
//! | 5‥7| reserved  | `0x7FC00000`                             | NV |
//!
//! This module must not use `crate::rtl`: it is what the RTL is checked
//! against.
use softfloat_wrapper::{ExceptionFlags, Float, RoundingMode, F32};

/// Operation codes.
pub mod op {
    pub const ADD: u8 = 0;
    pub const SUB: u8 = 1;
    pub const MUL: u8 = 2;
    pub const DIV: u8 = 3;
    pub const CMP: u8 = 4;
    /// Number of defined operations (codes 0‥4); 5‥7 are reserved.
    pub const COUNT: u8 = 5;
}

/// Flag bits of `flags_o` = `{NV, DZ, OF, UF, NX}` (bit 4 … bit 0).
pub mod flag {
    /// Invalid operation.
    pub const NV: u8 = 0x10;
    /// Division by zero.
    pub const DZ: u8 = 0x08;
    /// Overflow.
    pub const OF: u8 = 0x04;
    /// Underflow (tiny after rounding and inexact).
    pub const UF: u8 = 0x02;
    /// Inexact.
    pub const NX: u8 = 0x01;
}

/// Compare result bits (`result_o` of op 4).
pub mod cmp {
    pub const LT: u32 = 1;
    pub const EQ: u32 = 2;
    pub const GT: u32 = 4;
    pub const UNORDERED: u32 = 8;
}

/// The one NaN the FPU may return.
pub const CANONICAL_NAN: u32 = 0x7FC0_0000;

/// Short name of an operation code, as used in reports and on the command line.
pub fn op_name(op: u8) -> &'static str {
    match op {
        op::ADD => "add",
        op::SUB => "sub",
        op::MUL => "mul",
        op::DIV => "div",
        op::CMP => "cmp",
        5 => "rsv5",
        6 => "rsv6",
        _ => "rsv7",
    }
}

/// `true` for any NaN encoding.
pub fn is_nan(x: u32) -> bool {
    (x & 0x7F80_0000) == 0x7F80_0000 && (x & 0x007F_FFFF) != 0
}

/// `true` for a signaling NaN (quiet bit 22 clear).
pub fn is_snan(x: u32) -> bool {
    is_nan(x) && (x & 0x0040_0000) == 0
}

/// `flags` as text, e.g. `NV|NX`, or `-` for none.
pub fn flags_str(flags: u8) -> String {
    let names = [(flag::NV, "NV"), (flag::DZ, "DZ"), (flag::OF, "OF"), (flag::UF, "UF"), (flag::NX, "NX")];
    let v: Vec<&str> = names.iter().filter(|(b, _)| flags & b != 0).map(|(_, n)| *n).collect();
    if v.is_empty() {
        "-".to_string()
    } else {
        v.join("|")
    }
}

fn canon(x: u32) -> u32 {
    if is_nan(x) {
        CANONICAL_NAN
    } else {
        x
    }
}

/// SoftFloat's exception flags in the SPEC's order, built flag by flag from
/// the wrapper's accessors (not from its raw byte, whose layout
/// [`softfloat_raw_flags_match_spec`] checks separately).
fn spec_flags(f: &ExceptionFlags) -> u8 {
    let mut r = 0;
    if f.is_invalid() {
        r |= flag::NV;
    }
    if f.is_infinite() {
        r |= flag::DZ;
    }
    if f.is_overflow() {
        r |= flag::OF;
    }
    if f.is_underflow() {
        r |= flag::UF;
    }
    if f.is_inexact() {
        r |= flag::NX;
    }
    r
}

/// Runs `f` on SoftFloat's (thread-local) state with round to nearest even,
/// tininess after rounding and cleared flags; returns its result and the
/// flags it raised.
fn with_softfloat<R>(f: impl FnOnce() -> R) -> (R, ExceptionFlags) {
    unsafe {
        softfloat_sys::softfloat_detectTininess_write_helper(softfloat_sys::softfloat_tininess_afterRounding);
    }
    ExceptionFlags::default().set();
    let r = f();
    let mut flags = ExceptionFlags::default();
    flags.get();
    (r, flags)
}

/// Result bits and flags of `op` on `a`, `b` per Berkeley SoftFloat.
pub fn softfloat(op: u8, a: u32, b: u32) -> (u32, u8) {
    let (x, y) = (F32::from_bits(a), F32::from_bits(b));
    let rne = RoundingMode::TiesToEven;
    match op {
        op::ADD | op::SUB | op::MUL | op::DIV => {
            let (r, f) = with_softfloat(|| match op {
                op::ADD => x.add(y, rne),
                op::SUB => x.sub(y, rne),
                op::MUL => x.mul(y, rne),
                _ => x.div(y, rne),
            });
            (canon(r.to_bits()), spec_flags(&f))
        }
        op::CMP => {
            // Quiet predicates: f32_eq and f32_lt_quiet signal only on sNaN.
            let ((eq, lt, gt), f) = with_softfloat(|| (x.eq(y), x.lt_quiet(y), y.lt_quiet(x)));
            let r = if x.is_nan() || y.is_nan() {
                cmp::UNORDERED
            } else if eq {
                cmp::EQ
            } else if lt {
                cmp::LT
            } else {
                assert!(gt, "SoftFloat: ordered operands {a:08x} {b:08x} neither <, = nor >");
                cmp::GT
            };
            (r, spec_flags(&f))
        }
        _ => (CANONICAL_NAN, flag::NV),
    }
}

/// Result bits of `op` on `a`, `b` computed by the host CPU (`f32`).
pub fn cpu(op: u8, a: u32, b: u32) -> u32 {
    let (x, y) = (f32::from_bits(a), f32::from_bits(b));
    match op {
        op::ADD => canon((x + y).to_bits()),
        op::SUB => canon((x - y).to_bits()),
        op::MUL => canon((x * y).to_bits()),
        op::DIV => canon((x / y).to_bits()),
        op::CMP => match x.partial_cmp(&y) {
            None => cmp::UNORDERED,
            Some(std::cmp::Ordering::Less) => cmp::LT,
            Some(std::cmp::Ordering::Equal) => cmp::EQ,
            Some(std::cmp::Ordering::Greater) => cmp::GT,
        },
        _ => CANONICAL_NAN,
    }
}

/// Checks, on `op`, `a`, `b`, that SoftFloat's raw flag byte has the SPEC's
/// bit order (invalid 0x10, infinite 0x08, overflow 0x04, underflow 0x02,
/// inexact 0x01), i.e. equals what the accessors say. Used by the tests.
pub fn softfloat_raw_flags_match_spec(op: u8, a: u32, b: u32) -> bool {
    let (x, y) = (F32::from_bits(a), F32::from_bits(b));
    let rne = RoundingMode::TiesToEven;
    let (_, f) = with_softfloat(|| match op {
        op::ADD => x.add(y, rne),
        op::SUB => x.sub(y, rne),
        op::MUL => x.mul(y, rne),
        _ => x.div(y, rne),
    });
    f.to_bits() == spec_flags(&f)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flags_of_known_cases() {
        // 1/3: inexact only.
        assert_eq!(softfloat(op::DIV, 0x3F80_0000, 0x4040_0000), (0x3EAA_AAAB, flag::NX));
        // 1/0: +Inf, DZ.
        assert_eq!(softfloat(op::DIV, 0x3F80_0000, 0), (0x7F80_0000, flag::DZ));
        // max * 2: +Inf, OF|NX.
        assert_eq!(softfloat(op::MUL, 0x7F7F_FFFF, 0x4000_0000), (0x7F80_0000, flag::OF | flag::NX));
        // Inf - Inf: NaN, NV.
        assert_eq!(softfloat(op::SUB, 0x7F80_0000, 0x7F80_0000), (CANONICAL_NAN, flag::NV));
        // Quiet compare with a quiet NaN: no flag; with a signaling NaN: NV.
        assert_eq!(softfloat(op::CMP, 0x7FC0_0001, 0), (cmp::UNORDERED, 0));
        assert_eq!(softfloat(op::CMP, 0x7F80_0001, 0), (cmp::UNORDERED, flag::NV));
        assert_eq!(softfloat(op::CMP, 0x8000_0000, 0), (cmp::EQ, 0));
    }

    #[test]
    fn tininess_after_rounding() {
        // (1 + 2^-23) * (2^-126 - 2^-149) = 2^-126 - 2^-172: below 2^-126,
        // but rounded to 24 bits with an unbounded exponent it is 2^-126, so
        // with tininess after rounding it is not tiny: NX without UF.
        assert_eq!(softfloat(op::MUL, 0x3F80_0001, 0x007F_FFFF), (0x0080_0000, flag::NX));
        // (1 - 2^-24) * 2^-126 is exact in 24 bits and below 2^-126: tiny; it
        // rounds (ties to even) to 0x00800000, inexact: UF|NX.
        assert_eq!(softfloat(op::MUL, 0x3F7F_FFFF, 0x0080_0000), (0x0080_0000, flag::UF | flag::NX));
    }
}
