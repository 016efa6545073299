//! The open synthesis flow behind `raytri synth` (see `synth/README.md`).
//!
//! For every design of [`crate::rtl::emit::all_designs`] it writes the
//! emitted Verilog into `DIR/<design>/`, runs the scripts of `synth/` there
//! with Yosys and nextpnr-ice40, and gathers what they print into a
//! [`Report`] (`DIR/report.md`, `DIR/report.json`):
//!
//! | step      | script         | what it gives                                        |
//! |-----------|----------------|------------------------------------------------------|
//! | `generic` | `generic.ys`   | generic cell counts, `check -assert`, latches        |
//! | `asic`    | `asic.ys`      | flat area in NAND2 equivalents on `synth/cells.lib`  |
//! | `cmos`    | `cmos.ys`      | `stat -tech cmos` transistors / 4 (second method)    |
//! | `hier`    | `hier.ys`      | the same mapping with the hierarchy kept: per block  |
//! | `ice40`   | `ice40.ys`     | `synth_ice40` cells and the netlist for nextpnr      |
//! | `pnr-sN`  | (command line) | nextpnr-ice40 HX8K ct256, seed N: LCs, Fmax, path    |
//!
//! Every command is recorded with its working directory, so the report can
//! be reproduced by hand. Nothing is written outside `DIR`.
use anyhow::{anyhow, bail, Context, Result};
use serde_json::{json, Value};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// Area bar: the thesis' 44,389 gate equivalents (SPEC §1).
pub const NAND2_BAR: f64 = 44_389.0;
/// Fmax bar on iCE40 HX8K, post-route, in MHz.
pub const FMAX_BAR_MHZ: f64 = 25.0;
/// The nextpnr device and package.
pub const DEVICE: &str = "hx8k";
pub const PACKAGE: &str = "ct256";

/// The cell library (areas in NAND2 equivalents) and its Verilog models.
pub const CELLS_LIB: &str = include_str!("../synth/cells.lib");
pub const CELLS_V: &str = include_str!("../synth/cells.v");
/// The Yosys scripts, with `{top}` standing for the top module.
pub const SCRIPTS: [(&str, &str); 5] = [
    ("generic", include_str!("../synth/generic.ys")),
    ("asic", include_str!("../synth/asic.ys")),
    ("cmos", include_str!("../synth/cmos.ys")),
    ("hier", include_str!("../synth/hier.ys")),
    ("ice40", include_str!("../synth/ice40.ys")),
];

// ---------------------------------------------------------------------------
// Tools
// ---------------------------------------------------------------------------

/// An external program found on `PATH`, with the version it reports.
#[derive(Clone, Debug)]
pub struct Tool {
    pub name: String,
    pub version: String,
}

/// The Debian/Ubuntu install command for a tool this project uses.
pub fn install_hint(name: &str) -> String {
    let pkg = match name {
        "iverilog" => "iverilog",
        other => other,
    };
    format!("sudo apt-get install {pkg}")
}

/// Finds `name` on `PATH` and asks its version; a clear error with the
/// install command if it is missing.
pub fn require_tool(name: &str) -> Result<Tool> {
    let flag = match name {
        "yosys" => "-V",
        "iverilog" => "-V",
        _ => "--version",
    };
    let out = match Command::new(name).arg(flag).stdin(Stdio::null()).output() {
        Ok(o) => o,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => bail!(
            "`{name}` is not installed (not found on PATH); install it with `{}`",
            install_hint(name)
        ),
        Err(e) => return Err(e).with_context(|| format!("cannot run `{name} {flag}`")),
    };
    let text = format!(
        "{}{}",
        String::from_utf8_lossy(&out.stdout),
        String::from_utf8_lossy(&out.stderr)
    );
    let version = text
        .lines()
        .map(str::trim)
        .find(|l| !l.is_empty())
        .unwrap_or("(no version printed)")
        .to_string();
    Ok(Tool { name: name.to_string(), version })
}

// ---------------------------------------------------------------------------
// Options and progress
// ---------------------------------------------------------------------------

/// What `raytri synth` runs.
#[derive(Clone, Debug)]
pub struct Options {
    /// Output directory; everything is written below it.
    pub out: PathBuf,
    /// Designs to run (names of `all_designs()`); empty = all.
    pub designs: Vec<String>,
    /// nextpnr seeds; the reported Fmax is their median. Empty = no nextpnr.
    pub seeds: Vec<u64>,
    /// Clock constraint given to nextpnr (`--freq`), MHz.
    pub freq_mhz: f64,
    /// Steps run at once.
    pub jobs: usize,
}

/// Status line while the flow runs (a spinner on a terminal, plain lines
/// otherwise), listing the steps in progress and the phase nextpnr is in.
pub struct Progress {
    bar: indicatif::ProgressBar,
    running: Mutex<BTreeMap<String, String>>,
    quiet: bool,
    /// Printed before each line: the command's name.
    prefix: &'static str,
}

impl Progress {
    pub fn new(quiet: bool) -> Self {
        Self::named(quiet, "raytri synth")
    }

