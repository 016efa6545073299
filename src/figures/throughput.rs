//! `raytri throughput`: how many intersections per second one accelerator
//! unit completes, from its clock and its cycle counts.
//!
//! ```text
//! compute-bound  intersections/s = Fmax / latency
//! stream-bound   intersections/s = Fmax / (LOAD_CYCLES + latency)
//!                (with the overlapped load: Fmax / (latency + 1))
//! ```
//!
//! - *latency*: cycles from the start strobe to `done_o`, per exit of the
//!   algorithm, from the cycle model [`raytri_golden::cycle`] (the design's
//!   static schedule; `testbench/accel.rs` checks every simulated
//!   transaction against it);
//! - *load*: the serial protocol (SPEC §3) takes the 15 input words one per
//!   cycle and then the start strobe, and the next request's first word may
//!   come in the cycle after `done_o`; so a unit fed back to back completes
//!   one intersection every `16 + latency` cycles — the bound of one unit's
//!   stream (with the overlapped load, `Config::overlap_load`, the next
//!   request's words come while the unit computes: `latency + 1`). The compute-bound figure is that of the datapath alone (as if
//!   the operands were already in place);
//! - *Fmax*: the post-route Fmax of `raytri synth` (median over nextpnr
//!   seeds, iCE40 HX8K) or a clock given by hand.
//!
//! Rows: best (the earliest exit), worst (the longest exit, the hit), every
//! exit, and the mean over a scene's ray–triangle tests: the scene rendered
//! with the golden engine, its tests counted by exit, the rate
//! `tests / Σ cycles` (= Fmax / mean latency — the rate of that workload,
//! not the mean of the per-exit rates).
//!
//! Beside them: the thesis' accelerator (SPEC §1) and its Table 11 of
//! rays/s, cited as the thesis printed them.
//!
//! The tables and their JSON: `throughput/report.rs`; the JSON's schema:
//! `throughput/json.rs`.
use raytri_spec::config::Config;
use raytri_golden::model::Exit;
use crate::render::{scene, trace};
use raytri_sim::dut::Backend;
use anyhow::{anyhow, bail, Result};

use std::path::Path;

pub mod json;
mod report;

/// The thesis' figures, cited (one home: `raytri_spec::thesis`).
pub use raytri_spec::thesis::{self, asic as thesis_asic, Table11Row, TABLE_11};

// ---------------------------------------------------------------------------
// Inputs: the clock and the scene's exit mix
// ---------------------------------------------------------------------------

/// The clock the figures are computed at, and where it came from.
#[derive(Clone, Debug)]
pub struct Clock {
    pub mhz: f64,
    /// How it was obtained, for the caption.
    pub source: String,
    /// The synthesis figures, when the clock came from a synth report.
    pub synth: Option<SynthSummary>,
    /// The stream top's own post-route Fmax and its source, when the synth
    /// report has `ray_triangle_stream` with one.
    pub stream: Option<(f64, String)>,
}

impl Clock {
    /// A clock given by hand (`--fmax-mhz`).
    pub fn given(mhz: f64) -> Result<Clock> {
        if !(mhz > 0.0 && mhz.is_finite()) {
            bail!("the clock must be a positive number of MHz, not {mhz}");
        }
        Ok(Clock {
            mhz,
            source: format!("{mhz} MHz, given with --fmax-mhz (not measured here)"),
            synth: None,
            stream: None,
        })
    }

    /// The accelerator's post-route Fmax from a `raytri synth` report.
    pub fn from_synth_report(path: &Path) -> Result<Clock> {
        let s = SynthSummary::read(path, ACCELERATOR)?;
        let mhz = s.fmax_mhz.ok_or_else(|| {
            anyhow!(
                "{}: design `{ACCELERATOR}` has no Fmax (synthesized with --seeds 0?); \
                 rerun `raytri synth --out DIR` with at least one seed",
                path.display()
            )
        })?;
        Ok(Clock {
            mhz,
            source: format!(
                "{mhz:.2} MHz, post-route Fmax of `{ACCELERATOR}` on iCE40 {} (nextpnr-ice40, median of {} seed(s)) \
                 from {} (made by `{}`)",
                s.device,
                s.seeds.len(),
                path.display(),
                s.invocation
            ),
            synth: Some(s),
            stream: SynthSummary::read(path, STREAM)
                .ok()
                .and_then(|t| t.fmax_mhz.map(|f| (f, format!("{f:.2} MHz, post-route Fmax of `{STREAM}` from the same report")))),
        })
    }

