//! The back ends of the accelerator (and of the FPU): which model or
//! simulator runs a design, by name. A plain enum, so the drivers
//! (`fpu_driver.rs`, `rti_driver.rs`) and the command line name a back end
//! without depending on the DUT interface that opens one (`dut.rs`:
//! `Backend::open`).
use super::verilog::{self, Simulator};
use anyhow::Result;

/// The back ends of the accelerator.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Backend {
    /// The golden model (golden/), latencies from the cycle model
    Golden,
    /// The Rust-HDL model, simulated natively (alias `sim`)
    Native,
    /// The emitted Verilog under Icarus Verilog (file-based testbenches)
    Icarus,
    /// The emitted Verilog, Verilated and driven in process
    Verilator,
    /// The gate-level netlist synthesized onto synth/cells.lib, under Icarus
    Netlist,
}

impl Backend {
    /// Every back end, the golden model first.
    pub const ALL: [Backend; 5] = [Backend::Golden, Backend::Native, Backend::Icarus, Backend::Verilator, Backend::Netlist];
    /// The back ends that simulate clock cycles.
    pub const SIMULATORS: [Backend; 4] = [Backend::Native, Backend::Icarus, Backend::Verilator, Backend::Netlist];

    /// The name the command line uses.
    pub fn name(self) -> &'static str {
        match self {
            Backend::Golden => "golden",
            Backend::Native => "native",
            Backend::Icarus => "icarus",
            Backend::Verilator => "verilator",
            Backend::Netlist => "netlist",
        }
    }

    /// Other names the command line accepts for it (`sim` is `native`).
    pub fn aliases(self) -> &'static [&'static str] {
        match self {
            Backend::Native => &["sim"],
            _ => &[],
        }
    }

    /// The back end called `name` (as [`Backend::name`] or one of its
    /// [`Backend::aliases`], in any case, surrounding blanks ignored).
    pub fn parse(name: &str) -> Result<Backend> {
        let n = name.trim();
        Backend::ALL
            .into_iter()
            .find(|b| b.name().eq_ignore_ascii_case(n) || b.aliases().iter().any(|a| a.eq_ignore_ascii_case(n)))
            .ok_or_else(|| {
                let all: Vec<&str> = Backend::ALL.iter().map(|b| b.name()).collect();
                anyhow::anyhow!("unknown back end `{name}`; the back ends are: {}", all.join(", "))
            })
    }

    /// What it is, in one line (the command line's help for its name).
    pub fn help(self) -> &'static str {
        match self {
            Backend::Golden => "The golden model (golden/), latencies from the cycle model",
            Backend::Native => "The Rust-HDL model, simulated natively",
            Backend::Icarus => "The emitted Verilog under Icarus Verilog (file-based testbenches)",
            Backend::Verilator => "The emitted Verilog, Verilated and driven in process",
            Backend::Netlist => "The gate-level netlist synthesized onto synth/cells.lib, under Icarus",
        }
    }

    /// What runs, in a few words (for tables).
    pub fn what(self) -> &'static str {
        match self {
            Backend::Golden => "golden model (golden/, binary32 in Rust), no cycles",
            Backend::Native => "Rust-HDL native simulation, serial protocol",
            Backend::Icarus => "emitted Verilog, Icarus `vvp`, request testbench (files)",
            Backend::Verilator => "emitted Verilog, Verilator `--cc -O3` in process, serial protocol",
            Backend::Netlist => "gate-level netlist (Yosys asic.ys, synth/cells.lib), Icarus `vvp`, request testbench (files)",
        }
    }

    /// Whether it simulates clock cycles (and measures latencies).
    pub fn simulates(self) -> bool {
        self != Backend::Golden
    }

    /// The Verilog simulator behind it, if any.
    pub fn simulator(self) -> Option<Simulator> {
        match self {
            Backend::Icarus => Some(Simulator::Icarus),
            Backend::Verilator => Some(Simulator::Verilator),
            // Icarus runs a netlist there, not the emitted Verilog.
            Backend::Netlist => None,
            _ => None,
        }
    }

    /// Error (naming the install command) if a tool it needs is missing.
    pub fn available(self) -> Result<()> {
        match self.simulator() {
            Some(s) => verilog::require(s),
            // Yosys synthesizes the netlist, Icarus simulates it.
            None if self == Backend::Netlist => {
                raytri_tools::require("yosys").map_err(|e| e.context("the netlist cannot be synthesized"))?;
                verilog::require(Simulator::Icarus)
            }
            None => Ok(()),
        }
    }
}

impl std::str::FromStr for Backend {
    type Err = anyhow::Error;
    fn from_str(s: &str) -> Result<Backend> {
        Backend::parse(s)
    }
}

impl std::fmt::Display for Backend {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_names_aliases_and_case() {
        for b in Backend::ALL {
            assert_eq!(Backend::parse(b.name()).unwrap(), b);
            assert_eq!(b.name().to_uppercase().parse::<Backend>().unwrap(), b);
        }
        assert_eq!(Backend::parse(" sim ").unwrap(), Backend::Native);
        assert_eq!(Backend::parse("SIM").unwrap(), Backend::Native);
        let e = Backend::parse("spice").unwrap_err().to_string();
        assert_eq!(e, "unknown back end `spice`; the back ends are: golden, native, icarus, verilator, netlist");
    }
}
