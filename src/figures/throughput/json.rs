//! `throughput.json`: the schema its writer ([`super::Throughput::to_json`]) and
//! its reader (`raytri report`) share.
pub use raytri_flow::synth::json::Used;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Throughput {
    /// The configuration measured: its name, and for a configuration file
    /// its path and hash (`Config::label`).
    pub configuration: String,
    pub clock_mhz: f64,
    pub clock_source: String,
    /// Cycles a back-to-back stream spends per intersection beyond the
    /// latency, by exit, from the configuration's cycle model
    /// (`raytri_rtl::accel::transaction_cycles` − latency): the load of SPEC §3 (15
    /// words and the start strobe), or with the overlapped load the cycle
    /// after `done_o` (the rest of the load, if the latency is shorter).
    pub load_cycles_by_exit: BTreeMap<String, u64>,
    pub latency_by_exit: BTreeMap<String, u64>,
    pub synth: Option<Synth>,
    pub scenes: Vec<Scene>,
    pub rows: Vec<Row>,
    pub thesis: Thesis,
    pub caption: String,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Synth {
    pub design: String,
    pub invocation: String,
    pub device: String,
    pub fmax_median_mhz: Option<f64>,
    pub seeds: Vec<Seed>,
    pub logic_cells: Option<Used>,
    pub nand2_equivalents: f64,
    pub cmos_nand2_equivalents: f64,
}

#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct Seed {
    pub seed: u64,
    pub fmax_mhz: f64,
}


#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Scene {
    pub label: String,
    pub short: String,
    pub command: String,
    pub rays: u64,
    pub tests: u64,
    pub tests_by_exit: BTreeMap<String, u64>,
    pub mean_latency: f64,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Row {
    pub case: String,
    pub what: String,
    pub latency_cycles: f64,
    pub stream_cycles: f64,
    pub compute_bound_per_s: f64,
    pub stream_bound_per_s: f64,
    pub stream_bound_per_s_at_thesis_clock: f64,
    /// The stream top's (SPEC §3a) cycles per request of an unbroken stream.
    #[serde(default)]
    pub stream_top_ii: f64,
    /// Its rate at the clock: Fmax / II.
    #[serde(default)]
    pub stream_top_per_s: f64,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Thesis {
    pub mhz: f64,
    pub worst: Case,
    pub best: Case,
    pub gate_equivalents: f64,
    pub area_mm2: f64,
    pub power_mw: f64,
    pub table_11: Vec<Table11>,
}

#[derive(Clone, Copy, Debug, Serialize, Deserialize)]
pub struct Case {
    pub cycles: u64,
    pub us: f64,
    pub per_s: f64,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Table11 {
    pub item: u32,
    pub work: String,
    pub rays_per_s: f64,
    pub printed: String,
    pub fom: Option<String>,
}