    /// The clock of the stream top's rate: its own Fmax where known, else this one.
    pub fn stream_mhz(&self) -> f64 {
        self.stream.as_ref().map_or(self.mhz, |s| s.0)
    }
}

/// The stream top's module, as `raytri synth` names the design.
pub const STREAM: &str = raytri_sim::netlist::STREAM_TOP;

/// The accelerator's top module, as `raytri synth` names the design.
pub const ACCELERATOR: &str = "ray_triangle_intersection";

/// What a `raytri synth` report (`report.json`) says about one design.
#[derive(Clone, Debug)]
pub struct SynthSummary {
    pub design: String,
    pub invocation: String,
    pub device: String,
    /// Median post-route Fmax, MHz (`None` if place and route did not run).
    pub fmax_mhz: Option<f64>,
    /// (seed, Fmax MHz) of every nextpnr run.
    pub seeds: Vec<(u64, f64)>,
    /// Logic cells of the median run: (used, available).
    pub lcs: Option<(u64, u64)>,
    /// NAND2 equivalents on synth/cells.lib, and Yosys' CMOS transistors / 4.
    pub nand2: f64,
    pub cmos_nand2: f64,
}

impl SynthSummary {
    /// Reads design `design` from a `raytri synth` report.json (its schema:
    /// `raytri_flow::synth::json`, shared with the writer).
    pub fn read(path: &Path, design: &str) -> Result<SynthSummary> {
        let r = raytri_flow::synth::json::Report::read(path)?;
        let d = r.design(design).ok_or_else(|| {
            let names: Vec<&str> = r.designs.iter().map(|d| d.name.as_str()).collect();
            anyhow!("{}: no design `{design}` (it has: {})", path.display(), names.join(", "))
        })?;
        let ice = d.fpga().ok_or_else(|| anyhow!("{}: design `{design}` has no FPGA figures", path.display()))?;
        let logic_cell = ice.target()?.logic_cell();
        let lcs = ice
            .runs
            .iter()
            .find(|run| Some(run.seed) == ice.median_seed)
            .and_then(|run| run.utilization.get(logic_cell))
            .map(|u| (u.used, u.available));
        Ok(SynthSummary {
            design: design.to_string(),
            invocation: r.invocation.clone(),
            device: format!("{} {}", ice.device.to_uppercase(), ice.package).trim().to_string(),
            fmax_mhz: ice.fmax_median_mhz,
            seeds: ice.runs.iter().map(|run| (run.seed, run.fmax_mhz)).collect(),
            lcs,
            nand2: d.asic.nand2_equivalents,
            cmos_nand2: d.asic.cmos_nand2_equivalents,
        })
    }
}

/// How a scene's ray–triangle tests end: tests per exit.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ExitMix {
    /// What was counted, e.g. "the default scene at 400×300 (BVH)".
    pub label: String,
    /// A short name for the row, e.g. "BVH".
    pub short: String,
    /// The command that renders the same workload.
    pub command: String,
    /// Tests by exit, in [`Exit::ALL`] order.
    pub counts: [u64; 5],
    /// Rays traced (primary + reflection + shadow).
    pub rays: u64,
}

impl ExitMix {
    pub fn tests(&self) -> u64 {
        self.counts.iter().sum()
    }

    /// Σ latency over the tests, in cycles (cycle model of `cfg`).
    pub fn latency_cycles(&self, cfg: &Config) -> u64 {
        Exit::ALL
            .iter()
            .zip(self.counts)
            .map(|(&e, n)| n * raytri_rtl::accel::latency(cfg, e) as u64)
            .sum()
    }

