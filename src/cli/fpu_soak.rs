//! `raytri fpu-soak --ops N [--seed S] [--op OP] [--simulator SIM]` — long random
//! verification of the FPU.
//!
//! Runs N random cases per operation (half uniformly random bits, half
//! related pairs and near-boundary operands, `sim/fpu_cases.rs`) through the
//! emitted `fpu.v` under Verilator (default; the fastest simulator), in
//! chunks, every operation overlapped as densely as the FPU's rules allow,
//! with the handshake monitored every cycle, and compares each result and
//! flag set bit for bit with Berkeley SoftFloat (and the CPU's `f32`).
//! Prints a progress bar, the throughput and every mismatch (the first
//! 20 in full); exits with status 1 if there is any. The chunks run on
//! every core (rayon; `--threads`), each generated, simulated and scored on
//! its own, and are summed in chunk order: the result does not depend on
//! the number of threads.
//!
//! SoftFloat is the oracle, so this command is only in a binary built with
//! the cargo feature `softfloat` (its build needs CMake); the default binary
//! says how to get one.
use anyhow::Result;
use raytri_sim::dut::Backend;

#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum OpArg {
    Add,
    Sub,
    Mul,
    Div,
    Cmp,
    All,
}

#[derive(clap::Args)]
#[command(
    about = "Long random verification of the FPU's Verilog against SoftFloat (default: 10 million cases per op, Verilator)",
    long_about = "Runs N random cases per operation (fully random bits and the related-pair and \
near-boundary generators of sim/fpu_cases.rs) through the emitted fpu.v on a simulator (Verilator \
by default, the fastest), results and flags compared bit for bit with Berkeley SoftFloat (and results \
with the CPU), with a progress bar. Prints the mismatches (or 0) and the throughput, writes a VCD of \
the first failure, and exits 1 on any failure. Chunk k's cases come from a generator seeded by (--seed, k): \
--shard I/N runs only the chunks I, I+N, … (on another machine, say), --json FILE writes the report, and \
`raytri merge` sums the shards' reports into the whole run's (README.md: a 10⁹-case campaign with GNU \
parallel or a Slurm array job)."
)]
pub struct Args {
    /// Random cases per operation
    #[arg(long, value_name = "N", default_value_t = 10_000_000)]
    pub ops: u64,
    /// Seed of the random generator (the run is reproducible from it)
    #[arg(long, value_name = "S", default_value_t = 1)]
    pub seed: u64,
    /// Operation to soak (all = the five operations interleaved)
    #[arg(long, value_enum, default_value_t = OpArg::All)]
    pub op: OpArg,
    /// Simulator (native, icarus, verilator) [alias: --sim]
    #[arg(long = "simulator", alias = "sim", default_value_t = Backend::Verilator, value_parser = super::backend_parser())]
    pub sim: Backend,
    /// Cases per operation and simulator run
    #[arg(long, value_name = "N", default_value_t = 200_000)]
    pub chunk: u64,
    /// Worker threads [default: one per core]
    #[arg(long, value_name = "N")]
    pub threads: Option<usize>,
    /// No progress bar (for logs)
    #[arg(long)]
    pub quiet: bool,
    #[command(flatten)]
    pub campaign: super::CampaignArg,
}

/// Runs the soak, or explains how to build a binary that can.
pub fn run(a: Args) -> Result<()> {
    #[cfg(feature = "softfloat")]
    return soak::run(a);
    #[cfg(not(feature = "softfloat"))]
    {
        let _ = a;
        anyhow::bail!("{}", NEEDS_SOFTFLOAT)
    }
}

/// What the default binary says when a command needs the SoftFloat oracle.
#[cfg(not(feature = "softfloat"))]
const NEEDS_SOFTFLOAT: &str = "fpu-soak checks against Berkeley SoftFloat, which this binary was built without. \
Build it with the `softfloat` feature (its build runs CMake: `apt-get install -y cmake` first), e.g.\n  \
cargo run --release --features softfloat -- fpu-soak --ops 1000000";

#[cfg(feature = "softfloat")]
mod soak {
    use super::*;
    use anyhow::{bail, Result};
    use indicatif::{ProgressBar, ProgressStyle};
    use raytri::campaign;
    use raytri_golden::fpu_ref::op_name;
    use raytri_sim::fpu_cases::{self, OPS};
    use raytri_sim::{fpu_driver, fpu_monitor, fpu_stream::FpuStream};
    use raytri_sim::fpu_score::{self, Mismatch, KEEP};
    use rayon::prelude::*;
    use std::time::Instant;

