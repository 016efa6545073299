//! `raytri fpu-soak --ops N [--seed S] [--op OP] [--sim SIM]` — long random
//! verification of the FPU.
//!
//! Runs N random cases per operation (half uniformly random bits, half
//! related pairs and near-boundary operands, `sim/fpu_cases.rs`) through the
//! emitted `fpu.v` under Verilator (default; the fastest simulator), in
//! chunks, every operation overlapped as densely as the FPU's rules allow,
//! with the handshake monitored every cycle, and compares each result and
//! flag set bit for bit with Berkeley SoftFloat (and the CPU's `f32`).
//! Prints a progress bar, the throughput and every mismatch (the first
//! 20 in full); exits with status 1 if there is any. Three stages overlap:
//! generating chunk k+1, simulating chunk k, scoring chunk k−1.
//!
//! SoftFloat is the oracle, so this command is only in a binary built with
//! the cargo feature `softfloat` (its build needs CMake); the default binary
//! says how to get one.
use anyhow::Result;
use raytri::sim::dut::Backend;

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
the first failure, and exits 1 on any failure."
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
    /// Simulator (native, icarus, verilator)
    #[arg(long, value_enum, default_value_t = Backend::Verilator)]
    pub sim: Backend,
    /// Cases per operation and simulator run
    #[arg(long, value_name = "N", default_value_t = 200_000)]
    pub chunk: u64,
    /// No progress bar (for logs)
    #[arg(long)]
    pub quiet: bool,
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
    use anyhow::{bail, Context, Result};
    use indicatif::{ProgressBar, ProgressStyle};
    use raytri::golden::fpu_ref::op_name;
    use raytri::sim::fpu_cases::{self, OPS};
    use raytri::sim::fpu_driver::{self, Schedule};
    use raytri::sim::fpu_score::{self, Mismatch, KEEP};
    use std::path::PathBuf;
    use std::time::Instant;

    struct Chunk {
        index: u64,
        sched: Schedule,
        vectors: PathBuf,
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
            bail!("--sim {backend}: the FPU soak runs on a simulator (native, icarus, verilator)");
        }
        let bench = match backend.simulator() {
            Some(sim) => {
                eprintln!(
                    "building the {} testbench of fpu.v (cached under target/sim-cache/)…",
                    sim.name()
                );
                Some(fpu_driver::build_fpu_bench(raytri::config::DEFAULT.fpu, sim, false)?)
            }
            None => None,
        };
        // This process's own directory (concurrent soaks must not share files).
        let dir = fpu_driver::run_dir(&format!("soak-{}-{}", backend.name(), std::process::id()));
        std::fs::create_dir_all(&dir).with_context(|| format!("cannot create {}", dir.display()))?;
        let chunks = a.ops.div_ceil(a.chunk);
        let total = a.ops * ops.len() as u64;
        println!(
            "fpu-soak: {} random cases per op ({}) on {}, seed {}, {} chunks",
            a.ops,
            ops.iter().map(|&o| op_name(o)).collect::<Vec<_>>().join(" "),
            backend.name(),
            a.seed,
            chunks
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
        let mut first_failure: Option<(u64, Schedule, fpu_score::Report)> = None;

        // Stage 1 (a thread): generates chunk k+1 and writes its vectors.
        let (tx, rx) = std::sync::mpsc::sync_channel::<Result<Chunk>>(0);
        let gen_ops = ops.clone();
        let (seed, chunk, n, gen_dir) = (a.seed, a.chunk, a.ops, dir.clone());
        let write_files = bench.is_some();
        let producer = std::thread::spawn(move || {
            for index in 0..chunks {
                let per_op = chunk.min(n - index * chunk) as usize;
                let cases = fpu_cases::random_mix(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ index, &gen_ops, per_op);
                let sched = Schedule::packed(&cases);
                let vectors = gen_dir.join(format!("vectors-{}.txt", index % 3));
                let r = if write_files {
                    fpu_driver::write_vector_file(&sched, &vectors)
                } else {
                    Ok(())
                };
                let msg = r.map(|_| Chunk { index, sched, vectors });
                if tx.send(msg).is_err() {
                    return;
                }
            }
        });
        // Stage 2 (a child process): the simulator runs chunk k while stage 3
        // (here) scores chunk k-1.
        let mut score = |c: &Chunk, log: fpu_driver::Log| {
            let chk = fpu_driver::check(&c.sched, &log);
            let rep = fpu_score::score(backend, &c.sched, &chk);
            cycles += rep.cycles;
            for (c, r) in checked.iter_mut().zip(rep.checked) {
                *c += r;
            }
            total_mismatches += rep.total_mismatches;
            total_protocol += rep.total_protocol;
            disagreements += rep.oracle_disagreements.len() as u64;
            for m in &rep.mismatches {
                if mismatches.len() < KEEP {
                    mismatches.push((c.index, m.clone()));
                }
            }
            for e in &rep.protocol {
                if protocol.len() < KEEP {
                    protocol.push(format!("chunk {} cycle {}: {}", c.index, e.cycle, e.what));
                }
            }
            if !rep.ok() && first_failure.is_none() {
                first_failure = Some((c.index, c.sched.clone(), rep.clone()));
            }
            pb.inc(c.sched.ops() as u64);
            if total_mismatches + total_protocol > 0 {
                pb.set_message(format!("{} MISMATCHES", total_mismatches + total_protocol));
            }
        };
        let mut running: Option<(Chunk, fpu_driver::PendingRun)> = None;
        for msg in rx {
            let c = msg?;
            match &bench {
                Some(b) => {
                    let out = dir.join(format!("log-{}.txt", c.index % 2));
                    let run = fpu_driver::spawn_verilog_file(b, &c.vectors, &out)?;
                    if let Some((prev, prun)) = running.take() {
                        let log = prun.wait(b)?;
                        score(&prev, log);
                    }
                    running = Some((c, run));
                }
                None => {
                    let log = fpu_driver::run_native(&c.sched, None)?;
                    score(&c, log);
                }
            }
        }
        if let (Some(b), Some((prev, prun))) = (&bench, running.take()) {
            let log = prun.wait(b)?;
            score(&prev, log);
        }
        producer
            .join()
            .map_err(|_| anyhow::anyhow!("generator thread panicked"))?;
        pb.finish_and_clear();
        let secs = t0.elapsed().as_secs_f64();
        let n_checked: u64 = checked.iter().sum();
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
            println!("  chunk {chunk} [{}] {}", m.issue, m.describe());
        }
        for p in &protocol {
            println!("  {p}");
        }
        if let Some((index, sched, rep)) = first_failure {
            for (p, reproduced) in fpu_score::write_mismatch_vcd(backend, &sched, &rep, &format!("soak{index}"), 16) {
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