    /// Mean latency per test on `cfg`, cycles.
    pub fn mean_latency(&self, cfg: &Config) -> f64 {
        self.latency_cycles(cfg) as f64 / self.tests() as f64
    }
}

/// Renders `scene` at `width`×`height` with the golden engine and counts
/// its ray–triangle tests by exit: with the BVH (`accel = Bvh`, what
/// `raytri render` does by default: only rays that reach a triangle's box
/// test it), or every ray against every triangle (`None`, as the thesis'
/// software did).
pub fn scene_mix(
    scene_name: &str,
    width: u32,
    height: u32,
    accel: trace::Accel,
    meshes: Option<&Path>,
) -> Result<ExitMix> {
    let sc = scene::load(scene_name, meshes)?;
    let settings = trace::Settings {
        width,
        height,
        accel,
        progress: false,
        ..trace::Settings::default()
    };
    let r = trace::render(&sc, &Backend::Golden.opener(), &settings)?;
    let (how, short, flag) = match accel {
        trace::Accel::Bvh => ("BVH", "BVH", ""),
        trace::Accel::None => ("every ray against every triangle", "all pairs", " --no-bvh"),
    };
    let mix = ExitMix {
        label: format!("the {} scene at {width}×{height} ({how})", sc.name),
        short: format!("{}, {short}", sc.name),
        command: format!("raytri render --scene {scene_name} --width {width} --height {height}{flag}"),
        counts: r.stats.exits,
        rays: r.stats.total_rays(),
    };
    if mix.tests() == 0 {
        bail!("{} ran no ray–triangle test: no mean to take", mix.label);
    }
    // The renderer sums the engine's latencies; with the golden engine they
    // are the cycle model's, so they must agree with the exit counts.
    if r.stats.latency_cycles != mix.latency_cycles(&settings.config) {
        bail!(
            "internal: the render counted {} latency cycles, its exit counts give {}",
            r.stats.latency_cycles,
            mix.latency_cycles(&settings.config)
        );
    }
    Ok(mix)
}

// ---------------------------------------------------------------------------
// The figures
// ---------------------------------------------------------------------------

/// One row of the throughput table.
#[derive(Clone, Debug)]
pub struct Row {
    /// "best", "worst", "mean", or the exit's name.
    pub case: String,
    /// What the row is, in words.
    pub what: String,
    /// Latency, cycles (a mean for the scene row).
    pub latency: f64,
    /// Cycles one back-to-back transaction occupies the unit
    /// (`raytri_spec::latency::stream_cycles`: load + latency, or latency + 1 with the
    /// overlapped load).
    pub stream: f64,
    /// The stream top's (SPEC §3a) cycles per request of an unbroken
    /// stream of these (`raytri_spec::latency::StreamFigures`).
    pub stream_top_ii: f64,
}

impl Row {
    /// Intersections/s at `mhz`, latency only.
    pub fn compute_per_s(&self, mhz: f64) -> f64 {
        mhz * 1e6 / self.latency
    }
    /// Intersections/s at `mhz`, load + latency.
    pub fn stream_per_s(&self, mhz: f64) -> f64 {
        mhz * 1e6 / self.stream
    }
    /// Intersections/s of the stream top at `mhz`: Fmax / II.
    pub fn stream_top_per_s(&self, mhz: f64) -> f64 {
        mhz * 1e6 / self.stream_top_ii
    }
}

/// The exits with the smallest and largest latency on `cfg`.
fn extremes(cfg: &Config) -> (Vec<Exit>, Vec<Exit>) {
    let lo = Exit::ALL.iter().map(|&e| raytri_rtl::accel::latency(cfg, e)).min().expect("five exits");
    let hi = Exit::ALL.iter().map(|&e| raytri_rtl::accel::latency(cfg, e)).max().expect("five exits");
    let pick = |l: u32| Exit::ALL.iter().copied().filter(|&e| raytri_rtl::accel::latency(cfg, e) == l).collect();
    (pick(lo), pick(hi))
}

fn names(v: &[Exit]) -> String {
    v.iter().map(|e| e.name()).collect::<Vec<_>>().join(", ")
}

