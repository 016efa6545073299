//! The engines that run the renderer's ray–triangle tests: the golden model,
//! the native cycle-accurate simulation (`sim`), the emitted Verilog
//! under Verilator (`verilator`), the board top under Verilator behind a
//! simulated serial line (`uart-sim`) and the board itself (`fpga`), behind
//! one trait.
//!
//! The renderer hands an engine whole *batches* of tests — every test of one
//! traversal round of one image tile — so an engine that has a fixed cost
//! per call (a Verilator subprocess) pays it once per batch, not per test.
//! An engine answers each request with what the accelerator's ports show
//! (`collision_o`, `data_o`), the exit of the algorithm and the latency in
//! cycles; the image only depends on `collision_o`/`data_o`, so engines that
//! agree bit for bit give byte-identical images.

pub use crate::golden::model::Exit;
use crate::golden::{cycle, model};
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
                Outcome {
                    collision: r.collision(),
                    data_o: r.data_o,
                    exit: r.exit,
                    cycles: cycle::latency(r.exit),
                }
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
    /// The board top (UART bridge and accelerator) under Verilator, driven by the host driver through a simulated serial line, bit by bit
    UartSim,
    /// The board itself, over a serial port (--port)
    Fpga,
}

/// Where the board engines (`uart-sim`, `fpga`) find their board.
#[derive(Clone, Debug)]
pub struct BoardOptions {
    /// The serial port of the board (`fpga`).
    pub port: Option<String>,
    /// The link's baud rate (`fpga`: the port's; `uart-sim`: the simulated
    /// board's clocks per bit are 12 MHz ÷ baud).
    pub baud: u32,
}

impl Default for BoardOptions {
    fn default() -> Self {
        BoardOptions { port: None, baud: crate::rtl::board::DEFAULT_BAUD }
    }
}

/// The baud rate of the `uart-sim` engine when none is given: 1 Mbaud,
/// 12 clocks per bit at 12 MHz (a rate the FT2232H makes), so that a
/// simulated render is quick.
pub const UART_SIM_BAUD: u32 = 1_000_000;

/// The exit a simulating engine's answer corresponds to: a hit, or the miss
/// whose latency the cycle model gives (the four miss exits have distinct
/// latencies). An answer that matches no exit is an error.
pub fn exit_of(collision: bool, latency: u32) -> Result<Exit> {
    let exit = if collision {
        Some(Exit::Hit)
    } else {
        [Exit::Parallel, Exit::U, Exit::V, Exit::T].into_iter().find(|&e| cycle::latency(e) == latency)
    };
    match exit {
        Some(e) if cycle::latency(e) == latency => Ok(e),
        _ => anyhow::bail!(
            "the accelerator answered collision {} after {latency} cycles, which matches no exit of the \
             cycle model {:?}",
            collision as u8,
            cycle::LATENCY
        ),
    }
}

fn outcomes(responses: Vec<crate::sim::rti_requests::Response>) -> Result<Vec<Outcome>> {
    responses
        .into_iter()
        .map(|r| {
            Ok(Outcome { collision: r.collision, data_o: r.data, exit: exit_of(r.collision, r.latency)?, cycles: r.latency })
        })
        .collect()
}

/// The native cycle-accurate simulation of the accelerator: every request
/// through the serial protocol of a Rust-HDL model (one model per engine,
/// so one per worker thread).
#[derive(Clone, Copy, Debug, Default)]
pub struct Sim;

impl Engine for Sim {
    fn run(&mut self, requests: &[Request]) -> Result<Vec<Outcome>> {
        outcomes(crate::sim::rti_requests::run_native(requests, None)?)
    }
}

impl EngineFactory for Sim {
    fn name(&self) -> &'static str {
        "sim"
    }
    fn make(&self) -> Result<Box<dyn Engine>> {
        Ok(Box::new(Sim))
    }
    fn max_parallel(&self) -> Option<usize> {
        None
    }
}

/// The emitted Verilog under Verilator: each batch is one run of the request
/// testbench (`sim/tb/rti_req_tb.v`), built once and cached under target/.
pub struct Verilator {
    bench: crate::sim::verilog::Compiled,
}

struct VerilatorRun {
    bench: crate::sim::verilog::Compiled,
    dir: std::path::PathBuf,
}

impl Verilator {
    pub fn new() -> Result<Self> {
        Ok(Verilator { bench: crate::sim::rti_requests::build(crate::sim::verilog::Simulator::Verilator, false)? })
    }
}

impl Engine for VerilatorRun {
    fn run(&mut self, requests: &[Request]) -> Result<Vec<Outcome>> {
        outcomes(crate::sim::rti_requests::run_compiled(&self.bench, requests, &self.dir, None)?)
    }
}

impl EngineFactory for Verilator {
    fn name(&self) -> &'static str {
        "verilator"
    }
    fn make(&self) -> Result<Box<dyn Engine>> {
        static NEXT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
        let n = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let dir = crate::sim::verilog::target_dir()
            .join("raytri")
            .join(format!("render-verilator-{}-{n}", std::process::id()));
        Ok(Box::new(VerilatorRun { bench: self.bench.clone(), dir }))
    }
    fn max_parallel(&self) -> Option<usize> {
        None
    }
}

