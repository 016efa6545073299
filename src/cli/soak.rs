//! `raytri soak` — a long randomized run of the accelerator through Verilator.
use anyhow::{bail, Result};
use indicatif::{ProgressBar, ProgressStyle};
use rand::{rngs::StdRng, SeedableRng};
use raytri::golden::{cycle, model};
use raytri::sim::rti_cases;
use raytri::sim::rti_driver;
use raytri::sim::rti_plan::{self, Expected, Options};
use raytri::sim::verilog::{self, Simulator};
use std::time::Instant;

#[derive(clap::Args)]
#[command(
    about = "Soak the accelerator: millions of random transactions through Verilator",
    long_about = "Runs N random transactions — every stimulus category of sim/rti_cases.rs, mixed — through \
the emitted Verilog under Verilator (the fastest simulator), with the full protocol stress of the \
testbench (random gaps, data_av_i/data_i noise while busy, back-to-back transactions, resets in every \
phase), in chunks. Every output bit and every latency is checked, cycle by cycle, against the golden \
model and its cycle model. Prints the mismatches (or 0) and the throughput; exits 1 on any mismatch."
)]
pub struct Args {
    /// Transactions to run
    #[arg(long, default_value_t = 1_000_000)]
    pub transactions: u64,
    /// Random seed (the run is reproducible from it)
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Transactions per Verilator run
    #[arg(long, default_value_t = 20_000)]
    pub chunk: u64,
    /// Plain protocol only (no gaps, noise or resets)
    #[arg(long)]
    pub plain: bool,
}

fn expected(w: &[u32; 15]) -> Expected {
    let o = model::intersect_words(w);
    Expected { collision: o.collision(), data: o.data_o, latency: cycle::latency(o.exit), exit: o.exit.name() }
}

pub fn run(a: Args) -> Result<()> {
    if a.chunk == 0 {
        bail!("--chunk must be at least 1");
    }
    verilog::require(Simulator::Verilator)?;
    let t_build = Instant::now();
    let bench = verilog::build(Simulator::Verilator, &rti_driver::bench(false))?;
    eprintln!("Verilator build: {:.1} s (cached under {})", t_build.elapsed().as_secs_f64(), bench.dir.display());
    // This process's own directory (concurrent soaks must not share files).
    let dir = rti_driver::run_dir(&format!("soak-{}", std::process::id()));
    let bar = ProgressBar::new(a.transactions);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} transactions, {per_sec}, ETA {eta} {msg}")
            .unwrap(),
    );
    let opt = if a.plain { Options::plain() } else { Options::stress() };
    let mut rng = StdRng::seed_from_u64(a.seed);
    let (mut done, mut cycles, mut failures, mut completed) = (0u64, 0u64, 0usize, 0u64);
    let mut exits = std::collections::BTreeMap::new();
    let t = Instant::now();
    let mut shown = 0;
    while done < a.transactions {
        let n = a.chunk.min(a.transactions - done) as usize;
        let txns = rti_cases::random_mix(&mut rng, n);
        let plan = rti_plan::plan(&txns, &expected, &opt, &mut rng);
        let log = rti_driver::run_compiled(&bench, &plan.trace, &dir, None)?;
        let fails = rti_plan::score(&plan, &log, 20);
        for f in &fails {
            if shown < 20 {
                bar.println(format!("MISMATCH chunk at transaction {done}, cycle {}: {}", f.cycle, f.what));
                if let Some(i) = f.txn {
                    let w: Vec<String> = plan.txns[i].words.iter().map(|x| format!("{x:08x}")).collect();
                    bar.println(format!("  case: {}", w.join(" ")));
                }
                shown += 1;
            }
        }
        failures += fails.len();
        for p in &plan.txns {
            if p.done.is_some() {
                completed += 1;
                *exits.entry(p.expected.exit).or_insert(0u64) += 1;
            }
        }
        cycles += plan.trace.cycles();
        done += n as u64;
        bar.set_position(done);
        bar.set_message(format!("{failures} mismatches"));
    }
    bar.finish();
    let secs = t.elapsed().as_secs_f64();
    println!(
        "soak: {done} transactions ({completed} completed, {} interrupted by rst), seed {}, {} protocol, \
         {cycles} cycles through Verilator in {secs:.1} s ({:.0} transactions/s, {:.2} M cycles/s)",
        done - completed,
        a.seed,
        if a.plain { "plain" } else { "stressed" },
        done as f64 / secs,
        cycles as f64 / secs / 1e6
    );
    println!("exits of the completed transactions: {exits:?}");
    println!("mismatches: {failures}");
    if failures > 0 {
        bail!("{failures} mismatches");
    }
    Ok(())
}
