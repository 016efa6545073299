//! What `raytri explore` runs ([`Options`]), the design it synthesizes
//! ([`TOP`]) and a scene's mean latency: what the explore modules share.
use crate::figures::throughput::ExitMix;
use raytri_golden::model::Exit;
use raytri_spec::config::Config;
use raytri_spec::latency::LatencyTable;
use raytri_flow::synth;
use std::path::PathBuf;

/// The synthesized design's top module (SPEC §3), the one the netlist back
/// end simulates.
pub const TOP: &str = raytri_sim::netlist::TOP;

/// Which top a row's figures are of: SPEC §3's serial top ([`TOP`]) or
/// §3a's stream top (`--stream`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Port {
    Serial,
    Stream,
}

impl Port {
    /// The top module synthesized.
    pub fn design(self) -> &'static str {
        match self {
            Port::Serial => TOP,
            Port::Stream => raytri_sim::netlist::STREAM_TOP,
        }
    }

    /// Cycles a request of an unbroken stream of requests whose serial core
    /// takes `latency` cycles: load + latency (SPEC §3, or latency + 1 with
    /// the overlapped load), or the stream top's II (SPEC §3a).
    pub fn cycles(self, cfg: &Config, latency: f64) -> f64 {
        match self {
            Port::Serial => raytri_spec::latency::stream_cycles(cfg, latency),
            Port::Stream => raytri_spec::latency::stream_top_cycles(cfg, latency),
        }
    }
}

/// What `raytri explore` runs.
#[derive(Clone, Debug)]
pub struct Options {
    pub out: PathBuf,
    pub configs: Vec<Config>,
    /// nextpnr seeds (at least one).
    pub seeds: Vec<u64>,
    pub freq_mhz: f64,
    /// The FPGAs placed on (`--targets`, at least one): the first gives the
    /// rows' main figures; with two or more every row has each one's.
    pub targets: Vec<synth::Target>,
    /// Tool runs at once.
    pub jobs: usize,
    /// Netlist sample: requests per exit, and the generator's seed.
    pub per_exit: usize,
    pub sample_seed: u64,
    /// The scene of the mean rows.
    pub scene: String,
    pub width: u32,
    pub height: u32,
    pub meshes: Option<PathBuf>,
    /// Keep each netlist run's VCD (DIR/<config>/netlist/nets.vcd, tens of MB).
    pub keep_vcd: bool,
    /// Explore only the configurations `I`, `I + N`, … of `configs`.
    pub shard: crate::campaign::Shard,
    /// A negative control of the netlist check (a test hook): the first
    /// answer of this configuration's netlist gets bit 0 of `data_o`
    /// flipped before it is compared; the method says so.
    pub plant_wrong_answer: Option<String>,
    /// Also each configuration's stream top (SPEC §3a) on the first target:
    /// its area, Fmax, II, sustained rate and netlist ([`super::stream`]).
    pub stream: bool,
}

impl Options {
    /// The synthesis flow's options for `port`'s top of `cfg` on `target`,
    /// into `out`, with this run's seeds, clock and jobs.
    pub fn synth(&self, cfg: &Config, port: Port, target: synth::Target, out: PathBuf) -> synth::Options {
        synth::Options {
            out,
            designs: vec![port.design().into()],
            seeds: self.seeds.clone(),
            freq_mhz: self.freq_mhz,
            jobs: self.jobs,
            config: cfg.clone(),
            target,
        }
    }
}

/// Mean latency of a scene's tests under `lat`.
pub fn mean_latency(mix: &ExitMix, lat: &LatencyTable) -> f64 {
    let cycles: u64 = Exit::ALL.iter().zip(mix.counts).map(|(&e, n)| n * lat.of(e) as u64).sum();
    cycles as f64 / mix.tests() as f64
}
