//! `raytri explore --stream`: each configuration's stream top (SPEC §3a,
//! `ray_triangle_stream`: `stream.lanes` serial cores behind a W-word
//! AXI4-Stream port) beside its serial top. On the first target: its area
//! (NAND2, logic cells, DSP blocks) and Fmax through the flow of `raytri
//! synth`, its II from [`StreamFigures`] and measured on the native model,
//! the sustained rate Fmax / II ([`Port::Stream`]), and its cells.lib
//! netlist replaying, cycle for cycle under Icarus, a native run of the
//! sample with gaps and stalls whose monitor and scoreboard (against the
//! golden model) found nothing ([`stream_row`]); then its table
//! ([`Table::stream_markdown`]).
use super::options::{Options, Port};
use super::table::*;
use super::targets::{fit_line, fit_of};
use crate::figures::si;
use crate::figures::throughput::ExitMix;
use raytri_flow::synth::{self, Progress};
use raytri_golden::model::{intersect_words, Exit};
use raytri_sim::axis;
use raytri_spec::config::Config;
use raytri_spec::latency::{LatencyTable, StreamFigures};
use raytri_spec::Request;
use std::fmt::Write as _;
use std::path::Path;

/// The host's gap and stall probabilities a cycle of the netlist check.
const GAP: f64 = 0.2;
const STALL: f64 = 0.3;

/// The stream top of `cfg` in `dir/synth-stream/` and `dir/netlist-stream/`
/// on the first of `opts.targets`; `core` is the serial core's latency table,
/// `reqs` the sample.
#[allow(clippy::too_many_arguments)]
pub(super) fn stream_row(
    cfg: &Config,
    opts: &Options,
    dir: &Path,
    core: &LatencyTable,
    mix: &ExitMix,
    reqs: &[Request],
    tools: &[synth::Tool],
    invocation: &str,
    progress: &Progress,
) -> StreamRow {
    let design = Port::Stream.design();
    let verilog = raytri_rtl::emit::stream_verilog_for(cfg);
    let target = opts.targets[0];
    let sopts = opts.synth(cfg, Port::Stream, target, dir.join("synth-stream"));
    progress.line(&format!("{}: the stream top into {}", cfg.name, sopts.out.display()));
    synth::clear_pnr_logs(&sopts.out, design, &opts.seeds);
    let report = synth::run_designs(&sopts, &[(design.to_string(), verilog.clone())], tools.to_vec(), invocation, progress);
    let d = match report {
        Ok(r) => r.designs.into_iter().next().ok_or_else(|| anyhow::anyhow!("no design in the report")),
        Err(e) => Err(e),
    };
    let nand2 = d.as_ref().ok().map(|d| d.nand2);
    let fit = fit_of(d, &sopts.out, Port::Stream, cfg, opts, core, mix, nand2.unwrap_or(f64::NAN));
    let on_target = OnTarget { target: target.name().to_string(), synth_dir: sopts.out.display().to_string(), fit };
    progress.line(&format!("{}: stream top: {}", cfg.name, fit_line(&on_target)));

    let figures = StreamFigures::new(cfg, core);
    let ii_measured = reqs
        .iter()
        .find(|r| intersect_words(r).exit == Exit::Hit)
        .ok_or_else(|| "the sample has no hit".to_string())
        .and_then(|hit| axis::measure_interval(cfg, hit, 1 + 5 * cfg.stream.lanes as usize));
    let label = format!("{}/stream-netlist", cfg.name);
    progress.start(&label);
    let netlist = netlist_check(cfg, opts, &synth::netlist_path(&sopts.out, design), reqs, &dir.join("netlist-stream"));
    progress.done(
        &label,
        &format!(
            "{} requests, {} cycles in {:.1} s, {}",
            netlist.requests,
            netlist.cycles,
            netlist.seconds,
            if netlist.agrees { "every cycle as the native model's".to_string() } else { "DISAGREES".to_string() }
        ),
    );
    StreamRow {
        words: cfg.stream.words,
        lanes: cfg.stream.lanes,
        verilog_fnv1a64: synth::design_hash(&verilog),
        synth_dir: sopts.out.display().to_string(),
        nand2,
        latency: figures.latency,
        ii: figures.ii,
        ii_measured,
        netlist,
        on_target,
        stale: None,
    }
}

