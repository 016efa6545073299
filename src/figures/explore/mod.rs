//! `raytri explore`: the design-space table of the generator's
//! configurations.
//!
//! For each configuration ([`raytri_spec::config::PRESETS`] by default):
//!
//! 1. its accelerator's Verilog ([`emit_verilog`]) through the synthesis
//!    flow of `raytri synth` ([`raytri_flow::synth::run_designs`]): NAND2
//!    equivalents on `synth/cells.lib`, iCE40 HX8K logic cells, post-route
//!    Fmax (median over the nextpnr seeds, run in parallel) and its
//!    critical path;
//! 2. latency per exit from the configuration's cycle model
//!    ([`latency_table`]); throughput in the best case, the worst case and
//!    the mean over a scene (its ray–triangle tests counted by exit, as
//!    `raytri throughput` does), at the configuration's own Fmax, counting
//!    the load: Fmax / (16 + latency), or Fmax / (latency + 1) with the
//!    overlapped load; area × time per intersection;
//! 3. the gate-level netlist Yosys mapped onto `cells.lib` simulated under
//!    Icarus ([`netlist`]) on a sample of requests covering every exit,
//!    checked bit for bit against the golden model (`collision_o`, `data_o`)
//!    and the cycle model (latency); its net toggles per intersection, as a
//!    relative energy figure (relative to `default`), give the thesis' FoM =
//!    1 / (area · energy · time) as a relative value.
//!
//! A configuration that cannot be built or measured is a failed row with
//! its reason; the others go on. The table is written as JSON
//! ([`Table`], the one set of structs its writer and readers share), as
//! Markdown ([`Table::to_markdown`]) and as a picture ([`picture`]), all
//! from the same [`Table`].
pub mod netlist;
pub mod picture;

use raytri_spec::config::Config;
use raytri_golden::cycle::{self, LatencyTable};
use raytri_golden::model::{intersect_words, Exit};
use raytri_spec::thesis;
use raytri_spec::Request;
use raytri_flow::synth::{self, Progress};
use anyhow::{bail, Context, Result};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use super::throughput::{self, ExitMix};
use super::{si, thousands};

/// The synthesized design's top module (SPEC §3), the one the netlist back
/// end simulates.
pub const TOP: &str = raytri_sim::netlist::TOP;

// ---------------------------------------------------------------------------
// The two hooks the generator's other parts fill in
// ---------------------------------------------------------------------------

/// The accelerator of configuration `cfg` as Verilog, top module
/// `ray_triangle_intersection`.
pub fn emit_verilog(cfg: &Config) -> Result<String> {
    Ok(raytri_rtl::emit::accelerator_verilog_for(cfg))
}

/// The cycle model of configuration `cfg` (golden/cycle.rs): latency per exit.
pub fn latency_table(cfg: &Config) -> Result<LatencyTable> {
    cycle::try_latency_table(cfg)
}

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
    pub rows: Vec<Row>,
    /// The method, in words (also under the Markdown table).
    pub method: String,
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
    /// The parameters, e.g. `depth 3, div 2 bits/cycle, forwarding, list, no comparator`.
    pub parameters: String,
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
    /// the scene mean time per intersection; `None` without a reference.
    pub fom_rel: Option<f64>,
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
    /// Load + latency, cycles.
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

impl Table {
    /// Reads `DIR/explore.json`.
    pub fn read(path: &Path) -> Result<Table> {
        let t = std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
        serde_json::from_str(&t).with_context(|| format!("{} is not an explore table (explore.json)", path.display()))
    }

    /// The measured rows, with their figures.
    pub fn measured(&self) -> impl Iterator<Item = (&Row, &Figures)> {
        self.rows.iter().filter_map(|r| match &r.outcome {
            Outcome::Measured(f) => Some((r, f.as_ref())),
            Outcome::Failed { .. } => None,
        })
    }

    /// The picture's points: one per measured row.
    pub fn points(&self) -> Vec<picture::Point> {
        self.measured()
            .map(|(r, f)| picture::Point { label: r.config.clone(), time_us: f.worst.time_us, area: f.nand2 })
            .collect()
    }

    /// The SVG picture.
    pub fn to_svg(&self) -> String {
        picture::svg(
            &self.points(),
            "raytri explore: area against worst-case time per intersection",
            &format!("iCE40 HX8K post-route Fmax, median of {} seed(s); NAND2 eq. on synth/cells.lib", self.seeds.len()),
        )
    }

