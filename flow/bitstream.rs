//! `raytri bitstream`: the board top (`rtl/board/`) to an iCE40-HX8K
//! bitstream — Yosys `synth_ice40`, nextpnr-ice40 (`--hx8k --package
//! ct256`, the pins of `rtl/board/hx8k-breakout.pcf`, constrained to the
//! board's 12 MHz), `icepack`, and `icetime` for an independent timing
//! estimate — and its report: logic cells, Fmax (nextpnr and icetime)
//! against the clock, and the link's throughput beside the accelerator's.
//!
//! Writes `DIR/raytri.bin` (flash it with `iceprog DIR/raytri.bin`),
//! `DIR/timing.md` and `DIR/bitstream.json`, with every command and log in
//! `DIR/work/`. Fails, naming the figures, when either tool's Fmax is below
//! the board's clock.
use raytri_golden::model::Exit;
use raytri_rtl::board::{self, bridge, LinkConfig, BOARD_CLOCK_HZ};
use crate::synth::{self, CommandRun, Progress};
use anyhow::{anyhow, bail, Context, Result};
use serde_json::{json, Value};
use std::path::{Path, PathBuf};

/// The board's pins.
pub const PCF: &str = include_str!("../rtl/board/hx8k-breakout.pcf");
/// The boards `raytri bitstream` knows.
pub const BOARDS: &[&str] = &["hx8k-breakout"];

/// What a bitstream run produced.
#[derive(Clone, Debug)]
pub struct Bitstream {
    pub bin: PathBuf,
    pub link: LinkConfig,
    /// The baud rate asked for, and the one the clocks per bit give.
    pub requested_baud: u32,
    pub baud: f64,
    pub clock_mhz: f64,
    /// Logic cells used and available.
    pub lcs: (u64, u64),
    pub fmax_nextpnr_mhz: f64,
    pub fmax_icetime_mhz: f64,
    pub commands: Vec<CommandRun>,
    pub throughput: Throughput,
}

/// Tests per second the link and the accelerator allow.
#[derive(Clone, Copy, Debug)]
pub struct Throughput {
    /// Link-bound: baud ÷ (request bytes × 10 bits); replies (7 bytes)
    /// travel the other way at the same time.
    pub link: f64,
    /// The accelerator streamed at the board's clock, best (parallel exit)
    /// and worst (hit): clock ÷ (16 load cycles + latency).
    pub accel_best: f64,
    pub accel_worst: f64,
}

/// The throughput limits of a link at `baud` with the board's clock (the
/// board carries the default configuration's accelerator).
pub fn throughput(baud: f64, clock_hz: f64) -> Throughput {
    let per = |e: Exit| clock_hz / raytri_rtl::accel::transaction_cycles(&raytri_spec::config::DEFAULT, e) as f64;
    Throughput {
        link: baud / (bridge::REQUEST_BYTES as f64 * 10.0),
        accel_best: per(Exit::Parallel),
        accel_worst: per(Exit::Hit),
    }
}

impl Throughput {
    /// The lines a user reads: which limit binds.
    pub fn describe(&self, baud: f64, clock_mhz: f64) -> String {
        format!(
            "link limit: {:.0} tests/s ({} bytes per test ÷ {baud:.0} baud, 10 bits a byte; the {}-byte replies \
             go the other way at the same time)\naccelerator limit at {clock_mhz} MHz: {:.0}–{:.0} tests/s (16 load \
             cycles + latency per test)\nthe link binds, {:.0}× below the accelerator's worst case",
            self.link,
            bridge::REQUEST_BYTES,
            bridge::REPLY_BYTES,
            self.accel_worst,
            self.accel_best,
            self.accel_worst / self.link
        )
    }
}

fn read_json(path: &Path) -> Result<Value> {
    let t = std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    serde_json::from_str(&t).with_context(|| format!("{} is not JSON", path.display()))
}

