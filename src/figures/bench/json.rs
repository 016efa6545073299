//! `bench.json`: the schema its writer ([`super::Bench::to_json`]) and its reader
//! (`raytri report`) share. An engine's figures are there when it ran
//! (`status` "ran"), its `reason` or `error` when not.
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Bench {
    pub vectors: usize,
    pub seed: u64,
    pub generator: String,
    pub runs: usize,
    pub exits: BTreeMap<String, u64>,
    pub all_agree: bool,
    pub engines: Vec<Engine>,
}

#[derive(Clone, Debug, Default, Serialize, Deserialize)]
pub struct Engine {
    pub name: String,
    pub what: String,
    /// "ran", "unavailable" or "failed".
    pub status: String,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub reason: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub error: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub build: Option<String>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub build_seconds: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub run_seconds: Option<Vec<f64>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub median_seconds: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cpu_seconds: Option<Vec<f64>>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub intersections_per_s: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub intersections_per_cpu_s: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub one_request_seconds: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cycles_per_run: Option<u64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cycles_per_s: Option<f64>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub answers_differ: Option<usize>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub latencies_differ: Option<usize>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub answer_count_wrong: Option<usize>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub agrees: Option<bool>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub first_mismatch: Option<String>,
}
