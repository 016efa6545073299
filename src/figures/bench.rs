//! `raytri bench`: how fast each engine runs the same intersection requests
//! — the golden model, the native Rust-HDL simulation, and the emitted
//! Verilog under Icarus and Verilator — and whether they all answer alike.
//!
//! - Vectors: [`raytri_sim::rti_cases::random_mix`] from a fixed seed (every
//!   stimulus category of the accelerator's testbench, so every exit).
//! - Every engine is a [`raytri_sim::dut::Dut`] opened from its
//!   [`Backend`]; each simulator runs the vectors through the serial
//!   protocol, back to back (the Rust driver on the native and the Verilated
//!   model, the request testbench `tb/rti_req_tb.v` under Icarus); the
//!   golden model calls [`raytri_golden::model::intersect_words`] on each.
//! - Build time (Icarus, Verilator) is measured apart: by default a cold
//!   build into a fresh cache entry (removed afterwards); run times are the
//!   median of N runs, each a whole pass over the vectors including the
//!   simulator's start-up (and Icarus' request/response files), with the
//!   CPU time of each run beside it ([`cpu_seconds`]).
//! - Every run of every engine is checked against the golden model, bit for
//!   bit (`collision_o`, the 32 bits of `data_o`), and each simulator's
//!   measured latencies against the cycle model ([`check`]).
//!
//! The table and its JSON: `bench/report.rs`; the JSON's schema:
//! `bench/json.rs`.
use raytri_golden::model;
use raytri_sim::dut::{self, Backend, OpenDut, Options, WithOptions};
use raytri_sim::rti_cases;
use raytri_spec::{Request, Response};
use anyhow::Result;
use rand::SeedableRng;

use std::fmt::Write as _;
use std::time::{Duration, Instant};

use super::{median, secs, si};

pub mod json;
mod report;

/// The benchmark's vectors: `n` requests of [`rti_cases::random_mix`] from `seed`.
pub fn vectors(n: usize, seed: u64) -> Vec<Request> {
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    rti_cases::random_mix(&mut rng, n)
}

/// The golden model's answer to each request; the latency is the cycle
/// model's for the request's exit (what a simulator must measure).
pub fn reference(reqs: &[Request]) -> Vec<Response> {
    dut::golden(reqs)
}

/// Tests by exit (golden model), in [`model::Exit::ALL`] order.
pub fn exit_counts(reqs: &[Request]) -> [u64; 5] {
    let mut c = [0u64; 5];
    for w in reqs {
        let e = model::intersect_words(w).exit;
        c[model::Exit::ALL.iter().position(|&x| x == e).expect("an exit")] += 1;
    }
    c
}

// ---------------------------------------------------------------------------
// Checking
// ---------------------------------------------------------------------------

/// One request whose answer differs from the expected one.
#[derive(Clone, Debug)]
pub struct Mismatch {
    /// Index of the request (0-based).
    pub index: usize,
    pub words: Request,
    pub expected: Response,
    pub got: Response,
}

impl std::fmt::Display for Mismatch {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let w: Vec<String> = self.words.iter().map(|x| format!("{x:08x}")).collect();
        write!(
            f,
            "request {} [{}] => {} {:08x} ({}) latency {}, expected {} {:08x} ({}) latency {}",
            self.index + 1,
            w.join(" "),
            self.got.collision as u8,
            self.got.data,
            f32::from_bits(self.got.data),
            self.got.latency,
            self.expected.collision as u8,
            self.expected.data,
            f32::from_bits(self.expected.data),
            self.expected.latency
        )
    }
}

/// The outcome of comparing an engine's answers with the golden model's.
#[derive(Clone, Debug, Default)]
pub struct Agreement {
    /// Answers compared.
    pub checked: usize,
    /// The engine gave this many answers where `checked` were expected
    /// (`None`: as many as requests).
    pub count: Option<usize>,
    /// Requests whose `collision_o` or `data_o` differ (bit for bit).
    pub answers: Vec<Mismatch>,
    /// Requests whose latency differs from the cycle model's (checked only
    /// for engines that measure it).
    pub latencies: Vec<Mismatch>,
}

impl Agreement {
    pub fn ok(&self) -> bool {
        self.count.is_none() && self.answers.is_empty() && self.latencies.is_empty()
    }

    /// A one-line verdict for the table.
    pub fn summary(&self, latencies_checked: bool) -> String {
        if let Some(n) = self.count {
            return format!("**FAILED: {n} answers to {} requests**", self.checked);
        }
        let mut parts = Vec::new();
        if self.answers.is_empty() {
            parts.push(format!("all {} identical, bit for bit", self.checked));
        } else {
            parts.push(format!(
                "**{} of {} DIFFER** (first: {})",
                self.answers.len(),
                self.checked,
                self.answers[0]
            ));
        }
        if latencies_checked {
            if self.latencies.is_empty() {
                parts.push("latencies = cycle model".into());
            } else {
                parts.push(format!(
                    "**{} latencies differ from the cycle model** (first: {})",
                    self.latencies.len(),
                    self.latencies[0]
                ));
            }
        }
        parts.join("; ")
    }
}

