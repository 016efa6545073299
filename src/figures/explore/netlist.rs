//! `raytri explore`'s gate-level simulation of a configuration: the netlist
//! its synthesis run wrote (`asic.ys`, `DIR/<config>/synth/<top>/<top>_cells.v`)
//! on the netlist back end of the DUT interface (`raytri_sim::netlist`),
//! with its net toggles counted, the requests sent back to back over the
//! serial protocol of SPEC §3 (`Dut::run`, for every configuration, those
//! with the overlapped load too); and the comparison of its answers with
//! the expected ones. How toggles are counted: `sim/netlist/toggles.rs`.
use raytri_sim::dut::{self, Dut};
use raytri_sim::netlist::{Features, Netlist};
use raytri_spec::config::Config;
use raytri_spec::{Request, Response};
use anyhow::{Context, Result};
use std::path::{Path, PathBuf};

/// What one netlist run gave.
#[derive(Clone, Debug)]
pub struct Run {
    /// The netlist's answers, in request order (latency measured by the testbench).
    pub responses: Vec<Response>,
    /// Net toggles of each transaction.
    pub toggles: Vec<u64>,
    /// Nets counted.
    pub nets: usize,
    /// Simulated cycles, the reset cycle included.
    pub cycles: u64,
    /// Wall-clock seconds of the simulation (its testbench's build included).
    pub seconds: f64,
}

/// Runs `reqs` through `netlist` (configuration `cfg`'s, written by
/// `asic.ys`) and counts each transaction's toggles; `keep_vcd`: the VCD of
/// every net is kept there.
pub fn run(cfg: &Config, netlist: &Path, reqs: &[Request], keep_vcd: Option<PathBuf>) -> Result<Run> {
    let t0 = std::time::Instant::now();
    let opt = dut::Options { vcd: keep_vcd, cold: false, config: cfg.clone() };
    let features = Features { toggles: true, stuck: None, netlist: Some(netlist.to_path_buf()) };
    let mut dut = Netlist::open(&opt, features).context("building the netlist bench")?;
    let responses = dut.run(reqs)?;
    let seconds = t0.elapsed().as_secs_f64();
    let t = dut.toggles().context("the netlist counted no toggles")?;
    Ok(Run { responses, toggles: t.per_transaction.clone(), nets: t.nets, cycles: t.cycles(), seconds })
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
