//! The gate-level netlist as a back end of the one DUT interface
//! (`Backend::Netlist`, `raytri sim --simulator netlist`): a configuration's
//! accelerator synthesized by the flow's `synth/asic.ys` onto
//! `synth/cells.lib` ([`synthesize`], cached under
//! `target/sim-cache/netlist/`, keyed by a hash of the emitted Verilog, the
//! script, the library and Yosys' version) and simulated under Icarus with
//! the cell models of `synth/cells.v`, through the testbenches the emitted
//! Verilog runs on: `tb/rti_req_tb.v` for [`Dut::run`] (the serial protocol,
//! back to back) and `tb/rti_tb.v` for [`Dut::play`] (any cycle trace: every
//! protocol of a configuration, the overlapped load included), so the same
//! drivers, monitors and scoreboards check it. Each testbench runs inside
//! `netlist_tb` ([`bench`]), which gives the netlist the power-on reset
//! its flip-flops need (they have no initial values) and can plant a fault
//! ([`Stuck`], for the harness' own tests).
//!
//! What the back end adds ([`Features`]): net toggle counts of every run
//! (`toggles.rs`, from a VCD of every net; [`Netlist::toggles`]), a planted
//! fault, and a netlist synthesized already (`raytri explore` simulates the
//! one its synthesis run wrote). The native model's invariant monitor does
//! not apply: a netlist has no internal state to check by name (Yosys
//! flattened and renamed it), so [`Played::violations`] is always empty and
//! only the ports are checked.
pub mod toggles;

use super::dut::{self, Dut, Played};
use super::rti_driver::{self, Trace};
use super::rti_requests;
use super::verilog::{self, BuildKey, Bench, Compiled, Simulator};
use anyhow::{Context, Result};
use raytri_flow::synth;
use raytri_spec::config::Config;
use raytri_spec::{Request, Response};
use std::path::{Path, PathBuf};
pub use toggles::Toggles;

/// The synthesized design's top module (SPEC §3).
pub const TOP: &str = "ray_triangle_intersection";
/// The stream top's module (SPEC §3a).
pub const STREAM_TOP: &str = "ray_triangle_stream";
/// The testbench top around the accelerator's testbench (instance `tb`).
const WRAPPER: &str = "netlist_tb";

/// Error (naming the install command) unless Yosys and Icarus are here.
pub fn available() -> Result<()> {
    dut::Backend::Netlist.available()
}

/// A planted fault (for the harness' own tests): the signal at hierarchical
/// path `path` below the DUT (e.g. `_20800_.Q`, a flip-flop's output) held
/// at `value` for the whole run.
#[derive(Clone, Debug)]
pub struct Stuck {
    pub path: String,
    pub value: bool,
}

/// What the netlist back end can do beyond [`dut::Options`].
#[derive(Clone, Debug, Default)]
pub struct Features {
    /// Count the net toggles of every run ([`Netlist::toggles`]); with
    /// `dut::Options::vcd` the VCD of every net they are counted from is
    /// kept there.
    pub toggles: bool,
    /// Hold one signal of the netlist at a value.
    pub stuck: Option<Stuck>,
    /// Simulate this netlist (written by `synth/asic.ys`, e.g. by
    /// `raytri_flow::synth::run_designs`) instead of synthesizing the
    /// configuration's.
    pub netlist: Option<PathBuf>,
}

/// The gate-level netlist of configuration `cfg`'s accelerator, synthesized
/// by `asic.ys` alone into the cache (a fresh entry if `cold`); returns the
/// netlist's path and the cache entry.
pub fn synthesize(cfg: &Config, cold: bool) -> Result<(PathBuf, PathBuf)> {
    synthesize_top(cfg, TOP, &raytri_rtl::emit::accelerator_verilog_for(cfg), cold)
}

/// [`synthesize`] of top module `top` of `verilog` (one of `cfg`'s designs:
/// the serial top, or the stream top `ray_triangle_stream`).
pub fn synthesize_top(cfg: &Config, top: &str, verilog: &str, cold: bool) -> Result<(PathBuf, PathBuf)> {
    let asic = synth::SCRIPTS.iter().find(|(s, _)| *s == "asic").expect("the flow has asic.ys").1;
    let mut key = BuildKey::default();
    key.add(verilog::version_of("yosys", "-V").as_bytes())
        .add(verilog.as_bytes())
        .add(asic.as_bytes())
        .add(synth::CELLS_LIB.as_bytes());
    let mut name = rti_driver::cache_name(cfg, &format!("{top}_cells"));
    if cold {
        name = dut::cold_name(&name);
    }
    let dir = verilog::cached_build("netlist", &name, key, |tmp| synth::asic_netlist(tmp, top, verilog).map(|_| ()))
        .with_context(|| format!("synthesizing {top} of configuration {} onto synth/cells.lib", cfg.name))?;
    Ok((synth::netlist_path(&dir, top), dir))
}

