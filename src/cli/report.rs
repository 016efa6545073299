//! `raytri report --out DIR` — every figure of the project, each from the
//! command that makes it, into DIR/results.md and DIR/results.json.
//!
//! Each step runs this same program as a child process with the arguments
//! printed above its table, so every table can be remade by pasting its
//! command; the child's progress goes to the terminal, its standard output
//! (the table) into the page. A step and its Markdown: `report/step.rs`;
//! the Summary table: `report/summary.rs`.
mod step;
mod summary;

use anyhow::{bail, Context, Result};
use raytri::figures::machine::{self, Machine};
use raytri::figures::throughput::Clock;
use serde_json::{json, Value};
use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::Instant;
use step::{demote, explore_step, not_run, quote, run_child, s, synth_sections, Step};
use summary::summary;

#[derive(clap::Args)]
#[command(
    about = "Every figure from its command: synth, throughput, bench, scenes into DIR/results.md and .json",
    long_about = "Runs, as child processes of this program, in this order:\n\n\
  1. raytri synth --out DIR/synth --seeds N --no-bars      (skipped with --synth-report or --fmax-mhz)\n\
  2. raytri throughput --synth-report DIR/synth/report.json --json DIR/throughput.json\n\
  3. raytri bench --runs R --vectors V --json DIR/bench.json\n\
  4. raytri scenes --clock-mhz FMAX\n\
  5. raytri render --scene S --out DIR/img/S.png … and raytri sim --vcd DIR/img/transaction.vcd (the pictures)\n\
  6. with --explore-json FILE: the table and picture of an existing `raytri explore` run\n\n\
and writes DIR/results.md: each table under the exact command that produced it, when it ran and how long \
it took, after a header with the date (UTC), the machine (nproc, CPU model from /proc/cpuinfo, memory, \
kernel), the versions of the tools and the commit. DIR/results.json holds the same, with the JSON of \
synth, throughput and bench. The README's results section is made from this page.\n\n\
A full run takes about 10 minutes on 2 cores (synthesis about 5, the benchmark about 4, the scenes under 1). \
Exits 1 if a step failed (the page is written anyway, with the failure in its section).",
    after_help = "Examples:\n  raytri report --out target/report\n  \
raytri report --out target/report --synth-report target/synth/report.json\n  \
raytri report --out target/quick --fmax-mhz 30 --bench-vectors 50 --bench-runs 1 --scenes default,cube"
)]
pub struct Args {
    /// Output directory (created if missing)
    #[arg(long, value_name = "DIR")]
    pub out: PathBuf,
    /// Take an existing `raytri synth` report.json instead of running synthesis
    #[arg(long, value_name = "FILE", conflicts_with = "fmax_mhz")]
    pub synth_report: Option<PathBuf>,
    /// No synthesis: compute the figures at this clock (MHz), said so on the page
    #[arg(long, value_name = "MHZ")]
    pub fmax_mhz: Option<f64>,
    /// nextpnr seeds of the synthesis run (its Fmax is their median)
    #[arg(long, default_value_t = 3, value_name = "N")]
    pub seeds: u64,
    /// `raytri bench --runs`
    #[arg(long, default_value_t = 5, value_name = "N")]
    pub bench_runs: usize,
    /// `raytri bench --vectors`
    #[arg(long, default_value_t = 2000, value_name = "N")]
    pub bench_vectors: usize,
    /// `raytri bench --engines` [default: all]
    #[arg(long, value_delimiter = ',', value_name = "LIST")]
    pub bench_engines: Vec<String>,
    /// `raytri scenes --scenes` [default: all four]
    #[arg(long, value_delimiter = ',', value_name = "LIST")]
    pub scenes: Vec<String>,
    /// `raytri scenes --width --height`, WxH [default: 400x300]
    #[arg(long, value_name = "WxH")]
    pub scenes_size: Option<String>,
    /// `raytri scenes --no-check` (skip the small render on the native simulation)
    #[arg(long)]
    pub no_scene_check: bool,
    /// Skip the pictures (DIR/img/: the scenes rendered with the golden engine, a waveform)
    #[arg(long)]
    pub no_pictures: bool,
    /// Add the design-space table of an existing `raytri explore` run (its explore.json;
    /// the picture goes to DIR/img/explore.svg)
    #[arg(long, value_name = "FILE")]
    pub explore_json: Option<PathBuf>,
    /// Also put the summary table into FILE (e.g. README.md), between the lines
    /// `<!-- results:begin -->` and `<!-- results:end -->`
    #[arg(long, value_name = "FILE")]
    pub readme: Option<PathBuf>,
}

