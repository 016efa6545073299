//! Helpers shared by the testbenches: the external-tool policy, running a
//! FPU stream on a backend and failing readably, and proptest strategies.
#![allow(dead_code)]

pub mod strategies;

use raytri_sim::dut::Backend;
#[cfg(feature = "softfloat")]
use raytri_sim::{fpu_driver, fpu_monitor, fpu_stream::FpuStream};
#[cfg(feature = "softfloat")]
use raytri_sim::fpu_score::{self, Report};
#[cfg(feature = "softfloat")]
use std::time::Instant;

/// The `raytri` binary of this build, to add arguments to: the one way the
/// tests run the command line.
pub fn raytri() -> std::process::Command {
    std::process::Command::new(env!("CARGO_BIN_EXE_raytri"))
}

/// Runs `raytri ARGS` to the end and returns what it printed.
pub fn run_raytri(args: &[&str]) -> std::process::Output {
    raytri().args(args).output().expect("run raytri")
}

/// `true` when the environment variable `CI` is `true`.
pub fn ci() -> bool {
    std::env::var("CI").is_ok_and(|v| v == "true")
}

/// Whether a test needing `what` (checked by `probe`) can run. A missing tool
/// fails the test under `CI=true`; elsewhere the test is skipped loudly.
pub fn tool_present(what: &str, probe: anyhow::Result<()>) -> bool {
    match probe {
        Ok(()) => true,
        Err(e) => {
            if ci() {
                panic!("{what}: {e:#}\n(CI=true: a missing tool is a failure, not a skip)");
            }
            let msg = format!("SKIPPED {what}: {e:#} (set CI=true to make this a failure)");
            eprintln!("{msg}");
            println!("{msg}");
            false
        }
    }
}

/// Whether back end `b` can run here (see [`tool_present`]).
pub fn present(b: Backend) -> bool {
    tool_present(b.name(), b.available())
}


/// Seed for the random sets: `RAYTRI_SEED` if set, else `default`.
pub fn seed(default: u64) -> u64 {
    match std::env::var("RAYTRI_SEED") {
        Ok(s) => s.parse().unwrap_or_else(|_| panic!("RAYTRI_SEED={s:?} is not a number")),
        Err(_) => default,
    }
}

/// (Needs the SoftFloat oracle: cargo feature `softfloat`.)
///
/// Runs `stream` on `backend`, checks the protocol, scores the results
/// against the oracles, prints the vector counts, and on any failure writes
/// a VCD of the first failing case and panics with a readable report.
#[cfg(feature = "softfloat")]
pub fn verify(set: &str, backend: Backend, stream: &FpuStream) -> Report {
    stream.check_legal().unwrap_or_else(|e| panic!("fpu {set}: illegal stream: {e}"));
    let t = Instant::now();
    let log = fpu_driver::run(backend, stream, set, None)
        .unwrap_or_else(|e| panic!("fpu {set} [{}]: run failed: {e:#}", backend.name()));
    let checked = fpu_monitor::check(stream, &log);
    let rep = fpu_score::score(backend, stream, &checked);
    let line = format!(
        "fpu {set} [{}]: {} — {} vectors, {} mismatches, {} protocol errors ({} cycles, {:.1} s)",
        backend.name(),
        rep.counts(),
        rep.total(),
        rep.total_mismatches,
        rep.total_protocol,
        rep.cycles,
        t.elapsed().as_secs_f64()
    );
    println!("{line}");
    if !rep.ok() {
        let vcds = fpu_score::write_mismatch_vcd(backend, stream, &rep, set, 16);
        let mut msg = format!("{line}\n{}", rep.details());
        for (p, reproduced) in vcds {
            msg.push_str(&format!(
                "VCD of the first failing case: {} ({})\n",
                p.display(),
                if reproduced { "reproduces in isolation" } else { "does NOT reproduce in isolation: context-dependent" }
            ));
        }
        panic!("{msg}");
    }
    rep
}