    /// A progress display whose lines start with `prefix`.
    pub fn named(quiet: bool, prefix: &'static str) -> Self {
        let bar = if quiet {
            indicatif::ProgressBar::hidden()
        } else {
            let b = indicatif::ProgressBar::new_spinner();
            b.set_style(
                indicatif::ProgressStyle::with_template("{spinner} [{elapsed_precise}] {wide_msg}")
                    .expect("valid template"),
            );
            b.enable_steady_tick(Duration::from_millis(250));
            b
        };
        Progress { bar, running: Mutex::new(BTreeMap::new()), quiet, prefix }
    }
    fn refresh(&self) {
        let r = self.running.lock().unwrap();
        let msg: Vec<String> = r
            .iter()
            .map(|(k, v)| if v.is_empty() { k.clone() } else { format!("{k}: {v}") })
            .collect();
        self.bar.set_message(msg.join(" | "));
    }
    pub(crate) fn start(&self, label: &str) {
        self.running.lock().unwrap().insert(label.to_string(), String::new());
        self.refresh();
    }
    pub(crate) fn phase(&self, label: &str, phase: &str) {
        if let Some(v) = self.running.lock().unwrap().get_mut(label) {
            *v = phase.to_string();
        }
        self.refresh();
    }
    pub(crate) fn done(&self, label: &str, line: &str) {
        self.running.lock().unwrap().remove(label);
        self.refresh();
        self.line(&format!("{label}: {line}"));
    }
    /// Prints one line above the spinner.
    pub fn line(&self, s: &str) {
        if !self.quiet {
            self.bar.suspend(|| eprintln!("{}: {s}", self.prefix));
        }
    }
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

// ---------------------------------------------------------------------------
// Running commands
// ---------------------------------------------------------------------------

/// One command the flow ran, as a person would type it.
#[derive(Clone, Debug)]
pub struct CommandRun {
    pub step: String,
    /// Working directory, relative to `DIR`.
    pub cwd: String,
    pub argv: Vec<String>,
    pub seconds: f64,
}

impl CommandRun {
    pub fn shell(&self) -> String {
        format!("(cd {} && {})", self.cwd, self.argv.join(" "))
    }
}

fn tail(path: &Path, n: usize) -> String {
    let t = std::fs::read_to_string(path).unwrap_or_default();
    let lines: Vec<&str> = t.lines().collect();
    lines[lines.len().saturating_sub(n)..].join("\n")
}

/// Runs `argv` in `out/cwd`; for nextpnr, streams its log to `progress`.
pub(crate) fn run_cmd(
    out: &Path,
    cwd: &str,
    step: &str,
    argv: &[String],
    log: &str,
    progress: &Progress,
    label: &str,
) -> Result<CommandRun> {
    let dir = out.join(cwd);
    let t0 = Instant::now();
    let mut child = Command::new(&argv[0])
        .args(&argv[1..])
        .current_dir(&dir)
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| {
            if e.kind() == std::io::ErrorKind::NotFound {
                anyhow!("`{}` is not installed; install it with `{}`", argv[0], install_hint(&argv[0]))
            } else {
                anyhow!("cannot run `{}`: {e}", argv[0])
            }
        })?;
    let mut stderr_keep = Vec::new();
    if let Some(err) = child.stderr.take() {
        for line in BufReader::new(err).lines().map_while(|l| l.ok()) {
            let l = line.trim();
            // nextpnr's phases: "Info: Running main analytical placer.", routing iterations, …
            if let Some(p) = l.strip_prefix("Info: ") {
                if p.starts_with("Running")
                    || p.starts_with("Routing")
                    || p.contains("at iteration")
                    || p.starts_with("Packing")
                    || p.starts_with("Placing")
                    || p.starts_with("Setting up")
                    || p.contains("placer iter")
                {
                    let p: String = p.chars().take(70).collect();
                    progress.phase(label, &p);
                }
            } else if !l.is_empty() {
                stderr_keep.push(line.clone());
            }
        }
    }
    let status = child.wait()?;
    let seconds = t0.elapsed().as_secs_f64();
    if !status.success() {
        bail!(
            "step `{step}` of {cwd} failed ({status}): `{}` in {}\n--- last lines of {} ---\n{}\n{}",
            argv.join(" "),
            dir.display(),
            dir.join(log).display(),
            tail(&dir.join(log), 25),
            stderr_keep.join("\n")
        );
    }
    Ok(CommandRun { step: step.to_string(), cwd: cwd.to_string(), argv: argv.to_vec(), seconds })
}

fn strs(v: &[&str]) -> Vec<String> {
    v.iter().map(|s| s.to_string()).collect()
}

fn read_json(path: &Path) -> Result<Value> {
    let t = std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    // Yosys 0.23's `stat -json -top X` prints its hierarchy tree as plain
    // text lines (`   fpu__ua   1`) inside the JSON; JSON lines always hold
    // a quote or a brace, so drop the others.
    let t: String = t
        .lines()
        .filter(|l| l.trim().is_empty() || l.contains(['"', '{', '}', '[', ']']))
        .map(|l| format!("{l}\n"))
        .collect();
    serde_json::from_str(&t).with_context(|| format!("{} is not valid JSON", path.display()))
}

fn read_text(path: &Path) -> Result<String> {
    std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))
}

// ---------------------------------------------------------------------------
// Parsing what the tools wrote
// ---------------------------------------------------------------------------

