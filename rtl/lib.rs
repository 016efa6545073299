//! Rust-HDL descriptions of the hardware: the shared FPU (`fpu/`), the
//! intersection accelerator (`accel/`), and Verilog emission (`emit.rs`);
//! the blocks' bit-vector type (`bits.rs`) and named constants (`param.rs`),
//! imported through `prelude.rs`.
//!
//! Nothing here depends on the golden model (`golden/`): the two are
//! independent descriptions of the same arithmetic, compared by the tests.
pub mod accel;
pub mod bits;
pub mod emit;
pub mod fpu;
pub mod param;
pub mod prelude;
pub mod board;