/// Best, worst, the mean over each scene workload, then every exit, on `cfg`.
pub fn rows(cfg: &Config, mixes: &[ExitMix]) -> Vec<Row> {
    let (best, worst) = extremes(cfg);
    let top = raytri_spec::latency::StreamFigures::new(cfg, &raytri_rtl::accel::latency_table(cfg));
    let ii = |e: Exit| top.interval(cfg, e);
    let ii_of_mean = |l: f64| raytri_spec::latency::stream_top_cycles(cfg, l);
    let mut out = vec![
        Row {
            case: "best".into(),
            what: format!("earliest exit ({})", names(&best)),
            latency: raytri_rtl::accel::latency(cfg, best[0]) as f64,
            stream: raytri_rtl::accel::transaction_cycles(cfg, best[0]) as f64,
            stream_top_ii: ii(best[0]),
        },
        Row {
            case: "worst".into(),
            what: if worst.contains(&Exit::Hit) && worst.len() > 1 {
                let others: Vec<Exit> = worst.iter().copied().filter(|&e| e != Exit::Hit).collect();
                format!("longest exit: the hit ({} as long)", names(&others))
            } else {
                format!("longest exit ({})", names(&worst))
            },
            latency: raytri_rtl::accel::latency(cfg, worst[0]) as f64,
            stream: raytri_rtl::accel::transaction_cycles(cfg, worst[0]) as f64,
            stream_top_ii: ii(worst[0]),
        },
    ];
    for m in mixes {
        out.push(Row {
            case: format!("mean ({})", m.short),
            what: format!("mean over the {} ray–triangle tests of {}", m.tests(), m.label),
            latency: m.mean_latency(cfg),
            stream: raytri_spec::latency::stream_cycles(cfg, m.mean_latency(cfg)),
            stream_top_ii: ii_of_mean(m.mean_latency(cfg)),
        });
    }
    for e in Exit::ALL {
        out.push(Row {
            case: e.name().into(),
            what: exit_text(e).into(),
            latency: raytri_rtl::accel::latency(cfg, e) as f64,
            stream: raytri_rtl::accel::transaction_cycles(cfg, e) as f64,
            stream_top_ii: ii(e),
        });
    }
    out
}

fn exit_text(e: Exit) -> &'static str {
    match e {
        Exit::Parallel => "miss: ray parallel to the plane (−EPSILON < a < EPSILON)",
        Exit::U => "miss: u < 0 or u > 1",
        Exit::V => "miss: v < 0 or u + v > 1",
        Exit::T => "miss: t ≤ EPSILON (behind the origin)",
        Exit::Hit => "hit",
    }
}

/// Everything `raytri throughput` prints.
#[derive(Clone, Debug)]
pub struct Throughput {
    /// The accelerator's configuration (its cycle model's latencies).
    pub config: Config,
    pub clock: Clock,
    /// The scene workloads of the mean rows.
    pub mixes: Vec<ExitMix>,
    pub rows: Vec<Row>,
}

impl Throughput {
    /// The default configuration's throughput.
    pub fn new(clock: Clock, mixes: Vec<ExitMix>) -> Throughput {
        Throughput::of(&raytri_spec::config::DEFAULT, clock, mixes)
    }

    /// Configuration `cfg`'s throughput at `clock`.
    pub fn of(cfg: &Config, clock: Clock, mixes: Vec<ExitMix>) -> Throughput {
        let rows = rows(cfg, &mixes);
        Throughput { config: cfg.clone(), clock, mixes, rows }
    }

    fn row(&self, case: &str) -> Option<&Row> {
        self.rows.iter().find(|r| r.case == case)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn extremes_are_the_shortest_and_longest_exits() {
        for cfg in raytri_spec::config::PRESETS {
            let (best, worst) = extremes(&cfg);
            let lat: Vec<u32> = Exit::ALL.iter().map(|&e| raytri_rtl::accel::latency(&cfg, e)).collect();
            assert!(best.iter().all(|&e| raytri_rtl::accel::latency(&cfg, e) == *lat.iter().min().unwrap()));
            assert!(worst.contains(&Exit::Hit), "the hit runs every step of the algorithm");
        }
    }
}
