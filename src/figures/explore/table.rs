//! The explore table as data: the structs `DIR/explore.json` holds, shared
//! by its writer (`raytri explore`) and every reader (`raytri report`).
use raytri_spec::latency::LatencyTable;
use raytri_spec::config::Config;
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
// ---------------------------------------------------------------------------
// The table (JSON): shared by the writer and every reader
// ---------------------------------------------------------------------------

/// The whole explore run, as written to `DIR/explore.json`.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Table {
    /// The command line that made it.
    pub invocation: String,
    /// UTC start time, and seconds the run took.
    pub started: String,
    pub seconds: f64,
    /// Where it ran (`figures::machine`), and the tools' versions.
    pub machine: String,
    pub tools: Vec<(String, String)>,
    pub commit: Option<String>,
    /// Which configurations of the list this run explored: shard `I/N`
    /// explores the configurations `I`, `I + N`, … (`0/1`: all of them;
    /// `raytri merge` puts shards back together).
    pub shard: crate::campaign::Shard,
    /// nextpnr seeds, and the clock constraint given to nextpnr (MHz).
    pub seeds: Vec<u64>,
    pub freq_mhz: f64,
    /// Load cycles per transaction (SPEC §3: 15 words + start strobe).
    pub load_cycles: u32,
    /// The scene workload of the mean rows.
    pub scene: Scene,
    /// The netlist sample.
    pub sample: Sample,
    /// The configuration energies and FoMs are relative to (`default`), if
    /// it was measured in this run.
    pub reference: Option<String>,
    /// The FPGAs placed on (`--targets`), by name: the first gives every
    /// row's main figures (LCs, Fmax, throughput, FoM, the picture), each
    /// row's `targets` all of them. Absent (read: `ice40-hx8k` alone) for a
    /// run of that target alone, as before `--targets`.
    #[serde(default = "default_targets", skip_serializing_if = "is_default_targets")]
    pub targets: Vec<String>,
    pub rows: Vec<Row>,
    /// The method, in words (also under the Markdown table).
    pub method: String,
}

/// What a table of no `targets` field was placed on: the HX8K alone.
pub fn default_targets() -> Vec<String> {
    vec![raytri_flow::synth::Target::default().name().to_string()]
}

fn is_default_targets(t: &Vec<String>) -> bool {
    *t == default_targets()
}

/// A scene's ray–triangle tests by exit.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Scene {
    pub label: String,
    pub command: String,
    pub rays: u64,
    /// Tests per exit, by exit name (`parallel u v t hit`).
    pub tests_by_exit: BTreeMap<String, u64>,
}

/// The request sample run through every netlist.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Sample {
    /// Requests, and how many of them per exit (golden model).
    pub requests: usize,
    pub by_exit: BTreeMap<String, usize>,
    /// The seed of the generator (`rand::rngs::StdRng`) and the categories
    /// of `sim/rti_cases.rs` drawn from.
    pub seed: u64,
    pub categories: Vec<String>,
}

/// One configuration's row.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Row {
    pub config: String,
    /// Where the configuration came from: `preset`, or the file and its
    /// hash ([`raytri_spec::config::Origin::describe`]).
    pub origin: String,
    pub summary: String,
    /// The parameters, e.g. `FPU depth 3, divider 2 bit(s)/cycle, forwarding on, list schedule`.
    pub parameters: String,
    /// The configuration itself, as data: a reader re-emits its Verilog
    /// from it to tell whether the row is of today's design
    /// ([`Table::recheck`], `testbench/docs.rs`).
    pub design: Config,
    pub outcome: Outcome,
}

/// Measured, or failed with a reason.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(tag = "status", rename_all = "lowercase")]
pub enum Outcome {
    Measured(Box<Figures>),
    Failed {
        /// The step that failed: `configuration`, `verilog`, `cycle model`,
        /// `synthesis`, `netlist`.
        stage: String,
        reason: String,
    },
}

