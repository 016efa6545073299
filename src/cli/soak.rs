//! `raytri soak` — a long randomized run of the accelerator, on every core.
use anyhow::{bail, Result};
use indicatif::{ProgressBar, ProgressStyle};
use rand::{rngs::StdRng, SeedableRng};
use raytri::campaign;
use raytri_sim::dut::{Backend, Options as DutOptions, Request};
use raytri_sim::rti_cases;
use raytri_sim::rti_plan::{self, Expected, Options};
use rayon::prelude::*;
use std::sync::Mutex;
use std::time::Instant;

#[derive(clap::Args)]
#[command(
    about = "Soak the accelerator: millions of random transactions, in process under Verilator, on every core",
    long_about = "Runs N random transactions — every stimulus category of sim/rti_cases.rs, mixed — through \
the emitted Verilog Verilated in process (default; or another simulator, --simulator), with the full protocol \
stress of the testbench (random gaps, data_av_i/data_i noise while busy, back-to-back transactions, resets \
in every phase), in chunks spread over every core (rayon; --threads). Every output bit and every latency \
is checked, cycle by cycle, by the Rust scoreboard (sim/rti_plan.rs) against the golden model and its \
cycle model. A configuration with the overlapped load (`raytri info --config NAME`) is driven by its \
protocol: most transactions sent while the previous one computes, noise only where the unit ignores it. \
Chunk k draws its transactions from its own generator, seeded by (--seed, k): the run is \
reproducible whatever the number of threads, and --shard I/N runs only the chunks I, I+N, … of it (on \
another machine, say); --json FILE writes the report, and `raytri merge` sums the shards' into the whole \
run's. Prints the mismatches (or 0) and the throughput; exits 1 on any mismatch."
)]
pub struct Args {
    /// Transactions to run
    #[arg(long, default_value_t = 1_000_000)]
    pub transactions: u64,
    /// Random seed (the run is reproducible from it)
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Transactions per chunk (one cycle trace, one DUT run)
    #[arg(long, default_value_t = 20_000)]
    pub chunk: u64,
    /// Plain protocol only (no gaps, noise or resets)
    #[arg(long)]
    pub plain: bool,
    /// Which simulator runs the accelerator (native, icarus, verilator) [alias: --backend]
    #[arg(long = "simulator", alias = "backend", default_value = "verilator", value_parser = super::backend_parser())]
    pub backend: Backend,
    /// Worker threads [default: one per core]
    #[arg(long)]
    pub threads: Option<usize>,
    /// Which top: `serial` (SPEC §3, ray_triangle_intersection) or `stream` (SPEC §3a,
    /// ray_triangle_stream: random s_axis_tvalid gaps, m_axis_tready stalls and resets;
    /// native or verilator)
    #[arg(long, default_value = "serial", value_parser = ["serial", "stream"])]
    pub port: String,
    #[command(flatten)]
    pub config: super::ConfigArg,
    #[command(flatten)]
    pub campaign: super::CampaignArg,
}

/// The generator of chunk `k` of a soak seeded `seed`.
fn chunk_rng(seed: u64, k: u64) -> StdRng {
    StdRng::seed_from_u64(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ k.wrapping_add(1).wrapping_mul(0xD1B5_4A32_D192_ED03))
}

/// What one chunk found.
#[derive(Default)]
struct Tally {
    cycles: u64,
    completed: u64,
    failures: usize,
    exits: std::collections::BTreeMap<&'static str, u64>,
    /// Its first findings (mismatches, invariant violations), in order.
    findings: Vec<String>,
    /// Requests a reset dropped (the stream port's count).
    dropped: u64,
}

