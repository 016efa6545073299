//! Berkeley SoftFloat 3 as the FPU's oracle (cargo feature `softfloat`):
//! result bits and the IEEE flags `{NV, DZ, OF, UF, NX}`, round to nearest
//! even, tininess detected after rounding. Not in the default build: its
//! `c99` dependency runs CMake, which the main job must not need.
use super::nan::canon;
use raytri_spec::fpu::{cmp, flag, op, CANONICAL_NAN};
use softfloat_wrapper::{ExceptionFlags, Float, RoundingMode, F32};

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
        assert_eq!(
            softfloat(op::MUL, 0x7F7F_FFFF, 0x4000_0000),
            (0x7F80_0000, flag::OF | flag::NX)
        );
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
        assert_eq!(
            softfloat(op::MUL, 0x3F7F_FFFF, 0x0080_0000),
            (0x0080_0000, flag::UF | flag::NX)
        );
    }
}