/// Compares `got` with `expected` (the golden model's [`reference`]):
/// `collision_o` and every bit of `data_o`, and, if `latencies`, the latency.
pub fn check(reqs: &[Request], expected: &[Response], got: &[Response], latencies: bool) -> Agreement {
    let mut a = Agreement {
        checked: expected.len(),
        ..Default::default()
    };
    if got.len() != expected.len() {
        a.count = Some(got.len());
    }
    for (i, (e, g)) in expected.iter().zip(got).enumerate() {
        let m = || Mismatch {
            index: i,
            words: reqs[i],
            expected: *e,
            got: *g,
        };
        if e.collision != g.collision || e.data != g.data {
            a.answers.push(m());
        } else if latencies && e.latency != g.latency {
            a.latencies.push(m());
        }
    }
    a
}

// ---------------------------------------------------------------------------
// Engines
// ---------------------------------------------------------------------------

/// How an engine's build went.
#[derive(Clone, Copy, Debug)]
pub enum Build {
    /// Nothing to build (part of this program).
    None,
    /// A cold build, timed.
    Cold(Duration),
    /// Taken from the cache under target/sim-cache (time to get it, not a build time).
    Cached(Duration),
}

/// The back ends the table times, in its order: every back end but the
/// gate-level netlist (its synthesis and gate-level simulation are
/// `raytri explore`'s, not a speed to compare).
pub const ENGINES: [Backend; 4] = [Backend::Golden, Backend::Native, Backend::Icarus, Backend::Verilator];

/// The engine called `name` (a [`Backend`] name); `cold` builds Icarus and
/// Verilator into a fresh cache entry (removed afterwards).
pub fn engine(name: &str, cold: bool) -> Result<WithOptions> {
    Ok(WithOptions(Backend::parse(name)?, Options { cold, ..Options::default() }))
}

/// CPU time of this thread and of the child processes it waited for, in
/// seconds: the work of one engine run, on one core, whatever else the
/// machine is doing.
pub fn cpu_seconds() -> f64 {
    // SAFETY: plain system calls writing into local structs.
    unsafe {
        let mut t: libc::timespec = std::mem::zeroed();
        libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut t);
        let mut r: libc::rusage = std::mem::zeroed();
        libc::getrusage(libc::RUSAGE_CHILDREN, &mut r);
        let tv = |v: libc::timeval| v.tv_sec as f64 + v.tv_usec as f64 * 1e-6;
        t.tv_sec as f64 + t.tv_nsec as f64 * 1e-9 + tv(r.ru_utime) + tv(r.ru_stime)
    }
}

// ---------------------------------------------------------------------------
// Measuring
// ---------------------------------------------------------------------------

/// What an engine did.
#[derive(Clone, Debug)]
pub enum Outcome {
    /// It ran every run.
    Ran {
        build: Build,
        /// Wall time of each run, seconds.
        runs: Vec<f64>,
        /// CPU time of each run (this thread and its child processes), seconds.
        cpu: Vec<f64>,
        /// Clock cycles simulated in one run (simulators).
        cycles: Option<u64>,
        /// Median wall time of runs of the first request alone, seconds:
        /// the engine's start-up (process, model, files) plus one request.
        startup: Option<f64>,
        /// The first run that disagreed with the golden model, else the last.
        agreement: Agreement,
    },
    /// It cannot run here (e.g. a missing tool): why.
    Unavailable(String),
    /// It failed (build or run): the error.
    Failed(String),
}

/// One engine's row.
#[derive(Clone, Debug)]
pub struct EngineResult {
    pub name: String,
    pub what: String,
    pub simulates: bool,
    pub outcome: Outcome,
}

impl EngineResult {
    /// Median run time, seconds.
    pub fn median_secs(&self) -> Option<f64> {
        match &self.outcome {
            Outcome::Ran { runs, .. } => median(runs),
            _ => None,
        }
    }
    /// Intersections per second at the median run time.
    pub fn per_s(&self, n: usize) -> Option<f64> {
        self.median_secs().map(|s| n as f64 / s)
    }
    pub fn agrees(&self) -> bool {
        matches!(&self.outcome, Outcome::Ran { agreement, .. } if agreement.ok())
    }
}

/// Clock cycles a request stream takes on the request testbench: the reset
/// cycle, then per request the 16 load cycles and the measured latency
/// (the next request starts in the cycle after `done_o`).
pub fn simulated_cycles(got: &[Response]) -> u64 {
    1 + got
        .iter()
        .map(|r| raytri_spec::latency::LOAD_CYCLES as u64 + r.latency as u64)
        .sum::<u64>()
}

