//! The board as a back end of the accelerator ([`Dut`]): `uart-sim` (the
//! board top under Verilator behind a simulated serial line, every request a
//! UART frame, bit by bit, at the simulated baud) and `fpga` (the board over
//! a serial port). Both go through the same host driver ([`super::driver`]).
use super::driver::{Answer, Driver};
use super::line::{PortLine, SimLine};
use raytri_rtl::board::{Board, LinkConfig, BOARD_CLOCK_HZ};
use crate::dut::{Dut, OpenDut, Request, Response};
use crate::verilog::{self, Bench, Simulator};
use anyhow::Result;
use std::sync::{Arc, Mutex};
use std::time::Duration;

/// The baud rate of the `uart-sim` engine when none is given: 1 Mbaud,
/// 12 clocks per bit at 12 MHz (a rate the FT2232H makes), so that a
/// simulated render is quick.
pub const UART_SIM_BAUD: u32 = 1_000_000;

/// Time added to the link's own when waiting for the board's reply: the
/// FT2232H's USB latency timer (16 ms by default on Linux) and scheduling.
pub const USB_SLACK: Duration = Duration::from_millis(100);

/// The board's answers as the accelerator's responses (the latency is the
/// one the bridge measured).
fn responses(answers: Vec<Answer>) -> Vec<Response> {
    answers.into_iter().map(|a| Response { collision: a.collision, data: a.data, latency: a.latency }).collect()
}

type SimBoard = Driver<SimLine<crate::uart_line::Verilog>>;

/// Opens simulated boards: the board top under Verilator behind a simulated
/// serial line (one simulated board per DUT).
pub struct UartSim {
    link: LinkConfig,
    clock_hz: u32,
    bench: Bench,
}

impl UartSim {
    /// The HX8K Breakout's board top at `baud`.
    pub fn new(baud: u32) -> Result<Self> {
        Self::for_board(Board::Hx8kBreakout, BOARD_CLOCK_HZ, baud)
    }

    /// `board`'s board top at `clock_hz` (on a board with a PLL, the clock
    /// the PLL makes: the PLL is modelled as that clock) and `baud`.
    pub fn for_board(board: Board, clock_hz: u32, baud: u32) -> Result<Self> {
        let link = LinkConfig::for_baud(clock_hz, baud)?;
        let bench = crate::uart_line::board_bench_for(board, clock_hz, &link, false);
        // Build once now (cached), so that a missing tool fails here.
        verilog::build(Simulator::Verilator, &bench)?;
        Ok(UartSim { link, clock_hz, bench })
    }

    /// A simulated board with its driver (no slack: the simulated line has no USB).
    pub fn board(&self) -> Result<SimBoard> {
        let dir = verilog::target_dir().join("raytri").join("uart-sim");
        let v = crate::uart_line::Verilog::start(Simulator::Verilator, &self.bench, &dir, None)?;
        let line = SimLine::new(v, self.link, self.clock_hz);
        Ok(Driver::new(line, Duration::ZERO))
    }
}

struct UartSimDut(SimBoard);

impl Dut for UartSimDut {
    fn name(&self) -> String {
        "uart-sim".into()
    }
    fn run(&mut self, reqs: &[Request]) -> Result<Vec<Response>> {
        Ok(responses(self.0.run(reqs)?))
    }
}

impl OpenDut for UartSim {
    fn name(&self) -> String {
        "uart-sim".into()
    }
    fn what(&self) -> String {
        format!("board top under Verilator, simulated UART at {:.0} baud", self.link.baud(self.clock_hz))
    }
    fn available(&self) -> Result<()> {
        verilog::require(Simulator::Verilator)
    }
    fn open(&self) -> Result<Box<dyn Dut>> {
        Ok(Box::new(UartSimDut(self.board()?)))
    }
}

type PortBoard = Driver<PortLine>;

/// The board over a serial port; one port, so every DUT opened shares it
/// (one batch at a time).
pub struct Fpga {
    board: Arc<Mutex<PortBoard>>,
}

impl Fpga {
    /// Opens `port` at `baud` and resets the board (a break).
    pub fn open(port: &str, baud: u32) -> Result<Self> {
        let line = PortLine::open(port, baud)?;
        let mut d = Driver::new(line, USB_SLACK);
        d.reset()?;
        Ok(Fpga { board: Arc::new(Mutex::new(d)) })
    }
}

struct FpgaDut(Arc<Mutex<PortBoard>>);

impl Dut for FpgaDut {
    fn name(&self) -> String {
        "fpga".into()
    }
    fn run(&mut self, reqs: &[Request]) -> Result<Vec<Response>> {
        let mut d = self.0.lock().map_err(|_| anyhow::anyhow!("the board's driver panicked"))?;
        Ok(responses(d.run(reqs)?))
    }
}

impl OpenDut for Fpga {
    fn name(&self) -> String {
        "fpga".into()
    }
    fn what(&self) -> String {
        "the board over its serial port".into()
    }
    fn open(&self) -> Result<Box<dyn Dut>> {
        Ok(Box::new(FpgaDut(self.board.clone())))
    }
}