/// Answers from the board (or its simulation) as outcomes: the exit from
/// the latency the bridge measured.
fn board_outcomes(answers: Vec<crate::host::driver::Answer>) -> Result<Vec<Outcome>> {
    answers
        .into_iter()
        .map(|a| Ok(Outcome { collision: a.collision, data_o: a.data, exit: exit_of(a.collision, a.latency)?, cycles: a.latency }))
        .collect()
}

type SimBoard = crate::host::driver::Driver<crate::host::line::SimLine<crate::sim::uart_line::Verilog>>;

/// The board top under Verilator behind a simulated serial line: every
/// request is a UART frame, bit by bit, at the simulated baud, through the
/// same host driver as the `fpga` engine (one simulated board per engine).
pub struct UartSim {
    link: crate::rtl::board::LinkConfig,
    bench: crate::sim::verilog::Bench,
}

impl UartSim {
    pub fn new(baud: u32) -> Result<Self> {
        use crate::rtl::board::{LinkConfig, BOARD_CLOCK_HZ};
        let link = LinkConfig::for_baud(BOARD_CLOCK_HZ, baud)?;
        let bench = crate::sim::uart_line::board_bench(&link, false);
        // Build once now (cached), so that a missing tool fails here.
        crate::sim::verilog::build(crate::sim::verilog::Simulator::Verilator, &bench)?;
        Ok(UartSim { link, bench })
    }

    /// A simulated board with its driver (no slack: the simulated line has no USB).
    pub fn board(&self) -> Result<SimBoard> {
        static NEXT: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);
        let n = NEXT.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let dir = crate::sim::verilog::target_dir().join("raytri").join("uart-sim");
        let _ = n;
        let v = crate::sim::uart_line::Verilog::start(crate::sim::verilog::Simulator::Verilator, &self.bench, &dir, None)?;
        let line = crate::host::line::SimLine::new(v, self.link, crate::rtl::board::BOARD_CLOCK_HZ);
        Ok(crate::host::driver::Driver::new(line, std::time::Duration::ZERO))
    }
}

struct UartSimRun(SimBoard);

impl Engine for UartSimRun {
    fn run(&mut self, requests: &[Request]) -> Result<Vec<Outcome>> {
        board_outcomes(self.0.run(requests)?)
    }
}

impl EngineFactory for UartSim {
    fn name(&self) -> &'static str {
        "uart-sim"
    }
    fn make(&self) -> Result<Box<dyn Engine>> {
        Ok(Box::new(UartSimRun(self.board()?)))
    }
    fn max_parallel(&self) -> Option<usize> {
        None
    }
}

type PortBoard = crate::host::driver::Driver<crate::host::line::PortLine>;

/// The board over a serial port; one port, so one engine at a time, all
/// sharing the open port.
pub struct Fpga {
    board: std::sync::Arc<std::sync::Mutex<PortBoard>>,
}

/// Time added to the link's own when waiting for the board's reply: the
/// FT2232H's USB latency timer (16 ms by default on Linux) and scheduling.
pub const USB_SLACK: std::time::Duration = std::time::Duration::from_millis(100);

impl Fpga {
    /// Opens `port` at `baud` and resets the board (a break).
    pub fn open(port: &str, baud: u32) -> Result<Self> {
        let line = crate::host::line::PortLine::open(port, baud)?;
        let mut d = crate::host::driver::Driver::new(line, USB_SLACK);
        d.reset()?;
        Ok(Fpga { board: std::sync::Arc::new(std::sync::Mutex::new(d)) })
    }
}

struct FpgaRun(std::sync::Arc<std::sync::Mutex<PortBoard>>);

impl Engine for FpgaRun {
    fn run(&mut self, requests: &[Request]) -> Result<Vec<Outcome>> {
        let mut d = self.0.lock().map_err(|_| anyhow::anyhow!("the board's driver panicked"))?;
        board_outcomes(d.run(requests)?)
    }
}

impl EngineFactory for Fpga {
    fn name(&self) -> &'static str {
        "fpga"
    }
    fn make(&self) -> Result<Box<dyn Engine>> {
        Ok(Box::new(FpgaRun(self.board.clone())))
    }
    fn max_parallel(&self) -> Option<usize> {
        Some(1)
    }
}

/// The factory for an engine kind, or an error saying why it is not available.
pub fn factory(kind: EngineKind) -> Result<Box<dyn EngineFactory>> {
    factory_with(kind, &BoardOptions::default())
}

/// [`factory`] with the board engines' options.
pub fn factory_with(kind: EngineKind, board: &BoardOptions) -> Result<Box<dyn EngineFactory>> {
    match kind {
        EngineKind::Golden => Ok(Box::new(Golden)),
        EngineKind::Sim => Ok(Box::new(Sim)),
        EngineKind::Verilator => Ok(Box::new(Verilator::new()?)),
        EngineKind::UartSim => Ok(Box::new(UartSim::new(board.baud)?)),
        EngineKind::Fpga => match &board.port {
            Some(p) => Ok(Box::new(Fpga::open(p, board.baud)?)),
            None => anyhow::bail!("the fpga engine needs the board's serial port: --port /dev/ttyUSB1"),
        },
    }
}
