//! Special result words (SPEC §4, from `raytri_spec::fpu`), as the `u64`
//! values of `Param` fields.

/// The canonical quiet NaN, every NaN result.
pub const QNAN: u64 = raytri_spec::fpu::CANONICAL_NAN as u64;
/// +∞ (OR the sign bit in for −∞).
pub const INF: u64 = raytri_spec::fpu::INF as u64;