/// Cell name → area (NAND2 equivalents) from a Liberty file's `cell(X) { area : A; …`.
pub fn liberty_areas(lib: &str) -> BTreeMap<String, f64> {
    let mut out = BTreeMap::new();
    let mut cell: Option<String> = None;
    for line in lib.lines() {
        let l = line.trim();
        if let Some(rest) = l.strip_prefix("cell(").or_else(|| l.strip_prefix("cell (")) {
            cell = rest.split(')').next().map(|s| s.trim().trim_matches('"').to_string());
        } else if let (Some(c), Some(rest)) = (&cell, l.strip_prefix("area")) {
            let v = rest.trim_start_matches([' ', ':']).trim_end_matches(';').trim();
            if let Ok(a) = v.parse::<f64>() {
                out.insert(c.clone(), a);
            }
            cell = None;
        }
    }
    out
}

/// `"\\fpu"` → `"fpu"`.
fn unescape(name: &str) -> String {
    name.trim_start_matches('\\').to_string()
}

/// Module → cell type → count, from `stat -json`.
fn stat_cells(stat: &Value) -> Result<BTreeMap<String, BTreeMap<String, u64>>> {
    let mods = stat["modules"].as_object().ok_or_else(|| anyhow!("stat JSON has no modules"))?;
    let mut out = BTreeMap::new();
    for (m, v) in mods {
        let mut cells = BTreeMap::new();
        if let Some(by) = v["num_cells_by_type"].as_object() {
            for (t, n) in by {
                cells.insert(unescape(t), n.as_u64().unwrap_or(0));
            }
        }
        out.insert(unescape(m), cells);
    }
    Ok(out)
}

/// Module → area from `stat -liberty` text (`Chip area for module '\x': A`).
fn stat_areas(text: &str) -> BTreeMap<String, f64> {
    let mut out = BTreeMap::new();
    for l in text.lines() {
        let l = l.trim();
        if let Some(rest) = l.strip_prefix("Chip area for module '") {
            if let Some((name, a)) = rest.split_once("':") {
                if let Ok(a) = a.trim().parse::<f64>() {
                    out.insert(unescape(name), a);
                }
            }
        }
    }
    out
}

/// Whether the last `check` of a Yosys log found no problem.
fn last_check_clean(log: &str) -> bool {
    match log.rfind("Executing CHECK pass") {
        Some(i) => log[i..].contains("Found and reported 0 problems."),
        None => false,
    }
}

fn is_latch(cell_type: &str) -> bool {
    let t = cell_type.to_ascii_uppercase();
    t.contains("DLATCH") || t.starts_with("$_SR_") || t == "$SR" || t.contains("LATCH")
}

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
        self.fmax_median().and_then(|r| r.utilization.get("ICESTORM_LC").copied())
    }
}

