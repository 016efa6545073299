//! One interface to every back end of the accelerator: [`Dut`], opened from
//! a [`Backend`] (or anything else that implements [`OpenDut`]).
//!
//! - Transactions: [`Dut::run`] sends requests ([`Request`], the 15 words)
//!   back to back over the serial protocol and answers each with a
//!   [`Response`] (`collision_o`, `data_o`, the latency it measured). The
//!   golden model answers from `golden/`, its latencies from the cycle
//!   model.
//! - Cycle-level stimulus: [`Dut::play`] plays a [`Trace`] (inputs cycle by
//!   cycle) and returns the [`Log`] of the outputs, which the scoreboard
//!   (`rti_plan::score`) checks; the native model adds the violations of
//!   its internal invariants. Only simulators have cycles.
//!
//! The back ends ([`Backend`], named in `backend.rs`, opened in `backends.rs`):
//!
//! | [`Backend`] | runs | how |
//! |---|---|---|
//! | `golden` | `golden/` | a function call per request |
//! | `native` | the Rust-HDL model | `sim/native.rs`, in process |
//! | `icarus` | the emitted Verilog under Icarus | the testbenches `tb/rti_req_tb.v` and `tb/rti_tb.v`, request/stimulus and response/log files |
//! | `verilator` | the emitted Verilog under Verilator | Verilated in process (`sim/verilated/`), driven cycle by cycle from Rust |
//! | `netlist` | the gate-level netlist (`synth/asic.ys` on `synth/cells.lib`) under Icarus | `sim/netlist/`: the testbenches of `icarus` around the synthesized netlist; no internal invariants (a netlist has no named state) |
//!
//! The native model and Verilator are driven by the same Rust drivers
//! (`rti_requests::drive`, `rti_driver::play`) through [`rti_driver::Ports`].
use super::rti_driver::{Log, Trace, Violation};
use super::verilog;
pub use super::backend::Backend;
use raytri_spec::config::Config;
use raytri_golden::cycle;
pub use raytri_spec::{Request, Response};
use anyhow::{bail, Result};
use std::path::{Path, PathBuf};

/// How to open a DUT.
#[derive(Clone, Debug, Default)]
pub struct Options {
    /// Write a VCD of every run to this file (the last run's stays).
    pub vcd: Option<PathBuf>,
    /// Build into a fresh cache entry, removed when the DUT is dropped
    /// (to time a cold build), instead of the cached build.
    pub cold: bool,
    /// The accelerator's configuration: native builds it, Icarus and
    /// Verilator compile its emitted Verilog, golden answers with its cycle
    /// model's latencies.
    pub config: Config,
}

/// The accelerator (or a model of it).
pub trait Dut: Send {
    /// The back end's name.
    fn name(&self) -> String;
    /// One response per request, the requests sent back to back over the
    /// serial protocol from a reset (SPEC §3).
    fn run(&mut self, reqs: &[Request]) -> Result<Vec<Response>>;
    /// Plays `trace` from power-on and logs the outputs.
    fn play(&mut self, trace: &Trace) -> Result<Played> {
        let _ = trace;
        bail!("{} has no clock cycles: it cannot play a cycle trace", self.name())
    }
    /// The cache directory of its build, if it built one.
    fn build_dir(&self) -> Option<PathBuf> {
        None
    }
}

/// What [`Dut::play`] saw.
#[derive(Clone, Debug, Default)]
pub struct Played {
    pub log: Log,
    /// Violations of the design's internal invariants (native model only:
    /// the others show their ports alone).
    pub violations: Vec<Violation>,
}

/// Something that opens DUTs: a [`Backend`] ([`Backend::opener`],
/// [`WithOptions`]), or a test's own model. The
/// renderer opens one per image tile in flight, `raytri bench` one per
/// engine.
pub trait OpenDut: Sync {
    /// Name, as the command line spells it.
    fn name(&self) -> String;
    /// What runs, for tables.
    fn what(&self) -> String {
        self.name()
    }
    /// Whether it simulates clock cycles (its latencies are measured).
    fn simulates(&self) -> bool {
        true
    }
    /// Error if it cannot run here (a missing tool).
    fn available(&self) -> Result<()> {
        Ok(())
    }
    /// A new DUT (building what it needs: this call is the build time).
    fn open(&self) -> Result<Box<dyn Dut>>;
}

/// A back end with options (e.g. a cold build).
#[derive(Clone, Debug)]
pub struct WithOptions(pub Backend, pub Options);

impl OpenDut for WithOptions {
    fn name(&self) -> String {
        self.0.name().into()
    }
    fn what(&self) -> String {
        self.0.what().into()
    }
    fn simulates(&self) -> bool {
        self.0.simulates()
    }
    fn available(&self) -> Result<()> {
        self.0.available()
    }
    fn open(&self) -> Result<Box<dyn Dut>> {
        self.0.open_with(&self.1)
    }
}

/// The golden model's answer to each request; the latency is the cycle
/// model's for the request's exit (what a simulator must measure), in the
/// default configuration.
pub fn golden(reqs: &[Request]) -> Vec<Response> {
    golden_for(&raytri_spec::config::DEFAULT, reqs)
}

/// [`golden`] with the latencies of configuration `cfg`'s cycle model.
pub fn golden_for(cfg: &Config, reqs: &[Request]) -> Vec<Response> {
    cycle::expected_responses(reqs, &raytri_rtl::accel::latency_table(cfg))
}

/// A directory of this DUT's own under `target/raytri/` (concurrent DUTs
/// must not share files).
pub(crate) fn private_dir(what: &str) -> PathBuf {
    static NEXT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
    let n = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    verilog::target_dir().join("raytri").join(format!("{what}-{}-{n}", std::process::id()))
}

/// A fresh cache entry name for a cold build.
pub(crate) fn cold_name(name: &str) -> String {
    let nonce = std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_nanos());
    format!("{name}-cold-{}-{nonce}", std::process::id())
}

/// Whether `dir`'s build was made at or after `since` (a cold build) rather
/// than taken from the cache.
pub fn built_since(dir: &Path, since: std::time::SystemTime) -> bool {
    std::fs::metadata(dir.join("built.ok")).and_then(|m| m.modified()).is_ok_and(|m| m >= since)
}