    /// Writes `explore.json`, `explore.md` and `explore.svg` into `dir`.
    pub fn write(&self, dir: &Path) -> Result<[PathBuf; 3]> {
        let paths = [dir.join("explore.json"), dir.join("explore.md"), dir.join("explore.svg")];
        std::fs::write(&paths[0], serde_json::to_string_pretty(self)? + "\n")
            .with_context(|| format!("cannot write {}", paths[0].display()))?;
        std::fs::write(&paths[1], self.to_markdown()).with_context(|| format!("cannot write {}", paths[1].display()))?;
        std::fs::write(&paths[2], self.to_svg()).with_context(|| format!("cannot write {}", paths[2].display()))?;
        Ok(paths)
    }

    /// The Markdown page: the table, the netlist and FoM table, the
    /// targets, the failed rows, the thesis' Xtensa configurations, the method.
    pub fn to_markdown(&self) -> String {
        let mut o = String::new();
        let _ = writeln!(o, "## Design space: the generator's configurations\n");
        let _ = writeln!(
            o,
            "Made by `{}`, started {}, {:.0} s; {}; commit `{}`.\n",
            self.invocation,
            self.started,
            self.seconds,
            self.machine,
            self.commit.as_deref().unwrap_or("unknown")
        );
        let n = self.seeds.len();
        let _ = writeln!(
            o,
            "| configuration | parameters | NAND2 eq. | iCE40 LCs | Fmax (median of {n}) | critical path | latency parallel/u/v/t/hit | \
             best | worst | scene mean | area × time, worst (NAND2·µs) | area × time, scene |"
        );
        let _ = writeln!(o, "|---|---|---:|---:|---:|---|---|---:|---:|---:|---:|---:|");
        for r in &self.rows {
            match &r.outcome {
                Outcome::Measured(f) => {
                    let l = f.latency;
                    let _ = writeln!(
                        o,
                        "| **{}** | {} | {} | {} / {} | {:.2} MHz | {} → {} ({:.1} ns) | {}/{}/{}/{}/{} | {}/s | {}/s | {}/s | {} | {} |",
                        r.config,
                        r.parameters,
                        thousands(f.nand2),
                        f.ice40_lcs,
                        f.ice40_lcs_available,
                        f.fmax_mhz,
                        f.critical_path.from,
                        f.critical_path.to,
                        f.critical_path.ns,
                        l.parallel,
                        l.u,
                        l.v,
                        l.t,
                        l.hit,
                        si(f.best.per_s),
                        si(f.worst.per_s),
                        si(f.scene_mean.per_s),
                        thousands(f.area_time_worst),
                        thousands(f.area_time_mean),
                    );
                }
                Outcome::Failed { stage, .. } => {
                    let _ = writeln!(
                        o,
                        "| **{}** | {} | failed ({stage}) | – | – | – | – | – | – | – | – | – |",
                        r.config, r.parameters
                    );
                }
            }
        }
        let _ = writeln!(o);
        for r in self.rows.iter().filter(|r| r.origin != "preset") {
            let _ = writeln!(o, "`{}` is read from {}.\n", r.config, r.origin.trim_start_matches("file "));
        }
        let _ = writeln!(
            o,
            "Throughput: intersections/s at the configuration's own Fmax, counting the load: Fmax / ({} + latency), \
             or Fmax / (latency + 1) with the overlapped load (the next request's words come while the unit computes). \
             Scene mean: {} (`{}`).\n",
            self.load_cycles, self.scene.label, self.scene.command
        );

        // The netlist, energy and FoM.
        let refname = self.reference.as_deref().unwrap_or("–");
        let _ = writeln!(o, "### Gate-level netlist: bit for bit, toggles, FoM\n");
        let _ = writeln!(
            o,
            "| configuration | netlist vs golden + cycle model | nets | toggles / intersection, by exit parallel/u/v/t/hit | \
             toggles / intersection, scene | energy (rel. to {refname}) | time, scene (µs) | **FoM = 1/(area·energy·time), rel. to {refname}** |"
        );
        let _ = writeln!(o, "|---|---|---:|---|---:|---:|---:|---:|");
        for (r, f) in self.measured() {
            let nl = &f.netlist;
            let by: Vec<String> = Exit::ALL
                .iter()
                .map(|e| nl.toggles_by_exit.get(e.name()).map_or("–".into(), |t| thousands(*t)))
                .collect();
            let _ = writeln!(
                o,
                "| **{}** | {} | {} | {} | {} | {} | {:.3} | **{}** |",
                r.config,
                if nl.agrees {
                    format!("{} of {} requests agree", nl.requests, nl.requests)
                } else {
                    format!("**DISAGREES** ({} of {} requests)", nl.mismatch_count, nl.requests)
                },
                thousands(nl.nets as f64),
                by.join(" / "),
                thousands(nl.toggles_scene),
                f.energy_rel.map_or("–".into(), |e| format!("{e:.3}")),
                f.scene_mean.time_us,
                f.fom_rel.map_or("–".into(), |e| format!("{e:.3}")),
            );
        }
        let _ = writeln!(o);
        let by: Vec<String> = self.sample.by_exit.iter().map(|(e, n)| format!("{e} {n}")).collect();
        let _ = writeln!(
            o,
            "Sample: {} requests (by exit: {}), drawn with seed {} from the categories {} of sim/rti_cases.rs.\n",
            self.sample.requests,
            by.join(", "),
            self.sample.seed,
            self.sample.categories.join(", ")
        );

        o.push_str(&self.targets());

        let failed: Vec<&Row> = self.rows.iter().filter(|r| matches!(r.outcome, Outcome::Failed { .. })).collect();
        if !failed.is_empty() {
            let _ = writeln!(o, "### Failed rows\n");
            for r in failed {
                if let Outcome::Failed { stage, reason } = &r.outcome {
                    let _ = writeln!(o, "- `{}` ({stage}): {}", r.config, reason.replace('\n', " "));
                }
            }
            let _ = writeln!(o);
        }
        let mism: Vec<(&Row, &Figures)> = self.measured().filter(|(_, f)| !f.netlist.agrees).collect();
        if !mism.is_empty() {
            let _ = writeln!(o, "### Netlist mismatches\n");
            for (r, f) in mism {
                for m in &f.netlist.mismatches {
                    let _ = writeln!(o, "- `{}`: {m}", r.config);
                }
            }
            let _ = writeln!(o);
        }

        o.push_str(&thesis_xtensa_markdown());
        let _ = writeln!(o, "### Method\n\n{}", self.method);
        o
    }

