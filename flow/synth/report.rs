//! The report of a run: per design area, latches, Fmax and critical path, the
//! bars, and its Markdown and JSON forms.
use super::*;
use std::collections::BTreeMap;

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

/// One bar and whether it is met.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct Bar {
    pub design: String,
    pub what: String,
    pub value: f64,
    pub limit: f64,
    pub pass: bool,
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
            tools: self.tools.clone(),
            cell_areas_nand2: self.areas.clone(),
            bars: self.bars(),
            passed: self.passed(),
            designs,
            commands: self.commands.clone(),
        }
    }

    pub fn to_markdown(&self) -> String {
        let mut s = String::new();
        let o = &self.options;
        let _ = writeln!(s, "# raytri synthesis report\n");
        let _ = writeln!(
            s,
            "Produced by `{}`. Every figure below was read from the tools' own output \
            (files beside this report); `synth/README.md` explains the flow.\n",
            self.invocation
        );
        let _ = writeln!(s, "Tools:\n");
        for t in &self.tools {
            let _ = writeln!(s, "- `{}`: {}", t.name, t.version);
        }
        let _ = writeln!(s, "- ABC: the copy built into Yosys (`yosys-abc`)\n");

        let _ = writeln!(s, "## Summary\n");
        let _ = writeln!(s, "| design | NAND2 eq. (cells.lib) | NAND2 eq. (CMOS transistors / 4) | Yosys cells | latches | `check -assert` | iCE40 LCs | RAM | Fmax HX8K |");
        let _ = writeln!(s, "|---|---:|---:|---:|---:|---|---:|---:|---:|");
        for d in &self.designs {
            let lc = d
                .lc()
                .map(|(u, a)| format!("{u} / {a}"))
                .unwrap_or_else(|| "not run".into());
            let ram = d
                .fmax_median()
                .and_then(|r| r.utilization.get("ICESTORM_RAM"))
                .map(|(u, a)| format!("{u} / {a}"))
                .unwrap_or_else(|| "not run".into());
            let f = d
                .fmax_median()
                .map(|r| format!("{:.2} MHz", r.fmax_mhz))
                .unwrap_or_else(|| "not run".into());
            let _ = writeln!(
                s,
                "| `{}` | {:.0} | {:.0}{} | {} | {} | {} | {} | {} | {} |",
                d.name,
                d.nand2,
                d.cmos_nand2(),
                if d.transistors_exact { "" } else { " (lower bound)" },
                d.generic_cells.values().sum::<u64>(),
                d.latches + d.latch_messages,
                if d.check_assert { "clean" } else { "FAILED" },
                lc,
                ram,
                f
            );
        }
        let _ = writeln!(s, "\n## Bars\n");
        let _ = writeln!(s, "| design | bar | value | limit | result |");
        let _ = writeln!(s, "|---|---|---:|---:|---|");
        for b in self.bars() {
            let _ = writeln!(
                s,
                "| `{}` | {} | {} | {} | {} |",
                b.design,
                b.what,
                fmt_num(b.value),
                fmt_num(b.limit),
                if b.pass { "pass" } else { "**FAIL**" }
            );
        }
        let _ = writeln!(
            s,
            "\nOverall: {}.\n",
            if self.passed() {
                "all bars met"
            } else {
                "**bars not met**"
            }
        );

        for d in &self.designs {
            self.design_markdown(&mut s, d);
        }

        let _ = writeln!(s, "## Method\n");
        let _ = writeln!(
            s,
            "- Generic synthesis: `synth -flatten`, then `check -assert` (the script stops on any \
            problem: undriven or multiply driven wires, combinational loops). Latches are the latch cells \
            left after synthesis plus every `Latch inferred` message of `proc`."
        );
        let _ = writeln!(
            s,
            "- NAND2 equivalents: the flattened netlist with Rust-HDL's `initial` values dropped, every \
            flip-flop legalized to a plain rising-edge DFF (reset and enable become logic), mapped by \
            `dfflibmap` and `abc -liberty` onto `cells.lib`, summed by `stat -liberty`. Cell areas \
            (NAND2 = 1): {}.",
            self.areas
                .iter()
                .map(|(c, a)| format!("{c} {a}"))
                .collect::<Vec<_>>()
                .join(", ")
        );
        let _ = writeln!(
            s,
            "- Second method: the same netlist mapped by `abc -g cmos` onto Yosys' CMOS gates, \
            `stat -tech cmos` transistor estimate divided by 4 (transistors in a NAND2)."
        );
        let _ = writeln!(
            s,
            "- Per-block breakdown: the `asic` mapping with the hierarchy kept; Rust-HDL emits one module \
            per block instance and one per register, so each register module is counted in the block that \
            holds it. Blocks are not optimized across their boundaries, so its total exceeds the flat figure."
        );
        let _ = writeln!(
            s,
            "- iCE40: `synth_ice40`, then `nextpnr-ice40 --{DEVICE} --package {PACKAGE} --freq {} \
            --seed N` for seeds {:?}; no PCF, so nextpnr places every port bit on a package pin of its \
            choice (no wrapper, nothing excluded). Fmax is nextpnr's post-route figure for the \
            register-to-register paths of `clk`; the reported one is the median over the seeds (the lower \
            middle one for an even count), and the critical path shown is that run's. Paths from input \
            pins and to output pins are not part of Fmax.",
            fmt_num(o.freq_mhz),
            o.seeds
        );
        let _ = writeln!(s, "\n## Commands\n");
        let _ = writeln!(
            s,
            "Run from `{}` in this order (the scripts and inputs are in each design's folder; \
            `cells.lib` is one level up):\n",
            o.out.display()
        );
        let _ = writeln!(s, "```sh");
        for c in &self.commands {
            let _ = writeln!(s, "{}    # {:.1} s", c.shell(), c.seconds);
        }
        let _ = writeln!(s, "```");
        s
    }

    pub(crate) fn design_markdown(&self, s: &mut String, d: &DesignReport) {
        let _ = writeln!(s, "## `{}`\n", d.name);
        let _ = writeln!(s, "### Generic synthesis (`generic.ys`)\n");
        let _ = writeln!(
            s,
            "{} cells; `check -assert` {}; {} latch cells, {} `Latch inferred` messages.\n",
            d.generic_cells.values().sum::<u64>(),
            if d.check_assert { "clean" } else { "FAILED" },
            d.latches,
            d.latch_messages
        );
        let _ = writeln!(s, "| cell | count |\n|---|---:|");
        for (c, n) in &d.generic_cells {
            let _ = writeln!(s, "| `{c}` | {n} |");
        }
        let _ = writeln!(s, "\n### ASIC area (`asic.ys`, `cmos.ys`)\n");
        let _ = writeln!(
            s,
            "**{:.0} NAND2 equivalents** on `cells.lib` (flip-flops {:.0}, logic {:.0}); \
            second method: {} transistors / 4 = {:.0}{}.\n",
            d.nand2,
            d.nand2_flops,
            d.nand2 - d.nand2_flops,
            d.transistors,
            d.cmos_nand2(),
            if d.transistors_exact {
                ""
            } else {
                " (Yosys marks the count as a lower bound)"
            }
        );
        let _ = writeln!(s, "| cell | count | area each | area |\n|---|---:|---:|---:|");
        for (c, n) in &d.asic_cells {
            let a = self.areas.get(c).copied().unwrap_or(f64::NAN);
            let _ = writeln!(s, "| {c} | {n} | {a:.4} | {:.1} |", a * *n as f64);
        }
        let _ = writeln!(s, "\n### Per-block breakdown (`hier.ys`)\n");
        let _ = writeln!(
            s,
            "NAND2 equivalents; hierarchical total {:.0} (flat {:.0}). *registers* are the block's \
            own flip-flops (DFF cells), *logic* its other cells, *subtotal* includes its sub-blocks.\n",
            d.hier_total, d.nand2
        );
        let _ = writeln!(
            s,
            "| block | logic | registers (flip-flops) | subtotal | share |\n|---|---:|---:|---:|---:|"
        );
        for b in &d.blocks {
            let indent = "&nbsp;&nbsp;".repeat(b.depth);
            let _ = writeln!(
                s,
                "| {indent}`{}` | {:.0} | {:.0} ({}) | {:.0} | {:.1} % |",
                b.path,
                b.logic,
                b.regs,
                b.flops,
                b.total,
                100.0 * b.total / d.hier_total.max(1e-9)
            );
        }
        let _ = writeln!(
            s,
            "\n### iCE40 {} {} (`ice40.ys`, nextpnr-ice40)\n",
            DEVICE.to_uppercase(),
            PACKAGE
        );
        let _ = writeln!(
            s,
            "Yosys `synth_ice40` cells: {}. {} port bits, all on package pins placed by nextpnr.\n",
            d.ice40_cells
                .iter()
                .map(|(c, n)| format!("{c} {n}"))
                .collect::<Vec<_>>()
                .join(", "),
            d.port_bits
        );
        if d.pnr.is_empty() {
            let _ = writeln!(s, "nextpnr was not run (`--seeds 0`).\n");
            return;
        }
        let _ = writeln!(s, "| seed | Fmax (MHz) | ICESTORM_LC | ICESTORM_RAM | SB_IO | SB_GB | log |\n|---:|---:|---:|---:|---:|---:|---|");
        let u = |r: &PnrRun, k: &str| {
            r.utilization
                .get(k)
                .map(|(u, a)| format!("{u} / {a}"))
                .unwrap_or_default()
        };
        for r in &d.pnr {
            let _ = writeln!(
                s,
                "| {} | {:.2} | {} | {} | {} | {} | `{}/{}` |",
                r.seed,
                r.fmax_mhz,
                u(r, "ICESTORM_LC"),
                u(r, "ICESTORM_RAM"),
                u(r, "SB_IO"),
                u(r, "SB_GB"),
                d.name,
                r.log
            );
        }
        if let Some(m) = d.fmax_median() {
            let _ = writeln!(
                s,
                "\nMedian: **{:.2} MHz** (seed {}, constraint {} MHz, clock `{}`).\n",
                m.fmax_mhz,
                m.seed,
                fmt_num(self.options.freq_mhz),
                m.clock
            );
            let _ = writeln!(
                s,
                "Critical path of seed {}: {:.2} ns, from the register output `{}` to \
                the flip-flop input driven by `{}`. One row per signal: consecutive hops (routing + cell) \
                through nets of the same name are grouped, *at* is the arrival time at the end of the \
                group. Names are Yosys' hierarchical ones (`block.signal`); `x…` is a net that Yosys named \
                after `x`, one of the inputs of the LUT or carry that drives it. The full report is in \
                `{}/{}` (\"Critical path report for clock\").\n",
                m.seed, m.path_ns, m.path_from, m.path_to, d.name, m.log
            );
            let _ = writeln!(s, "| at (ns) | signal | hops | kind |\n|---:|---|---:|---|");
            for (t, sig, n, k) in &m.path {
                let _ = writeln!(s, "| {t:.2} | `{sig}` | {n} | {k} |");
            }
            let _ = writeln!(s);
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

/// `report.json`: the schema its writer ([`Report::to_json`]) and its
/// readers (`raytri throughput`, `raytri report`, `raytri explore`) share.
/// A field that changes name or type is a compile error on both sides, or
/// a clear error when an old file is read ([`json::Report::read`]).
pub mod json {
    use anyhow::{Context, Result};
    use serde::{Deserialize, Serialize};
    use std::collections::BTreeMap;
    use std::path::Path;

    #[derive(Clone, Debug, Serialize, Deserialize)]
    pub struct Report {
        pub invocation: String,
        pub tools: Vec<super::Tool>,
        pub cell_areas_nand2: BTreeMap<String, f64>,
        pub bars: Vec<super::Bar>,
        pub passed: bool,
        pub designs: Vec<Design>,
        pub commands: Vec<super::CommandRun>,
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
        pub ice40: Ice40,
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

    #[derive(Clone, Debug, Serialize, Deserialize)]
    pub struct Ice40 {
        pub device: String,
        pub package: String,
        pub yosys_cells_by_type: BTreeMap<String, u64>,
        pub port_bits: u64,
        pub freq_constraint_mhz: f64,
        pub fmax_median_mhz: Option<f64>,
        pub median_seed: Option<u64>,
        pub runs: Vec<Run>,
    }

    #[derive(Clone, Debug, Serialize, Deserialize)]
    pub struct Run {
        pub seed: u64,
        pub clock: String,
        pub fmax_mhz: f64,
        pub utilization: BTreeMap<String, Used>,
        pub critical_path: CriticalPath,
        pub log: String,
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

}
