//! What `raytri synth` runs: the designs, seeds, clock constraint, jobs,
//! configuration and target ([`Options`]), recorded in its report.
use std::path::PathBuf;

/// What `raytri synth` runs.
#[derive(Clone, Debug)]
pub struct Options {
    /// Output directory; everything is written below it.
    pub out: PathBuf,
    /// Designs to run (names of `all_designs()`); empty = all.
    pub designs: Vec<String>,
    /// nextpnr seeds; the reported Fmax is their median. Empty = no nextpnr.
    pub seeds: Vec<u64>,
    /// Clock constraint given to nextpnr (`--freq`), MHz.
    pub freq_mhz: f64,
    /// Steps run at once.
    pub jobs: usize,
    /// The generator's configuration whose designs are synthesized.
    pub config: raytri_spec::config::Config,
    /// The FPGA placed and routed on (`--target`).
    pub target: super::target::Target,
}