/// The header line of the results page that fingerprints the synthesized
/// Verilog (see `raytri_flow::synth::design_hash`).
pub const DESIGNS_LINE: &str = "Synthesized Verilog (FNV-1a 64 of each file): ";


pub fn run(a: Args) -> Result<()> {
    if let Some(f) = a.fmax_mhz {
        Clock::given(f).context("--fmax-mhz")?;
    }
    std::fs::create_dir_all(&a.out).with_context(|| format!("cannot create {}", a.out.display()))?;
    let m = Machine::probe();
    let started = machine::utc_now();
    let t0 = Instant::now();
    let invocation = std::iter::once("raytri".to_string())
        .chain(std::env::args().skip(1).map(|x| quote(&x)))
        .collect::<Vec<_>>()
        .join(" ");
    let mut steps: Vec<Step> = Vec::new();

    // 1. Synthesis.
    let synth_report: Option<PathBuf> = match (&a.synth_report, a.fmax_mhz) {
        (Some(p), _) => {
            if !p.is_file() {
                bail!(
                    "--synth-report {}: no such file (make one with `raytri synth --out DIR`)",
                    p.display()
                );
            }
            Some(p.clone())
        }
        (None, Some(_)) => None,
        (None, None) => {
            let dir = a.out.join("synth");
            let mut st = run_child(
                "Synthesis",
                vec![
                    "synth".into(),
                    "--out".into(),
                    s(&dir),
                    "--seeds".into(),
                    a.seeds.to_string(),
                    "--no-bars".into(),
                ],
                Some(&dir.join("report.json")),
            )?;
            let md_path = dir.join("report.md");
            // A failed synthesis says so below; a finished one must have its report.
            let md = if st.ok {
                std::fs::read_to_string(&md_path)
                    .with_context(|| format!("the synthesis finished but {} cannot be read", md_path.display()))?
            } else {
                String::new()
            };
            st.markdown = format!(
                "{}\nThe full report, with the per-block breakdown, the critical paths and every tool command: `{}`.\n",
                synth_sections(&md),
                s(&dir.join("report.md"))
            ) + if st.ok {
                ""
            } else {
                "\n**Synthesis FAILED; see the terminal.**\n"
            };
            let ok = st.ok;
            steps.push(st);
            ok.then(|| dir.join("report.json"))
        }
    };
    if let (Some(p), true) = (&a.synth_report, steps.is_empty()) {
        // An existing report: its summary, with the command that made it.
        let md_path = p.with_file_name("report.md");
        let md = std::fs::read_to_string(&md_path)
            .with_context(|| format!("--synth-report {}: cannot read its report.md ({})", p.display(), md_path.display()))?;
        let text = std::fs::read_to_string(p).with_context(|| format!("--synth-report {}: cannot read it", p.display()))?;
        let json: Value = serde_json::from_str(&text).with_context(|| format!("--synth-report {}: not JSON", p.display()))?;
        let inv = json["invocation"]
            .as_str()
            .with_context(|| format!("--synth-report {}: field `invocation` missing or not a string", p.display()))?
            .to_string();
        let modified = std::fs::metadata(p)
            .and_then(|m| m.modified())
            .map_err(anyhow::Error::from)
            .and_then(|t| Ok(t.duration_since(std::time::UNIX_EPOCH)?))
            .map(|d| machine::utc(d.as_secs()))
            .with_context(|| format!("--synth-report {}: no modification time", p.display()))?;
        steps.push(Step {
            title: "Synthesis (existing report)".into(),
            args: inv.split_whitespace().skip(1).map(String::from).collect(),
            started: format!("earlier (report written {modified})"),
            seconds: 0.0,
            ok: true,
            markdown: format!(
                "Taken from `{}` (given with --synth-report; not rerun by this report).\n\n{}\nFull report: `{}`.\n",
                s(p),
                synth_sections(&md),
                s(&md_path)
            ),
            json: Some(json),
        });
    }

    // The clock for the scenes.
    let clock = match (&synth_report, a.fmax_mhz) {
        (Some(p), _) => Some(Clock::from_synth_report(p)?),
        (None, Some(f)) => Some(Clock::given(f)?),
        (None, None) => None,
    };

    // 2. Throughput.
    let tj = a.out.join("throughput.json");
    let mut targs = vec!["throughput".to_string()];
    match (&synth_report, a.fmax_mhz) {
        (Some(p), _) => targs.extend(["--synth-report".into(), s(p)]),
        (None, Some(f)) => targs.extend(["--fmax-mhz".into(), f.to_string()]),
        (None, None) => {}
    }
    if clock.is_some() {
        targs.extend(["--json".into(), s(&tj)]);
        let _ = std::fs::remove_file(&tj);
        steps.push(run_child("Throughput", targs, Some(&tj))?);
    } else {
        steps.push(not_run("Throughput", targs, "no clock: the synthesis failed"));
    }

    // 3. Simulation speed.
    let bj = a.out.join("bench.json");
    let _ = std::fs::remove_file(&bj);
    let mut bargs = vec![
        "bench".to_string(),
        "--runs".into(),
        a.bench_runs.to_string(),
        "--vectors".into(),
        a.bench_vectors.to_string(),
    ];
    if !a.bench_engines.is_empty() {
        bargs.extend(["--engines".into(), a.bench_engines.join(",")]);
    }
    bargs.extend(["--json".into(), s(&bj)]);
    steps.push(run_child("Simulation speed", bargs, Some(&bj))?);

    // 4. Scenes.
    let mut sargs = vec!["scenes".to_string()];
    if !a.scenes.is_empty() {
        sargs.extend(["--scenes".into(), a.scenes.join(",")]);
    }
    if let Some(sz) = &a.scenes_size {
        let (w, h) = sz
            .split_once(['x', 'X'])
            .with_context(|| format!("--scenes-size {sz:?}: expected WxH"))?;
        sargs.extend(["--width".into(), w.into(), "--height".into(), h.into()]);
    }
    if a.no_scene_check {
        sargs.push("--no-check".into());
    }
    match (&clock, &synth_report) {
        // The clock straight from the synthesis report, as its Fmax.
        (Some(_), Some(p)) => {
            sargs.extend(["--synth-report".into(), s(p)]);
            steps.push(run_child("Scenes", sargs, None)?);
        }
        (Some(c), None) => {
            sargs.extend(["--clock-mhz".into(), c.mhz.to_string()]);
            steps.push(run_child("Scenes", sargs, None)?);
        }
        (None, _) => steps.push(not_run("Scenes", sargs, "no clock: the synthesis failed")),
    }

    // 5. Pictures: the four scenes (golden engine) and one transaction's waveform.
    if !a.no_pictures {
        let img = a.out.join("img");
        std::fs::create_dir_all(&img).with_context(|| format!("cannot create {}", img.display()))?;
        let scenes: Vec<String> = if a.scenes.is_empty() {
            ["default", "cube", "teapot", "bunny"].map(String::from).to_vec()
        } else {
            a.scenes.clone()
        };
        for sc in scenes {
            let png = img.join(format!("{sc}.png"));
            let args = vec![
                "render".into(),
                "--scene".into(),
                sc.clone(),
                "--engine".into(),
                "golden".into(),
                "--width".into(),
                "400".into(),
                "--height".into(),
                "300".into(),
                "--out".into(),
                s(&png),
            ];
            let mut st = run_child(&format!("Picture: the {sc} scene"), args, None)?;
            st.markdown = format!("![{sc}](img/{sc}.png)\n\n```text\n{}```\n", st.markdown);
            steps.push(st);
        }
        let vcd = img.join("transaction.vcd");
        let mut st = run_child(
            "Picture: one transaction's waveform",
            vec!["sim".into(), "--vcd".into(), s(&vcd)],
            None,
        )?;
        st.markdown = format!(
            "```text\n{}```\n\n![the end of the transaction](img/transaction-done.svg)\n\n\
             The load: `img/transaction-load.svg`; the whole transaction: `img/transaction.svg`.\n",
            st.markdown
        );
        steps.push(st);
    }

    // 6. The design space, from an existing `raytri explore` run.
    if let Some(p) = &a.explore_json {
        steps.push(explore_step(p, &a.out)?);
    }

    // The page.
    let tools = machine::tool_versions();
    let commit = machine::commit();
    let mut md = String::new();
    let _ = writeln!(md, "# raytri results\n");
    let _ = writeln!(
        md,
        "Made by `{invocation}`, started {started}, {:.0} s in all. Every table below is the output of the \
         command above it, run by that report; paste a command to remake its table (`raytri` is \
         `cargo run --release --` in this checkout). Nothing on this page was typed by hand.\n",
        t0.elapsed().as_secs_f64()
    );
    let _ = writeln!(md, "- Machine: {}", m.line());
    let _ = writeln!(md, "- Source: {}", machine::source(commit.as_deref()));
    let _ = writeln!(md, "- Tools:");
    for (t, v) in &tools {
        let _ = writeln!(md, "  - `{t}`: {v}");
    }
    // Which Verilog the synthesis figures are of (testbench/docs.rs compares
    // these fingerprints with the design as it is now).
    if let Some(p) = &synth_report {
        let designs: Vec<String> = raytri_flow::synth::json::Report::read(p)?
            .designs
            .iter()
            .map(|d| format!("`{}` {}", d.name, d.verilog_fnv1a64))
            .collect();
        if !designs.is_empty() {
            let _ = writeln!(md, "- {DESIGNS_LINE}{}", designs.join(", "));
        }
    }
    if a.fmax_mhz.is_some() {
        let _ = writeln!(
            md,
            "- **Clock given by hand (--fmax-mhz {}): no synthesis ran; the rates are at that clock, not a measured Fmax.**",
            a.fmax_mhz.unwrap_or_default()
        );
    }
    let _ = writeln!(md);
    md.push_str(&summary(&steps, synth_report.as_deref())?);
    for (i, st) in steps.iter().enumerate() {
        let _ = writeln!(md, "## {}. {}\n", i + 1, st.title);
        let _ = writeln!(md, "```sh\n{}\n```\n", st.command());
        let _ = writeln!(
            md,
            "Ran {}{}{}.\n",
            st.started,
            if st.seconds > 0.0 {
                format!(", {:.1} s", st.seconds)
            } else {
                String::new()
            },
            if st.ok { "" } else { ", **FAILED**" }
        );
        md.push_str(&demote(&st.markdown));
        md.push('\n');
    }
    let md_path = a.out.join("results.md");
    std::fs::write(&md_path, &md).with_context(|| format!("cannot write {}", md_path.display()))?;
    let j = json!({
        "invocation": invocation,
        "started": started,
        "seconds": t0.elapsed().as_secs_f64(),
        "machine": m.to_json(),
        "commit": commit,
        "tools": tools.iter().map(|(t, v)| json!({"name": t, "version": v})).collect::<Vec<_>>(),
        "clock_mhz": clock.as_ref().map(|c| c.mhz),
        "clock_source": clock.as_ref().map(|c| c.source.clone()),
        "steps": steps.iter().map(|st| json!({
            "title": st.title, "command": st.command(), "started": st.started, "seconds": st.seconds,
            "ok": st.ok, "markdown": st.markdown, "json": st.json,
        })).collect::<Vec<_>>(),
    });
    let json_path = a.out.join("results.json");
    super::throughput::write_json(&json_path, &j)?;
    println!("wrote {} and {}", md_path.display(), json_path.display());
    if let Some(r) = &a.readme {
        let text = std::fs::read_to_string(r).with_context(|| format!("cannot read {}", r.display()))?;
        let page = md_path.display().to_string();
        let block = raytri::figures::readme_block(&md, &page).context("results.md has no summary")?;
        let new = raytri::figures::replace_block(&text, &block).with_context(|| {
            format!("{} has no `{}` … `{}` block to replace", r.display(), raytri::figures::README_BEGIN, raytri::figures::README_END)
        })?;
        std::fs::write(r, new).with_context(|| format!("cannot write {}", r.display()))?;
        println!("updated the results block of {}", r.display());
    }
    let failed: Vec<&str> = steps.iter().filter(|st| !st.ok).map(|st| st.title.as_str()).collect();
    if !failed.is_empty() {
        bail!("step(s) failed: {} (see {})", failed.join(", "), md_path.display());
    }
    Ok(())
}