/// One bar and whether it is met.
#[derive(Clone, Debug)]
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
    /// The bars of issue 4 on every design: NAND2 ≤ 44,389, no latch,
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

    pub fn to_json(&self) -> Value {
        let designs: Vec<Value> = self
            .designs
            .iter()
            .map(|d| {
                json!({
                    "name": d.name,
                    "verilog_fnv1a64": d.verilog_hash,
                    "generic": {
                        "cells_by_type": d.generic_cells,
                        "cells": d.generic_cells.values().sum::<u64>(),
                        "latches": d.latches,
                        "latch_messages": d.latch_messages,
                        "check_assert_clean": d.check_assert,
                    },
                    "asic": {
                        "library": "synth/cells.lib (raytri_nand2)",
                        "cells_by_type": d.asic_cells,
                        "nand2_equivalents": d.nand2,
                        "nand2_equivalents_flip_flops": d.nand2_flops,
                        "cmos_transistors": d.transistors,
                        "cmos_transistors_exact": d.transistors_exact,
                        "cmos_nand2_equivalents": d.cmos_nand2(),
                        "hierarchical_nand2_equivalents": d.hier_total,
                    },
                    "blocks": d.blocks.iter().map(|b| json!({
                        "path": b.path, "module": b.module, "depth": b.depth,
                        "logic": b.logic, "registers": b.regs, "flip_flops": b.flops,
                        "total": b.total,
                    })).collect::<Vec<_>>(),
                    "ice40": {
                        "device": DEVICE, "package": PACKAGE,
                        "yosys_cells_by_type": d.ice40_cells,
                        "port_bits": d.port_bits,
                        "freq_constraint_mhz": self.options.freq_mhz,
                        "fmax_median_mhz": d.fmax_median().map(|r| r.fmax_mhz),
                        "median_seed": d.fmax_median().map(|r| r.seed),
                        "runs": d.pnr.iter().map(|r| json!({
                            "seed": r.seed,
                            "clock": r.clock,
                            "fmax_mhz": r.fmax_mhz,
                            "utilization": r.utilization.iter().map(|(k, (u, a))| (k.clone(), json!({"used": u, "available": a}))).collect::<serde_json::Map<_, _>>(),
                            "critical_path": {
                                "from": r.path_from, "to": r.path_to, "delay_ns": r.path_ns,
                                "steps": r.path.iter().map(|(t, s, n, k)| json!({"at_ns": t, "signal": s, "hops": n, "kind": k})).collect::<Vec<_>>(),
                            },
                            "log": r.log,
                        })).collect::<Vec<_>>(),
                    },
                })
            })
            .collect();
        json!({
            "invocation": self.invocation,
            "tools": self.tools.iter().map(|t| json!({"name": t.name, "version": t.version})).collect::<Vec<_>>(),
            "cell_areas_nand2": self.areas,
            "bars": self.bars().iter().map(|b| json!({
                "design": b.design, "what": b.what, "value": b.value, "limit": b.limit, "pass": b.pass
            })).collect::<Vec<_>>(),
            "passed": self.passed(),
            "designs": designs,
            "commands": self.commands.iter().map(|c| json!({
                "step": c.step, "cwd": c.cwd, "argv": c.argv, "seconds": c.seconds,
            })).collect::<Vec<_>>(),
        })
    }

    pub fn to_markdown(&self) -> String {
        let mut s = String::new();
        let o = &self.options;
        let _ = writeln!(s, "# raytri synthesis report\n");
        let _ = writeln!(s, "Produced by `{}`. Every figure below was read from the tools' own output \
            (files beside this report); `synth/README.md` explains the flow.\n", self.invocation);
        let _ = writeln!(s, "Tools:\n");
        for t in &self.tools {
            let _ = writeln!(s, "- `{}`: {}", t.name, t.version);
        }
        let _ = writeln!(s, "- ABC: the copy built into Yosys (`yosys-abc`)\n");

        let _ = writeln!(s, "## Summary\n");
        let _ = writeln!(s, "| design | NAND2 eq. (cells.lib) | NAND2 eq. (CMOS transistors / 4) | Yosys cells | latches | `check -assert` | iCE40 LCs | RAM | Fmax HX8K |");
        let _ = writeln!(s, "|---|---:|---:|---:|---:|---|---:|---:|---:|");
        for d in &self.designs {
            let lc = d.lc().map(|(u, a)| format!("{u} / {a}")).unwrap_or_else(|| "not run".into());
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
        let _ = writeln!(s, "\nOverall: {}.\n", if self.passed() { "all bars met" } else { "**bars not met**" });

        for d in &self.designs {
            self.design_markdown(&mut s, d);
        }

        let _ = writeln!(s, "## Method\n");
        let _ = writeln!(s, "- Generic synthesis: `synth -flatten`, then `check -assert` (the script stops on any \
            problem: undriven or multiply driven wires, combinational loops). Latches are the latch cells \
            left after synthesis plus every `Latch inferred` message of `proc`.");
        let _ = writeln!(s, "- NAND2 equivalents: the flattened netlist with Rust-HDL's `initial` values dropped, every \
            flip-flop legalized to a plain rising-edge DFF (reset and enable become logic), mapped by \
            `dfflibmap` and `abc -liberty` onto `cells.lib`, summed by `stat -liberty`. Cell areas \
            (NAND2 = 1): {}.",
            self.areas.iter().map(|(c, a)| format!("{c} {a}")).collect::<Vec<_>>().join(", "));
        let _ = writeln!(s, "- Second method: the same netlist mapped by `abc -g cmos` onto Yosys' CMOS gates, \
            `stat -tech cmos` transistor estimate divided by 4 (transistors in a NAND2).");
        let _ = writeln!(s, "- Per-block breakdown: the `asic` mapping with the hierarchy kept; Rust-HDL emits one module \
            per block instance and one per register, so each register module is counted in the block that \
            holds it. Blocks are not optimized across their boundaries, so its total exceeds the flat figure.");
        let _ = writeln!(s, "- iCE40: `synth_ice40`, then `nextpnr-ice40 --{DEVICE} --package {PACKAGE} --freq {} \
            --seed N` for seeds {:?}; no PCF, so nextpnr places every port bit on a package pin of its \
            choice (no wrapper, nothing excluded). Fmax is nextpnr's post-route figure for the \
            register-to-register paths of `clk`; the reported one is the median over the seeds (the lower \
            middle one for an even count), and the critical path shown is that run's. Paths from input \
            pins and to output pins are not part of Fmax.",
            fmt_num(o.freq_mhz), o.seeds);
        let _ = writeln!(s, "\n## Commands\n");
        let _ = writeln!(s, "Run from `{}` in this order (the scripts and inputs are in each design's folder; \
            `cells.lib` is one level up):\n", o.out.display());
        let _ = writeln!(s, "```sh");
        for c in &self.commands {
            let _ = writeln!(s, "{}    # {:.1} s", c.shell(), c.seconds);
        }
        let _ = writeln!(s, "```");
        s
    }

    fn design_markdown(&self, s: &mut String, d: &DesignReport) {
        let _ = writeln!(s, "## `{}`\n", d.name);
        let _ = writeln!(s, "### Generic synthesis (`generic.ys`)\n");
        let _ = writeln!(s, "{} cells; `check -assert` {}; {} latch cells, {} `Latch inferred` messages.\n",
            d.generic_cells.values().sum::<u64>(),
            if d.check_assert { "clean" } else { "FAILED" }, d.latches, d.latch_messages);
        let _ = writeln!(s, "| cell | count |\n|---|---:|");
        for (c, n) in &d.generic_cells {
            let _ = writeln!(s, "| `{c}` | {n} |");
        }
        let _ = writeln!(s, "\n### ASIC area (`asic.ys`, `cmos.ys`)\n");
        let _ = writeln!(s, "**{:.0} NAND2 equivalents** on `cells.lib` (flip-flops {:.0}, logic {:.0}); \
            second method: {} transistors / 4 = {:.0}{}.\n",
            d.nand2, d.nand2_flops, d.nand2 - d.nand2_flops, d.transistors, d.cmos_nand2(),
            if d.transistors_exact { "" } else { " (Yosys marks the count as a lower bound)" });
        let _ = writeln!(s, "| cell | count | area each | area |\n|---|---:|---:|---:|");
        for (c, n) in &d.asic_cells {
            let a = self.areas.get(c).copied().unwrap_or(f64::NAN);
            let _ = writeln!(s, "| {c} | {n} | {a:.4} | {:.1} |", a * *n as f64);
        }
        let _ = writeln!(s, "\n### Per-block breakdown (`hier.ys`)\n");
        let _ = writeln!(s, "NAND2 equivalents; hierarchical total {:.0} (flat {:.0}). *registers* are the block's \
            own flip-flops (DFF cells), *logic* its other cells, *subtotal* includes its sub-blocks.\n",
            d.hier_total, d.nand2);
        let _ = writeln!(s, "| block | logic | registers (flip-flops) | subtotal | share |\n|---|---:|---:|---:|---:|");
        for b in &d.blocks {
            let indent = "&nbsp;&nbsp;".repeat(b.depth);
            let _ = writeln!(s, "| {indent}`{}` | {:.0} | {:.0} ({}) | {:.0} | {:.1} % |",
                b.path, b.logic, b.regs, b.flops, b.total, 100.0 * b.total / d.hier_total.max(1e-9));
        }
        let _ = writeln!(s, "\n### iCE40 {} {} (`ice40.ys`, nextpnr-ice40)\n", DEVICE.to_uppercase(), PACKAGE);
        let _ = writeln!(s, "Yosys `synth_ice40` cells: {}. {} port bits, all on package pins placed by nextpnr.\n",
            d.ice40_cells.iter().map(|(c, n)| format!("{c} {n}")).collect::<Vec<_>>().join(", "),
            d.port_bits);
        if d.pnr.is_empty() {
            let _ = writeln!(s, "nextpnr was not run (`--seeds 0`).\n");
            return;
        }
        let _ = writeln!(s, "| seed | Fmax (MHz) | ICESTORM_LC | ICESTORM_RAM | SB_IO | SB_GB | log |\n|---:|---:|---:|---:|---:|---:|---|");
        let u = |r: &PnrRun, k: &str| r.utilization.get(k).map(|(u, a)| format!("{u} / {a}")).unwrap_or_default();
        for r in &d.pnr {
            let _ = writeln!(s, "| {} | {:.2} | {} | {} | {} | {} | `{}/{}` |", r.seed, r.fmax_mhz,
                u(r, "ICESTORM_LC"), u(r, "ICESTORM_RAM"), u(r, "SB_IO"), u(r, "SB_GB"), d.name, r.log);
        }
        if let Some(m) = d.fmax_median() {
            let _ = writeln!(s, "\nMedian: **{:.2} MHz** (seed {}, constraint {} MHz, clock `{}`).\n",
                m.fmax_mhz, m.seed, fmt_num(self.options.freq_mhz), m.clock);
            let _ = writeln!(s, "Critical path of seed {}: {:.2} ns, from the register output `{}` to \
                the flip-flop input driven by `{}`. One row per signal: consecutive hops (routing + cell) \
                through nets of the same name are grouped, *at* is the arrival time at the end of the \
                group. Names are Yosys' hierarchical ones (`block.signal`); `x…` is a net that Yosys named \
                after `x`, one of the inputs of the LUT or carry that drives it. The full report is in \
                `{}/{}` (\"Critical path report for clock\").\n", m.seed, m.path_ns, m.path_from, m.path_to, d.name, m.log);
            let _ = writeln!(s, "| at (ns) | signal | hops | kind |\n|---:|---|---:|---|");
            for (t, sig, n, k) in &m.path {
                let _ = writeln!(s, "| {t:.2} | `{sig}` | {n} | {k} |");
            }
            let _ = writeln!(s);
        }
    }
}

