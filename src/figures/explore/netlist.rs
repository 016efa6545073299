//! `raytri explore`'s gate-level simulation of a configuration: the netlist
//! its synthesis run wrote (`asic.ys`, `DIR/<config>/synth/<top>/<top>_cells.v`)
//! on the netlist back end of the DUT interface (`raytri_sim::netlist`),
//! with its net toggles counted, the requests streamed back to back in the
//! configuration's own protocol (`raytri_sim::rti_stream`: SPEC §3, or the
//! overlapped load for a configuration with it) and the log scored cycle
//! by cycle; and the comparison of its answers with the expected ones. How
//! toggles are counted: `sim/netlist/toggles.rs`; over which cycles:
//! `rti_stream::Stream::windows`, the cycles the time per intersection
//! counts.
use raytri_sim::dut;
use raytri_sim::netlist::{toggles, Features, Netlist};
use raytri_sim::rti_stream;
use raytri_spec::config::Config;
use raytri_spec::{Request, Response};
use anyhow::{Context, Result};
use std::path::{Path, PathBuf};

/// What one netlist run gave.
#[derive(Clone, Debug)]
pub struct Run {
    /// The netlist's answers, in request order (the n-th `done_o`'s outputs,
    /// its latency from the cycle the stream started that request).
    pub responses: Vec<Response>,
    /// Where the netlist's outputs depart from the stream's plan in a cycle
    /// no request's answer shows (`done_o` where no result is due, outputs
    /// changing between results), one line each.
    pub protocol: Vec<String>,
    /// Net toggles of each transaction, over its [`Run::windows`].
    pub toggles: Vec<u64>,
    /// The cycles (first, last) each transaction is charged with: toggles
    /// and time count the same cycles (`rti_stream::Stream::windows`).
    pub windows: Vec<(u64, u64)>,
    /// Nets counted.
    pub nets: usize,
    /// Simulated cycles, the reset cycle included.
    pub cycles: u64,
    /// Wall-clock seconds of the simulation (its testbench's build included).
    pub seconds: f64,
}

/// Streams `reqs` through `netlist` (configuration `cfg`'s, written by
/// `asic.ys`) in `cfg`'s own protocol and counts each transaction's
/// toggles; `keep_vcd`: the VCD of every net is kept there.
pub fn run(cfg: &Config, netlist: &Path, reqs: &[Request], keep_vcd: Option<PathBuf>) -> Result<Run> {
    let t0 = std::time::Instant::now();
    let opt = dut::Options { vcd: keep_vcd, cold: false, config: cfg.clone() };
    let features = Features { toggles: true, stuck: None, netlist: Some(netlist.to_path_buf()) };
    let mut dut = Netlist::open(&opt, features).context("building the netlist bench")?;
    let stream = rti_stream::run(&mut dut, cfg, reqs)?;
    let seconds = t0.elapsed().as_secs_f64();
    let t = dut.toggles().context("the netlist counted no toggles")?;
    let windows = stream.windows(cfg)?;
    let protocol = stream
        .failures
        .iter()
        .filter(|f| f.txn.is_none())
        .map(|f| format!("cycle {}: {}", f.cycle, f.what))
        .collect();
    Ok(Run {
        responses: stream.responses,
        protocol,
        toggles: toggles::over(&t.per_cycle, &windows)?,
        windows,
        nets: t.nets,
        cycles: stream.plan.trace.cycles(),
        seconds,
    })
}

/// One disagreement between the netlist and the expected answer.
pub fn mismatches(expected: &[Response], got: &[Response], reqs: &[Request]) -> Vec<String> {
    let mut out = Vec::new();
    if expected.len() != got.len() {
        out.push(format!("{} answers for {} requests", got.len(), expected.len()));
    }
    for (k, (e, g)) in expected.iter().zip(got).enumerate() {
        if e != g {
            let words: Vec<String> = reqs[k].iter().map(|w| format!("{w:08x}")).collect();
            out.push(format!(
                "request {} ({}): expected {} {:08x} {} (golden model, cycle model), netlist gave {} {:08x} {}",
                k + 1,
                words.join(" "),
                e.collision as u8,
                e.data,
                e.latency,
                g.collision as u8,
                g.data,
                g.latency
            ));
        }
    }
    out
}

/// How many answers (`collision`, `data`) differ from the expected ones,
/// and how many latencies (a request may count in both).
pub fn wrong_answers_and_latencies(expected: &[Response], got: &[Response]) -> (usize, usize) {
    let answers = expected.iter().zip(got).filter(|(e, g)| (e.collision, e.data) != (g.collision, g.data)).count();
    let latencies = expected.iter().zip(got).filter(|(e, g)| e.latency != g.latency).count();
    let missing = expected.len().abs_diff(got.len());
    (answers + missing, latencies)
}
