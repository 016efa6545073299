//! The shared binary32 FPU and its parts, one block per file.
//!
//! `fpu.rs` is the top (Verilog module `fpu`) and documents ports, latencies
//! and handshake, its logic piece by piece in `fpu/stages.rs` (the pieces'
//! numbers in `fpu/piece.rs`); the parts in pipeline order are `input.rs`
//! (the ports, or the input stage), `unpack.rs` (with `normalize.rs`),
//! `special.rs`, `compare.rs`, `addsub.rs`, `mul.rs`, `mul_split.rs` (the
//! 4-stage FPU's product), `mul_iter.rs` (the iterative product),
//! `divide.rs` and the shared `round.rs` (with `round_prep.rs`); `parts.rs`
//! is how one block type builds each configuration's circuit; `code.rs` and
//! `flag.rs` hold the special result words and the flag bits as `Param`
//! values.
pub mod addsub;
pub mod code;
pub mod compare;
pub mod divide;
pub mod flag;
pub mod fpu;
pub mod input;
pub mod mul;
pub mod mul_split;
pub mod mul_iter;
pub mod normalize;
pub mod parts;
pub mod round;
pub mod round_prep;
pub mod special;
pub mod unpack;

pub use fpu::{op, Fpu};
