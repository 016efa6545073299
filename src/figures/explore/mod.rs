//! `raytri explore`: the design-space table of the generator's
//! configurations. (About 700 lines: the run, from a configuration to its
//! row, in one place; the table's types are in `table.rs`, its files in
//! `report.rs`, the netlist sample in `netlist.rs`, the targets of
//! `--targets` in `targets.rs`.)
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
//!    streamed in the configuration's own protocol (the overlapped load
//!    where it has one),
//!    checked bit for bit against the golden model (`collision_o`, `data_o`)
//!    and the cycle model (latency); its net toggles per intersection, as a
//!    relative energy figure (relative to `default`), give the thesis' FoM =
//!    1 / (area · energy · time) as a relative value.
//!
//! A configuration that cannot be built or measured is a failed row with
//! its reason; the others go on. A row whose netlist disagrees with the
//! golden model or with its latency table, or whose Verilog is not what the
//! generator emits today ([`Table::recheck`], run by `raytri report` on an
//! existing table), claims nothing ([`Figures::doubt`]): no FoM, no target
//! met, the targets table says why, and the command exits 1. The table is written as JSON
//! ([`Table`], the one set of structs its writer and readers share), as
//! Markdown ([`Table::to_markdown`]) and as a picture ([`picture`]), all
//! from the same [`Table`].
pub mod netlist;
pub mod picture;
mod report;
mod table;
mod options;
mod stream;
mod targets;

pub use report::thesis_xtensa_markdown;
pub use table::*;
pub use options::{mean_latency, Options, Port, TOP};
pub use targets::{fit_line, lcs_label};
use targets::{fit_of, further_targets, Handoff};

use raytri_spec::config::Config;
use raytri_golden::cycle;
use raytri_spec::latency::LatencyTable;
use raytri_golden::model::{intersect_words, Exit};
use raytri_spec::Request;
use raytri_flow::synth::{self, Progress};
use anyhow::{bail, Context, Result};
use std::collections::BTreeMap;

use super::throughput::{self, ExitMix};
use super::{si, thousands};


// ---------------------------------------------------------------------------
// The two hooks the generator's other parts fill in
// ---------------------------------------------------------------------------

/// The accelerator of configuration `cfg` as Verilog, top module
/// `ray_triangle_intersection`.
pub fn emit_verilog(cfg: &Config) -> Result<String> {
    Ok(raytri_rtl::emit::accelerator_verilog_for(cfg))
}

/// FNV-1a 64 (`synth::design_hash`) of what [`emit_verilog`] gives for
/// `cfg` today: what a row's `verilog_fnv1a64` must be for the row to be
/// of today's design.
pub fn verilog_hash_today(cfg: &Config) -> Result<String> {
    Ok(synth::design_hash(&emit_verilog(cfg)?))
}

/// The latency per exit of configuration `cfg`, from its schedule
/// (`raytri_rtl::accel::latency`).
pub fn latency_table(cfg: &Config) -> Result<LatencyTable> {
    raytri_rtl::accel::try_latency_table(cfg)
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


fn fail(stage: &'static str) -> impl Fn(anyhow::Error) -> (String, String) {
    move |e| (stage.to_string(), format!("{e:#}"))
}

/// What the measurement of one configuration reads.
#[derive(Clone, Copy)]
struct Measure<'a> {
    cfg: &'a Config,
    opts: &'a Options,
    mix: &'a ExitMix,
    reqs: &'a [Request],
    tools: &'a [synth::Tool],
    invocation: &'a str,
    progress: &'a Progress,
}

