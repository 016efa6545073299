//! The engines that run the renderer's ray–triangle tests: the golden model
//! now; the native cycle-accurate simulation (`sim`) and the emitted Verilog
//! under Verilator (`verilator`) plug in behind the same trait.
//!
//! The renderer hands an engine whole *batches* of tests — every test of one
//! traversal round of one image tile — so an engine that has a fixed cost
//! per call (a Verilator subprocess) pays it once per batch, not per test.
//! An engine answers each request with what the accelerator's ports show
//! (`collision_o`, `data_o`), the exit of the algorithm and the latency in
//! cycles; the image only depends on `collision_o`/`data_o`, so engines that
//! agree bit for bit give byte-identical images.

use crate::golden::{cycle, model};
pub use crate::golden::model::Exit;
use anyhow::Result;

/// One ray–triangle test request: the 15 input words in SPEC §3 load order.
pub type Request = [u32; 15];

/// The answer to one request.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Outcome {
    /// `collision_o`.
    pub collision: bool,
    /// `data_o`: `t` on a hit, `+Inf` (`0x7F800000`) on a miss.
    pub data_o: u32,
    /// Which line of SPEC §2 decided.
    pub exit: Exit,
    /// Latency in cycles, start strobe to `done_o` (SPEC §3): measured by a
    /// simulating engine, from the cycle model for the golden one.
    pub cycles: u32,
}

/// Runs batches of ray–triangle tests.
pub trait Engine: Send {
    /// One outcome per request, in order.
    fn run(&mut self, requests: &[Request]) -> Result<Vec<Outcome>>;
}

/// Makes engines: one per image tile in flight.
pub trait EngineFactory: Sync {
    /// The engine's name as the command line spells it.
    fn name(&self) -> &'static str;
    /// A new engine.
    fn make(&self) -> Result<Box<dyn Engine>>;
    /// How many engines may run at the same time (`None`: as many as there
    /// are worker threads).
    fn max_parallel(&self) -> Option<usize>;
}

/// The golden model (src/golden), latencies from the cycle model.
#[derive(Clone, Copy, Debug, Default)]
pub struct Golden;

impl Engine for Golden {
    fn run(&mut self, requests: &[Request]) -> Result<Vec<Outcome>> {
        Ok(requests
            .iter()
            .map(|w| {
                let r = model::intersect_words(w);
                Outcome { collision: r.collision(), data_o: r.data_o, exit: r.exit, cycles: cycle::latency(r.exit) }
            })
            .collect())
    }
}

impl EngineFactory for Golden {
    fn name(&self) -> &'static str {
        "golden"
    }
    fn make(&self) -> Result<Box<dyn Engine>> {
        Ok(Box::new(Golden))
    }
    fn max_parallel(&self) -> Option<usize> {
        None
    }
}

/// The engines the command line knows.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum EngineKind {
    /// The golden model (src/golden)
    Golden,
    /// The native cycle-accurate simulation of the accelerator
    Sim,
    /// The emitted Verilog under Verilator
    Verilator,
}

/// The factory for an engine kind, or an error saying why it is not available.
pub fn factory(kind: EngineKind) -> Result<Box<dyn EngineFactory>> {
    match kind {
        EngineKind::Golden => Ok(Box::new(Golden)),
        EngineKind::Sim => anyhow::bail!(
            "the `sim` engine (native cycle-accurate simulation) is not available yet: \
             the accelerator is not in this build; use --engine golden"
        ),
        EngineKind::Verilator => anyhow::bail!(
            "the `verilator` engine (emitted Verilog under Verilator) is not available yet: \
             the accelerator is not in this build; use --engine golden"
        ),
    }
}
