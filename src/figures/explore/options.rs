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
}

/// Mean latency of a scene's tests under `lat`.
pub fn mean_latency(mix: &ExitMix, lat: &LatencyTable) -> f64 {
    let cycles: u64 = Exit::ALL.iter().zip(mix.counts).map(|(&e, n)| n * lat.of(e) as u64).sum();
    cycles as f64 / mix.tests() as f64
}