/// Runs `chunk(k, first, n)` for each chunk `k` of `mine` (its first
/// transaction `first`, `n` of them) on the pool, with the progress bar and
/// the running count of mismatches; the tallies in chunk order, and the
/// seconds it took.
fn run_chunks(
    a: &Args,
    pool: &rayon::ThreadPool,
    mine: &[u64],
    bar: &ProgressBar,
    chunk: impl Fn(u64, u64, usize) -> Result<Tally> + Sync,
) -> (Vec<Result<(u64, Tally)>>, f64) {
    let failures_so_far = std::sync::atomic::AtomicUsize::new(0);
    let t = Instant::now();
    let tallies = pool.install(|| {
        mine.par_iter()
            .map(|&k| -> Result<(u64, Tally)> {
                let first = k * a.chunk;
                let n = a.chunk.min(a.transactions - first) as usize;
                let tally = chunk(k, first, n)?;
                let total = failures_so_far.fetch_add(tally.failures, std::sync::atomic::Ordering::Relaxed) + tally.failures;
                bar.inc(n as u64);
                bar.set_message(format!("{total} mismatches"));
                Ok((k, tally))
            })
            .collect()
    });
    bar.finish();
    (tallies, t.elapsed().as_secs_f64())
}

/// Sums the chunks' tallies (in chunk order) and writes the campaign
/// report of the run (`--json`): `protocol` names it; `(chunks, shard,
/// in_shard)` as the run split it.
fn summarise(
    a: &Args,
    cfg: &raytri_spec::config::Config,
    protocol: &str,
    (chunks, shard, in_shard): (u64, campaign::Shard, u64),
    tallies: Vec<Result<(u64, Tally)>>,
    secs: f64,
) -> Result<Tally> {
    let mut sum = Tally::default();
    let mut findings = Vec::new();
    for t in tallies {
        let (k, r) = t?;
        sum.cycles += r.cycles;
        sum.completed += r.completed;
        sum.failures += r.failures;
        sum.dropped += r.dropped;
        for (e, n) in r.exits {
            *sum.exits.entry(e).or_insert(0) += n;
        }
        findings.extend(r.findings.into_iter().map(|what| campaign::Finding { chunk: k, what }));
    }
    let mut counts = std::collections::BTreeMap::new();
    campaign::add(&mut counts, "transactions", in_shard);
    campaign::add(&mut counts, "completed", sum.completed);
    if a.port == "stream" {
        campaign::add(&mut counts, "dropped by rst", sum.dropped);
    }
    campaign::add(&mut counts, "cycles", sum.cycles);
    campaign::add(&mut counts, "mismatches", sum.failures as u64);
    for (e, n) in &sum.exits {
        campaign::add(&mut counts, &format!("exit {e}"), *n);
    }
    let parameters = [
        ("seed", a.seed.to_string()),
        ("transactions", a.transactions.to_string()),
        ("chunk", a.chunk.to_string()),
        ("protocol", protocol.to_string()),
        ("simulator", a.backend.to_string()),
        ("configuration", serde_json::to_string(cfg)?),
    ];
    a.campaign.write(&campaign::Campaign::of("soak", &parameters, chunks, shard, counts, findings, sum.failures as u64, secs))?;
    Ok(sum)
}

