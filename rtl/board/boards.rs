//! The boards the board top (`board_top.rs`) is built for ([`Board`]):
//! their oscillator, the clock the board top runs at, the Verilog module
//! names and the pin files.
//!
//! | board | FPGA | oscillator | board top's clock | host link |
//! |---|---|---|---|---|
//! | `hx8k-breakout` | iCE40-HX8K ct256 | 12 MHz | the oscillator, no PLL | FT2232H channel B |
//! | `ulx3s-25f`, `ulx3s-85f` | ECP5 LFE5U-25F / -85F CABGA381 | 25 MHz | an `EHXPLLL` (parameters from `ecppll`), [`ULX3S_CLOCK_HZ`] unless asked otherwise | FT231X |
//!
//! On the ULX3S the Rust-HDL board top is the module `raytri_ulx3s_core`
//! (the same blocks as the HX8K's `raytri_hx8k`, its link timing made for
//! the PLL's clock); `rtl/board/raytri_ulx3s.v` wires it to the pins and the
//! PLL (wiring only: the PLL is a vendor primitive, so a simulation of the
//! board top models it as the clock it makes).
use super::board_top::MODULE as HX8K_MODULE;
use super::link::BOARD_CLOCK_HZ;
use anyhow::{bail, Result};

/// The ULX3S's oscillator (pin G2, `clk_25mhz`).
pub const ULX3S_OSC_HZ: u32 = 25_000_000;
/// The clock the ULX3S's PLL makes for the board top unless another is
/// asked for: 40 MHz (25 × 8 / 5), below the routed Fmax of the board top on
/// both ECP5 parts with a margin for the seed (`raytri bitstream` checks
/// it on every build).
pub const ULX3S_CLOCK_HZ: u32 = 40_000_000;

/// A board `raytri bitstream --board NAME` builds for.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Board {
    /// Lattice iCE40-HX8K Breakout Board.
    #[default]
    Hx8kBreakout,
    /// Radiona ULX3S with an LFE5U-25F.
    Ulx3s25f,
    /// Radiona ULX3S with an LFE5U-85F.
    Ulx3s85f,
}

impl Board {
    pub const ALL: [Board; 3] = [Board::Hx8kBreakout, Board::Ulx3s25f, Board::Ulx3s85f];

    /// The name `--board` takes.
    pub fn name(self) -> &'static str {
        match self {
            Board::Hx8kBreakout => "hx8k-breakout",
            Board::Ulx3s25f => "ulx3s-25f",
            Board::Ulx3s85f => "ulx3s-85f",
        }
    }

    /// Every board's name, for `--board`'s list of values.
    pub fn names() -> [&'static str; 3] {
        Board::ALL.map(|b| b.name())
    }

    /// The board called `name`, or an error listing the boards.
    pub fn parse(name: &str) -> Result<Board> {
        match Board::ALL.into_iter().find(|b| b.name() == name) {
            Some(b) => Ok(b),
            None => bail!("unknown board `{name}`; the boards are: {}", Board::names().join(", ")),
        }
    }

    /// The board as a heading names it.
    pub fn title(self) -> &'static str {
        match self {
            Board::Hx8kBreakout => "Lattice iCE40-HX8K Breakout Board",
            Board::Ulx3s25f => "ULX3S (ECP5 LFE5U-25F)",
            Board::Ulx3s85f => "ULX3S (ECP5 LFE5U-85F)",
        }
    }

    /// The board's oscillator.
    pub fn oscillator_hz(self) -> u32 {
        match self {
            Board::Hx8kBreakout => BOARD_CLOCK_HZ,
            Board::Ulx3s25f | Board::Ulx3s85f => ULX3S_OSC_HZ,
        }
    }

    /// Whether a PLL makes the board top's clock from the oscillator.
    pub fn has_pll(self) -> bool {
        self != Board::Hx8kBreakout
    }

    /// The board top's clock unless another is asked for (a board with a
    /// PLL only).
    pub fn default_clock_hz(self) -> u32 {
        if self.has_pll() {
            ULX3S_CLOCK_HZ
        } else {
            self.oscillator_hz()
        }
    }

    /// The board top's clock for a request of `clock_hz` (`None`: the
    /// default), or an error for a board without a PLL asked for another
    /// clock than its oscillator's.
    pub fn clock_hz(self, clock_hz: Option<u32>) -> Result<u32> {
        match clock_hz {
            None => Ok(self.default_clock_hz()),
            Some(f) if self.has_pll() || f == self.oscillator_hz() => Ok(f),
            Some(f) => bail!(
                "the {} has no PLL here: its board top runs at the {} MHz oscillator, not {} MHz",
                self.title(),
                self.oscillator_hz() as f64 / 1e6,
                f as f64 / 1e6
            ),
        }
    }

    /// The module of the bitstream's top: the pins.
    pub fn top_module(self) -> &'static str {
        match self {
            Board::Hx8kBreakout => HX8K_MODULE,
            Board::Ulx3s25f | Board::Ulx3s85f => ULX3S_MODULE,
        }
    }

    /// The module of the Rust-HDL board top (`board_top.rs`): what a
    /// simulation of the board runs.
    pub fn core_module(self) -> &'static str {
        match self {
            Board::Hx8kBreakout => HX8K_MODULE,
            Board::Ulx3s25f | Board::Ulx3s85f => ULX3S_CORE_MODULE,
        }
    }
}