/// The native model's run of `reqs` with gaps and stalls (its monitor and
/// scoreboard), then the netlist in file `netlist` replaying its inputs:
/// every cycle's outputs must be the native run's.
fn netlist_check(cfg: &Config, opts: &Options, netlist: &Path, reqs: &[Request], work: &Path) -> StreamNetlist {
    let plan = axis::Plan { reqs: reqs.to_vec(), seed: opts.sample_seed, gap: GAP, stall: STALL, reset: 0.0, stalled: vec![] };
    let native = axis::run_native_with(cfg, &plan, true);
    let mut problems: Vec<String> = native.violations.iter().take(10).cloned().collect();
    if native.results.len() != reqs.len() {
        problems.push(format!("the native model gave {} results for {} requests", native.results.len(), reqs.len()));
    }
    let t = std::time::Instant::now();
    match axis::replay_netlist_file(cfg, netlist, &native.cycles, work) {
        Ok(log) => {
            let want = axis::log_of(&native.cycles);
            if let Some((k, (g, w))) = log.lines().zip(want.lines()).enumerate().find(|(_, (g, w))| g != w) {
                problems.push(format!("cycle {k}: the netlist shows `{g}`, the native model `{w}`"));
            } else if log.lines().count() != want.lines().count() {
                problems.push(format!("the netlist logged {} cycles, the native model {}", log.lines().count(), want.lines().count()));
            }
        }
        Err(e) => problems.push(format!("the netlist did not run: {e:#}")),
    }
    problems.truncate(10);
    StreamNetlist {
        requests: reqs.len(),
        gap: GAP,
        stall: STALL,
        cycles: native.cycles_run,
        results: native.results.len(),
        seconds: t.elapsed().as_secs_f64(),
        agrees: problems.is_empty(),
        problems,
    }
}

/// The method's sentences on the stream top (`--stream`).
pub(super) fn method(opts: &Options) -> String {
    if !opts.stream {
        return String::new();
    }
    format!(
        " **Stream top** (`--stream`, SPEC §3a): each configuration's `ray_triangle_stream` (its `stream.lanes` serial \
         cores behind a W-word port) through the same flow on {} into DIR/<configuration>/synth-stream/: its area and \
         Fmax; its **II** (cycles a request of an unbroken stream of hits) from `raytri_spec::latency::StreamFigures` \
         and measured on the native model (`raytri_sim::axis::measure_interval`), which must agree; its **sustained \
         rate** = the stream top's Fmax / II (best: the earliest exit's II, worst: the hit's, scene: the II of the \
         scene's mean latency); its cells.lib netlist under Icarus (sim/tb/stream_tb.v) replaying the inputs of a \
         native run of the sample (gaps p {GAP}, `m_axis_tready` low p {STALL} a cycle, seed {}), whose AXI4-Stream \
         monitor and scoreboard against the golden model found nothing: every cycle's outputs equal. A stream top \
         that does not fit the target is a cell that says so, not a failed row.",
        opts.targets[0], opts.sample_seed
    )
}

impl Table {
    /// The stream top's table (rows explored with `--stream`; empty without).
    pub fn stream_markdown(&self) -> String {
        let mut o = String::new();
        let rows: Vec<(&Row, &Figures, &StreamRow)> =
            self.measured().filter_map(|(r, f)| f.stream.as_deref().map(|s| (r, f, s))).collect();
        if rows.is_empty() {
            return o;
        }
        let _ = writeln!(o, "### The stream port (SPEC §3a) on `{}`, beside SPEC §3\n", self.first_target());
        let _ = writeln!(
            o,
            "| configuration | W × lanes | NAND2 eq. | logic cells | DSP blocks | Fmax | stream latency, hit | II (hit) | \
             sustained, worst (Fmax / II) | scene mean | SPEC §3 worst | netlist (gaps, stalls) |"
        );
        let _ = writeln!(o, "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|");
        for (r, f, s) in rows {
            let name = match s.doubt().or_else(|| f.doubt()) {
                Some(why) => format!("**{}** (**not claimed**: {why})", r.config),
                None => format!("**{}**", r.config),
            };
            let nl = &s.netlist;
            let check = if nl.agrees {
                format!("{} requests, {} cycles as the native model's", nl.requests, nl.cycles)
            } else {
                format!("**DISAGREES**: {}", nl.problems.first().map_or("", |p| p.as_str()).replace('|', "\\|"))
            };
            let area = s.nand2.map_or("–".into(), crate::figures::thousands);
            let cells = match &s.on_target.fit {
                Fit::Fits(x) => format!(
                    "{} {} / {} | {} | {:.2} MHz",
                    x.logic_cell,
                    x.logic_cells,
                    x.logic_cells_available,
                    x.dsp_blocks.map_or("–".into(), |d| format!("{d} / {}", x.dsp_blocks_available.unwrap_or(0))),
                    x.fmax_mhz
                ),
                Fit::DoesNotFit { over } => format!("**does not fit**: {} | – | –", over.join(", ")),
                Fit::Failed { reason } => format!("failed: {} | – | –", reason.lines().next().unwrap_or("").replace('|', "\\|")),
            };
            let (worst, mean) = s
                .on_target
                .figures()
                .map_or(("–".into(), "–".into()), |x| (format!("{}/s", si(x.worst.per_s)), format!("{}/s", si(x.scene_mean.per_s))));
            let _ = writeln!(
                o,
                "| {name} | {} × {} | {area} | {cells} | {} | {} | {worst} | {mean} | {}/s | {check} |",
                s.words,
                s.lanes,
                s.latency.hit,
                s.ii,
                si(f.worst.per_s),
            );
        }
        let _ = writeln!(
            o,
            "\nII: cycles a request of an unbroken stream of hits (`StreamFigures`, measured on the native model); the \
             port's bound is 15 / W cycles (a free lane takes a beat a cycle). SPEC §3 worst: the serial top's worst case at its \
             own Fmax (the main table).\n"
        );
        o
    }
}
