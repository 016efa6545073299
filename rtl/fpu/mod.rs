//! The shared binary32 FPU and its parts, one block per file.
//!
//! `fpu.rs` is the top (Verilog module `fpu`) and documents ports, latencies
//! and handshake; the parts in pipeline order are `unpack.rs` (with
//! `normalize.rs`), `special.rs`, `compare.rs`, `addsub.rs`, `mul.rs`,
//! `divide.rs` and the shared `round.rs` (with `round_prep.rs`).
pub mod addsub;
pub mod compare;
pub mod divide;
pub mod fpu;
pub mod mul;
pub mod normalize;
pub mod round;
pub mod round_prep;
pub mod special;
pub mod unpack;

pub use divide::DIV_CYCLES;
pub use fpu::{code, flag, op, Fpu, DIV_INTERVAL, LATENCY};