impl std::fmt::Display for Board {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

/// The ULX3S bitstream's top module (`rtl/board/raytri_ulx3s.v`).
pub const ULX3S_MODULE: &str = "raytri_ulx3s";
/// The Rust-HDL board top on the ULX3S.
pub const ULX3S_CORE_MODULE: &str = "raytri_ulx3s_core";
/// The module `ecppll` is asked to write (instantiated by `raytri_ulx3s.v`).
pub const ULX3S_PLL_MODULE: &str = "raytri_pll";
/// The ULX3S's top: the pins, the PLL and the board top.
pub const ULX3S_TOP_V: &str = include_str!("raytri_ulx3s.v");
/// The ULX3S's pins (from the board's `ulx3s_v20.lpf`).
pub const ULX3S_LPF: &str = include_str!("ulx3s.lpf");
/// The HX8K Breakout's pins.
pub const HX8K_PCF: &str = include_str!("hx8k-breakout.pcf");

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_board_parses_back_and_a_wrong_one_lists_them() {
        for b in Board::ALL {
            assert_eq!(Board::parse(b.name()).unwrap(), b);
        }
        let e = Board::parse("ulx3s-45f").unwrap_err().to_string();
        assert!(e.contains("unknown board `ulx3s-45f`") && e.contains("hx8k-breakout, ulx3s-25f, ulx3s-85f"), "{e}");
        assert_eq!(Board::Ulx3s85f.clock_hz(None).unwrap(), ULX3S_CLOCK_HZ);
        assert_eq!(Board::Ulx3s25f.clock_hz(Some(55_000_000)).unwrap(), 55_000_000);
        assert_eq!(Board::Hx8kBreakout.clock_hz(None).unwrap(), 12_000_000);
        let e = Board::Hx8kBreakout.clock_hz(Some(40_000_000)).unwrap_err().to_string();
        assert!(e.contains("no PLL") && e.contains("12 MHz") && e.contains("40 MHz"), "{e}");
    }

    /// The ULX3S top instantiates the modules these names give, and its
    /// constraint file places every port of it.
    #[test]
    fn the_ulx3s_top_names_its_modules_and_every_port_has_a_pin() {
        assert!(ULX3S_TOP_V.contains(&format!("module {ULX3S_MODULE}(")), "{ULX3S_TOP_V}");
        assert!(ULX3S_TOP_V.contains(&format!("{ULX3S_PLL_MODULE} pll(")));
        assert!(ULX3S_TOP_V.contains(&format!("{ULX3S_CORE_MODULE} core(")));
        for port in ["clk_25mhz", "ftdi_txd", "ftdi_rxd", "wifi_gpio0"] {
            assert!(ULX3S_LPF.contains(&format!("LOCATE COMP \"{port}\" SITE")), "{port}");
        }
        for i in 0..8 {
            assert!(ULX3S_LPF.contains(&format!("LOCATE COMP \"led[{i}]\" SITE")), "led[{i}]");
        }
        assert!(ULX3S_LPF.contains(&format!("FREQUENCY PORT \"clk_25mhz\" {} MHZ;", ULX3S_OSC_HZ / 1_000_000)));
    }
}