fn fmt_num(v: f64) -> String {
    if v.fract() == 0.0 && v.abs() < 1e15 {
        format!("{}", v as i64)
    } else {
        format!("{v:.2}")
    }
}

// ---------------------------------------------------------------------------
// The flow
// ---------------------------------------------------------------------------

fn yosys_step(out: &Path, design: &str, step: &str, progress: &Progress) -> Result<CommandRun> {
    let label = format!("{design}/{step}");
    progress.start(&label);
    let argv = strs(&["yosys", "-q", "-l", &format!("{step}.log"), "-s", &format!("{step}.ys")]);
    let r = run_cmd(out, design, step, &argv, &format!("{step}.log"), progress, &label);
    match &r {
        Ok(c) => progress.done(&label, &format!("done in {:.1} s", c.seconds)),
        Err(_) => progress.done(&label, "FAILED"),
    }
    r
}

fn pnr_step(out: &Path, design: &str, seed: u64, freq: f64, progress: &Progress) -> Result<(CommandRun, PnrRun)> {
    let step = format!("pnr-s{seed}");
    let label = format!("{design}/{step}");
    progress.start(&label);
    let log = format!("nextpnr_seed{seed}.log");
    let report = format!("nextpnr_seed{seed}.json");
    let argv = vec![
        "nextpnr-ice40".to_string(),
        format!("--{DEVICE}"),
        "--package".into(),
        PACKAGE.into(),
        "--json".into(),
        format!("{design}_ice40.json"),
        "--freq".into(),
        fmt_num(freq),
        "--seed".into(),
        seed.to_string(),
        "--timing-allow-fail".into(),
        "--report".into(),
        report.clone(),
        "-l".into(),
        log.clone(),
    ];
    let r = run_cmd(out, design, &step, &argv, &log, progress, &label);
    let c = match r {
        Ok(c) => c,
        Err(e) => {
            progress.done(&label, "FAILED");
            return Err(e);
        }
    };
    let run = parse_pnr(&out.join(design).join(&report), seed, &log)?;
    progress.done(&label, &format!("done in {:.1} s, Fmax {:.2} MHz", c.seconds, run.fmax_mhz));
    Ok((c, run))
}