/// The testbench `tb` (module `tb_top`, source `tb_src`: `rti_req_tb` or
/// `rti_tb`) around `netlist` (a flat `ray_triangle_intersection` on the
/// cells of `synth/cells.v`), inside [`WRAPPER`], with `stuck` planted.
///
/// The wrapper gives the netlist its power-on reset: an ASIC's flip-flops
/// have no power-up value (`asic.ys` drops the RTL's initial values), so
/// `rst` is held high through the rising edge before cycle 0 (at 5 ns),
/// the edge the RTL meets with its initial values; from cycle 0 on the
/// testbench drives it (`rti_req_tb` holds it high there anyway).
pub fn bench(tb_top: &str, tb_src: &str, netlist: &str, stuck: Option<&Stuck>) -> Bench {
    bench_of(TOP, tb_top, tb_src, netlist, stuck)
}

/// [`bench`] around the netlist of top module `top`.
pub fn bench_of(top: &str, tb_top: &str, tb_src: &str, netlist: &str, stuck: Option<&Stuck>) -> Bench {
    let force = match stuck {
        Some(s) => format!("    initial force tb.dut.{} = 1'b{};\n", s.path, s.value as u8),
        None => String::new(),
    };
    let wrapper = format!(
        "// {WRAPPER}: {tb_top} around the gate-level netlist (sim/netlist/mod.rs).\n\
         `timescale 1ns / 1ps\n\
         module {WRAPPER};\n\
         \x20   {tb_top} tb ();\n\
         \x20   // Power-on reset: rst high through the rising edge before cycle 0.\n\
         \x20   initial begin\n\
         \x20       force tb.rst = 1'b1;\n\
         \x20       #6 release tb.rst;\n\
         \x20   end\n\
         {force}\
         endmodule\n"
    );
    Bench {
        name: format!("{WRAPPER}-{tb_top}"),
        top: WRAPPER.into(),
        sources: vec![
            (format!("{WRAPPER}.v"), wrapper),
            (format!("{tb_top}.v"), tb_src.into()),
            ("cells.v".into(), synth::CELLS_V.into()),
            (format!("{top}_cells.v"), netlist.into()),
        ],
        includes: verilog::includes(&[verilog::TB_FILES_VH, verilog::RTI_DUT_VH]),
        ..Default::default()
    }
}

/// The synthesized netlist under Icarus: the request testbench for
/// [`Dut::run`], the cycle-trace testbench for [`Dut::play`] (built on
/// first use), each run through files in a directory of its own.
pub struct Netlist {
    features: Features,
    netlist: PathBuf,
    text: String,
    req: Compiled,
    /// The cycle-trace testbench, and its cache entry's name.
    trace: Option<Compiled>,
    trace_name: String,
    vcd: Option<PathBuf>,
    dir: PathBuf,
    remove: Vec<PathBuf>,
    toggles: Option<Toggles>,
}

impl Netlist {
    /// Synthesizes configuration `opt.config` (or takes `features.netlist`)
    /// and builds the request testbench around it: this call is the build
    /// time. `opt.vcd`: a VCD of every run (of the testbench and every net).
    pub fn open(opt: &dut::Options, features: Features) -> Result<Netlist> {
        available()?;
        let mut remove = vec![];
        let netlist = match &features.netlist {
            Some(p) => p.clone(),
            None => {
                let (path, dir) = synthesize(&opt.config, opt.cold)?;
                if opt.cold {
                    remove.push(dir);
                }
                path
            }
        };
        let text = std::fs::read_to_string(&netlist).with_context(|| format!("cannot read {}", netlist.display()))?;
        let mut b = bench("rti_req_tb", rti_requests::RTI_REQ_TB, &text, features.stuck.as_ref());
        b.name = rti_driver::cache_name(&opt.config, &b.name);
        if opt.cold {
            b.name = dut::cold_name(&b.name);
        }
        let req = verilog::build(Simulator::Icarus, &b).context("building the netlist's request testbench")?;
        if opt.cold {
            remove.push(req.dir.clone());
        }
        let vcd = opt.vcd.as_ref().map(|p| std::path::absolute(p).unwrap_or_else(|_| p.clone()));
        Ok(Netlist {
            trace_name: rti_driver::cache_name(&opt.config, &format!("{WRAPPER}-rti_tb")),
            features,
            netlist,
            text,
            req,
            trace: None,
            vcd,
            dir: dut::private_dir("netlist"),
            remove,
            toggles: None,
        })
    }

