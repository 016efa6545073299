//! NaN encodings of binary32: which words are NaNs, signaling ones, and
//! the canonical quiet NaN every NaN result becomes.
use raytri_spec::fpu::CANONICAL_NAN;

/// `true` for any NaN encoding.
pub fn is_nan(x: u32) -> bool {
    (x & 0x7F80_0000) == 0x7F80_0000 && (x & 0x007F_FFFF) != 0
}

/// `true` for a signaling NaN (quiet bit 22 clear).
pub fn is_snan(x: u32) -> bool {
    is_nan(x) && (x & 0x0040_0000) == 0
}

/// `x`, or the canonical quiet NaN if `x` is a NaN.
pub(crate) fn canon(x: u32) -> u32 {
    if is_nan(x) {
        CANONICAL_NAN
    } else {
        x
    }
}
