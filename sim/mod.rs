//! Simulation harness: the native cycle-accurate driver of the Rust-HDL
//! blocks (`native.rs`) and the runners of the emitted Verilog under Icarus
//! and Verilator.
pub mod native;
