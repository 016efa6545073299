//! Bits of `flags_o` = `{NV, DZ, OF, UF, NX}` (SPEC §4, from
//! `raytri_spec::fpu::flag`), as the `u64` values of `Param` fields.
use raytri_spec::fpu::flag;

/// Invalid operation.
pub const NV: u64 = flag::NV as u64;
/// Division by zero.
pub const DZ: u64 = flag::DZ as u64;
/// Overflow.
pub const OF: u64 = flag::OF as u64;
/// Underflow (tiny after rounding and inexact).
pub const UF: u64 = flag::UF as u64;
/// Inexact.
pub const NX: u64 = flag::NX as u64;