    /// The three design-space targets (Fmax ≥ 50 MHz, ≥ 600 k intersections/s
    /// in the worst case, ≤ 15,000 NAND2), each against the best measured row.
    pub fn targets(&self) -> String {
        let mut o = String::from("### Targets\n\n| target | best configuration | value | result |\n|---|---|---:|---|\n");
        let best = |key: &dyn Fn(&Figures) -> f64, max: bool| {
            self.measured().max_by(|a, b| {
                let (x, y) = (key(a.1), key(b.1));
                if max {
                    x.total_cmp(&y)
                } else {
                    y.total_cmp(&x)
                }
            })
        };
        let n = self.seeds.len();
        if let Some((r, f)) = best(&|f| f.fmax_mhz, true) {
            let ok = f.fmax_mhz >= 50.0;
            let _ = writeln!(
                o,
                "| post-route Fmax ≥ 50 MHz, HX8K ct256, median of {n} seed(s){} | `{}` | {:.2} MHz | {} |",
                if n == 3 { "" } else { " (the target asks for 3)" },
                r.config,
                f.fmax_mhz,
                if ok {
                    "met".to_string()
                } else {
                    format!(
                        "**missed** by {:.2} MHz ({:.0} %); limited by the critical path {} → {} ({:.1} ns)",
                        50.0 - f.fmax_mhz,
                        (50.0 - f.fmax_mhz) / 50.0 * 100.0,
                        f.critical_path.from,
                        f.critical_path.to,
                        f.critical_path.ns
                    )
                }
            );
        }
        if let Some((r, f)) = best(&|f| f.worst.per_s, true) {
            let ok = f.worst.per_s >= 600e3;
            let _ = writeln!(
                o,
                "| ≥ 600 k intersections/s in the worst case, own Fmax, load counted | `{}` | {}/s | {} |",
                r.config,
                si(f.worst.per_s),
                if ok {
                    "met".to_string()
                } else {
                    format!(
                        "**missed** by {}/s ({:.0} %): {:.0} cycles per worst-case intersection ({} load + {:.0} latency, or latency + 1 overlapped) at {:.2} MHz; \
                         600 k/s needs Fmax ≥ {:.1} MHz at these cycles, or ≤ {:.0} cycles at this Fmax",
                        si(600e3 - f.worst.per_s),
                        (600e3 - f.worst.per_s) / 600e3 * 100.0,
                        f.worst.cycles,
                        self.load_cycles,
                        f.worst.latency,
                        f.fmax_mhz,
                        600e3 * f.worst.cycles / 1e6,
                        f.fmax_mhz * 1e6 / 600e3
                    )
                }
            );
        }
        if let Some((r, f)) = best(&|f| f.nand2, false) {
            let ok = f.nand2 <= 15_000.0;
            let _ = writeln!(
                o,
                "| ≤ 15,000 NAND2 equivalents | `{}` | {} | {} |",
                r.config,
                thousands(f.nand2),
                if ok {
                    "met".to_string()
                } else {
                    format!(
                        "**missed** by {} ({:.0} %); {} flip-flops = {} NAND2 eq. of it",
                        thousands(f.nand2 - 15_000.0),
                        (f.nand2 - 15_000.0) / 15_000.0 * 100.0,
                        f.flops,
                        thousands(f.flops as f64 * synth::liberty_areas(synth::CELLS_LIB).get("DFF").copied().unwrap_or(f64::NAN))
                    )
                }
            );
        }
        o.push_str("\nOnly the configurations measured in this run count; a failed row is not a measurement.\n\n");
        o
    }
}

