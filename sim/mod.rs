//! Simulation harness: the native cycle-accurate driver of the Rust-HDL
//! blocks (`native.rs`) and the runners of the emitted Verilog under Icarus
//! and Verilator (`verilog.rs`, generic). For the FPU: stimulus
//! (`fpu_cases.rs`), the drivers and protocol monitor (`fpu_driver.rs`, with
//! the Verilog testbench `tb/fpu_tb.v`) and the scoreboard (`fpu_score.rs`).
//! For the accelerator: the cycle-trace drivers with the native invariant
//! monitor (`rti_driver.rs`, testbench `tb/rti_tb.v`) and the stimulus
//! planner and scoreboard (`rti_plan.rs`).
pub mod fpu_cases;
pub mod fpu_driver;
pub mod fpu_score;
pub mod gtkw;
pub mod native;
pub mod rti_cases;
pub mod rti_driver;
pub mod rti_plan;
pub mod rti_requests;
pub mod uart_line;
pub mod verilog;
pub mod wave;
