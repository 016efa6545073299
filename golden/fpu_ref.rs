//! Reference models of the FPU (SPEC §4), independent of the RTL.
//!
//! Two oracles:
//! - `softfloat` — Berkeley SoftFloat 3 (through `softfloat-wrapper`; cargo
//!   feature `softfloat`, which the tests and `raytri fpu-soak` turn on),
//!   round to nearest even, tininess detected after rounding: result bits
//!   and the IEEE flags `{NV, DZ, OF, UF, NX}`;
//! - [`cpu`] — the host CPU's own binary32 arithmetic (Rust `f32`, SSE on
//!   x86-64, no flush-to-zero): result bits only.
//!
//! Both return the canonical quiet NaN `0x7FC00000` for every NaN result
//! (SoftFloat and the CPU propagate payloads; the contract does not); the
//! NaN classes are in `fpu_ref/nan.rs`.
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
//! This module must not use `raytri_rtl`: it is what the RTL is checked
//! against.
#[cfg(feature = "softfloat")]
mod softfloat;
#[cfg(feature = "softfloat")]
pub use softfloat::{softfloat, softfloat_raw_flags_match_spec};

pub use raytri_spec::fpu::{cmp, flag, flags_str, op, op_name, CANONICAL_NAN};

mod nan;
pub use nan::{is_nan, is_snan};
use nan::canon;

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