/// The thesis' Tables 3 and 10 (its four Xtensa configurations), cited.
pub fn thesis_xtensa_markdown() -> String {
    let mut o = String::from(
        "### Beside the thesis' four Xtensa configurations (cited: Table 3, chapter 4.3.1; FoM: Table 10, chapter 5.1.2)\n\n",
    );
    let _ = writeln!(
        o,
        "| configuration | MHz | pipeline stages | memory interface (bits) | AR registers | FLIX | prefetch | FPU | area (gates) | area (mm²) | power (mW) | FoM rel. to Controle: default / teapot / bunny / cube |"
    );
    let _ = writeln!(o, "|---|---:|---:|---:|---:|---|---|---|---:|---:|---:|---|");
    let yn = |b: bool| if b { "yes" } else { "no" };
    for c in thesis::XTENSA_CONFIGS {
        let fom: Vec<String> = c.fom_rel.iter().map(|x| format!("{x}")).collect();
        let _ = writeln!(
            o,
            "| {} | {} | {} | {} | {} | {} | {} | {} | {} | {} | {:.2} | {} |",
            c.name,
            c.mhz,
            c.pipeline_stages,
            c.memory_bits,
            c.ar_registers,
            yn(c.flix),
            yn(c.prefetch),
            yn(c.fpu),
            thousands(c.gates),
            c.area_mm2,
            c.power_mw,
            fom.join(" / ")
        );
    }
    let v: Vec<String> = thesis::VHDL_FOM_REL.iter().map(|x| format!("{x:.3e}")).collect();
    let _ = writeln!(
        o,
        "\nThe thesis' figures as printed (28 nm HPM, Xtensa Xplorer's estimates; the power \"does not consider the \
         execution of the applications\"). Its FoM = 1 / (area · energy · time), with gates, mJ and ms of each \
         scene's run, normalized to Controle; its VHDL accelerator's row in Table 10 is {} (best case applied to each \
         scene). Table 3's text extraction reads 871 MHz for Controle_FPU, its text 874 MHz. The FoM of the table \
         above is of the same form, relative to `default`: area in NAND2 equivalents, energy as net toggles per \
         intersection of the gate-level netlist, time per intersection over the scene; the two are not on one scale.\n",
        v.join(" / ")
    );
    o
}

// ---------------------------------------------------------------------------
// The run
// ---------------------------------------------------------------------------

/// What `raytri explore` runs.
#[derive(Clone, Debug)]
pub struct Options {
    pub out: PathBuf,
    pub configs: Vec<Config>,
    /// nextpnr seeds (at least one).
    pub seeds: Vec<u64>,
    pub freq_mhz: f64,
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
}