/// Figures of one configuration, or the stage that failed and why: the
/// first target's flow and the netlist ([`measure_first`]), and the further
/// targets' flows in a thread of their own beside them.
fn measure(m: Measure, twin: Option<&Figures>) -> std::result::Result<Figures, (String, String)> {
    let Measure { cfg, opts, mix, progress, .. } = m;
    cfg.validate().map_err(fail("configuration"))?;
    let verilog = emit_verilog(cfg).map_err(fail("verilog"))?;
    let lat = latency_table(cfg).map_err(fail("cycle model"))?;
    let dir = opts.out.join(cfg.name.as_ref());
    if let Some(twin) = twin {
        // The stream top too, if the twin's is this one's (the same words
        // and lanes) and was measured.
        let mut f = twin.clone();
        let same_stream = f.stream.as_ref().is_some_and(|s| (s.words, s.lanes) == (cfg.stream.words, cfg.stream.lanes));
        if opts.stream && !same_stream {
            f.stream = Some(Box::new(stream::stream_row(cfg, opts, &dir, &lat, mix, m.reqs, m.tools, m.invocation, progress)));
        }
        return Ok(f);
    }
    let handoff = Handoff::default();
    let (first, further, stream) = std::thread::scope(|s| {
        let further = (opts.targets.len() > 1)
            .then(|| s.spawn(|| further_targets(cfg, opts, &dir, &verilog, &lat, mix, &handoff, progress)));
        let stream = opts
            .stream
            .then(|| s.spawn(|| stream::stream_row(cfg, opts, &dir, &lat, mix, m.reqs, m.tools, m.invocation, progress)));
        let first = measure_first(m, &verilog, &lat, &dir, &handoff);
        handoff.set(None);
        (first, further.map(|h| h.join()), stream.map(|h| h.join()))
    });
    let (mut f, on_first) = first?;
    if let Some(stream) = stream {
        let stream = stream.map_err(|_| ("stream".to_string(), "the stream top's thread panicked".to_string()))?;
        f.stream = Some(Box::new(stream));
    }
    if let Some(further) = further {
        let further = further.map_err(|_| ("synthesis".to_string(), "the further targets' thread panicked".to_string()))?;
        f.targets = std::iter::once(on_first).chain(further).collect();
    }
    Ok(f)
}

/// The first target's flow and the netlist check of [`measure`]: the
/// row's figures and its first target's.
fn measure_first(
    m: Measure,
    verilog: &str,
    lat: &LatencyTable,
    dir: &std::path::Path,
    handoff: &Handoff,
) -> std::result::Result<(Figures, OnTarget), (String, String)> {
    let Measure { cfg, opts, mix, reqs, tools, invocation, progress } = m;
    let lat = *lat;
    let sopts = opts.synth(cfg, Port::Serial, opts.targets[0], dir.join("synth"));
    progress.line(&format!("{}: synthesis into {}", cfg.name, sopts.out.display()));
    synth::clear_pnr_logs(&sopts.out, TOP, &opts.seeds);
    let report = synth::run_designs(&sopts, &[(TOP.to_string(), verilog.to_string())], tools.to_vec(), invocation, progress);
    let d = match &report {
        Ok(r) => r.designs.first().cloned().context("no design in the report"),
        Err(e) => Err(anyhow::anyhow!("{e:#}")),
    };
    let nand2 = d.as_ref().map_or(0.0, |d| d.nand2);
    handoff.set(d.as_ref().ok().map(|d| d.nand2));
    let main = match fit_of(d, &sopts.out, Port::Serial, cfg, opts, &lat, mix, nand2) {
        Fit::Fits(f) => f,
        Fit::DoesNotFit { over } => {
            return Err(("fit".into(), format!("does not fit {}: {}", sopts.target, over.join(", "))))
        }
        Fit::Failed { reason } => return Err(("synthesis".into(), reason)),
    };
    let report = report.map_err(fail("synthesis"))?;
    let d = report.designs.first().ok_or_else(|| ("synthesis".to_string(), "no design in the report".to_string()))?;

    // The netlist.
    let nl_path = synth::netlist_path(&sopts.out, TOP);
    let label = format!("{}/netlist-sim", cfg.name);
    progress.start(&label);
    let keep_vcd = opts.keep_vcd.then(|| dir.join("netlist").join("nets.vcd"));
    let mut run = match netlist::run(cfg, &nl_path, reqs, keep_vcd) {
        Ok(x) => x,
        Err(e) => {
            progress.done(&label, "FAILED");
            return Err(("netlist".into(), format!("{e:#}")));
        }
    };
    if opts.plant_wrong_answer.as_deref() == Some(cfg.name.as_ref()) {
        if let Some(r) = run.responses.first_mut() {
            r.data ^= 1;
            progress.line(&format!("{}: PLANTED a wrong answer (--plant-wrong-answer): request 1's data_o bit 0 flipped", cfg.name));
        }
    }
    let exp = cycle::expected_responses(reqs, &lat);
    let mut mism = netlist::mismatches(&exp, &run.responses, reqs);
    mism.extend(run.protocol.iter().cloned());
    let (wrong_answers, wrong_latencies) = netlist::wrong_answers_and_latencies(&exp, &run.responses);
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

    let on_first = OnTarget {
        target: opts.targets[0].name().to_string(),
        synth_dir: sopts.out.display().to_string(),
        fit: Fit::Fits(main.clone()),
    };
    let main = *main;
    let f = Figures {
        verilog_fnv1a64: d.verilog_hash.clone(),
        synth_report: sopts.out.join("report.md").display().to_string(),
        nand2: d.nand2,
        cmos_nand2: d.cmos_nand2(),
        flops: d.asic_cells.get("DFF").copied().unwrap_or(0),
        ice40_lcs: main.logic_cells,
        ice40_lcs_available: main.logic_cells_available,
        fmax_by_seed: main.fmax_by_seed,
        fmax_mhz: main.fmax_mhz,
        critical_path: main.critical_path,
        latency: lat,
        area_time_worst: main.area_time_worst,
        area_time_mean: main.area_time_mean,
        best: main.best,
        worst: main.worst,
        scene_mean: main.scene_mean,
        netlist: NetlistCheck {
            netlist: nl_path.display().to_string(),
            simulator: format!("icarus ({})", raytri_sim::verilog::version_of("iverilog", "-V")),
            requests: reqs.len(),
            agrees: mism.is_empty(),
            mismatch_count: mism.len(),
            wrong_answers,
            wrong_latencies,
            mismatches: mism.into_iter().take(10).collect(),
            nets: run.nets,
            cycles: run.cycles,
            seconds: run.seconds,
            toggles_by_exit,
            toggles_scene,
        },
        energy_rel: None,
        fom_rel: None,
        stale: None,
        targets: Vec::new(),
        stream: None,
    };
    Ok((f, on_first))
}

