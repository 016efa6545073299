//! The report of a run: per design area, latches, Fmax and critical path,
//! the bars, and its conversion to `report.json`'s schema ([`json`]); the
//! Markdown form is `report/markdown.rs`.
use super::exec::CommandRun;
use super::options::Options;
use super::target::{Bar, DEVICE, FMAX_BAR_MHZ, NAND2_BAR, PACKAGE};
use super::tool::Tool;
use std::collections::BTreeMap;

mod markdown;
pub mod json;

// ---------------------------------------------------------------------------
// The report
// ---------------------------------------------------------------------------

/// One block of the hierarchical breakdown.
#[derive(Clone, Debug)]
pub struct Block {
    /// Instance path, e.g. `fpu.round.norm`.
    pub path: String,
    pub module: String,
    pub depth: usize,
    /// Own combinational cells (NAND2 eq.).
    pub logic: f64,
    /// Own flip-flops: DFF cells in the module and its register sub-modules.
    pub regs: f64,
    pub flops: u64,
    /// Everything below, this block included.
    pub total: f64,
}

/// One nextpnr run.
#[derive(Clone, Debug)]
pub struct PnrRun {
    pub seed: u64,
    pub fmax_mhz: f64,
    pub clock: String,
    pub utilization: BTreeMap<String, (u64, u64)>,
    /// Condensed critical path: (cumulative ns at the end of the group,
    /// signal, hops, kind).
    pub path: Vec<(f64, String, usize, String)>,
    pub path_ns: f64,
    pub path_from: String,
    pub path_to: String,
    pub log: String,
}

/// Everything measured on one design.
#[derive(Clone, Debug, Default)]
pub struct DesignReport {
    pub name: String,
    pub generic_cells: BTreeMap<String, u64>,
    pub latches: u64,
    pub latch_messages: u64,
    pub check_assert: bool,
    pub asic_cells: BTreeMap<String, u64>,
    pub nand2: f64,
    pub nand2_flops: f64,
    pub transistors: u64,
    pub transistors_exact: bool,
    pub hier_total: f64,
    pub blocks: Vec<Block>,
    pub ice40_cells: BTreeMap<String, u64>,
    pub port_bits: u64,
    pub pnr: Vec<PnrRun>,
    /// FNV-1a (64-bit, hex) of the Verilog synthesized: ties the figures to
    /// one version of the design (`design_hash`).
    pub verilog_hash: String,
}