pub fn run(a: Args) -> Result<()> {
    if a.chunk == 0 {
        bail!("--chunk must be at least 1");
    }
    if !a.backend.simulates() {
        bail!("--simulator {}: the soak checks cycles; choose native, icarus or verilator", a.backend);
    }
    a.backend.available()?;
    if a.port == "stream" {
        return run_stream(a);
    }
    let cfg = a.config.config.clone();
    raytri_rtl::accel::try_latency_table(&cfg)?;
    let dut_opt = DutOptions { config: cfg.clone(), ..Default::default() };
    let t_build = Instant::now();
    drop(a.backend.open_with(&dut_opt)?); // builds (or takes from the cache) before the clock starts
    eprintln!(
        "{} build of configuration {}: {:.1} s (cached under target/sim-cache/)",
        a.backend,
        cfg.name,
        t_build.elapsed().as_secs_f64()
    );
    let pool = rayon::ThreadPoolBuilder::new().num_threads(a.threads.unwrap_or(0)).build()?;
    let bar = ProgressBar::new(a.transactions);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} transactions, {per_sec}, ETA {eta} {msg}").unwrap(),
    );
    let opt = if a.plain { Options::plain() } else { Options::stress() }.on(&cfg);
    let chunks = a.transactions.div_ceil(a.chunk);
    let shard = a.campaign.shard();
    let mine = shard.chunks(chunks);
    let in_shard: u64 = mine.iter().map(|&k| a.chunk.min(a.transactions - k * a.chunk)).sum();
    bar.set_length(in_shard);
    let shown = Mutex::new(0usize);
    let (tallies, secs) = run_chunks(&a, &pool, &mine, &bar, |k, first, n| -> Result<Tally> {
        let mut rng = chunk_rng(a.seed, k);
        let txns = rti_cases::random_mix(&mut rng, n);
        let plan = rti_plan::plan(&txns, &|w: &Request| Expected::golden(&cfg, w), &opt, &mut rng);
        let played = a.backend.open_with(&dut_opt)?.play(&plan.trace)?;
        let fails = rti_plan::score(&plan, &played.log, 20);
        let mut tally = Tally { cycles: plan.trace.cycles(), failures: fails.len(), ..Default::default() };
        for v in &played.violations {
            let line = format!("INVARIANT chunk {k} (seed {}), cycle {}: {}", a.seed, v.cycle, v.what);
            bar.println(&line);
            tally.findings.push(line);
        }
        tally.failures += played.violations.len();
        for f in &fails {
            let mut line = format!("MISMATCH chunk {k} (transactions from {first}), cycle {}: {}", f.cycle, f.what);
            if let Some(i) = f.txn {
                let w: Vec<String> = plan.txns[i].words.iter().map(|x| format!("{x:08x}")).collect();
                line += &format!("; case: {}", w.join(" "));
            }
            tally.findings.push(line);
            let mut s = shown.lock().unwrap_or_else(|e| e.into_inner());
            if *s < 20 {
                bar.println(format!("MISMATCH chunk {k} (transactions from {first}), cycle {}: {}", f.cycle, f.what));
                if let Some(i) = f.txn {
                    let w: Vec<String> = plan.txns[i].words.iter().map(|x| format!("{x:08x}")).collect();
                    bar.println(format!("  case: {}", w.join(" ")));
                }
                *s += 1;
            }
        }
        for p in &plan.txns {
            if p.done.is_some() {
                tally.completed += 1;
                *tally.exits.entry(p.expected.exit).or_insert(0) += 1;
            }
        }
        Ok(tally)
    });
    let sum = summarise(&a, &cfg, if a.plain { "plain" } else { "stressed" }, (chunks, shard, in_shard), tallies, secs)?;
    let done = in_shard;
    if shard != campaign::Shard::WHOLE {
        println!("shard {shard}: chunks {} of {chunks}, {done} of {} transactions", mine.len(), a.transactions);
    }
    println!(
        "soak: {done} transactions ({} completed, {} interrupted by rst), seed {}, {} protocol, {} cycles through {} \
         (configuration {}) on {} thread(s) in {secs:.1} s ({:.0} transactions/s, {:.2} M cycles/s)",
        sum.completed,
        done - sum.completed,
        a.seed,
        match (a.plain, cfg.overlap_load) {
            (true, false) => "plain",
            (false, false) => "stressed",
            (true, true) => "plain overlapped-load",
            (false, true) => "stressed overlapped-load",
        },
        sum.cycles,
        a.backend,
        cfg.label(),
        pool.current_num_threads(),
        done as f64 / secs,
        sum.cycles as f64 / secs / 1e6
    );
    verdict(&sum, "completed transactions")
}

