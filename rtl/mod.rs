//! Rust-HDL descriptions of the hardware: the shared FPU (`fpu/`), the
//! intersection accelerator (`accel/`), and Verilog emission (`emit.rs`).
//!
//! Nothing here depends on the golden model (`src/golden/`): the two are
//! independent descriptions of the same arithmetic, compared by the tests.
pub mod emit;
pub mod accel;
pub mod fpu;
pub mod board;