/// Opens (builds) `engine` and runs `reqs` through it `runs` times,
/// checking every run against `expected`. `say` gets progress lines.
pub fn measure(
    engine: &dyn OpenDut,
    reqs: &[Request],
    expected: &[Response],
    runs: usize,
    say: &dyn Fn(&str),
) -> EngineResult {
    let name = engine.name();
    let mut res = EngineResult {
        name: name.clone(),
        what: engine.what(),
        simulates: engine.simulates(),
        outcome: Outcome::Unavailable(String::new()),
    };
    if let Err(e) = engine.available() {
        res.outcome = Outcome::Unavailable(format!("{e:#}"));
        say(&format!("{name}: not run: {e:#}"));
        return res;
    }
    res.outcome = (|| -> Result<Outcome> {
        say(&format!("{name}: building…"));
        let (t, since) = (Instant::now(), std::time::SystemTime::now());
        let mut dut = engine.open()?;
        let dt = t.elapsed();
        let build = match dut.build_dir() {
            None => Build::None,
            Some(d) if dut::built_since(&d, since) => Build::Cold(dt),
            Some(_) => Build::Cached(dt),
        };
        match build {
            Build::Cold(d) => say(&format!("{name}: built in {}", secs(d.as_secs_f64()))),
            Build::Cached(d) => say(&format!("{name}: cached build ({})", secs(d.as_secs_f64()))),
            Build::None => {}
        }
        let mut times = Vec::new();
        let mut cpu = Vec::new();
        let mut agreement: Option<Agreement> = None;
        let mut cycles = None;
        for k in 0..runs.max(1) {
            let (t, c) = (Instant::now(), cpu_seconds());
            let got = dut.run(reqs)?;
            let dt = t.elapsed().as_secs_f64();
            times.push(dt);
            cpu.push(cpu_seconds() - c);
            let a = check(reqs, expected, &got, engine.simulates());
            if engine.simulates() {
                cycles = Some(simulated_cycles(&got));
            }
            say(&format!(
                "{name}: run {}/{}: {} ({}/s; CPU {}){}",
                k + 1,
                runs.max(1),
                secs(dt),
                si(reqs.len() as f64 / dt),
                secs(cpu[k]),
                if a.ok() {
                    String::new()
                } else {
                    format!(" — {}", a.summary(engine.simulates()))
                }
            ));
            if agreement.as_ref().is_none_or(|x| x.ok()) {
                agreement = Some(a);
            }
        }
        // Start-up: the same runs on the first request alone.
        let mut startup = None;
        if reqs.len() > 1 {
            let mut t1 = Vec::new();
            for _ in 0..runs.max(1) {
                let t = Instant::now();
                let got = dut.run(&reqs[..1])?;
                t1.push(t.elapsed().as_secs_f64());
                let a = check(&reqs[..1], &expected[..1], &got, engine.simulates());
                if !a.ok() && agreement.as_ref().is_none_or(|x| x.ok()) {
                    agreement = Some(a);
                }
            }
            startup = median(&t1);
            say(&format!(
                "{name}: one request alone: {} (median of {})",
                secs(startup.unwrap_or(0.0)),
                t1.len()
            ));
        }
        Ok(Outcome::Ran {
            build,
            runs: times,
            cpu,
            cycles,
            startup,
            agreement: agreement.expect("at least one run"),
        })
    })()
    .unwrap_or_else(|e| {
        say(&format!("{name}: FAILED: {e:#}"));
        Outcome::Failed(format!("{e:#}"))
    });
    res
}

/// What `raytri bench` measured.
#[derive(Clone, Debug)]
pub struct Bench {
    pub vectors: usize,
    pub seed: u64,
    pub runs: usize,
    /// Exit mix of the vectors (golden model).
    pub exits: [u64; 5],
    pub results: Vec<EngineResult>,
}

/// Runs `engines` on `n` vectors from `seed`, `runs` times each.
pub fn run(engines: &[&dyn OpenDut], n: usize, seed: u64, runs: usize, say: &dyn Fn(&str)) -> Bench {
    let reqs = vectors(n, seed);
    let expected = reference(&reqs);
    let results = engines.iter().map(|e| measure(*e, &reqs, &expected, runs, say)).collect();
    Bench {
        vectors: n,
        seed,
        runs,
        exits: exit_counts(&reqs),
        results,
    }
}

impl Bench {
    /// Every engine that ran agreed with the golden model.
    pub fn all_agree(&self) -> bool {
        self.results
            .iter()
            .all(|r| !matches!(r.outcome, Outcome::Ran { .. }) || r.agrees())
    }
    /// Engines that failed.
    pub fn failed(&self) -> Vec<&EngineResult> {
        self.results
            .iter()
            .filter(|r| matches!(r.outcome, Outcome::Failed(_)))
            .collect()
    }
    /// Engines that could not run here.
    pub fn unavailable(&self) -> Vec<&EngineResult> {
        self.results
            .iter()
            .filter(|r| matches!(r.outcome, Outcome::Unavailable(_)))
            .collect()
    }

    fn rates(&self) -> Vec<f64> {
        self.results.iter().filter_map(|r| r.per_s(self.vectors)).collect()
    }
}