/// The sample: `per_exit` requests of every exit (golden model), drawn
/// from the categories of `sim/rti_cases.rs` in turn, interleaved by exit.
pub fn sample(per_exit: usize, seed: u64) -> Result<Vec<Request>> {
    use raytri_sim::rti_cases;
    use rand::SeedableRng;
    let mut rng = rand::rngs::StdRng::seed_from_u64(seed);
    let mut by: BTreeMap<Exit, Vec<Request>> = BTreeMap::new();
    let mut tries = 0usize;
    while Exit::ALL.iter().any(|e| by.get(e).map_or(0, |v| v.len()) < per_exit) {
        for cat in rti_cases::CATEGORIES {
            let r = rti_cases::one(cat, &mut rng);
            let v = by.entry(intersect_words(&r).exit).or_default();
            if v.len() < per_exit {
                v.push(r);
            }
        }
        tries += 1;
        if tries > 100_000 {
            bail!("could not draw {per_exit} requests of every exit from sim/rti_cases.rs");
        }
    }
    let mut out = Vec::new();
    for k in 0..per_exit {
        for e in Exit::ALL {
            out.push(by[&e][k]);
        }
    }
    Ok(out)
}

fn parameters(c: &Config) -> String {
    let f = &c.fpu;
    let mut p = format!(
        "{}FPU depth {}, divider {} bit(s)/cycle{}",
        if f.input_stage { "input stage + " } else { "" },
        f.depth,
        f.div_bits,
        if f.div_blocking { " (blocking)" } else { "" }
    );
    if f.mul_iterative() {
        p += &format!(", multiplier {} bits/cycle", f.mul_bits);
    }
    if f.prep_in_s2 {
        p += ", exponent words in S2";
    }
    p += &format!(
        ", forwarding {}, {} schedule",
        if c.forwarding { "on" } else { "off" },
        match c.scheduling {
            raytri_spec::config::Scheduling::List => "list",
            raytri_spec::config::Scheduling::Sequential => "sequential",
        }
    );
    if c.fewest_registers {
        p += " (fewest registers)";
    }
    if c.overlap_load {
        p += ", overlapped load";
    }
    p
}

fn rate(cfg: &Config, what: String, latency: f64, fmax_mhz: f64) -> Rate {
    let cycles = cycle::stream_cycles(cfg, latency);
    Rate { what, latency, cycles, time_us: cycles / fmax_mhz, per_s: fmax_mhz * 1e6 / cycles }
}

/// Mean latency of a scene's tests under `lat`.
pub fn mean_latency(mix: &ExitMix, lat: &LatencyTable) -> f64 {
    let cycles: u64 = Exit::ALL.iter().zip(mix.counts).map(|(&e, n)| n * lat.of(e) as u64).sum();
    cycles as f64 / mix.tests() as f64
}