/// FNV-1a, 64-bit, as 16 hex digits: the fingerprint of a design's Verilog
/// in the synthesis report (and the results page), so a stale report can be
/// told from a current one.
pub fn design_hash(verilog: &str) -> String {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in verilog.bytes() {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    format!("{h:016x}")
}

impl DesignReport {
    pub fn cmos_nand2(&self) -> f64 {
        self.transistors as f64 / 4.0
    }
    /// Median Fmax over the seeds (the lower middle one for an even count).
    pub fn fmax_median(&self) -> Option<&PnrRun> {
        let mut v: Vec<&PnrRun> = self.pnr.iter().collect();
        v.sort_by(|a, b| a.fmax_mhz.total_cmp(&b.fmax_mhz));
        if v.is_empty() {
            None
        } else {
            Some(v[(v.len() - 1) / 2])
        }
    }
    pub fn lc(&self) -> Option<(u64, u64)> {
        self.fmax_median()
            .and_then(|r| r.utilization.get("ICESTORM_LC").copied())
    }
}

/// The whole run.
#[derive(Clone, Debug)]
pub struct Report {
    pub invocation: String,
    pub tools: Vec<Tool>,
    pub options: Options,
    pub designs: Vec<DesignReport>,
    pub commands: Vec<CommandRun>,
    pub areas: BTreeMap<String, f64>,
}

impl Report {
    /// The bars every design must clear: NAND2 ≤ 44,389 (the thesis' area), no latch,
    /// `check -assert` clean, Fmax (median) ≥ 25 MHz when nextpnr ran.
    pub fn bars(&self) -> Vec<Bar> {
        let mut out = Vec::new();
        for d in &self.designs {
            out.push(Bar {
                design: d.name.clone(),
                what: "area, NAND2 equivalents (cells.lib, flat) ≤".into(),
                value: d.nand2,
                limit: NAND2_BAR,
                pass: d.nand2 <= NAND2_BAR,
            });
            out.push(Bar {
                design: d.name.clone(),
                what: "latches =".into(),
                value: (d.latches + d.latch_messages) as f64,
                limit: 0.0,
                pass: d.latches == 0 && d.latch_messages == 0,
            });
            out.push(Bar {
                design: d.name.clone(),
                what: "`check -assert` problems =".into(),
                value: if d.check_assert { 0.0 } else { 1.0 },
                limit: 0.0,
                pass: d.check_assert,
            });
            if let Some(r) = d.fmax_median() {
                out.push(Bar {
                    design: d.name.clone(),
                    what: format!("Fmax HX8K, MHz, median of {} seed(s) ≥", d.pnr.len()),
                    value: r.fmax_mhz,
                    limit: FMAX_BAR_MHZ,
                    pass: r.fmax_mhz >= FMAX_BAR_MHZ,
                });
            }
        }
        out
    }

    pub fn passed(&self) -> bool {
        self.bars().iter().all(|b| b.pass)
    }

    /// The report as `report.json` holds it ([`json::Report`]).
    pub fn to_json(&self) -> json::Report {
        let designs = self
            .designs
            .iter()
            .map(|d| json::Design {
                name: d.name.clone(),
                verilog_fnv1a64: d.verilog_hash.clone(),
                generic: json::Generic {
                    cells_by_type: d.generic_cells.clone(),
                    cells: d.generic_cells.values().sum::<u64>(),
                    latches: d.latches,
                    latch_messages: d.latch_messages,
                    check_assert_clean: d.check_assert,
                },
                asic: json::Asic {
                    library: "synth/cells.lib (raytri_nand2)".into(),
                    cells_by_type: d.asic_cells.clone(),
                    nand2_equivalents: d.nand2,
                    nand2_equivalents_flip_flops: d.nand2_flops,
                    cmos_transistors: d.transistors,
                    cmos_transistors_exact: d.transistors_exact,
                    cmos_nand2_equivalents: d.cmos_nand2(),
                    hierarchical_nand2_equivalents: d.hier_total,
                },
                blocks: d
                    .blocks
                    .iter()
                    .map(|b| json::Block {
                        path: b.path.clone(),
                        module: b.module.clone(),
                        depth: b.depth,
                        logic: b.logic,
                        registers: b.regs,
                        flip_flops: b.flops,
                        total: b.total,
                    })
                    .collect(),
                ice40: json::Ice40 {
                    device: DEVICE.into(),
                    package: PACKAGE.into(),
                    yosys_cells_by_type: d.ice40_cells.clone(),
                    port_bits: d.port_bits,
                    freq_constraint_mhz: self.options.freq_mhz,
                    fmax_median_mhz: d.fmax_median().map(|r| r.fmax_mhz),
                    median_seed: d.fmax_median().map(|r| r.seed),
                    runs: d
                        .pnr
                        .iter()
                        .map(|r| json::Run {
                            seed: r.seed,
                            clock: r.clock.clone(),
                            fmax_mhz: r.fmax_mhz,
                            utilization: r
                                .utilization
                                .iter()
                                .map(|(k, (u, a))| (k.clone(), json::Used { used: *u, available: *a }))
                                .collect(),
                            critical_path: json::CriticalPath {
                                from: r.path_from.clone(),
                                to: r.path_to.clone(),
                                delay_ns: r.path_ns,
                                steps: r
                                    .path
                                    .iter()
                                    .map(|(t, s, n, k)| json::Step { at_ns: *t, signal: s.clone(), hops: *n, kind: k.clone() })
                                    .collect(),
                            },
                            log: r.log.clone(),
                        })
                        .collect(),
                },
            })
            .collect();
        json::Report {
            invocation: self.invocation.clone(),
            configuration: self.options.config.label(),
            tools: self.tools.clone(),
            cell_areas_nand2: self.areas.clone(),
            bars: self.bars(),
            passed: self.passed(),
            designs,
            commands: self.commands.clone(),
        }
    }
}

pub(crate) fn fmt_num(v: f64) -> String {
    if v.fract() == 0.0 && v.abs() < 1e15 {
        format!("{}", v as i64)
    } else {
        format!("{v:.2}")
    }
}