/// Runs the flow for `board` at `baud` into `out`.
pub fn run(board_name: &str, baud: u32, out: &Path, progress: &Progress) -> Result<Bitstream> {
    if !BOARDS.contains(&board_name) {
        bail!("unknown board {board_name:?}; known: {}", BOARDS.join(", "));
    }
    let link = LinkConfig::for_baud(BOARD_CLOCK_HZ, baud)?;
    for t in ["yosys", "nextpnr-ice40", "icepack", "icetime"] {
        synth::require_tool(t).map_err(|e| {
            if t.starts_with("ice") {
                anyhow!("{e:#} (Debian package fpga-icestorm: `apt-get install -y fpga-icestorm`)")
            } else {
                e
            }
        })?;
    }
    let top = board::board_top::MODULE;
    let work = out.join("work");
    std::fs::create_dir_all(&work).with_context(|| format!("cannot create {}", work.display()))?;
    std::fs::write(work.join(format!("{top}.v")), board::board_verilog(&link))?;
    std::fs::write(work.join("hx8k-breakout.pcf"), PCF)?;
    std::fs::write(
        work.join("synth.ys"),
        format!("read_verilog {top}.v\nsynth_ice40 -top {top} -json {top}.json\n"),
    )?;
    let clock_mhz = BOARD_CLOCK_HZ as f64 / 1e6;
    let s = |v: &[&str]| v.iter().map(|x| x.to_string()).collect::<Vec<String>>();
    let steps: Vec<(&str, Vec<String>, &str)> = vec![
        ("yosys", s(&["yosys", "-q", "-l", "yosys.log", "-s", "synth.ys"]), "yosys.log"),
        (
            "nextpnr",
            s(&[
                "nextpnr-ice40",
                &format!("--{}", synth::DEVICE),
                "--package",
                synth::PACKAGE,
                "--pcf",
                "hx8k-breakout.pcf",
                "--json",
                &format!("{top}.json"),
                "--asc",
                "raytri.asc",
                "--freq",
                &clock_mhz.to_string(),
                "--timing-allow-fail",
                "--report",
                "nextpnr.json",
                "-l",
                "nextpnr.log",
            ]),
            "nextpnr.log",
        ),
        ("icepack", s(&["icepack", "raytri.asc", "raytri.bin"]), "icepack.log"),
        (
            "icetime",
            s(&[
                "icetime",
                "-d",
                &format!("{}", synth::DEVICE),
                "-P",
                synth::PACKAGE,
                "-p",
                "hx8k-breakout.pcf",
                "-t",
                "-r",
                "icetime.txt",
                "raytri.asc",
            ]),
            "icetime.txt",
        ),
    ];
    let mut commands = Vec::new();
    for (step, argv, log) in &steps {
        progress.start(step);
        let r = synth::run_cmd(out, "work", step, argv, log, progress, step);
        match r {
            Ok(c) => {
                progress.done(step, &format!("done in {:.1} s", c.seconds));
                commands.push(c);
            }
            Err(e) => {
                progress.done(step, "FAILED");
                return Err(e);
            }
        }
    }
    let rep = read_json(&work.join("nextpnr.json"))?;
    let fmax = rep["fmax"]
        .as_object()
        .and_then(|m| m.values().next())
        .and_then(|f| f["achieved"].as_f64())
        .ok_or_else(|| anyhow!("{}: no achieved Fmax", work.join("nextpnr.json").display()))?;
    let lc = &rep["utilization"]["ICESTORM_LC"];
    let lcs = (
        lc["used"].as_u64().ok_or_else(|| anyhow!("nextpnr.json: no ICESTORM_LC count"))?,
        lc["available"].as_u64().unwrap_or(0),
    );
    let icetime = std::fs::read_to_string(work.join("icetime.txt"))?;
    let fmax_icetime = icetime
        .lines()
        .find_map(|l| {
            let l = l.trim();
            let rest = l.strip_prefix("Total path delay:")?;
            let mhz = rest.split('(').nth(1)?.split_whitespace().next()?;
            mhz.parse::<f64>().ok()
        })
        .ok_or_else(|| anyhow!("{}: no \"Total path delay\" line", work.join("icetime.txt").display()))?;
    let bin = out.join("raytri.bin");
    std::fs::copy(work.join("raytri.bin"), &bin).with_context(|| format!("cannot write {}", bin.display()))?;
    let baud_actual = link.baud(BOARD_CLOCK_HZ);
    let b = Bitstream {
        bin,
        link,
        requested_baud: baud,
        baud: baud_actual,
        clock_mhz,
        lcs,
        fmax_nextpnr_mhz: fmax,
        fmax_icetime_mhz: fmax_icetime,
        commands,
        throughput: throughput(baud_actual, BOARD_CLOCK_HZ as f64),
    };
    std::fs::write(out.join("timing.md"), report_md(&b))?;
    std::fs::write(out.join("bitstream.json"), serde_json::to_string_pretty(&report_json(&b))? + "\n")?;
    check_timing(clock_mhz, fmax, fmax_icetime)
        .with_context(|| format!("reports: {}, {}", work.join("nextpnr.log").display(), work.join("icetime.txt").display()))?;
    Ok(b)
}

