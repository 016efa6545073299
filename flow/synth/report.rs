//! The report of a run: per design area, latches, Fmax and critical path,
//! the bars, and its conversion to `report.json`'s schema ([`json`]); the
//! Markdown form is `report/markdown.rs`.
use super::exec::CommandRun;
use super::options::Options;
use super::target::{Bar, Family, Target, FMAX_BAR_MHZ, NAND2_BAR};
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
    /// The register groups (endpoint cells condensed, [`super::condense`])
    /// whose worst register-to-register arrival time exceeds the period of
    /// the `--freq` constraint, slowest first: (name, arrival in ns), from
    /// nextpnr's `--detailed-timing-report`. Empty when the constraint is met.
    pub over_constraint: Vec<(String, f64)>,
    pub log: String,
}

/// One product (`*`) of the design and the DSP blocks it became: on ECP5
/// the MULT18X18D cells whose source is its Verilog line.
#[derive(Clone, Debug, Default)]
pub struct Product {
    /// Instance path of the block holding it, e.g. `fpu.mul` (empty: the top).
    pub instance: String,
    /// `file.v:line` of the `*`.
    pub line: String,
    /// That line of the Verilog, trimmed.
    pub verilog: String,
    /// DSP blocks (MULT18X18D) it was mapped to.
    pub dsp_blocks: u64,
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
    /// The target the FPGA figures are of.
    pub target: Target,
    /// Yosys' cells of the target's mapping (`synth_ice40`, `synth_ecp5`).
    pub fpga_cells: BTreeMap<String, u64>,
    /// ECP5: every product and its DSP blocks (empty for iCE40, which has none).
    pub products: Vec<Product>,
    /// ECP5: DSP blocks whose source is no product's line (0 when every
    /// block is accounted for).
    pub dsp_unattributed: u64,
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
    /// The target's logic cells in the median run: (used, available).
    pub fn lc(&self) -> Option<(u64, u64)> {
        self.used(self.target.logic_cell())
    }
    /// nextpnr's utilization of cell `kind` in the median run.
    pub fn used(&self, kind: &str) -> Option<(u64, u64)> {
        self.fmax_median().and_then(|r| r.utilization.get(kind).copied())
    }
    /// The resources of [`RESOURCES_ECP5`] (ECP5; none for iCE40, whose
    /// report keeps its own tables).
    pub fn resources(&self) -> Vec<json::Resource> {
        if self.target.family() != Family::Ecp5 {
            return Vec::new();
        }
        RESOURCES_ECP5
            .iter()
            .map(|&(what, yosys_cell, pnr_cell)| {
                let used = pnr_cell.and_then(|c| self.used(c));
                json::Resource {
                    what: what.into(),
                    yosys_cell: yosys_cell.into(),
                    yosys: self.fpga_cells.get(yosys_cell).copied().unwrap_or(0),
                    nextpnr_cell: pnr_cell.map(String::from),
                    used: used.map(|u| u.0),
                    available: used.map(|u| u.1),
                }
            })
            .collect()
    }
    /// DSP blocks of the design: the target's Yosys cells.
    pub fn dsp_blocks(&self) -> u64 {
        self.products.iter().map(|p| p.dsp_blocks).sum::<u64>() + self.dsp_unattributed
    }
}

/// What an ECP5 report counts: (resource, Yosys `synth_ecp5` cell, nextpnr
/// cell). nextpnr's TRELLIS_COMB is one LUT4 site of a slice, used by a
/// LUT4, half a CCU2C carry or a distributed RAM's logic, so it counts more
/// than Yosys' LUT4 cells; CCU2C has no nextpnr row of its own.
pub const RESOURCES_ECP5: [(&str, &str, Option<&str>); 6] = [
    ("LUT4s", "LUT4", Some("TRELLIS_COMB")),
    ("flip-flops", "TRELLIS_FF", Some("TRELLIS_FF")),
    ("DSP blocks", "MULT18X18D", Some("MULT18X18D")),
    ("block RAMs", "DP16KD", Some("DP16KD")),
    ("carry cells", "CCU2C", None),
    ("distributed RAMs", "TRELLIS_DPR16X4", Some("TRELLIS_RAMW")),
];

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
    /// The bars every design must clear: NAND2 ≤ 44,389 (the thesis' area;
    /// a lane each for the stream top, SPEC §3a, whose `stream.lanes` cores
    /// are each the thesis' unit), no latch, `check -assert` clean, Fmax
    /// (median) ≥ 25 MHz when nextpnr ran.
    pub fn bars(&self) -> Vec<Bar> {
        let mut out = Vec::new();
        for d in &self.designs {
            let lanes = if d.name == "ray_triangle_stream" { self.options.config.stream.lanes } else { 1 };
            let limit = NAND2_BAR * lanes as f64;
            out.push(Bar {
                design: d.name.clone(),
                what: if lanes == 1 {
                    "area, NAND2 equivalents (cells.lib, flat) ≤".into()
                } else {
                    format!("area, NAND2 equivalents (cells.lib, flat), the thesis' area a lane × {lanes} lanes ≤")
                },
                value: d.nand2,
                limit,
                pass: d.nand2 <= limit,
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
                    what: format!("Fmax {}, MHz, median of {} seed(s) ≥", d.target.short(), d.pnr.len()),
                    value: r.fmax_mhz,
                    limit: FMAX_BAR_MHZ,
                    pass: r.fmax_mhz >= FMAX_BAR_MHZ,
                });
            }
        }
        out
    }

    /// The FPGA figures of `d` as `report.json` holds them: under `ice40`
    /// as always for the HX8K, under `ecp5` with its target, resources and
    /// products for an ECP5.
    fn fpga_json(&self, d: &DesignReport) -> json::Fpga {
        let ecp5 = d.target.family() == Family::Ecp5;
        json::Fpga {
            target: ecp5.then(|| d.target.name().to_string()),
            device: d.target.device().into(),
            package: d.target.package().into(),
            yosys_cells_by_type: d.fpga_cells.clone(),
            port_bits: d.port_bits,
            resources: ecp5.then(|| d.resources()),
            products: ecp5.then(|| {
                d.products
                    .iter()
                    .map(|p| json::Product {
                        instance: p.instance.clone(),
                        line: p.line.clone(),
                        verilog: p.verilog.clone(),
                        dsp_blocks: p.dsp_blocks,
                    })
                    .collect()
            }),
            dsp_blocks_unattributed: ecp5.then_some(d.dsp_unattributed),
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
                    over_constraint: r
                        .over_constraint
                        .iter()
                        .map(|(e, ns)| json::Endpoint { endpoint: e.clone(), arrival_ns: *ns })
                        .collect(),
                    log: r.log.clone(),
                })
                .collect(),
        }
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
                ice40: (d.target.family() == Family::Ice40).then(|| self.fpga_json(d)),
                ecp5: (d.target.family() == Family::Ecp5).then(|| self.fpga_json(d)),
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
