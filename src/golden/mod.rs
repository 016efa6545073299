//! The golden models: independent references the RTL is checked against.
//! `model` is the arithmetic contract of the accelerator (SPEC §2), `cycle`
//! its latency per exit, `fpu_ref` the FPU's oracles (SoftFloat and the CPU).
//! Nothing here uses `crate::rtl` or `crate::sim`.
pub mod cycle;
pub mod fpu_ref;
pub mod model;