    /// What one chunk gave: its index, its score, and its stream if it failed
    /// (for the VCD of the first failure).
    struct Scored {
        index: u64,
        rep: fpu_score::Report,
        failed: Option<FpuStream>,
    }

    pub fn run(a: Args) -> Result<()> {
        if a.ops == 0 {
            bail!("--ops must be at least 1");
        }
        if a.chunk == 0 {
            bail!("--chunk must be at least 1");
        }
        let ops: Vec<u8> = match a.op {
            OpArg::Add => vec![0],
            OpArg::Sub => vec![1],
            OpArg::Mul => vec![2],
            OpArg::Div => vec![3],
            OpArg::Cmp => vec![4],
            OpArg::All => OPS.to_vec(),
        };
        let backend = a.sim;
        if !backend.simulates() {
            bail!("--simulator {backend}: the FPU soak runs on a simulator (native, icarus, verilator)");
        }
        // Build (or find cached) what the simulator needs before the chunks start.
        if let Some(sim) = backend.simulator() {
            eprintln!("building the {} model of fpu.v (cached under target/)…", sim.name());
            let probe = FpuStream::packed(&fpu_cases::random_mix(0, &ops, 1));
            let name = format!("soak-probe-{}", std::process::id());
            fpu_driver::run(backend, &probe, &name, None)?;
            fpu_driver::remove_run_dir(backend, &name);
        }
        let chunks = a.ops.div_ceil(a.chunk);
        let shard = a.campaign.shard();
        let mine = shard.chunks(chunks);
        let per_op_in_shard: u64 = mine.iter().map(|&k| a.chunk.min(a.ops - k * a.chunk)).sum();
        let total = per_op_in_shard * ops.len() as u64;
        println!(
            "fpu-soak: {} random cases per op ({}) on {}, seed {}, {} chunks on {} threads{}",
            a.ops,
            ops.iter().map(|&o| op_name(o)).collect::<Vec<_>>().join(" "),
            backend.name(),
            a.seed,
            chunks,
            a.threads.unwrap_or_else(rayon::current_num_threads),
            if shard == campaign::Shard::WHOLE {
                String::new()
            } else {
                format!("; shard {shard}: {} of the chunks, {per_op_in_shard} cases per op", mine.len())
            }
        );
        let pb = if a.quiet {
            ProgressBar::hidden()
        } else {
            ProgressBar::new(total)
        };
        pb.set_style(
            ProgressStyle::with_template(
                "{elapsed_precise} [{bar:40}] {human_pos}/{human_len} cases ({per_sec}, eta {eta}) {msg}",
            )
            .unwrap()
            .progress_chars("=> "),
        );
        let t0 = Instant::now();
        let mut checked = [0u64; 8];
        let mut mismatches: Vec<(u64, Mismatch)> = Vec::new();
        let mut total_mismatches = 0u64;
        let mut protocol: Vec<String> = Vec::new();
        let mut total_protocol = 0u64;
        let mut disagreements = 0u64;
        let mut cycles = 0u64;
        let mut first_failure: Option<(u64, FpuStream, fpu_score::Report)> = None;

        // Each chunk on its own (generate, simulate, score), on every core.
        // SoftFloat keeps its flags in a global: the scoring takes turns.
        let oracle = std::sync::Mutex::new(());
        let pool = rayon::ThreadPoolBuilder::new().num_threads(a.threads.unwrap_or(0)).build()?;
        let (seed, chunk, n) = (a.seed, a.chunk, a.ops);
        let one = |index: u64| -> Result<Scored> {
            let per_op = chunk.min(n - index * chunk) as usize;
            let cases = fpu_cases::random_mix(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ index, &ops, per_op);
            let stream = FpuStream::packed(&cases);
            // Native and Verilator in process; Icarus through the vector files
            // of a directory of this chunk's own.
            let name = format!("soak-{}-{index}", std::process::id());
            let log = fpu_driver::run(backend, &stream, &name, None)?;
            let chk = fpu_monitor::check(&stream, &log);
            let rep = {
                let _turn = oracle.lock().unwrap_or_else(|e| e.into_inner());
                fpu_score::score(backend, &stream, &chk)
            };
            pb.inc(stream.ops() as u64);
            if rep.total_mismatches + rep.total_protocol > 0 {
                pb.set_message("MISMATCHES");
            }
            if rep.ok() {
                // Icarus' vector and log files of a clean chunk: nothing to
                // look at, and a long soak would fill the disk with them.
                fpu_driver::remove_run_dir(backend, &name);
            }
            let failed = (!rep.ok()).then_some(stream);
            Ok(Scored { index, rep, failed })
        };
        let scored: Vec<Scored> = pool.install(|| mine.par_iter().map(|&k| one(k)).collect::<Result<Vec<_>>>())?;
        let mut findings: Vec<campaign::Finding> = Vec::new();
        // Summed in chunk order.
        for c in scored {
            let rep = c.rep;
            cycles += rep.cycles;
            for (k, r) in checked.iter_mut().zip(rep.checked) {
                *k += r;
            }
            total_mismatches += rep.total_mismatches;
            total_protocol += rep.total_protocol;
            disagreements += rep.oracle_disagreements.len() as u64;
            for m in &rep.mismatches {
                findings.push(campaign::Finding { chunk: c.index, what: format!("[{}] {}", m.step, m.describe()) });
                if mismatches.len() < KEEP {
                    mismatches.push((c.index, m.clone()));
                }
            }
            for e in &rep.protocol {
                findings.push(campaign::Finding { chunk: c.index, what: format!("protocol, cycle {}: {}", e.cycle, e.what) });
                if protocol.len() < KEEP {
                    protocol.push(format!("chunk {} cycle {}: {}", c.index, e.cycle, e.what));
                }
            }
            if let (Some(stream), None) = (c.failed, &first_failure) {
                first_failure = Some((c.index, stream, rep.clone()));
            }
        }
        pb.finish_and_clear();
        let secs = t0.elapsed().as_secs_f64();
        let n_checked: u64 = checked.iter().sum();
        let mut counts = std::collections::BTreeMap::new();
        for &o in &ops {
            campaign::add(&mut counts, &format!("cases {}", op_name(o)), checked[o as usize]);
        }
        campaign::add(&mut counts, "cycles", cycles);
        campaign::add(&mut counts, "mismatches", total_mismatches);
        campaign::add(&mut counts, "protocol errors", total_protocol);
        campaign::add(&mut counts, "oracle disagreements", disagreements);
        let parameters = [
            ("seed", a.seed.to_string()),
            ("ops", a.ops.to_string()),
            ("chunk", a.chunk.to_string()),
            ("operations", ops.iter().map(|&o| op_name(o)).collect::<Vec<_>>().join(" ")),
            ("simulator", backend.name().to_string()),
        ];
        let failures = total_mismatches + total_protocol + disagreements;
        a.campaign.write(&campaign::Campaign::of("fpu-soak", &parameters, chunks, shard, counts, findings, failures, secs))?;
        let per_op: Vec<String> = ops
            .iter()
            .map(|&o| format!("{} {}", op_name(o), checked[o as usize]))
            .collect();
        println!(
            "checked: {} ({} cases, {} cycles)",
            per_op.join(", "),
            n_checked,
            cycles
        );
        println!(
            "throughput: {:.0} cases/s, {:.0} cycles/s ({:.1} s)",
            n_checked as f64 / secs,
            cycles as f64 / secs,
            secs
        );
        println!(
            "mismatches: {total_mismatches}; protocol errors: {total_protocol}; oracle disagreements: {disagreements}"
        );
        for (chunk, m) in &mismatches {
            println!("  chunk {chunk} [{}] {}", m.step, m.describe());
        }
        for p in &protocol {
            println!("  {p}");
        }
        if let Some((index, stream, rep)) = first_failure {
            for (p, reproduced) in fpu_score::write_mismatch_vcd(backend, &stream, &rep, &format!("soak{index}"), 16) {
                println!(
                    "VCD: {} ({})",
                    p.display(),
                    if reproduced {
                        "reproduces"
                    } else {
                        "does not reproduce in isolation"
                    }
                );
            }
        }
        if n_checked != total {
            bail!("checked {n_checked} cases, expected {total}");
        }
        if total_mismatches + total_protocol + disagreements > 0 {
            bail!("{} failures", total_mismatches + total_protocol + disagreements);
        }
        Ok(())
    }
}
