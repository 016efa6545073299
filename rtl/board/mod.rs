//! The board: the accelerator behind a UART bridge on the Lattice
//! iCE40-HX8K Breakout Board (`board_top.rs`), with the blocks it is built
//! from — a UART receiver (`uart_rx.rs`) and transmitter (`uart_tx.rs`), the
//! bridge from UART frames to the serial protocol of SPEC §3 (`bridge.rs`,
//! whose header defines the framing) — and a loopback fixture
//! (`uart_loopback.rs`) that puts the UART alone behind the board's pins
//! for its cross-simulation.
//!
//! Every block here is parameterised by a [`LinkConfig`]: the clocks per
//! UART bit, the inter-byte time-out and the break length. The board runs
//! on the breakout's 12 MHz oscillator directly (no PLL: the accelerator
//! closes timing far above 12 MHz), so the simulation of the board top is
//! the board's own circuit, clock included.
pub mod board_top;
pub mod bridge;
pub mod uart_loopback;
pub mod uart_rx;
pub mod uart_tx;

pub use board_top::BoardTop;
pub use bridge::Bridge;
pub use uart_loopback::UartLoopback;
pub use uart_rx::UartRx;
pub use uart_tx::UartTx;

use anyhow::{bail, Result};
use crate::prelude::*;

/// The breakout's oscillator (12 MHz, pin J3), the board top's clock.
pub const BOARD_CLOCK_HZ: u32 = 12_000_000;
/// The default baud rate of the board's link.
pub const DEFAULT_BAUD: u32 = 115_200;
/// Fewest clocks per bit the bridge supports: a byte (10 bits) must take
/// longer than the accelerator's slowest answer plus the bridge's own
/// cycles, so that a byte arriving while the bridge waits for `done_o` is
/// taken before the next one completes (the UART receiver holds one byte).
pub const MIN_CLOCKS_PER_BIT: u32 = 10;
/// Largest baud-rate error accepted: the receiver samples mid-bit, so a
/// frame of 10 bits tolerates about 5 %; half of it is left to the host.
pub const MAX_BAUD_ERROR: f64 = 0.02;

/// The link's timing, in clock cycles of the board top.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct LinkConfig {
    /// Clock cycles per UART bit (clock ÷ baud).
    pub clocks_per_bit: u32,
    /// Cycles without a byte, mid-frame, after which the bridge aborts the
    /// frame with a time-out error reply.
    pub timeout_cycles: u32,
    /// Cycles of a continuously low RX line that make a break: it resets
    /// the bridge, the UARTs and the accelerator.
    pub break_cycles: u32,
}

/// The inter-byte time-out, in bit times.
pub const TIMEOUT_BITS: u32 = 256;
/// The break length, in bit times (more than three characters of zeros).
pub const BREAK_BITS: u32 = 32;

impl LinkConfig {
    /// The timing for `clocks_per_bit` clocks per bit.
    pub fn new(clocks_per_bit: u32) -> Self {
        assert!(
            clocks_per_bit >= MIN_CLOCKS_PER_BIT && clocks_per_bit < (1 << 16),
            "clocks per bit {clocks_per_bit} not in {MIN_CLOCKS_PER_BIT}..65536"
        );
        LinkConfig {
            clocks_per_bit,
            timeout_cycles: clocks_per_bit * TIMEOUT_BITS,
            break_cycles: clocks_per_bit * BREAK_BITS,
        }
    }

    /// The timing for `baud` on a `clock_hz` clock, or an error if the
    /// nearest whole number of clocks per bit misses `baud` by more than
    /// [`MAX_BAUD_ERROR`] or is below [`MIN_CLOCKS_PER_BIT`].
    pub fn for_baud(clock_hz: u32, baud: u32) -> Result<Self> {
        if baud == 0 {
            bail!("baud rate 0");
        }
        let cpb = ((clock_hz as f64) / (baud as f64)).round() as u32;
        if cpb < MIN_CLOCKS_PER_BIT {
            bail!(
                "{baud} baud is too fast for a {} MHz clock: {cpb} clocks per bit, the bridge needs at least \
                 {MIN_CLOCKS_PER_BIT} (at most {} baud)",
                clock_hz as f64 / 1e6,
                clock_hz / MIN_CLOCKS_PER_BIT
            );
        }
        if cpb >= 1 << 16 {
            bail!("{baud} baud is too slow: {cpb} clocks per bit (at most 65535)");
        }
        let actual = clock_hz as f64 / cpb as f64;
        let err = (actual - baud as f64).abs() / baud as f64;
        if err > MAX_BAUD_ERROR {
            bail!(
                "{baud} baud cannot be made from {} MHz: {cpb} clocks per bit give {actual:.0} baud, {:.1} % off \
                 (at most {:.0} %)",
                clock_hz as f64 / 1e6,
                err * 100.0,
                MAX_BAUD_ERROR * 100.0
            );
        }
        Ok(Self::new(cpb))
    }

    /// The baud rate this timing gives on a `clock_hz` clock.
    pub fn baud(&self, clock_hz: u32) -> f64 {
        clock_hz as f64 / self.clocks_per_bit as f64
    }
}

/// The board top's Verilog (module [`board_top::MODULE`], self-contained:
/// the accelerator and every other block inside, prefixed with its name),
/// with a header comment.
pub fn board_verilog(link: &LinkConfig) -> String {
    let mut b = BoardTop::new(link);
    b.connect_all();
    let v = crate::emit::emit(&b, board_top::MODULE);
    format!(
        "// {} - ray_triangle_intersection behind a UART bridge, for the iCE40-HX8K\n\
// Breakout Board (rtl/board/board_top.rs; framing: rtl/board/bridge.rs).\n\
// Ports: clk (12 MHz), uart_rx, uart_tx, leds[7:0]. Link: {} clocks per bit\n\
// ({:.0} baud at 12 MHz), 8N1; time-out {} cycles; break {} cycles.\n\
// Generated by raytri from the Rust-HDL sources in rtl/. Do not edit.\n\n{v}",
        board_top::MODULE,
        link.clocks_per_bit,
        link.baud(BOARD_CLOCK_HZ),
        link.timeout_cycles,
        link.break_cycles
    )
}

/// The Verilog module name of the loopback fixture.
pub const LOOPBACK_MODULE: &str = "uart_loopback";

/// The UART loopback fixture's Verilog (module [`LOOPBACK_MODULE`]).
pub fn loopback_verilog(clocks_per_bit: u32) -> String {
    let mut b = UartLoopback::new(clocks_per_bit);
    b.connect_all();
    format!(
        "// {LOOPBACK_MODULE} - UART receiver and transmitter, {clocks_per_bit} clocks per bit, echoing\n\
// every byte (rtl/board/uart_loopback.rs). Generated by raytri. Do not edit.\n\n{}",
        crate::emit::emit(&b, LOOPBACK_MODULE)
    )
}
