//! The board's link: its clock, the UART timing every block of the board is
//! built for ([`LinkConfig`]: clocks per bit, inter-byte time-out, break
//! length) and the bounds on the baud rate.
use anyhow::{bail, Result};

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
