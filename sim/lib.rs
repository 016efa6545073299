//! Simulation harness: one interface to every back end of the accelerator
//! (`backend.rs` names them, `dut.rs` opens them: golden, native, Icarus,
//! Verilator, the gate-level netlist of `netlist/` under Icarus), the native cycle-accurate driver of the Rust-HDL blocks
//! (`native.rs`), Verilator in process (`verilated/`, generic over any top)
//! and the testbench runners of the emitted Verilog under Icarus and
//! Verilator (`verilog.rs`, generic), with the builds they load memoised
//! once per process (`memo.rs`). For the FPU: test cases (`fpu_cases.rs`),
//! the stimulus and its timing rules (`fpu_stream.rs`), one driver for the
//! native and the Verilated model (`fpu_driver.rs`), the Verilog testbench
//! `tb/fpu_tb.v` for Icarus (`fpu_bench.rs`), the protocol monitor
//! (`fpu_monitor.rs`) and the scoreboard (`fpu_score.rs`, against
//! SoftFloat: cargo feature `softfloat`). For the accelerator: stimulus
//! (`rti_cases.rs`), the request driver (`rti_requests.rs`), the cycle-trace
//! driver, output monitor and native invariant monitor on the native and the
//! Verilated model (`rti_driver.rs`; testbench `tb/rti_tb.v` for Icarus) and
//! the stimulus planner and scoreboard (`rti_plan.rs`), a configuration's
//! own protocol back to back on any DUT (`rti_stream.rs`). The board as a DUT:
//! the host's side of its UART link (`host/`) and the simulated serial line
//! (`uart_line.rs`). The one VCD reader (`vcd_read.rs`).
pub mod axis;
pub mod backend;
pub mod backends;
pub mod dut;
pub mod fpu_bench;
pub mod fpu_cases;
pub mod fpu_driver;
pub mod fpu_monitor;
#[cfg(feature = "softfloat")]
pub mod fpu_score;
pub mod fpu_stream;
pub mod gtkw;
pub mod memo;
pub mod microcode_model;
pub mod host;
pub mod native;
pub mod netlist;
pub mod rti_cases;
pub mod rti_driver;
pub mod rti_plan;
pub mod rti_requests;
pub mod rti_stream;
pub mod verilated;
pub mod uart_line;
pub mod verilog;
pub mod vcd_read;