/// Everything measured on one configuration.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Figures {
    /// FNV-1a 64 of the Verilog synthesized (`synth::design_hash`).
    pub verilog_fnv1a64: String,
    /// The synthesis report of this configuration.
    pub synth_report: String,
    pub nand2: f64,
    pub cmos_nand2: f64,
    pub flops: u64,
    pub ice40_lcs: u64,
    pub ice40_lcs_available: u64,
    pub fmax_by_seed: Vec<SeedFmax>,
    /// Median over the seeds (the lower middle one for an even count).
    pub fmax_mhz: f64,
    pub critical_path: CriticalPath,
    pub latency: LatencyTable,
    pub best: Rate,
    pub worst: Rate,
    pub scene_mean: Rate,
    /// NAND2 equivalents × µs per intersection (load + latency, or latency +
    /// 1 with the overlapped load).
    pub area_time_worst: f64,
    pub area_time_mean: f64,
    pub netlist: NetlistCheck,
    /// Toggles per intersection (scene mix) / the reference's; `None`
    /// without a reference.
    pub energy_rel: Option<f64>,
    /// (area · energy · time)_reference / (area · energy · time), time =
    /// the scene mean time per intersection; `None` without a reference,
    /// and for a row that is not claimed ([`Figures::doubt`]).
    pub fom_rel: Option<f64>,
    /// Set by [`Table::recheck`] when the Verilog this row synthesized
    /// (`verilog_fnv1a64`) is not what the generator emits today for its
    /// configuration: what today's hash is.
    pub stale: Option<String>,
    /// Every target of `--targets` when there are two or more (empty, and
    /// absent from the JSON, for one): the first one's figures are also the
    /// fields above.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub targets: Vec<OnTarget>,
    /// The configuration's stream top (SPEC §3a) on the first target, with
    /// `--stream` (absent from the JSON without it).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stream: Option<Box<StreamRow>>,
}

/// A configuration's stream top (SPEC §3a, `ray_triangle_stream`:
/// `stream.lanes` copies of its serial core behind a W-word AXI4-Stream
/// port) beside its serial top: its area and its figures on the first
/// target, at its own Fmax, with the stream's cycles per request (II) for
/// `Rate::cycles`.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct StreamRow {
    /// W (words a beat) and the lanes.
    pub words: u32,
    pub lanes: u32,
    /// FNV-1a 64 of the stream top's Verilog synthesized.
    pub verilog_fnv1a64: String,
    /// The folder of its synthesis (reports, logs, netlist).
    pub synth_dir: String,
    /// NAND2 equivalents (`synth/cells.lib`); `None` when the synthesis failed.
    pub nand2: Option<f64>,
    /// Stream latency per exit (last beat to `m_axis_tvalid`) and the II of
    /// an unbroken stream of hits, from [`raytri_spec::latency::StreamFigures`].
    pub latency: LatencyTable,
    pub ii: f64,
    /// The II measured on the native model (an unbroken stream of hits),
    /// or why it could not be.
    pub ii_measured: std::result::Result<f64, String>,
    /// The gate-level netlist replaying the native model's run of the
    /// sample with gaps and stalls, cycle for cycle.
    pub netlist: StreamNetlist,
    /// On the first target: fits (its figures; best/worst/scene rates at
    /// II cycles a request), does not fit, or failed.
    pub on_target: OnTarget,
    /// Set by [`Table::recheck`] when `verilog_fnv1a64` is not what the
    /// generator emits today: today's hash.
    pub stale: Option<String>,
}

/// The stream top's netlist check of [`StreamRow`].
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct StreamNetlist {
    pub requests: usize,
    /// The host's gap and stall probabilities a cycle.
    pub gap: f64,
    pub stall: f64,
    /// Cycles run, results that moved, wall-clock seconds of the netlist.
    pub cycles: u64,
    pub results: usize,
    pub seconds: f64,
    /// The native run's monitor and scoreboard (against the golden model)
    /// found nothing, and the netlist's outputs equal the native run's in
    /// every cycle.
    pub agrees: bool,
    /// What disagreed (at most 10 lines).
    pub problems: Vec<String>,
}

impl StreamRow {
    /// Why the stream figures claim nothing, or `None` when its netlist
    /// agreed, its II is the measured one and its Verilog is today's.
    pub fn doubt(&self) -> Option<String> {
        if !self.netlist.agrees {
            return Some(format!("stream netlist disagrees: {}", self.netlist.problems.first().map_or("", |s| s.as_str())));
        }
        match &self.ii_measured {
            Err(e) => return Some(format!("II not measured: {e}")),
            Ok(m) if (m - self.ii).abs() > 1e-9 => return Some(format!("II measured {m}, figured {}", self.ii)),
            Ok(_) => {}
        }
        self.stale.as_ref().map(|today| {
            format!("stream Verilog is not today's (synthesized {}, the generator emits {today})", self.verilog_fnv1a64)
        })
    }
}

/// One configuration on one FPGA target.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct OnTarget {
    /// `--targets`' name, e.g. `ecp5-85f`.
    pub target: String,
    /// The folder of its synthesis and nextpnr runs (logs, reports).
    pub synth_dir: String,
    #[serde(flatten)]
    pub fit: Fit,
}