/// Figures of one configuration, or the stage that failed and why.
fn measure(
    cfg: &Config,
    opts: &Options,
    mix: &ExitMix,
    reqs: &[Request],
    tools: &[synth::Tool],
    invocation: &str,
    progress: &Progress,
) -> std::result::Result<Figures, (String, String)> {
    fn fail(stage: &'static str) -> impl Fn(anyhow::Error) -> (String, String) {
        move |e| (stage.to_string(), format!("{e:#}"))
    }
    cfg.validate().map_err(fail("configuration"))?;
    let verilog = emit_verilog(cfg).map_err(fail("verilog"))?;
    let lat = latency_table(cfg).map_err(fail("cycle model"))?;
    let dir = opts.out.join(cfg.name.as_ref());
    let sopts = synth::Options {
        out: dir.join("synth"),
        designs: vec![TOP.into()],
        seeds: opts.seeds.clone(),
        freq_mhz: opts.freq_mhz,
        jobs: opts.jobs,
        config: cfg.clone(),
    };
    progress.line(&format!("{}: synthesis into {}", cfg.name, sopts.out.display()));
    let report = synth::run_designs(&sopts, &[(TOP.to_string(), verilog)], tools.to_vec(), invocation, progress)
        .map_err(fail("synthesis"))?;
    let d = report.designs.first().ok_or_else(|| ("synthesis".to_string(), "no design in the report".to_string()))?;
    let med = d
        .fmax_median()
        .ok_or_else(|| ("synthesis".to_string(), "nextpnr gave no Fmax".to_string()))?;
    let (lcs, lcs_avail) = d
        .lc()
        .ok_or_else(|| ("synthesis".to_string(), "nextpnr reported no ICESTORM_LC utilization".to_string()))?;
    let fmax = med.fmax_mhz;

    // The netlist.
    let nl_path = synth::netlist_path(&sopts.out, TOP);
    let label = format!("{}/netlist-sim", cfg.name);
    progress.start(&label);
    let keep_vcd = opts.keep_vcd.then(|| dir.join("netlist").join("nets.vcd"));
    let run = match netlist::run(cfg, &nl_path, reqs, keep_vcd) {
        Ok(x) => x,
        Err(e) => {
            progress.done(&label, "FAILED");
            return Err(("netlist".into(), format!("{e:#}")));
        }
    };
    let exp = cycle::expected_responses(reqs, &lat);
    let mism = netlist::mismatches(&exp, &run.responses, reqs);
    progress.done(
        &label,
        &format!(
            "{} requests in {:.1} s, {}",
            reqs.len(),
            run.seconds,
            if mism.is_empty() { "all agree bit for bit".to_string() } else { format!("{} MISMATCHES", mism.len()) }
        ),
    );
    let mut sum: BTreeMap<Exit, (u64, u64)> = BTreeMap::new();
    for (r, t) in reqs.iter().zip(&run.toggles) {
        let e = sum.entry(intersect_words(r).exit).or_default();
        e.0 += t;
        e.1 += 1;
    }
    let toggles_by_exit: BTreeMap<String, f64> =
        sum.iter().map(|(e, (t, n))| (e.name().to_string(), *t as f64 / *n as f64)).collect();
    let mut ts = 0.0;
    for (e, n) in Exit::ALL.iter().zip(mix.counts) {
        if n > 0 {
            let t = toggles_by_exit
                .get(e.name())
                .ok_or_else(|| ("netlist".to_string(), format!("the sample has no request of exit {e}")))?;
            ts += n as f64 * t;
        }
    }
    let toggles_scene = ts / mix.tests() as f64;

    let lats: Vec<(Exit, u32)> = Exit::ALL.iter().map(|&e| (e, lat.of(e))).collect();
    let lo = lats.iter().map(|x| x.1).min().unwrap_or(0);
    let hi = lats.iter().map(|x| x.1).max().unwrap_or(0);
    let names = |l: u32| lats.iter().filter(|x| x.1 == l).map(|x| x.0.name()).collect::<Vec<_>>().join(", ");
    let best = rate(cfg, format!("earliest exit ({})", names(lo)), lo as f64, fmax);
    let worst = rate(cfg, format!("longest exit ({})", names(hi)), hi as f64, fmax);
    let scene_mean = rate(cfg, format!("mean over {}", mix.label), mean_latency(mix, &lat), fmax);
    Ok(Figures {
        verilog_fnv1a64: d.verilog_hash.clone(),
        synth_report: sopts.out.join("report.md").display().to_string(),
        nand2: d.nand2,
        cmos_nand2: d.cmos_nand2(),
        flops: d.asic_cells.get("DFF").copied().unwrap_or(0),
        ice40_lcs: lcs,
        ice40_lcs_available: lcs_avail,
        fmax_by_seed: d.pnr.iter().map(|r| SeedFmax { seed: r.seed, mhz: r.fmax_mhz }).collect(),
        fmax_mhz: fmax,
        critical_path: CriticalPath {
            seed: med.seed,
            from: synth::condense(&med.path_from),
            to: med.path_to.clone(),
            ns: med.path_ns,
        },
        latency: lat,
        area_time_worst: d.nand2 * worst.time_us,
        area_time_mean: d.nand2 * scene_mean.time_us,
        best,
        worst,
        scene_mean,
        netlist: NetlistCheck {
            netlist: nl_path.display().to_string(),
            simulator: format!("icarus ({})", raytri_sim::verilog::version_of("iverilog", "-V")),
            requests: reqs.len(),
            agrees: mism.is_empty(),
            mismatch_count: mism.len(),
            mismatches: mism.into_iter().take(10).collect(),
            nets: run.nets,
            cycles: run.cycles,
            seconds: run.seconds,
            toggles_by_exit,
            toggles_scene,
        },
        energy_rel: None,
        fom_rel: None,
    })
}

/// Fills in the energies and FoMs relative to the reference row (`default`).
pub fn relate(rows: &mut [Row], reference: &str) -> Option<String> {
    let r = rows.iter().find_map(|r| match &r.outcome {
        Outcome::Measured(f) if r.config == reference && f.netlist.agrees => Some(f.as_ref().clone()),
        _ => None,
    })?;
    let aet = |f: &Figures| f.nand2 * f.netlist.toggles_scene * f.scene_mean.time_us;
    for row in rows.iter_mut() {
        if let Outcome::Measured(f) = &mut row.outcome {
            f.energy_rel = Some(f.netlist.toggles_scene / r.netlist.toggles_scene);
            f.fom_rel = Some(aet(&r) / aet(f));
        }
    }
    Some(reference.to_string())
}