/// `raytri soak --port stream`: chunks of random requests through the stream
/// top (SPEC §3a) with the host driver, AXI4-Stream monitor and golden
/// scoreboard of `sim/axis.rs`, on every core.
fn run_stream(a: Args) -> Result<()> {
    use raytri_sim::axis::{self, Plan};
    let cfg = a.config.config.clone();
    raytri_rtl::accel::try_latency_table(&cfg)?;
    let run_chunk = |plan: &Plan| -> Result<axis::Run> {
        match a.backend {
            Backend::Native => Ok(axis::run_native_with(&cfg, plan, false)),
            Backend::Verilator => axis::run_verilated(&cfg, plan, false),
            b => bail!("--port stream soaks on native or verilator, not {b}"),
        }
    };
    let t_build = Instant::now();
    run_chunk(&Plan::unbroken(vec![]))?; // builds (or takes from the cache) before the clock starts
    eprintln!("{} build of the stream top of {}: {:.1} s", a.backend, cfg.name, t_build.elapsed().as_secs_f64());
    let pool = rayon::ThreadPoolBuilder::new().num_threads(a.threads.unwrap_or(0)).build()?;
    let chunks = a.transactions.div_ceil(a.chunk);
    let shard = a.campaign.shard();
    let mine = shard.chunks(chunks);
    let in_shard: u64 = mine.iter().map(|&k| a.chunk.min(a.transactions - k * a.chunk)).sum();
    let bar = ProgressBar::new(in_shard);
    bar.set_style(ProgressStyle::with_template("{bar:40} {pos}/{len} requests, {per_sec}, ETA {eta} {msg}").unwrap());
    let (gap, stall, reset) = if a.plain { (0.0, 0.0, 0.0) } else { (0.2, 0.3, 0.0005) };
    let (tallies, secs) = run_chunks(&a, &pool, &mine, &bar, |k, first, n| -> Result<Tally> {
        let mut rng = chunk_rng(a.seed, k);
        let reqs = rti_cases::random_mix(&mut rng, n);
        let plan = Plan { reqs, seed: a.seed ^ k, gap, stall, reset, stalled: vec![] };
        let run = run_chunk(&plan)?;
        let mut tally = Tally {
            cycles: run.cycles_run,
            completed: run.results.len() as u64,
            failures: run.violations.len(),
            dropped: run.dropped as u64,
            ..Default::default()
        };
        for m in &run.results {
            *tally.exits.entry(model_exit(&plan.reqs[m.req])).or_insert(0) += 1;
        }
        for v in run.violations.iter().take(20) {
            let line = format!("MISMATCH chunk {k} (requests from {first}): {v}");
            bar.println(&line);
            tally.findings.push(line);
        }
        Ok(tally)
    });
    let sum = summarise(&a, &cfg, if a.plain { "stream plain" } else { "stream gaps, stalls, resets" }, (chunks, shard, in_shard), tallies, secs)?;
    let dropped = sum.dropped;
    println!(
        "soak --port stream: {in_shard} requests ({} answered, {dropped} dropped by rst), seed {}, {}, {} cycles through {} \
         (configuration {}, {} word(s) a beat, {} lane(s)) on {} thread(s) in {secs:.1} s ({:.0} requests/s, {:.2} M cycles/s)",
        sum.completed,
        a.seed,
        if a.plain { "unbroken stream" } else { "random gaps (p 0.2), stalls (p 0.3) and resets (p 0.0005 a cycle)" },
        sum.cycles,
        a.backend,
        cfg.label(),
        cfg.stream.words,
        cfg.stream.lanes,
        pool.current_num_threads(),
        in_shard as f64 / secs,
        sum.cycles as f64 / secs / 1e6
    );
    verdict(&sum, "answered requests")
}

/// The golden model's exit of request `w`, as the soak's tallies name it.
fn model_exit(w: &Request) -> &'static str {
    raytri_golden::model::intersect_words(w).exit.name()
}

/// Prints the exits of the `what` and the mismatches; an error if any.
fn verdict(sum: &Tally, what: &str) -> Result<()> {
    println!("exits of the {what}: {:?}", sum.exits);
    println!("mismatches: {}", sum.failures);
    if sum.failures > 0 {
        bail!("{} mismatches", sum.failures);
    }
    Ok(())
}