/// Whether the configuration fits the target, and its figures there.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(tag = "fit", rename_all = "snake_case")]
pub enum Fit {
    Fits(Box<TargetFigures>),
    /// nextpnr's device utilisation over 100 %: each over-filled cell type
    /// as `TYPE used/available (N %)`, as nextpnr counted it.
    DoesNotFit { over: Vec<String> },
    /// The flow failed for another reason.
    Failed { reason: String },
}

/// A configuration's figures on one target: its cells, Fmax, throughput at
/// that Fmax, area × time and FoM (the area and energy are the
/// target-independent NAND2 and toggles of the row).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct TargetFigures {
    /// nextpnr's logic cell (`ICESTORM_LC`, `TRELLIS_COMB`), used and available (median run).
    pub logic_cell: String,
    pub logic_cells: u64,
    pub logic_cells_available: u64,
    /// MULT18X18D blocks used and available (ECP5; `None`: the family has none).
    pub dsp_blocks: Option<u64>,
    pub dsp_blocks_available: Option<u64>,
    pub fmax_by_seed: Vec<SeedFmax>,
    /// Median over the seeds (the lower middle one for an even count).
    pub fmax_mhz: f64,
    pub critical_path: CriticalPath,
    pub best: Rate,
    pub worst: Rate,
    pub scene_mean: Rate,
    pub area_time_worst: f64,
    pub area_time_mean: f64,
    /// (A·E·T)_reference / (A·E·T), T at this target's Fmax, against the
    /// reference on this target; `None` without a claimed reference that
    /// fits it, and for a row that is not claimed.
    pub fom_rel: Option<f64>,
}

impl OnTarget {
    /// The figures, when the configuration fits the target.
    pub fn figures(&self) -> Option<&TargetFigures> {
        match &self.fit {
            Fit::Fits(f) => Some(f),
            _ => None,
        }
    }
}

impl Figures {
    /// The row on target `name` (of a table of two or more targets).
    pub fn on(&self, name: &str) -> Option<&OnTarget> {
        self.targets.iter().find(|t| t.target == name)
    }

    /// Why this row's figures claim nothing (no FoM, no target met), or
    /// `None` when its netlist agreed with the golden model and with its
    /// latency table and its Verilog is today's.
    pub fn doubt(&self) -> Option<String> {
        let nl = &self.netlist;
        if !nl.agrees {
            return Some(format!(
                "netlist disagrees ({} of {} requests: {} answer(s) differ from the golden model, {} latency(ies) from its latency table)",
                nl.mismatch_count, nl.requests, nl.wrong_answers, nl.wrong_latencies
            ));
        }
        self.stale.as_ref().map(|today| {
            format!("Verilog is not today's (synthesized {}, the generator emits {today})", self.verilog_fnv1a64)
        })
    }
}

#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct SeedFmax {
    pub seed: u64,
    pub mhz: f64,
}

/// The median run's critical path (register to register, `clk`).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct CriticalPath {
    pub seed: u64,
    pub from: String,
    pub to: String,
    pub ns: f64,
}

/// One throughput case.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct Rate {
    /// Which exits (or the scene), in words.
    pub what: String,
    /// Latency, cycles (a mean for the scene).
    pub latency: f64,
    /// Cycles a request: load + latency (SPEC §3; latency + 1 with the
    /// overlapped load), or the stream top's II (a [`StreamRow`]'s).
    pub cycles: f64,
    /// Time per intersection at the row's Fmax, µs.
    pub time_us: f64,
    /// Intersections/s at the row's Fmax: Fmax / (load + latency), or
    /// Fmax / (latency + 1) with the overlapped load.
    pub per_s: f64,
}

/// The gate-level simulation of the configuration's netlist.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct NetlistCheck {
    pub netlist: String,
    pub simulator: String,
    pub requests: usize,
    /// Every answer (collision, data, latency) equal to the expected one.
    pub agrees: bool,
    /// How many answers disagree, and the first (at most 10) of them.
    pub mismatch_count: usize,
    /// Of those: answers (`collision_o`, `data_o`) not the golden model's,
    /// and latencies not the latency table's (one request may count in both).
    pub wrong_answers: usize,
    pub wrong_latencies: usize,
    pub mismatches: Vec<String>,
    /// Nets counted, cycles simulated, wall-clock seconds.
    pub nets: usize,
    pub cycles: u64,
    pub seconds: f64,
    /// Mean toggles per intersection by exit (sample), and weighted by the
    /// scene's exit mix.
    pub toggles_by_exit: BTreeMap<String, f64>,
    pub toggles_scene: f64,
}