/// The method paragraph.
pub fn method(opts: &Options, mix: &ExitMix) -> String {
    format!(
        "Each configuration's accelerator (Verilog from `figures::explore::emit_verilog`) goes through the flow of \
         `raytri synth` (synth/README.md) into DIR/<configuration>/synth/: **area** = NAND2 equivalents of the flat \
         netlist on synth/cells.lib (Yosys `abc -liberty`, `stat -liberty`); **iCE40 LCs** and **Fmax** from \
         nextpnr-ice40 --hx8k --package ct256 --freq {} with seeds {:?} (run in parallel), Fmax the post-route \
         register-to-register figure of `clk`, the median over the seeds, and the critical path of the median run. \
         **Latency** per exit from the configuration's cycle model (`figures::explore::latency_table`). \
         **Throughput** at the configuration's own Fmax, counting the load: Fmax / ({} + latency) (SPEC §3: 15 words \
         and the start strobe, the next request's first word in the cycle after `done_o`), or Fmax / (latency + 1) \
         for a configuration with the overlapped load (`Config::overlap_load`: the next request's words and strobe \
         come while the unit computes; it starts in the cycle after `done_o`); best = the earliest exit, \
         worst = the longest, scene mean = the mean latency over the {} ray–triangle tests of {} (`{}`, golden \
         engine; tests by exit {:?}). **Area × time** = NAND2 equivalents × µs per intersection. **Netlist**: \
         the cells.lib netlist Yosys wrote (`write_verilog -noattr`), with synth/cells.v as the cell models, under \
         Icarus through sim/tb/rti_req_tb.v (requests back to back over the serial protocol of SPEC §3, also for a \
         configuration with the overlapped load, whose toggles per intersection then include its load cycles while \
         its time counts latency + 1), {} requests per exit \
         (seed {}); each answer checked bit for bit against the golden model (collision_o, data_o) and its latency \
         against the cycle model. **Toggles**: from a VCD of the run, every net driven by a cell output (and every \
         input port but clk) counted once, a toggle = a 0↔1 change between two time steps of the zero-delay \
         simulation (no glitches, no x), over each transaction's {} + latency cycles; the clock net is not counted. \
         Toggles per intersection by exit are means over the sample; the scene figure weights them by the scene's \
         exit mix. **Energy** (relative) = toggles per intersection (scene) / the reference's; **FoM** = 1 / (area · \
         energy · time) with time = the scene mean time per intersection, relative to the reference: \
         (A·E·T)_reference / (A·E·T). Toggle counts are a proxy for dynamic energy (equal weight per net, no \
         capacitance, no clock tree, no leakage), so the FoM is a relative figure only.",
        opts.freq_mhz,
        opts.seeds,
        cycle::LOAD_CYCLES,
        mix.tests(),
        mix.label,
        mix.command,
        mix.counts,
        opts.per_exit,
        opts.sample_seed,
        cycle::LOAD_CYCLES,
    )
}