/// An error unless both Fmax figures reach the clock.
pub fn check_timing(clock_mhz: f64, fmax_nextpnr_mhz: f64, fmax_icetime_mhz: f64) -> Result<()> {
    if fmax_nextpnr_mhz < clock_mhz || fmax_icetime_mhz < clock_mhz {
        bail!(
            "timing not met at the board's {clock_mhz} MHz clock: nextpnr Fmax {fmax_nextpnr_mhz:.2} MHz, icetime \
             {fmax_icetime_mhz:.2} MHz; the bitstream would not run reliably"
        );
    }
    Ok(())
}

fn report_md(b: &Bitstream) -> String {
    let ok = |f: f64| if f >= b.clock_mhz { "met" } else { "NOT MET" };
    let mut s = format!(
        "# raytri bitstream: iCE40-HX8K Breakout Board\n\n\
         Made by `raytri bitstream --board hx8k-breakout --baud {}`; flash with `iceprog raytri.bin`.\n\n\
         | figure | value |\n|---|---:|\n\
         | clock | {} MHz (the board's oscillator, no PLL) |\n\
         | logic cells | {} / {} |\n\
         | Fmax, nextpnr-ice40 post-route | {:.2} MHz ({}) |\n\
         | Fmax, icetime estimate | {:.2} MHz ({}) |\n\
         | link | {} clocks per bit = {:.0} baud, 8N1 |\n\
         | link limit | {:.0} tests/s |\n\
         | accelerator limit at {} MHz | {:.0}–{:.0} tests/s |\n\n",
        b.requested_baud,
        b.clock_mhz,
        b.lcs.0,
        b.lcs.1,
        b.fmax_nextpnr_mhz,
        ok(b.fmax_nextpnr_mhz),
        b.fmax_icetime_mhz,
        ok(b.fmax_icetime_mhz),
        b.link.clocks_per_bit,
        b.baud,
        b.throughput.link,
        b.clock_mhz,
        b.throughput.accel_worst,
        b.throughput.accel_best,
    );
    s.push_str(&b.throughput.describe(b.baud, b.clock_mhz).replace('\n', "\n\n"));
    s.push_str("\n\n## Commands (in work/)\n\n");
    for c in &b.commands {
        s.push_str(&format!("- `{}` ({:.1} s)\n", c.argv.join(" "), c.seconds));
    }
    s
}

fn report_json(b: &Bitstream) -> Value {
    json!({
        "board": "hx8k-breakout",
        "clock_mhz": b.clock_mhz,
        "clocks_per_bit": b.link.clocks_per_bit,
        "baud": b.baud,
        "lcs_used": b.lcs.0,
        "lcs_available": b.lcs.1,
        "fmax_nextpnr_mhz": b.fmax_nextpnr_mhz,
        "fmax_icetime_mhz": b.fmax_icetime_mhz,
        "timing_met": b.fmax_nextpnr_mhz >= b.clock_mhz && b.fmax_icetime_mhz >= b.clock_mhz,
        "link_tests_per_s": b.throughput.link,
        "accel_tests_per_s_best": b.throughput.accel_best,
        "accel_tests_per_s_worst": b.throughput.accel_worst,
        "commands": b.commands.iter().map(|c| c.argv.join(" ")).collect::<Vec<_>>(),
    })
}
