//! The golden models: independent references the RTL is checked against.
//! `model` is the arithmetic contract of the accelerator (SPEC §2), `cycle`
//! its latency per exit, `fpu_ref` the FPU's oracles (SoftFloat and the CPU).
//! Its manifest depends on neither rust-hdl nor the RTL nor the harness, so
//! the compiler keeps it independent of the design under test
//! (`testbench/setup.rs` checks the dependency graph as well).
pub mod cycle;
pub mod fpu_ref;
pub mod model;