/// Runs the whole exploration and writes the table, its Markdown and its
/// picture into `opts.out`. Failed rows are in the table, not errors.
pub fn run(opts: &Options, invocation: &str, progress: &Progress) -> Result<Table> {
    if opts.seeds.is_empty() {
        bail!("explore needs at least one nextpnr seed (the throughput is at each configuration's Fmax)");
    }
    if opts.configs.is_empty() {
        bail!("no configuration to explore");
    }
    let t0 = std::time::Instant::now();
    let started = super::machine::utc_now();
    let tools = vec![synth::require_tool("yosys")?, synth::require_tool("nextpnr-ice40")?];
    raytri_sim::verilog::require(raytri_sim::verilog::Simulator::Icarus)?;
    std::fs::create_dir_all(&opts.out).with_context(|| format!("cannot create {}", opts.out.display()))?;
    progress.line(&format!(
        "rendering the {} scene at {}×{} with the golden engine to count its tests by exit",
        opts.scene, opts.width, opts.height
    ));
    let mix = throughput::scene_mix(&opts.scene, opts.width, opts.height, crate::render::trace::Accel::Bvh, opts.meshes.as_deref())?;
    let reqs = sample(opts.per_exit, opts.sample_seed)?;
    progress.line(&format!(
        "{} configuration(s): {}; {} nextpnr seed(s) each; netlist sample of {} requests",
        opts.configs.len(),
        opts.configs.iter().map(|c| c.label()).collect::<Vec<_>>().join(", "),
        opts.seeds.len(),
        reqs.len()
    ));
    let mut rows = Vec::new();
    for (k, cfg) in opts.configs.iter().enumerate() {
        progress.line(&format!("== {} ({} of {}): {}", cfg.name, k + 1, opts.configs.len(), cfg.summary));
        let outcome = match measure(cfg, opts, &mix, &reqs, &tools, invocation, progress) {
            Ok(f) => {
                progress.line(&format!(
                    "{}: {} NAND2 eq., {:.2} MHz, worst {}/s, netlist {}",
                    cfg.name,
                    thousands(f.nand2),
                    f.fmax_mhz,
                    si(f.worst.per_s),
                    if f.netlist.agrees { "agrees" } else { "DISAGREES" }
                ));
                Outcome::Measured(Box::new(f))
            }
            Err((stage, reason)) => {
                progress.line(&format!("{}: FAILED ({stage}): {}", cfg.name, reason.lines().next().unwrap_or("")));
                Outcome::Failed { stage, reason }
            }
        };
        rows.push(Row { config: cfg.name.to_string(), origin: cfg.origin.describe(), summary: cfg.summary.to_string(), parameters: parameters(cfg), outcome });
    }
    let reference = relate(&mut rows, &raytri_spec::config::DEFAULT.name);
    let mut by_exit = BTreeMap::new();
    for r in &reqs {
        *by_exit.entry(intersect_words(r).exit.name().to_string()).or_insert(0) += 1;
    }
    let table = Table {
        invocation: invocation.to_string(),
        started,
        seconds: t0.elapsed().as_secs_f64(),
        machine: super::machine::Machine::probe().line(),
        tools: super::machine::tool_versions(),
        commit: super::machine::commit(),
        seeds: opts.seeds.clone(),
        freq_mhz: opts.freq_mhz,
        load_cycles: cycle::LOAD_CYCLES,
        scene: Scene {
            label: mix.label.clone(),
            command: mix.command.clone(),
            rays: mix.rays,
            tests_by_exit: Exit::ALL.iter().zip(mix.counts).map(|(e, n)| (e.name().to_string(), n)).collect(),
        },
        sample: Sample {
            requests: reqs.len(),
            by_exit,
            seed: opts.sample_seed,
            categories: raytri_sim::rti_cases::CATEGORIES.iter().map(|s| s.to_string()).collect(),
        },
        reference,
        rows,
        method: method(opts, &mix),
    };
    table.write(&opts.out)?;
    Ok(table)
}

/// Failed rows and netlist mismatches, one line each (empty: all good).
pub fn problems(t: &Table) -> Vec<String> {
    let mut v = Vec::new();
    for r in &t.rows {
        match &r.outcome {
            Outcome::Failed { stage, reason } => {
                v.push(format!("{}: failed ({stage}): {}", r.config, reason.lines().next().unwrap_or("")))
            }
            Outcome::Measured(f) if !f.netlist.agrees => v.push(format!(
                "{}: the netlist disagrees with the golden/cycle model on {} request(s)",
                r.config,
                f.netlist.mismatch_count
            )),
            _ => {}
        }
    }
    v
}

/// The configurations `list` names (presets or configuration files,
/// [`raytri_spec::config::load`]), in order; all presets for an empty list.
/// They are not validated here: a configuration the generator cannot build
/// is a failed row of the table ([`run`]).
pub fn configs(list: &[String]) -> Result<Vec<Config>> {
    if list.is_empty() {
        return Ok(raytri_spec::config::PRESETS.to_vec());
    }
    let mut out: Vec<Config> = Vec::new();
    for n in list.iter().filter(|s| !s.trim().is_empty()) {
        let c = raytri_spec::config::load(n)?;
        if let Some(o) = out.iter().find(|o| o.name == c.name) {
            bail!("two configurations are named `{}` ({} and {}): each needs a name of its own", c.name, o.label(), c.label());
        }
        out.push(c);
    }
    if out.is_empty() {
        bail!("--configs names no configuration");
    }
    Ok(out)
}