/// Fills in the energies and FoMs relative to the reference row (`default`),
/// for the rows that claim something ([`Figures::doubt`] is `None`); a
/// doubted row gets none (and a doubted reference gives no one any).
pub fn relate(rows: &mut [Row], reference: &str) -> Option<String> {
    for row in rows.iter_mut() {
        if let Outcome::Measured(f) = &mut row.outcome {
            f.energy_rel = None;
            f.fom_rel = None;
            for t in f.targets.iter_mut() {
                if let Fit::Fits(tf) = &mut t.fit {
                    tf.fom_rel = None;
                }
            }
        }
    }
    let r = rows.iter().find_map(|r| match &r.outcome {
        Outcome::Measured(f) if r.config == reference && f.doubt().is_none() => Some(f.as_ref().clone()),
        _ => None,
    })?;
    let aet = |f: &Figures, time_us: f64| f.nand2 * f.netlist.toggles_scene * time_us;
    for row in rows.iter_mut() {
        if let Outcome::Measured(f) = &mut row.outcome {
            if f.doubt().is_none() {
                f.energy_rel = Some(f.netlist.toggles_scene / r.netlist.toggles_scene);
                f.fom_rel = Some(aet(&r, r.scene_mean.time_us) / aet(f, f.scene_mean.time_us));
                let mine = aet(f, 1.0);
                for t in f.targets.iter_mut() {
                    let theirs = r.on(&t.target).and_then(|o| o.figures()).map(|rt| aet(&r, rt.scene_mean.time_us));
                    if let (Fit::Fits(tf), Some(theirs)) = (&mut t.fit, theirs) {
                        tf.fom_rel = Some(theirs / (mine * tf.scene_mean.time_us));
                    }
                }
            }
        }
    }
    Some(reference.to_string())
}