    /// The netlist simulated.
    pub fn path(&self) -> &Path {
        &self.netlist
    }

    /// The net toggles of the last run or trace played, if counted
    /// ([`Features::toggles`]); `per_cycle` indexed by the request
    /// testbench's cycles after [`Dut::run`] (whose `per_transaction` it
    /// fills), by the trace's cycles after [`Dut::play`].
    pub fn toggles(&self) -> Option<&Toggles> {
        self.toggles.as_ref()
    }

    /// The VCD of the next run: the one asked for, or (to count toggles) a
    /// file of this DUT's own.
    fn vcd_of_run(&self) -> Result<Option<PathBuf>> {
        let v = match &self.vcd {
            Some(v) => v.clone(),
            None if self.features.toggles => self.dir.join("nets.vcd"),
            None => return Ok(None),
        };
        if let Some(d) = v.parent() {
            std::fs::create_dir_all(d).with_context(|| format!("cannot create {}", d.display()))?;
        }
        let _ = std::fs::remove_file(&v);
        Ok(Some(v))
    }

    /// Counts the toggles in `vcd` (if asked to), then removes it unless it
    /// is the one asked for.
    fn count(&mut self, vcd: Option<&Path>, latencies: Option<&[u32]>) -> Result<()> {
        self.toggles = None;
        let Some(v) = vcd else { return Ok(()) };
        if self.features.toggles {
            let mut t = toggles::count(v, &format!("{WRAPPER}.tb"))?;
            if let Some(l) = latencies {
                t.per_transaction = toggles::per_transaction(&t.per_cycle, l)?;
            }
            self.toggles = Some(t);
        }
        if self.vcd.is_none() {
            std::fs::remove_file(v).with_context(|| format!("cannot remove {}", v.display()))?;
        }
        Ok(())
    }
}

impl Dut for Netlist {
    fn name(&self) -> String {
        "netlist".into()
    }
    fn run(&mut self, reqs: &[Request]) -> Result<Vec<Response>> {
        let vcd = self.vcd_of_run()?;
        let out = rti_requests::run_compiled(&self.req, reqs, &self.dir, vcd.as_deref())?;
        let lat: Vec<u32> = out.iter().map(|r| r.latency).collect();
        self.count(vcd.as_deref(), Some(&lat))?;
        Ok(out)
    }
    /// Plays `trace` on the netlist; no invariant violations (see the
    /// module's doc: only the ports are checked).
    fn play(&mut self, trace: &Trace) -> Result<Played> {
        if self.trace.is_none() {
            let mut b = bench("rti_tb", rti_driver::RTI_TB, &self.text, self.features.stuck.as_ref());
            b.name = self.trace_name.clone();
            self.trace = Some(verilog::build(Simulator::Icarus, &b).context("building the netlist's trace testbench")?);
        }
        let vcd = self.vcd_of_run()?;
        let b = self.trace.as_ref().expect("built");
        let log = rti_driver::run_compiled(b, trace, &self.dir, vcd.as_deref())?;
        self.count(vcd.as_deref(), None)?;
        // `rti_tb` advances its counter as it applies a cycle's inputs, so
        // the toggles of trace cycle c (its inputs, the edge that ends it)
        // are under c + 1: shifted here to the trace's cycles (those of the
        // counter's first value, before cycle 0's inputs, dropped).
        if let Some(t) = &mut self.toggles {
            if !t.per_cycle.is_empty() {
                t.per_cycle.remove(0);
            }
        }
        Ok(Played { log, violations: vec![] })
    }
    fn build_dir(&self) -> Option<PathBuf> {
        Some(self.req.dir.clone())
    }
}

impl Drop for Netlist {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.dir);
        for d in self.remove.drain(..) {
            let _ = std::fs::remove_dir_all(d);
        }
    }
}
