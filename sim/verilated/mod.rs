//! Verilator in process: a Verilog top, Verilated into a C++ model,
//! compiled into a shared library and driven from Rust cycle by cycle —
//! no testbench, no vector files, no per-cycle text.
//!
//! # API (generic: any top whose ports are at most 64 bits wide)
//!
//! ```no_run
//! use raytri_sim::{verilated, verilog::Bench};
//! # fn main() -> anyhow::Result<()> {
//! let bench = Bench {
//!     name: "board".into(),             // cache entry name
//!     top: "board_top".into(),          // the Verilog top module = the model
//!     sources: vec![("board_top.v".into(), String::from("module board_top(…); …"))],
//!     includes: vec![],                 // files the sources `include`
//!     verilator_config: vec![],         // lint waivers (`.vlt`), if any
//!     defines: vec![],
//!     trace: false,                     // true: VCD support (`trace_to`)
//! };
//! let lib = verilated::build(&bench)?;  // cached under target/sim-cache/verilated/
//! let mut m = lib.model();              // one model; as many as you like, one per thread
//! let clk = m.port("clk")?;             // a port by name (error if absent)
//! let rx = m.port("uart_rx")?;
//! let tx = m.port("uart_tx")?;
//! m.set(rx, 1);                         // inputs: the value, masked to the port's width
//! m.cycle(clk);                         // one clock cycle: falling edge + eval, rising edge + eval
//! let bit = m.get(tx);                  // outputs after the rising edge
//! m.eval();                             // or drive any edge yourself with set + eval
//! let mut now = [0u64; 1];              // the fast path: inputs, cycle, outputs in one call
//! m.step(clk, &[rx], &[0], &[tx], &mut now);
//! for p in lib.ports() { println!("{} {:?} {} bits", p.name, p.dir, p.width); }
//! # let _ = bit; Ok(()) }
//! ```
//!
//! - [`build`] Verilates `bench.top` (`verilator --cc -O3 --x-assign fast
//!   --x-initial fast`, `--trace` if `bench.trace`), generates the C shim
//!   below from the model's port list, compiles everything with `g++ -O3`
//!   into `libmodel.so` and loads it; the build is cached in
//!   `target/sim-cache/verilated/NAME-HASH/`, keyed by the sources, flags,
//!   Verilator's version and the shim's, and loaded once per process.
//! - [`Model`] is one instance (its own `VerilatedContext`): `Send`, so
//!   parallel threads each drive their own. `initial` blocks have run when
//!   [`Library::model`] returns.
//! - [`Model::cycle`] is the cycle rule of the harness' native driver
//!   (`sim/native.rs`): the inputs set before it are seen at the rising edge
//!   that ends the cycle; registered outputs then show the next cycle. It
//!   costs one eval instead of two where the Verilated code shows that the
//!   clock is used for its rising edge only (`one_eval_clocks`; listed in
//!   the build's `one_eval_clocks.txt`).
//! - [`ISOLATE_ASSIGNMENTS`]: a Verilator configuration to pass in
//!   `verilator_config` for Rust-HDL designs (twice as fast);
//!   [`emitted_config`] is it with the project's lint waivers.
//! - [`Model::trace_to`] (a `trace: true` build) writes a VCD; each
//!   [`Model::cycle`] then dumps both edges, 10 ns per cycle.
//!
//! The files: `model.rs` (a loaded library and its models), `shim.rs` (the
//! C++ shim, generated per model), `compile.rs` (Verilator, g++, the cache).
//!
//! The C ABI of the shim (all `extern "C"`, `h` a model handle):
//! `rtv_abi()`, `rtv_port_count()`, `rtv_port_name(i)`, `rtv_port_width(i)`,
//! `rtv_port_dir(i)` (0 in, 1 out, 2 inout), `rtv_new()`, `rtv_free(h)`,
//! `rtv_set(h, i, u64)`, `rtv_get(h, i) -> u64`, `rtv_eval(h)`,
//! `rtv_cycle(h, clk)`, `rtv_step(h, clk, n_in, in_ports, in_values,
//! n_out, out_ports, out_values)`, `rtv_trace_open(h, path) -> int`,
//! `rtv_trace_dump(h, time_ps)`, `rtv_trace_close(h)`.
mod compile;
mod model;
mod shim;

pub use compile::{build, emitted_config, ISOLATE_ASSIGNMENTS, VERILATOR_FLAGS};
pub use model::{Dir, Library, Model, Port, PortId};
