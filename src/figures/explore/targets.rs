//! `raytri explore --targets`: one configuration on each FPGA target — its
//! figures at that target's Fmax ([`target_figures`]), whether it fits
//! ([`fit_of`]: nextpnr's device utilisation), the targets after the first
//! in a thread of their own ([`further_targets`], handed the first target's
//! area and mapping by [`Handoff`]), and a target's cell in words.
use super::options::{mean_latency, Options, Port, TOP};
use super::table::*;
use raytri_golden::model::Exit;
use crate::figures::si;
use anyhow::{Context, Result};
use raytri_flow::synth::Progress;
use std::path::PathBuf;
use crate::figures::throughput::ExitMix;
use raytri_flow::synth;
use raytri_spec::config::Config;
use raytri_spec::latency::LatencyTable;

pub(super) fn rate(cfg: &Config, port: Port, what: String, latency: f64, fmax_mhz: f64) -> Rate {
    let cycles = port.cycles(cfg, latency);
    Rate { what, latency, cycles, time_us: cycles / fmax_mhz, per_s: fmax_mhz * 1e6 / cycles }
}

/// A configuration's figures on the target of the flow's report `d` of its
/// accelerator (`port`'s top): the target's cells, the median Fmax and its
/// path, the rates and area × time at that Fmax (area: `nand2`). `Err`:
/// what nextpnr did not give.
pub(super) fn target_figures(
    cfg: &Config,
    port: Port,
    d: &synth::DesignReport,
    lat: &LatencyTable,
    mix: &ExitMix,
    nand2: f64,
) -> std::result::Result<TargetFigures, String> {
    let t = d.target;
    let med = d.fmax_median().ok_or_else(|| "nextpnr gave no Fmax".to_string())?;
    let (lcs, lcs_avail) = d.lc().ok_or_else(|| format!("nextpnr reported no {} utilization", t.logic_cell()))?;
    let dsp = (t.family() == synth::Family::Ecp5).then(|| d.used("MULT18X18D")).flatten();
    let fmax = med.fmax_mhz;
    let lats: Vec<(Exit, u32)> = Exit::ALL.iter().map(|&e| (e, lat.of(e))).collect();
    let lo = lats.iter().map(|x| x.1).min().unwrap_or(0);
    let hi = lats.iter().map(|x| x.1).max().unwrap_or(0);
    let names = |l: u32| lats.iter().filter(|x| x.1 == l).map(|x| x.0.name()).collect::<Vec<_>>().join(", ");
    let best = rate(cfg, port, format!("earliest exit ({})", names(lo)), lo as f64, fmax);
    let worst = rate(cfg, port, format!("longest exit ({})", names(hi)), hi as f64, fmax);
    let scene_mean = rate(cfg, port, format!("mean over {}", mix.label), mean_latency(mix, lat), fmax);
    Ok(TargetFigures {
        logic_cell: t.logic_cell().to_string(),
        logic_cells: lcs,
        logic_cells_available: lcs_avail,
        dsp_blocks: dsp.map(|x| x.0),
        dsp_blocks_available: dsp.map(|x| x.1),
        fmax_by_seed: d.pnr.iter().map(|r| SeedFmax { seed: r.seed, mhz: r.fmax_mhz }).collect(),
        fmax_mhz: fmax,
        critical_path: CriticalPath {
            seed: med.seed,
            from: synth::condense(&med.path_from),
            to: med.path_to.clone(),
            ns: med.path_ns,
        },
        area_time_worst: nand2 * worst.time_us,
        area_time_mean: nand2 * scene_mean.time_us,
        best,
        worst,
        scene_mean,
        fom_rel: None,
    })
}

/// The flow's outcome `run` on `target` in `out` (of `port`'s top) as a
/// [`Fit`]: does not fit when a nextpnr log's device utilisation exceeds
/// the device ([`synth::over_capacity`], whether nextpnr then failed or
/// not), failed when the flow failed otherwise, else the figures.
#[allow(clippy::too_many_arguments)]
pub(super) fn fit_of(
    run: Result<synth::DesignReport>,
    out: &std::path::Path,
    port: Port,
    cfg: &Config,
    opts: &Options,
    lat: &LatencyTable,
    mix: &ExitMix,
    nand2: f64,
) -> Fit {
    let over = synth::over_capacity(out, port.design(), &opts.seeds);
    if !over.is_empty() {
        return Fit::DoesNotFit { over };
    }
    match run.map_err(|e| format!("{e:#}")).and_then(|d| target_figures(cfg, port, &d, lat, mix, nand2)) {
        Ok(f) => Fit::Fits(Box::new(f)),
        Err(reason) => Fit::Failed { reason },
    }
}

