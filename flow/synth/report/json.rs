//! `report.json`: the schema its writer ([`super::Report::to_json`]) and its
//! readers (`raytri throughput`, `raytri report`, `raytri explore`) share.
//! A field that changes name or type is a compile error on both sides, or
//! a clear error when an old file is read ([`Report::read`]).
use anyhow::{Context, Result};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::path::Path;

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Report {
    pub invocation: String,
    /// The generator's configuration synthesized: its name, and for a
    /// configuration file its path and hash (`Config::label`).
    pub configuration: String,
    pub tools: Vec<crate::synth::tool::Tool>,
    pub cell_areas_nand2: BTreeMap<String, f64>,
    pub bars: Vec<crate::synth::target::Bar>,
    pub passed: bool,
    pub designs: Vec<Design>,
    pub commands: Vec<crate::synth::exec::CommandRun>,
}

impl Report {
    /// Reads `path`, a `report.json` of `raytri synth`.
    pub fn read(path: &Path) -> Result<Report> {
        let text = std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
        serde_json::from_str(&text).with_context(|| {
            format!(
                "{} is not the report.json of this version of `raytri synth` (remake it with `raytri synth --out DIR`)",
                path.display()
            )
        })
    }

    /// The design called `name`.
    pub fn design(&self, name: &str) -> Option<&Design> {
        self.designs.iter().find(|d| d.name == name)
    }
}



#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Design {
    pub name: String,
    pub verilog_fnv1a64: String,
    pub generic: Generic,
    pub asic: Asic,
    pub blocks: Vec<Block>,
    /// The iCE40 HX8K figures (`--target ice40-hx8k`, the default).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ice40: Option<Fpga>,
    /// The ECP5 figures (`--target ecp5-25f|ecp5-85f`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub ecp5: Option<Fpga>,
}

impl Design {
    /// The FPGA figures, of whichever target the run had.
    pub fn fpga(&self) -> Option<&Fpga> {
        self.ice40.as_ref().or(self.ecp5.as_ref())
    }
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Generic {
    pub cells_by_type: BTreeMap<String, u64>,
    pub cells: u64,
    pub latches: u64,
    pub latch_messages: u64,
    pub check_assert_clean: bool,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Asic {
    pub library: String,
    pub cells_by_type: BTreeMap<String, u64>,
    pub nand2_equivalents: f64,
    pub nand2_equivalents_flip_flops: f64,
    pub cmos_transistors: u64,
    pub cmos_transistors_exact: bool,
    pub cmos_nand2_equivalents: f64,
    pub hierarchical_nand2_equivalents: f64,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Block {
    pub path: String,
    pub module: String,
    pub depth: usize,
    pub logic: f64,
    pub registers: f64,
    pub flip_flops: u64,
    pub total: f64,
}

/// One FPGA target's figures. The fields that only an ECP5 report has are
/// absent from an iCE40 one (whose JSON stays as it was).
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Fpga {
    /// `--target`'s name (ECP5; an iCE40 report is `ice40-hx8k`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub target: Option<String>,
    pub device: String,
    pub package: String,
    pub yosys_cells_by_type: BTreeMap<String, u64>,
    pub port_bits: u64,
    /// LUT4s, flip-flops, DSP blocks, block RAMs, carry cells, distributed
    /// RAMs: Yosys' count and nextpnr's (median run).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub resources: Option<Vec<Resource>>,
    /// Every product of the design and its DSP blocks.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub products: Option<Vec<Product>>,
    /// DSP blocks whose source is no product's line.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub dsp_blocks_unattributed: Option<u64>,
    pub freq_constraint_mhz: f64,
    pub fmax_median_mhz: Option<f64>,
    pub median_seed: Option<u64>,
    pub runs: Vec<Run>,
}

impl Fpga {
    /// The target these figures are of.
    pub fn target(&self) -> Result<crate::synth::target::Target> {
        crate::synth::target::Target::parse(self.target.as_deref().unwrap_or(crate::synth::target::Target::Ice40Hx8k.name()))
    }
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Resource {
    pub what: String,
    pub yosys_cell: String,
    pub yosys: u64,
    pub nextpnr_cell: Option<String>,
    pub used: Option<u64>,
    pub available: Option<u64>,
}

impl Resource {
    /// nextpnr's `used{sep}available`, or Yosys' count where nextpnr has
    /// no figure (not run, or no cell of its own).
    pub fn figure(&self, sep: &str) -> String {
        match (self.used, self.available) {
            (Some(u), Some(a)) => format!("{u}{sep}{a}"),
            _ => format!("{} (Yosys)", self.yosys),
        }
    }
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Product {
    pub instance: String,
    pub line: String,
    pub verilog: String,
    pub dsp_blocks: u64,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Run {
    pub seed: u64,
    pub clock: String,
    pub fmax_mhz: f64,
    pub utilization: BTreeMap<String, Used>,
    pub critical_path: CriticalPath,
    /// Register groups slower than the `--freq` constraint, slowest first.
    pub over_constraint: Vec<Endpoint>,
    pub log: String,
}

/// A register group and its worst register-to-register arrival time.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Endpoint {
    pub endpoint: String,
    pub arrival_ns: f64,
}


#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct CriticalPath {
    pub from: String,
    pub to: String,
    pub delay_ns: f64,
    pub steps: Vec<Step>,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Step {
    pub at_ns: f64,
    pub signal: String,
    pub hops: usize,
    pub kind: String,
}

#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct Used {
    pub used: u64,
    pub available: u64,
}