/// Reads a nextpnr `--report` file.
fn parse_pnr(path: &Path, seed: u64, log: &str) -> Result<PnrRun> {
    let v = read_json(path)?;
    let fmax = v["fmax"].as_object().ok_or_else(|| anyhow!("{}: no fmax", path.display()))?;
    let (clock, f) = fmax
        .iter()
        .next()
        .ok_or_else(|| anyhow!("{}: nextpnr found no clock", path.display()))?;
    let fmax_mhz = f["achieved"].as_f64().ok_or_else(|| anyhow!("{}: no achieved fmax", path.display()))?;
    let mut utilization = BTreeMap::new();
    if let Some(u) = v["utilization"].as_object() {
        for (k, x) in u {
            utilization.insert(k.clone(), (x["used"].as_u64().unwrap_or(0), x["available"].as_u64().unwrap_or(0)));
        }
    }
    let clk_edge = format!("posedge {clock}");
    let cp = v["critical_paths"]
        .as_array()
        .and_then(|a| a.iter().find(|p| p["from"] == clk_edge.as_str() && p["to"] == clk_edge.as_str()))
        .ok_or_else(|| anyhow!("{}: no register-to-register critical path", path.display()))?;
    let steps = cp["path"].as_array().cloned().unwrap_or_default();
    let mut t = 0.0;
    let mut groups: Vec<(f64, String, usize, String)> = Vec::new();
    let mut path_from = String::new();
    let mut path_to = String::new();
    for st in &steps {
        t += st["delay"].as_f64().unwrap_or(0.0);
        if st["type"] != "routing" {
            continue;
        }
        let net = st["net"].as_str().unwrap_or("");
        if path_from.is_empty() {
            path_from = net.to_string();
        }
        path_to = net.to_string();
        let kind = if net.contains("SB_CARRY") || st["to"]["port"] == "CIN" {
            "carry"
        } else {
            "LUT"
        };
        let sig = condense(net);
        match groups.last_mut() {
            Some(g) if g.1 == sig && g.3 == kind => {
                g.0 = t;
                g.2 += 1;
            }
            _ => groups.push((t, sig, 1, kind.to_string())),
        }
    }
    Ok(PnrRun {
        seed,
        fmax_mhz,
        clock: clock.clone(),
        utilization,
        path: groups,
        path_ns: t,
        path_from,
        path_to: condense(&path_to),
        log: log.to_string(),
    })
}

/// `round.mask_SB_LUT4_O_I3[4]` → `round.mask…` (a net Yosys named after
/// one of the inputs of the LUT or carry driving it); `round.sig_i[16]` →
/// `round.sig_i`.
fn condense(net: &str) -> String {
    let base = net.split('[').next().unwrap_or(net);
    match ["_SB_LUT4", "_SB_CARRY", "_SB_DFF", "_LC"].iter().filter_map(|p| base.find(p)).min() {
        Some(cut) => format!("{}…", &base[..cut]),
        None => base.to_string(),
    }
}

/// Reads the outputs of the Yosys steps of one design.
fn collect(out: &Path, name: &str, areas: &BTreeMap<String, f64>) -> Result<DesignReport> {
    let dir = out.join(name);
    let mut d = DesignReport { name: name.to_string(), ..Default::default() };
    let v = dir.join(format!("{name}.v"));
    d.verilog_hash = design_hash(&std::fs::read_to_string(&v).with_context(|| format!("cannot read {}", v.display()))?);
    // generic
    let g = stat_cells(&read_json(&dir.join("generic_stat.json"))?)?;
    d.generic_cells = g.get(name).cloned().ok_or_else(|| anyhow!("generic_stat.json: no module {name}"))?;
    d.latches = d.generic_cells.iter().filter(|(t, _)| is_latch(t)).map(|(_, n)| n).sum();
    d.latch_messages = read_text(&dir.join("generic.log"))?
        .lines()
        .filter(|l| l.trim_start().starts_with("Latch inferred"))
        .count() as u64;
    // The last CHECK pass of the log is the script's `check -assert`.
    d.check_assert = last_check_clean(&read_text(&dir.join("generic.log"))?);
    // asic
    let a = stat_cells(&read_json(&dir.join("asic_stat.json"))?)?;
    d.asic_cells = a.get(name).cloned().ok_or_else(|| anyhow!("asic_stat.json: no module {name}"))?;
    d.nand2 = *stat_areas(&read_text(&dir.join("asic_stat.txt"))?)
        .get(name)
        .ok_or_else(|| anyhow!("asic_stat.txt: no chip area for {name}"))?;
    d.nand2_flops = d.asic_cells.get("DFF").copied().unwrap_or(0) as f64 * areas.get("DFF").copied().unwrap_or(0.0);
    // cmos
    let c = read_text(&dir.join("cmos_stat.txt"))?;
    let line = c
        .lines()
        .find(|l| l.contains("Estimated number of transistors"))
        .ok_or_else(|| anyhow!("cmos_stat.txt: no transistor estimate"))?;
    let num = line.split(':').nth(1).unwrap_or("").trim();
    d.transistors_exact = !num.ends_with('+');
    d.transistors = num.trim_end_matches('+').parse().context("cmos_stat.txt: bad transistor count")?;
    // hier
    let h = stat_cells(&read_json(&dir.join("hier_stat.json"))?)?;
    let harea = stat_areas(&read_text(&dir.join("hier_stat.txt"))?);
    d.blocks = breakdown(name, &h, &harea, areas)?;
    d.hier_total = d.blocks.first().map(|b| b.total).unwrap_or(0.0);
    // ice40
    let i = stat_cells(&read_json(&dir.join("ice40_stat.json"))?)?;
    d.ice40_cells = i.get(name).cloned().unwrap_or_default();
    let net = read_json(&dir.join(format!("{name}_ice40.json")))?;
    if let Some(ports) = net["modules"][name]["ports"].as_object() {
        d.port_bits = ports.values().map(|p| p["bits"].as_array().map_or(0, |b| b.len() as u64)).sum();
    }
    Ok(d)
}