/// The targets of `opts.targets` after the first, on `cfg`'s accelerator
/// (`verilog`): each one's own steps ([`synth::run_fpga`]) into
/// `dir/synth-<target>/`, a family's mapping made once (the first target's
/// in `dir/synth/` included, once its flow is done: `handoff`, which also
/// gives the area).
#[allow(clippy::too_many_arguments)]
pub(super) fn further_targets(
    cfg: &Config,
    opts: &Options,
    dir: &std::path::Path,
    verilog: &str,
    lat: &LatencyTable,
    mix: &ExitMix,
    handoff: &Handoff,
    progress: &Progress,
) -> Vec<OnTarget> {
    let mut mapped: Vec<(synth::Target, PathBuf)> = vec![(opts.targets[0], dir.join("synth"))];
    let mut out = Vec::new();
    for &t in &opts.targets[1..] {
        let sopts = opts.synth(cfg, Port::Serial, t, dir.join(format!("synth-{t}")));
        if t.family() == opts.targets[0].family() {
            handoff.wait();
        }
        let from = mapped
            .iter()
            .find(|(m, p)| m.family() == t.family() && p.join(TOP).join(format!("{TOP}_{}.json", t.step())).is_file())
            .map(|(_, p)| p.clone());
        progress.line(&format!("{}: {t} into {}", cfg.name, sopts.out.display()));
        synth::clear_pnr_logs(&sopts.out, TOP, &opts.seeds);
        let run = synth::required_tools(&sopts)
            .and_then(|_| synth::run_fpga(&sopts, &[(TOP.to_string(), verilog.to_string())], from.as_deref(), progress))
            .and_then(|(mut ds, _)| ds.pop().context("no design in the run"));
        let nand2 = handoff.wait().unwrap_or(f64::NAN);
        let fit = fit_of(run, &sopts.out, Port::Serial, cfg, opts, lat, mix, nand2);
        let o = OnTarget { target: t.name().to_string(), synth_dir: sopts.out.display().to_string(), fit };
        progress.line(&format!("{}: {t}: {}", cfg.name, fit_line(&o)));
        mapped.push((t, sopts.out.clone()));
        out.push(o);
    }
    out
}

/// The first target's NAND2 area, handed from its flow to the further
/// targets' thread ([`further_targets`]), which waits for it before it
/// reuses the first target's mapping or figures an area × time: `None`
/// when that flow failed.
#[derive(Default)]
pub(super) struct Handoff {
    nand2: std::sync::Mutex<Option<Option<f64>>>,
    ready: std::sync::Condvar,
}

impl Handoff {
    /// Sets the area, unless it is set already.
    pub(super) fn set(&self, v: Option<f64>) {
        let mut g = self.nand2.lock().unwrap_or_else(|e| e.into_inner());
        if g.is_none() {
            *g = Some(v);
            self.ready.notify_all();
        }
    }
    pub(super) fn wait(&self) -> Option<f64> {
        let mut g = self.nand2.lock().unwrap_or_else(|e| e.into_inner());
        while g.is_none() {
            g = self.ready.wait(g).unwrap_or_else(|e| e.into_inner());
        }
        g.unwrap_or(None)
    }
}

/// One target's cell of a row in words: its cells and Fmax, "does not
/// fit" with nextpnr's count, or the failure.
pub fn fit_line(o: &OnTarget) -> String {
    match &o.fit {
        Fit::Fits(f) => format!(
            "{} {}/{}{}, {:.2} MHz, worst {}/s{}",
            f.logic_cell,
            f.logic_cells,
            f.logic_cells_available,
            f.dsp_blocks.map_or(String::new(), |d| format!(", MULT18X18D {d}/{}", f.dsp_blocks_available.unwrap_or(0))),
            f.fmax_mhz,
            si(f.worst.per_s),
            f.fom_rel.map_or(String::new(), |x| format!(", FoM {x:.3}")),
        ),
        Fit::DoesNotFit { over } => format!("does not fit: {}", over.join(", ")),
        Fit::Failed { reason } => format!("failed: {}", reason.lines().next().unwrap_or("")),
    }
}

/// The main table's logic-cell column: iCE40 LCs, or the target's LUT4s.
pub fn lcs_label(t: synth::Target) -> String {
    match t.family() {
        synth::Family::Ice40 => "iCE40 LCs".to_string(),
        synth::Family::Ecp5 => format!("{} LUT4s", t.short()),
    }
}
