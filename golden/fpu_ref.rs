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
//! This module must not use `raytri_rtl`: it is what the RTL is checked
//! against.
#[cfg(feature = "softfloat")]
mod softfloat;
#[cfg(feature = "softfloat")]
pub use softfloat::{softfloat, softfloat_raw_flags_match_spec};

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

pub(crate) fn canon(x: u32) -> u32 {
    if is_nan(x) {
        CANONICAL_NAN
    } else {
        x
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