impl Table {
    /// Ties every measured row to today's design: a row whose
    /// `verilog_fnv1a64` is not the hash of what the generator emits today
    /// for its configuration ([`verilog_hash_today`]) is marked stale
    /// (`Figures::stale`), and the FoMs are made again without it. A
    /// configuration that no longer emits is an error.
    pub fn recheck(&mut self) -> Result<()> {
        for row in self.rows.iter_mut() {
            if let Outcome::Measured(f) = &mut row.outcome {
                let today = verilog_hash_today(&row.design)
                    .with_context(|| format!("row `{}`: its configuration no longer emits Verilog", row.config))?;
                f.stale = (today != f.verilog_fnv1a64).then_some(today);
                if let Some(s) = f.stream.as_deref_mut() {
                    let today = synth::design_hash(&raytri_rtl::emit::stream_verilog_for(&row.design));
                    s.stale = (today != s.verilog_fnv1a64).then_some(today);
                }
            }
        }
        self.reference = relate(&mut self.rows, &raytri_spec::config::DEFAULT.name);
        Ok(())
    }
}

/// The method paragraph.
pub fn method(opts: &Options, mix: &ExitMix) -> String {
    let first = opts.targets[0];
    let further = if opts.targets.len() > 1 {
        let each: Vec<String> = opts.targets[1..]
            .iter()
            .map(|t| format!("{t} ({} --{} --package {})", t.nextpnr(), t.device(), t.package()))
            .collect();
        format!(
            " **Further targets** ({}; `--targets`): each one's mapping (Yosys `synth/<family>.ys`, made once a family \
             and reused for its other devices) and nextpnr with the same seeds and clock into \
             DIR/<configuration>/synth-<target>/; its logic cells, DSP blocks, Fmax, and the throughput, area × time \
             and FoM at that Fmax (area and energy are the target-independent NAND2 and toggles), the FoM relative to \
             the reference on the same target. A configuration whose nextpnr log's device utilisation exceeds a \
             device (nextpnr then stops before placing) **does not fit** it: its cell says so with nextpnr's count; \
             a row that does not fit the first target ({first}) is a failed row (stage `fit`).",
            each.join(", ")
        )
    } else {
        String::new()
    };
    format!(
        "Each configuration's accelerator (Verilog from `figures::explore::emit_verilog`) goes through the flow of \
         `raytri synth` (synth/README.md) into DIR/<configuration>/synth/: **area** = NAND2 equivalents of the flat \
         netlist on synth/cells.lib (Yosys `abc -liberty`, `stat -liberty`); **{}** and **Fmax** from \
         {} --{} --package {} --freq {} with seeds {:?} (run in parallel), Fmax the post-route \
         register-to-register figure of `clk`, the median over the seeds, and the critical path of the median run.{} \
         **Latency** per exit from the configuration's schedule (`raytri_rtl::accel::latency_table`). \
         **Throughput** at the configuration's own Fmax, counting the load: Fmax / ({} + latency) (SPEC §3: 15 words \
         and the start strobe, the next request's first word in the cycle after `done_o`), or Fmax / (latency + 1) \
         for a configuration with the overlapped load (`Config::overlap_load`: the next request's words and strobe \
         come while the unit computes; it starts in the cycle after `done_o`); best = the earliest exit, \
         worst = the longest, scene mean = the mean latency over the {} ray–triangle tests of {} (`{}`, golden \
         engine; tests by exit {:?}). **Area × time** = NAND2 equivalents × µs per intersection. **Netlist**: \
         the cells.lib netlist Yosys wrote (`write_verilog -noattr`), with synth/cells.v as the cell models, under \
         Icarus through sim/tb/rti_tb.v, the requests streamed back to back in the configuration's own protocol \
         (`raytri_sim::rti_stream`): SPEC §3 (15 words, the strobe, the next request's first word in the cycle after \
         `done_o`), or, with the overlapped load, every request's words and strobe while the previous one computes \
         (it starts in the cycle after `done_o`); {} requests per exit (seed {}), {} in all; each answer checked bit \
         for bit against the golden model (collision_o, data_o) and its latency against the cycle model, and the \
         outputs of every cycle against the stream's plan (`rti_plan::score`: `done_o` nowhere else, results held). \
         **Toggles**: from a VCD of the run, every net driven by a cell output (and every input port but clk) \
         counted once, a toggle = a 0↔1 change between two time steps of the zero-delay simulation (no glitches, \
         no x); the clock net is not counted. Toggles and time count the same cycles: each transaction is charged \
         with the cycles of its stream time ending at its `done_o` cycle, {} + latency over SPEC §3 (its words, \
         strobe and computation), latency + 1 with the overlapped load (its start cycle to its done cycle, while \
         which the next request is loaded); these follow one another without a gap (checked), so the reset cycle, \
         the first request's 15 words when they are loaded while nothing computes (the overlapped load) and the \
         idle cycles after the last `done_o` are the only cycles counted in no transaction. \
         Toggles per intersection by exit are means over the sample; the scene figure weights them by the scene's \
         exit mix. **Energy** (relative) = toggles per intersection (scene) / the reference's; **FoM** = 1 / (area · \
         energy · time) with time = the scene mean time per intersection, relative to the reference: \
         (A·E·T)_reference / (A·E·T). Toggle counts are a proxy for dynamic energy (equal weight per net, no \
         capacitance, no clock tree, no leakage), so the FoM is a relative figure only.",
        lcs_label(first),
        first.nextpnr(),
        first.device(),
        first.package(),
        opts.freq_mhz,
        opts.seeds,
        further,
        raytri_spec::latency::LOAD_CYCLES,
        mix.tests(),
        mix.label,
        mix.command,
        mix.counts,
        opts.per_exit,
        opts.sample_seed,
        opts.per_exit * Exit::ALL.len(),
        raytri_spec::latency::LOAD_CYCLES,
    ) + &stream::method(opts)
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
    if opts.targets.is_empty() {
        bail!("explore needs at least one target");
    }
    let first = synth::Options {
        out: opts.out.clone(),
        designs: vec![],
        seeds: opts.seeds.clone(),
        freq_mhz: opts.freq_mhz,
        jobs: opts.jobs,
        config: raytri_spec::config::DEFAULT,
        target: opts.targets[0],
    };
    let tools = synth::required_tools(&first)?;
    for &t in &opts.targets[1..] {
        synth::required_tools(&synth::Options { target: t, ..first.clone() })?;
    }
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
    let mine = opts.shard.chunks(opts.configs.len() as u64);
    for (k, cfg) in opts.configs.iter().enumerate().filter(|(k, _)| mine.contains(&(*k as u64))) {
        progress.line(&format!("== {} ({} of {}): {}", cfg.name, k + 1, opts.configs.len(), cfg.summary));
        let reuse = serial_twin(&rows, cfg);
        if let Some((twin, _)) = reuse {
            progress.line(&format!("{}: its serial top is `{twin}`'s design: that row's figures (and its stream top's, if the same)", cfg.name));
        }
        let m = Measure { cfg, opts, mix: &mix, reqs: &reqs, tools: &tools, invocation, progress };
        let outcome = match measure(m, reuse.map(|(_, f)| f)) {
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
        rows.push(Row {
            config: cfg.name.to_string(),
            origin: cfg.origin.describe(),
            summary: cfg.summary.to_string(),
            parameters: parameters(cfg),
            design: cfg.clone(),
            outcome,
        });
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
        shard: opts.shard,
        seeds: opts.seeds.clone(),
        freq_mhz: opts.freq_mhz,
        load_cycles: raytri_spec::latency::LOAD_CYCLES,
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
        targets: opts.targets.iter().map(|t| t.name().to_string()).collect(),
        rows,
        method: method(opts, &mix)
            + &opts.plant_wrong_answer.as_ref().map_or(String::new(), |c| {
                format!(" **Negative control: a wrong answer was planted** in `{c}`'s netlist run (--plant-wrong-answer: request 1's data_o bit 0 flipped before the comparison).")
            }),
    };
    table.write(&opts.out)?;
    Ok(table)
}

/// An earlier row of `rows` measured on the same serial top as `cfg`
/// (`Config::serial_design`: they differ only in the stream top, e.g.
/// `lanes` and `default`): its name and figures, which are `cfg`'s too (the
/// flow is deterministic: the same Verilog, seeds and sample give the same
/// figures), so only `cfg`'s stream top is measured.
fn serial_twin<'a>(rows: &'a [Row], cfg: &Config) -> Option<(&'a str, &'a Figures)> {
    rows.iter().find_map(|r| match &r.outcome {
        Outcome::Measured(f) if r.design.serial_design() == cfg.serial_design() => Some((r.config.as_str(), f.as_ref())),
        _ => None,
    })
}