/// The per-block table from the hierarchical run: a module whose cells are
/// all DFFs is a register and counts in its parent.
fn breakdown(
    top: &str,
    cells: &BTreeMap<String, BTreeMap<String, u64>>,
    area: &BTreeMap<String, f64>,
    lib: &BTreeMap<String, f64>,
) -> Result<Vec<Block>> {
    let dff_area = lib.get("DFF").copied().unwrap_or(0.0);
    let is_reg = |m: &str| {
        cells.get(m).is_some_and(|c| c.keys().all(|t| t == "DFF"))
    };
    let subs = |m: &str| -> Vec<(String, u64)> {
        cells
            .get(m)
            .map(|c| c.iter().filter(|(t, _)| cells.contains_key(*t)).map(|(t, n)| (t.clone(), *n)).collect())
            .unwrap_or_default()
    };
    fn total(
        m: &str,
        cells: &BTreeMap<String, BTreeMap<String, u64>>,
        area: &BTreeMap<String, f64>,
        depth: usize,
    ) -> f64 {
        assert!(depth < 64, "module hierarchy too deep (recursive?)");
        let own = area.get(m).copied().unwrap_or(0.0);
        let c = match cells.get(m) {
            Some(c) => c,
            None => return own,
        };
        own + c
            .iter()
            .filter(|(t, _)| cells.contains_key(*t))
            .map(|(t, n)| *n as f64 * total(t, cells, area, depth + 1))
            .sum::<f64>()
    }
    if !cells.contains_key(top) {
        bail!("hierarchical stat has no module {top}");
    }
    let mut out = Vec::new();
    let mut stack = vec![(top.to_string(), top.to_string(), 0usize)];
    while let Some((m, path, depth)) = stack.pop() {
        let own_cells = &cells[&m];
        let own_ff = own_cells.get("DFF").copied().unwrap_or(0);
        let own_area = area.get(&m).copied().unwrap_or(0.0);
        let mut regs = own_ff as f64 * dff_area;
        let mut flops = own_ff;
        let mut children = Vec::new();
        for (s, n) in subs(&m) {
            if is_reg(&s) {
                let k = cells[&s].get("DFF").copied().unwrap_or(0) * n;
                flops += k;
                regs += k as f64 * dff_area;
            } else {
                children.push(s);
            }
        }
        out.push(Block {
            path: path.clone(),
            module: m.clone(),
            depth,
            logic: own_area - own_ff as f64 * dff_area,
            regs,
            flops,
            total: total(&m, cells, area, 0),
        });
        // Depth-first, children in name order.
        for s in children.into_iter().rev() {
            let inst = s.strip_prefix(&format!("{m}__")).unwrap_or(&s).to_string();
            stack.push((s, format!("{path}.{inst}"), depth + 1));
        }
    }
    Ok(out)
}

