//! The FPU's contract (SPEC §4): operation codes, the bits of `flags_o` and
//! of a compare's result, and the special result words. Defined here once:
//! the golden oracles (`raytri_golden::fpu_ref`) and the RTL
//! (`raytri_rtl::fpu`) both take them from this module.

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

/// The one NaN the FPU may return (the canonical quiet NaN).
pub const CANONICAL_NAN: u32 = 0x7FC0_0000;

/// +∞ (OR the sign bit in for −∞).
pub const INF: u32 = 0x7F80_0000;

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

