//! The open synthesis flow behind `raytri synth` (see `synth/README.md`).
//!
//! For every design of [`raytri_rtl::emit::all_designs`] it writes the
//! emitted Verilog into `DIR/<design>/`, runs the scripts of `synth/` there
//! with Yosys and the nextpnr of the [`Target`] (iCE40 HX8K by default, or
//! an ECP5), and gathers what they print into a [`Report`]
//! (`DIR/report.md`, `DIR/report.json`):
//!
//! | step      | script         | what it gives                                        |
//! |-----------|----------------|------------------------------------------------------|
//! | `generic` | `generic.ys`   | generic cell counts, `check -assert`, latches        |
//! | `asic`    | `asic.ys`      | flat area in NAND2 equivalents on `synth/cells.lib`  |
//! | `cmos`    | `cmos.ys`      | `stat -tech cmos` transistors / 4 (second method)    |
//! | `hier`    | `hier.ys`      | the same mapping with the hierarchy kept: per block  |
//! | `ice40`   | `ice40.ys`     | `synth_ice40` cells and the netlist for nextpnr      |
//! | `ecp5`    | `ecp5.ys`      | instead, for an ECP5 target: the products, `synth_ecp5` |
//! | `pnr-sN`  | (command line) | nextpnr of the target, seed N: cells, Fmax, path     |
//!
//! Every command is recorded with its working directory, so the report can
//! be reproduced by hand. Nothing is written outside `DIR`.
use anyhow::{bail, Context, Result};
use std::path::{Path, PathBuf};

mod exec;
mod options;
mod parse;
mod report;
mod target;
mod tool;
use exec::*;
pub(crate) use exec::run_cmd;
pub use parse::parse_pnr;
pub use exec::{CommandRun, Progress};
pub use options::Options;
pub use parse::{device_utilisation, liberty_areas};
pub use parse::condense;
use parse::*;
pub use report::*;
pub use target::{Bar, Family, Target, DEVICE, FMAX_BAR_MHZ, NAND2_BAR, PACKAGE};
pub use tool::{install_hint, require_tool, Tool};

/// The cell library (areas in NAND2 equivalents) and its Verilog models.
pub const CELLS_LIB: &str = include_str!("../../synth/cells.lib");
pub const CELLS_V: &str = include_str!("../../synth/cells.v");
/// The Yosys scripts, with `{top}` standing for the top module: four for
/// every target, then one per family ([`Target::step`]; [`scripts`]).
pub const SCRIPTS: [(&str, &str); 6] = [
    ("generic", include_str!("../../synth/generic.ys")),
    ("asic", include_str!("../../synth/asic.ys")),
    ("cmos", include_str!("../../synth/cmos.ys")),
    ("hier", include_str!("../../synth/hier.ys")),
    ("ice40", include_str!("../../synth/ice40.ys")),
    ("ecp5", include_str!("../../synth/ecp5.ys")),
];

/// The scripts a run on `target` runs: the four of every target and the
/// target family's mapping.
pub fn scripts(target: Target) -> Vec<(&'static str, &'static str)> {
    SCRIPTS
        .into_iter()
        .filter(|(step, _)| *step == target.step() || Target::ALL.iter().all(|t| t.step() != *step))
        .collect()
}

// ---------------------------------------------------------------------------
// The flow
// ---------------------------------------------------------------------------

/// Runs `synth/<step>.ys` on `design`: with the target's own Yosys for its
/// mapping step ([`Target::yosys`]), Debian's `yosys` for the others.
fn yosys_step(out: &Path, design: &str, step: &str, target: Target, progress: &Progress) -> Result<CommandRun> {
    let label = format!("{design}/{step}");
    progress.start(&label);
    let yosys = if step == target.step() { target.yosys() } else { "yosys" };
    let argv = strs(&[yosys, "-q", "-l", &format!("{step}.log"), "-s", &format!("{step}.ys")]);
    let r = run_cmd(out, design, step, &argv, &format!("{step}.log"), progress, &label);
    match &r {
        Ok(c) => progress.done(&label, &format!("done in {:.1} s", c.seconds)),
        Err(_) => progress.done(&label, "FAILED"),
    }
    r
}