/// Failed rows and rows that claim nothing ([`Figures::doubt`]: a netlist
/// that disagrees, a stale Verilog), one line each (empty: all good).
pub fn problems(t: &Table) -> Vec<String> {
    let mut v = Vec::new();
    for r in &t.rows {
        match &r.outcome {
            Outcome::Failed { stage, reason } => {
                v.push(format!("{}: failed ({stage}): {}", r.config, reason.lines().next().unwrap_or("")))
            }
            Outcome::Measured(f) => {
                if let Some(why) = f.doubt() {
                    v.push(format!("{}: not claimed: {why}", r.config))
                }
                if let Some(why) = f.stream.as_ref().and_then(|s| s.doubt()) {
                    v.push(format!("{}: stream top not claimed: {why}", r.config))
                }
            }
        }
    }
    v
}

impl Table {
    /// The table without what differs between two runs of the same
    /// exploration: the command line, the start, the times, the machine's
    /// load. What `raytri merge` of the shards must equal of the whole run.
    pub fn timeless(&self) -> Table {
        let mut t = self.clone();
        t.invocation.clear();
        t.started.clear();
        t.seconds = 0.0;
        t.machine.clear();
        for r in t.rows.iter_mut() {
            if let Outcome::Measured(f) = &mut r.outcome {
                f.netlist.seconds = 0.0;
                if let Some(s) = f.stream.as_deref_mut() {
                    s.netlist.seconds = 0.0;
                }
            }
        }
        t
    }
}

