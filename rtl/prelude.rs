//! What every block file imports: Rust-HDL's prelude, with this crate's
//! fast `Bits` ([`super::bits`]) and its `bits`/`bit_cast` in place of
//! Rust-HDL's (explicit imports shadow the glob), and named constants
//! ([`super::param::Param`]).
pub use super::bits::{bit_cast, bits, Bits};
pub use super::param::Param;
pub use rust_hdl::prelude::*;