/// Runs the whole flow into `opts.out` and writes `report.md` and
/// `report.json` there. Returns the report (bars are not enforced here).
pub fn run(opts: &Options, invocation: &str, progress: &Progress) -> Result<Report> {
    let mut tools = vec![require_tool("yosys")?];
    if !opts.seeds.is_empty() {
        tools.push(require_tool("nextpnr-ice40")?);
    }
    let all = crate::rtl::emit::all_designs();
    let names: Vec<&str> = all.iter().map(|(n, _)| *n).collect();
    for d in &opts.designs {
        if !names.contains(&d.as_str()) {
            bail!("unknown design `{d}`; the designs are: {}", names.join(", "));
        }
    }
    let designs: Vec<(&str, String)> = all
        .into_iter()
        .filter(|(n, _)| opts.designs.is_empty() || opts.designs.iter().any(|d| d == n))
        .collect();
    let out = &opts.out;
    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    std::fs::write(out.join("cells.lib"), CELLS_LIB)?;
    std::fs::write(out.join("cells.v"), CELLS_V)?;
    let areas = liberty_areas(CELLS_LIB);
    for (name, text) in &designs {
        let dir = out.join(name);
        std::fs::create_dir_all(&dir).with_context(|| format!("cannot create {}", dir.display()))?;
        std::fs::write(dir.join(format!("{name}.v")), text)?;
        for (step, script) in SCRIPTS {
            std::fs::write(dir.join(format!("{step}.ys")), script.replace("{top}", name))?;
        }
    }
    progress.line(&format!(
        "{} design(s): {}; {} Yosys steps, {} nextpnr runs, {} at a time; outputs in {}",
        designs.len(),
        designs.iter().map(|d| d.0).collect::<Vec<_>>().join(", "),
        designs.len() * SCRIPTS.len(),
        designs.len() * opts.seeds.len(),
        opts.jobs.max(1),
        out.display()
    ));

    // Phase 1: the Yosys steps. Phase 2: nextpnr (needs ice40's netlist).
    let mut jobs1: Vec<(String, String)> = Vec::new();
    for (name, _) in &designs {
        for (step, _) in SCRIPTS {
            jobs1.push((name.to_string(), step.to_string()));
        }
    }
    let r1 = pool(opts.jobs, &jobs1, |(d, s)| yosys_step(out, d, s, progress));
    let mut commands = Vec::new();
    for r in r1 {
        commands.push(r?);
    }
    let mut jobs2: Vec<(String, u64)> = Vec::new();
    for (name, _) in &designs {
        for &seed in &opts.seeds {
            jobs2.push((name.to_string(), seed));
        }
    }
    let r2 = pool(opts.jobs, &jobs2, |(d, seed)| pnr_step(out, d, *seed, opts.freq_mhz, progress));
    let mut reports = Vec::new();
    for (name, _) in &designs {
        reports.push(collect(out, name, &areas)?);
    }
    for (job, r) in jobs2.iter().zip(r2) {
        let (c, run) = r?;
        commands.push(c);
        if let Some(d) = reports.iter_mut().find(|d| d.name == job.0) {
            d.pnr.push(run);
        }
    }
    let report = Report {
        invocation: invocation.to_string(),
        tools,
        options: opts.clone(),
        designs: reports,
        commands,
        areas,
    };
    std::fs::write(out.join("report.md"), report.to_markdown())?;
    std::fs::write(out.join("report.json"), serde_json::to_string_pretty(&report.to_json())? + "\n")?;
    Ok(report)
}

/// Runs `f` on every job, `n` at a time; results in job order.
fn pool<J: Sync, R: Send>(n: usize, jobs: &[J], f: impl Fn(&J) -> R + Sync) -> Vec<R> {
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<R>>> = Mutex::new((0..jobs.len()).map(|_| None).collect());
    std::thread::scope(|sc| {
        for _ in 0..n.max(1).min(jobs.len().max(1)) {
            sc.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::SeqCst);
                if i >= jobs.len() {
                    break;
                }
                let r = f(&jobs[i]);
                results.lock().unwrap()[i] = Some(r);
            });
        }
    });
    results.into_inner().unwrap().into_iter().map(|r| r.expect("every job ran")).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn liberty_areas_reads_every_cell() {
        let a = liberty_areas(CELLS_LIB);
        assert_eq!(a.get("NAND2"), Some(&1.0));
        assert_eq!(a.get("DFF"), Some(&5.6667));
        for c in ["INV", "BUF", "NOR2", "AOI21", "OAI21", "AOI22", "OAI22", "XOR2", "XNOR2", "MUX2"] {
            assert!(a.contains_key(c), "{c} missing from cells.lib");
        }
        // Every cell of the library has a Verilog model.
        for c in a.keys() {
            assert!(CELLS_V.contains(&format!("module {c} ")), "{c} missing from cells.v");
        }
    }

    #[test]
    fn condense_cuts_lut_suffixes() {
        assert_eq!(condense("round.mask_SB_LUT4_O_I3[4]"), "round.mask…");
        assert_eq!(condense("round.inc_SB_CARRY_I0_CO[1]"), "round.inc…");
        assert_eq!(condense("round.sig_i[16]"), "round.sig_i");
    }

    #[test]
    fn breakdown_counts_register_modules_in_their_parent() {
        let mut cells = BTreeMap::new();
        let m = |v: &[(&str, u64)]| v.iter().map(|(a, b)| (a.to_string(), *b)).collect::<BTreeMap<_, _>>();
        cells.insert("t".to_string(), m(&[("NAND2", 3), ("t__r", 1), ("t__b", 1)]));
        cells.insert("t__r".to_string(), m(&[("DFF", 2)]));
        cells.insert("t__b".to_string(), m(&[("INV", 3), ("DFF", 1)]));
        let lib = liberty_areas(CELLS_LIB);
        let area: BTreeMap<String, f64> = [
            ("t".to_string(), 3.0),
            ("t__r".to_string(), 2.0 * 5.6667),
            ("t__b".to_string(), 3.0 * 0.6667 + 5.6667),
        ]
        .into_iter()
        .collect();
        let b = breakdown("t", &cells, &area, &lib).unwrap();
        assert_eq!(b.len(), 2);
        assert_eq!((b[0].path.as_str(), b[0].flops), ("t", 2));
        assert!((b[0].logic - 3.0).abs() < 1e-9);
        assert!((b[0].total - (3.0 + 2.0 * 5.6667 + 3.0 * 0.6667 + 5.6667)).abs() < 1e-9);
        assert_eq!((b[1].path.as_str(), b[1].flops, b[1].depth), ("t.b", 1, 1));
        assert!((b[1].logic - 2.0001).abs() < 1e-9);
    }
}