/// Puts the shards of one exploration (`raytri explore --shard I/N`, the
/// same other options) back together: the rows in the order of the whole
/// list (row `k` from shard `k mod N`), the energies and FoMs made again
/// relative to `default`. Every shard must be there once, of the same run.
pub fn merge(parts: &[(String, Table)], invocation: &str) -> Result<Table> {
    let Some((first_name, first)) = parts.first() else { bail!("nothing to merge") };
    let n = first.shard.count;
    let mut by: BTreeMap<u64, &Table> = BTreeMap::new();
    for (name, p) in parts {
        let same = |a: &Table, b: &Table| {
            a.seeds == b.seeds
                && a.freq_mhz == b.freq_mhz
                && a.load_cycles == b.load_cycles
                && a.scene == b.scene
                && a.sample == b.sample
                && a.method == b.method
                && a.commit == b.commit
                && a.tools == b.tools
                && a.targets == b.targets
        };
        if !same(p, first) || p.shard.count != n {
            bail!("{name} and {first_name} are not shards of one exploration (seeds, clock, targets, scene, sample, commit, tools and shard count must agree)");
        }
        if by.insert(p.shard.index, p).is_some() {
            bail!("shard {} is given twice", p.shard);
        }
    }
    let missing: Vec<String> = (0..n).filter(|i| !by.contains_key(i)).map(|i| format!("{i}/{n}")).collect();
    if !missing.is_empty() {
        bail!("shard(s) {} missing: a merge puts every shard of the exploration together", missing.join(", "));
    }
    let total: usize = by.values().map(|t| t.rows.len()).sum();
    let mut rows = Vec::with_capacity(total);
    for k in 0..total {
        let t = by[&(k as u64 % n)];
        let row = t.rows.get(k / n as usize).with_context(|| format!("shard {}: too few rows for {total} configurations", t.shard))?;
        rows.push(row.clone());
    }
    let reference = relate(&mut rows, &raytri_spec::config::DEFAULT.name);
    Ok(Table {
        invocation: invocation.to_string(),
        started: first.started.clone(),
        seconds: by.values().map(|t| t.seconds).sum(),
        machine: first.machine.clone(),
        shard: crate::campaign::Shard::WHOLE,
        reference,
        rows,
        ..first.clone()
    })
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
