//! `raytri bench` — simulation speed of every engine on the same vectors,
//! with a bit-for-bit check of their answers against the golden model.
use super::throughput::write_json;
use anyhow::{bail, Result};
use raytri::figures::bench;
use std::path::PathBuf;

#[derive(clap::Args)]
#[command(
    about = "Simulation speed: golden model, native Rust-HDL, Icarus, Verilator on the same vectors, checked against golden",
    long_about = "Runs the same random intersection requests (raytri_sim::rti_cases::random_mix, fixed seed) \
through the golden model, the native Rust-HDL simulation, and the emitted Verilog under Icarus (request \
testbench, files) and Verilator (in process) — the simulators through the serial protocol, back to back, and prints a Markdown table: build time (apart; \
by default a cold build into a fresh cache entry, removed afterwards), the median run time of --runs runs, \
intersections/s, simulated clock cycles/s, and the ratios to the slowest and the fastest engine. Every run of \
every engine is compared with the golden model bit for bit (collision_o, data_o) and each simulator's \
latencies with the cycle model; the table says whether they agree.\n\n\
A simulator that is not installed gets a `not run` row with the install command. Exit status: 1 if an engine \
failed or disagreed with the golden model, or (with CI=true) if one could not run; else 0.\n\n\
Each run's CPU time (this thread and its child processes) is given beside its wall time: the engine's \
cost on one core, whatever else the machine runs.\n\n\
Time, on 2 cores: the native simulation runs about 1,500 requests/s, Icarus about 65/s, Verilator (in \
process) about 100,000/s, so the default (2000 requests, 5 runs, plus as many one-request runs) takes \
about 3 minutes, nearly all of it Icarus, with the cold Verilator build (about 15-30 s).",
    after_help = "Example: raytri bench --vectors 200 --runs 3 --engines golden,native,verilator --json target/bench.json"
)]
pub struct Args {
    /// Runs per engine; the table gives the median
    #[arg(long, default_value_t = 5, value_name = "N")]
    pub runs: usize,
    /// Requests per run
    #[arg(long, default_value_t = 2000, value_name = "N")]
    pub vectors: usize,
    /// Seed of the requests
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Engines, comma separated (golden, native, icarus, verilator)
    #[arg(long, value_delimiter = ',', default_value = "golden,native,icarus,verilator")]
    pub engines: Vec<String>,
    /// Take Icarus' and Verilator's builds from the cache under target/sim-cache instead of a cold build
    #[arg(long)]
    pub cached_build: bool,
    /// Also write the figures as JSON
    #[arg(long, value_name = "FILE")]
    pub json: Option<PathBuf>,
    /// No progress lines
    #[arg(long)]
    pub quiet: bool,
}

pub fn run(a: Args) -> Result<()> {
    if a.runs == 0 {
        bail!("--runs must be at least 1");
    }
    if a.vectors == 0 {
        bail!("--vectors must be at least 1");
    }
    let engines = a
        .engines
        .iter()
        .map(|n| bench::engine(n.trim(), !a.cached_build))
        .collect::<Result<Vec<_>>>()?;
    let engines: Vec<&dyn raytri_sim::dut::OpenDut> = engines.iter().map(|e| e as _).collect();
    let quiet = a.quiet;
    let say = move |s: &str| {
        if !quiet {
            eprintln!("raytri bench: {s}");
        }
    };
    say(&format!(
        "{} requests (seed {}), {} run(s) per engine: {}",
        a.vectors,
        a.seed,
        a.runs,
        a.engines.join(", ")
    ));
    let b = bench::run(&engines, a.vectors, a.seed, a.runs, &say);
    print!("{}", b.to_markdown());
    if let Some(p) = &a.json {
        write_json(p, &b.to_json())?;
        say(&format!("wrote {}", p.display()));
    }
    let mut problems = Vec::new();
    if !b.all_agree() {
        problems.push("an engine disagreed with the golden model".to_string());
    }
    for r in b.failed() {
        problems.push(format!("{} failed", r.name));
    }
    let ci = std::env::var("CI").is_ok_and(|v| v == "true");
    for r in b.unavailable() {
        if ci {
            problems.push(format!(
                "{} could not run (CI=true: a missing tool is a failure)",
                r.name
            ));
        } else {
            eprintln!("raytri bench: note: {} could not run here (see its row)", r.name);
        }
    }
    if !problems.is_empty() {
        bail!("{}", problems.join("; "));
    }
    Ok(())
}