/// nextpnr of `target` on the netlist of its mapping step, seed `seed`
/// (every path relative to the design's folder, its working directory: the
/// YoWASP tools see nothing else).
fn pnr_step(out: &Path, design: &str, seed: u64, freq: f64, target: Target, progress: &Progress) -> Result<(CommandRun, PnrRun)> {
    let step = format!("pnr-s{seed}");
    let label = format!("{design}/{step}");
    progress.start(&label);
    let log = format!("nextpnr_seed{seed}.log");
    let report = format!("nextpnr_seed{seed}.json");
    let argv = vec![
        target.nextpnr().to_string(),
        format!("--{}", target.device()),
        "--package".into(),
        target.package().into(),
        "--json".into(),
        format!("{design}_{}.json", target.step()),
        "--freq".into(),
        fmt_num(freq),
        "--seed".into(),
        seed.to_string(),
        "--timing-allow-fail".into(),
        "--report".into(),
        report.clone(),
        "--detailed-timing-report".into(),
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
    let run = parse_pnr(&out.join(design).join(&report), seed, &log, target.family(), Some(1000.0 / freq))?;
    progress.done(
        &label,
        &format!("done in {:.1} s, Fmax {:.2} MHz", c.seconds, run.fmax_mhz),
    );
    Ok((c, run))
}

/// Runs the whole flow into `opts.out` and writes `report.md` and
/// `report.json` there. Returns the report (bars are not enforced here).
pub fn run(opts: &Options, invocation: &str, progress: &Progress) -> Result<Report> {
    let tools = required_tools(opts)?;
    let all = raytri_rtl::emit::all_designs_for(&opts.config);
    let names: Vec<&str> = all.iter().map(|(n, _)| *n).collect();
    for d in &opts.designs {
        if !names.contains(&d.as_str()) {
            bail!("unknown design `{d}`; the designs are: {}", names.join(", "));
        }
    }
    let designs: Vec<(String, String)> = all
        .into_iter()
        .filter(|(n, _)| opts.designs.is_empty() || opts.designs.iter().any(|d| d == n))
        .map(|(n, v)| (n.to_string(), v))
        .collect();
    run_designs(opts, &designs, tools, invocation, progress)
}

/// The tools a run of `opts` needs, with their versions: `yosys`, the
/// target's Yosys if it is another, and its nextpnr unless no seed is run.
pub fn required_tools(opts: &Options) -> Result<Vec<Tool>> {
    let t = opts.target;
    let mut tools = vec![require_tool("yosys")?];
    if t.yosys() != "yosys" {
        tools.push(require_tool(t.yosys())?);
    }
    if !opts.seeds.is_empty() {
        tools.push(require_tool(t.nextpnr())?);
    }
    Ok(tools)
}

/// The flow of [`run`] on designs given as (top module name, Verilog text),
/// e.g. one configuration's accelerator (`raytri explore`); `opts.designs`
/// is not consulted. `tools` are the versions [`run`] found.
pub fn run_designs(
    opts: &Options,
    designs: &[(String, String)],
    tools: Vec<Tool>,
    invocation: &str,
    progress: &Progress,
) -> Result<Report> {
    let out = &opts.out;
    let target = opts.target;
    write_inputs(out, designs, target)?;
    let steps = scripts(target);
    let areas = liberty_areas(CELLS_LIB);
    progress.line(&format!(
        "{} design(s): {}; target {}; {} Yosys steps, {} nextpnr runs, {} at a time; outputs in {}",
        designs.len(),
        designs.iter().map(|d| d.0.as_str()).collect::<Vec<_>>().join(", "),
        target,
        designs.len() * steps.len(),
        designs.len() * opts.seeds.len(),
        opts.jobs.max(1),
        out.display()
    ));

    // Phase 1: the Yosys steps. Phase 2: nextpnr (needs ice40's netlist).
    let mut jobs1: Vec<(String, String)> = Vec::new();
    for (name, _) in designs {
        for (step, _) in &steps {
            jobs1.push((name.to_string(), step.to_string()));
        }
    }
    let r1 = pool(opts.jobs, &jobs1, |(d, s)| yosys_step(out, d, s, target, progress))?;
    let mut commands = Vec::new();
    for r in r1 {
        commands.push(r?);
    }
    let mut jobs2: Vec<(String, u64)> = Vec::new();
    for (name, _) in designs {
        for &seed in &opts.seeds {
            jobs2.push((name.to_string(), seed));
        }
    }
    let r2 = pool(opts.jobs, &jobs2, |(d, seed)| {
        pnr_step(out, d, *seed, opts.freq_mhz, target, progress)
    })?;
    let mut reports = Vec::new();
    for (name, _) in designs {
        reports.push(collect(out, name, &areas, target)?);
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
    std::fs::write(
        out.join("report.json"),
        serde_json::to_string_pretty(&report.to_json())? + "\n",
    )?;
    Ok(report)
}

/// The files a target's mapping step leaves in a design's folder: its
/// netlist for nextpnr, its `stat`, its log (and on ECP5 the products).
fn mapping_outputs(design: &str, target: Target) -> Vec<String> {
    let step = target.step();
    let mut v = vec![format!("{design}_{step}.json"), format!("{step}_stat.json"), format!("{step}.log")];
    if target.family() == Family::Ecp5 {
        v.push("ecp5_products.txt".into());
    }
    v
}

/// The target's own steps alone on designs given as (top module name,
/// Verilog text), into `opts.out`: its mapping ([`Target::step`]) and
/// nextpnr with every seed, for a run whose target-independent figures
/// (NAND2 area, the netlist) come from another run of the flow (`raytri
/// explore`'s further targets). `mapped`: the folder of an earlier run of
/// the same family on these designs, whose mapping is copied instead of
/// made again (the script is the family's, not the device's). Returns each
/// design's FPGA figures (its other fields empty) and the commands run; no
/// report file is written. A nextpnr that fails is an error
/// ([`over_capacity`] tells whether the design did not fit).
pub fn run_fpga(
    opts: &Options,
    designs: &[(String, String)],
    mapped: Option<&Path>,
    progress: &Progress,
) -> Result<(Vec<DesignReport>, Vec<CommandRun>)> {
    let (out, target) = (&opts.out, opts.target);
    write_inputs(out, designs, target)?;
    let mut commands = Vec::new();
    for (name, _) in designs {
        match mapped {
            Some(from) => {
                for f in mapping_outputs(name, target) {
                    let (a, b) = (from.join(name).join(&f), out.join(name).join(&f));
                    std::fs::copy(&a, &b).with_context(|| format!("cannot copy {} to {}", a.display(), b.display()))?;
                }
                progress.line(&format!("{name}/{}: the mapping of {} reused", target.step(), from.display()));
            }
            None => commands.push(yosys_step(out, name, target.step(), target, progress)?),
        }
    }
    let jobs: Vec<(String, u64)> =
        designs.iter().flat_map(|(n, _)| opts.seeds.iter().map(move |&s| (n.clone(), s))).collect();
    let runs = pool(opts.jobs, &jobs, |(d, seed)| pnr_step(out, d, *seed, opts.freq_mhz, target, progress))?;
    let mut reports = Vec::new();
    for (name, _) in designs {
        let mut d = parse::design_report(&out.join(name), name, target)?;
        parse::collect_fpga(&out.join(name), name, target, &mut d)?;
        reports.push(d);
    }
    for (job, r) in jobs.iter().zip(runs) {
        let (c, run) = r?;
        commands.push(c);
        if let Some(d) = reports.iter_mut().find(|d| d.name == job.0) {
            d.pnr.push(run);
        }
    }
    Ok((reports, commands))
}

/// The nextpnr log of each seed of `design` in `out`.
fn pnr_log(out: &Path, design: &str, seed: u64) -> PathBuf {
    out.join(design).join(format!("nextpnr_seed{seed}.log"))
}

/// Removes the nextpnr logs an earlier run left in `out`, so that
/// [`over_capacity`] reads only this run's.
pub fn clear_pnr_logs(out: &Path, design: &str, seeds: &[u64]) {
    for &s in seeds {
        let _ = std::fs::remove_file(pnr_log(out, design, s));
    }
}

/// What of the device a design placed on `target` in `out` over-fills:
/// every cell type whose use exceeds the device's in the "Device
/// utilisation" of a nextpnr log of `seeds` (as `TYPE used/available (N %)`),
/// empty when the design fits or nextpnr did not get so far.
pub fn over_capacity(out: &Path, design: &str, seeds: &[u64]) -> Vec<String> {
    let mut v: Vec<String> = Vec::new();
    for &s in seeds {
        let log = std::fs::read_to_string(pnr_log(out, design, s)).unwrap_or_default();
        for (cell, used, avail) in parse::device_utilisation(&log) {
            let line = format!("{cell} {used}/{avail} ({:.0} %)", used as f64 * 100.0 / avail.max(1) as f64);
            if used > avail && !v.contains(&line) {
                v.push(line);
            }
        }
    }
    v
}

/// Writes what the flow reads into `out`: the cell library and its models,
/// and for each design (top module name, Verilog text) `out/<design>/`
/// with its Verilog and the scripts of `target`.
fn write_inputs(out: &Path, designs: &[(String, String)], target: Target) -> Result<()> {
    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    std::fs::write(out.join("cells.lib"), CELLS_LIB)?;
    std::fs::write(out.join("cells.v"), CELLS_V)?;
    for (name, text) in designs {
        let dir = out.join(name);
        std::fs::create_dir_all(&dir).with_context(|| format!("cannot create {}", dir.display()))?;
        std::fs::write(dir.join(format!("{name}.v")), text)?;
        for (step, script) in scripts(target) {
            std::fs::write(dir.join(format!("{step}.ys")), script.replace("{top}", name))?;
        }
    }
    Ok(())
}

/// Where the `asic` step leaves the flat gate-level netlist of design `top`
/// in the flow's directory `out`: `out/<top>/<top>_cells.v` (`write_verilog
/// -noattr`), a netlist of the cells of `cells.lib`, modelled by [`CELLS_V`].
pub fn netlist_path(out: &Path, top: &str) -> PathBuf {
    out.join(top).join(format!("{top}_cells.v"))
}

/// The `asic` step alone on `verilog` (top module `top`) in `out`: the flat
/// gate-level netlist on `cells.lib` ([`netlist_path`]), without the other
/// steps and nextpnr (what a gate-level simulation needs). Returns its path.
pub fn asic_netlist(out: &Path, top: &str, verilog: &str) -> Result<PathBuf> {
    require_tool("yosys")?;
    write_inputs(out, &[(top.to_string(), verilog.to_string())], Target::default())?;
    yosys_step(out, top, "asic", Target::default(), &Progress::new(true))?;
    let path = netlist_path(out, top);
    if !path.is_file() {
        bail!("yosys asic.ys wrote no {} (see {})", path.display(), out.join(top).join("asic.log").display());
    }
    Ok(path)
}

/// Runs `f` on every job, `n` at a time (a rayon pool of `n` threads);
/// results in job order.
fn pool<J: Sync, R: Send>(n: usize, jobs: &[J], f: impl Fn(&J) -> R + Sync + Send) -> Result<Vec<R>> {
    use rayon::prelude::*;
    let threads = rayon::ThreadPoolBuilder::new()
        .num_threads(n.max(1))
        .build()
        .context("cannot start the job pool")?;
    Ok(threads.install(|| jobs.par_iter().with_max_len(1).map(&f).collect()))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BTreeMap;

    /// A stat or nextpnr JSON with a field missing or malformed is an error
    /// naming the file and the field, never a count of 0.
    #[test]
    fn a_missing_or_malformed_field_is_named() {
        let f = std::path::Path::new("x/asic_stat.json");
        let ok = serde_json::json!({"modules": {"\\top": {"num_cells_by_type": {"DFF": 3}}}});
        assert_eq!(parse::stat_cells(f, &ok).unwrap()["top"]["DFF"], 3);
        for (bad, field) in [
            (serde_json::json!({"modules": {"\\top": {"num_cells_by_type": {"DFF": "3"}}}}), "modules.\\top.num_cells_by_type.DFF"),
            (serde_json::json!({"modules": {"\\top": {}}}), "modules.\\top.num_cells_by_type"),
            (serde_json::json!({}), "modules"),
        ] {
            let e = format!("{:#}", parse::stat_cells(f, &bad).unwrap_err());
            assert!(e.contains("x/asic_stat.json") && e.contains(&format!("field `{field}`")), "{e}");
        }
        let dir = std::env::temp_dir().join(format!("raytri-parse-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("pnr.json");
        let path = serde_json::json!([{"type": "routing", "net": "a", "delay": 1.0}]);
        for (util, field) in [
            (serde_json::json!({"ICESTORM_LC": {"available": 7680}}), "utilization.ICESTORM_LC.used"),
            (serde_json::Value::Null, "utilization"),
        ] {
            let mut j = serde_json::json!({
                "fmax": {"clk": {"achieved": 30.0}},
                "critical_paths": [{"from": "posedge clk", "to": "posedge clk", "path": path}],
            });
            if !util.is_null() {
                j["utilization"] = util;
            }
            std::fs::write(&p, j.to_string()).unwrap();
            let e = format!("{:#}", parse::parse_pnr(&p, 1, "", Family::Ice40, None).unwrap_err());
            assert!(e.contains(&p.display().to_string()) && e.contains(&format!("field `{field}`")), "{e}");
        }
        let _ = std::fs::remove_dir_all(&dir);
    }

    /// The register groups over the constraint: both nextpnr formats of an
    /// arrival (a number, a [min, max] pair), bits of one register together
    /// at their worst, other clocks and groups within the period left out,
    /// slowest first; a report without the detailed timing is an error.
    #[test]
    fn over_constraint_groups_the_slow_registers() {
        let dir = std::env::temp_dir().join(format!("raytri-over-test-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let p = dir.join("pnr.json");
        let ep = |cell: &str, delay: serde_json::Value, event: &str| serde_json::json!({"cell": cell, "port": "DI", "event": event, "delay": delay});
        let clk = "posedge clk";
        let j = serde_json::json!({
            "fmax": {"clk": {"achieved": 80.0}},
            "utilization": {"TRELLIS_COMB": {"used": 10, "available": 100}},
            "critical_paths": [{"from": clk, "to": clk, "path": [{"type": "routing", "net": "a", "delay": 12.5}]}],
            "detailed_net_timings": [
                {"event": clk, "net": "n1", "endpoints": [
                    ep("round.r_pack_n_TRELLIS_FF_Q", serde_json::json!([4.0, 12.5]), clk),
                    ep("round.r_pack_n_TRELLIS_FF_Q_1", serde_json::json!(11.0), clk),
                    ep("adds.aligned_i_TRELLIS_FF_Q", serde_json::json!(10.5), clk),
                    ep("slow.other_clock", serde_json::json!(50.0), "posedge clk2"),
                ]},
                {"event": "posedge clk2", "net": "n2", "endpoints": [ep("launched.elsewhere", serde_json::json!(40.0), clk)]},
                {"event": clk, "net": "n3", "endpoints": [ep("fast.q_TRELLIS_FF_Q", serde_json::json!(9.9), clk)]},
            ],
        });
        std::fs::write(&p, j.to_string()).unwrap();
        let r = parse::parse_pnr(&p, 1, "", Family::Ecp5, Some(10.0)).unwrap();
        assert_eq!(r.over_constraint, vec![("round.r_pack_n…".to_string(), 12.5), ("adds.aligned_i…".to_string(), 10.5)]);
        assert!(parse::parse_pnr(&p, 1, "", Family::Ecp5, Some(20.0)).unwrap().over_constraint.is_empty());
        let mut bare = j.clone();
        bare.as_object_mut().unwrap().remove("detailed_net_timings");
        std::fs::write(&p, bare.to_string()).unwrap();
        let e = format!("{:#}", parse::parse_pnr(&p, 1, "", Family::Ecp5, Some(10.0)).unwrap_err());
        assert!(e.contains("detailed_net_timings"), "{e}");
        assert!(parse::parse_pnr(&p, 1, "", Family::Ecp5, None).unwrap().over_constraint.is_empty());
        let _ = std::fs::remove_dir_all(&dir);
    }

    /// nextpnr's device utilisation, over 100 % as well (HX1K's 1,280
    /// LCs): every row read, and nothing after the block.
    #[test]
    fn device_utilisation_reads_every_row() {
        let log = "Info: Packing done.\nInfo: Device utilisation:\nInfo: \t         ICESTORM_LC:  5794/ 1280   452%\n\
                   Info: \t               SB_IO:    69/  112    61%\n\nInfo: Placed 0 cells based on constraints.\n";
        assert_eq!(
            device_utilisation(log),
            [("ICESTORM_LC".to_string(), 5794, 1280), ("SB_IO".to_string(), 69, 112)]
        );
        assert!(device_utilisation("Info: no such block\n").is_empty());
    }

    #[test]
    fn liberty_areas_reads_every_cell() {
        let a = liberty_areas(CELLS_LIB);
        assert_eq!(a.get("NAND2"), Some(&1.0));
        assert_eq!(a.get("DFF"), Some(&5.6667));
        for c in [
            "INV", "BUF", "NOR2", "AOI21", "OAI21", "AOI22", "OAI22", "XOR2", "XNOR2", "MUX2",
        ] {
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
    fn condense_cuts_ecp5_suffixes() {
        assert_eq!(condense("miss.q_TRELLIS_FF_Q_1_DI_LUT4_Z_D_LUT4_D_Z_LUT4_Z_1_C[3]"), "miss.q…");
        assert_eq!(condense("fpu.round.x_LUT4_Z_C_CCU2C_S1_CIN[2]"), "fpu.round.x…");
        assert_eq!(condense("fpu.mul.hh_MULT18X18D_P9"), "fpu.mul.hh…");
    }

    #[test]
    fn each_target_runs_the_common_steps_and_its_own_mapping() {
        let names = |t: Target| scripts(t).into_iter().map(|(s, _)| s).collect::<Vec<_>>();
        assert_eq!(names(Target::Ice40Hx8k), ["generic", "asic", "cmos", "hier", "ice40"]);
        assert_eq!(names(Target::Ecp5_85f), ["generic", "asic", "cmos", "hier", "ecp5"]);
        assert_eq!(names(Target::Ecp5_25f), names(Target::Ecp5_85f));
    }

    #[test]
    fn products_count_the_dsp_blocks_of_their_line() {
        let listed = "top/$flatten\\fpu.\\mul.$top.v:3$mul$12\ntop/$top.v:2$mul$7\n";
        let verilog = "module top;\n  assign p = a * b;\n    ll = al * bl;\nendmodule\n";
        let dsp = |src: &str| serde_json::json!({"type": "MULT18X18D", "attributes": {"src": src}});
        let module = serde_json::json!({"cells": {
            "fpu.mul.ll_MULT18X18D_P9": dsp("top.v:3.14-3.21|/share/mul2dsp.v:255.6-259.5"),
            "fpu.mul.ll_MULT18X18D_P9_1": dsp("top.v:3.14-3.21|/share/mul2dsp.v:80.6-84.5"),
            "x_MULT18X18D": dsp("other.v:9.1-9.2"),
            "y_LUT4": {"type": "LUT4", "attributes": {"src": "top.v:2.1-2.9"}},
        }});
        let (p, unattributed) = parse::products(listed, verilog, &module);
        let got: Vec<(&str, &str, &str, u64)> =
            p.iter().map(|p| (p.instance.as_str(), p.line.as_str(), p.verilog.as_str(), p.dsp_blocks)).collect();
        assert_eq!(got, [("", "top.v:2", "assign p = a * b;", 0), ("fpu.mul", "top.v:3", "ll = al * bl;", 2)]);
        assert_eq!(unattributed, 1);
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
