//! The stream top (SPEC §3a, `ray_triangle_stream`) in the harness: a host
//! driver with random `s_axis_tvalid` gaps, random `m_axis_tready` stalls
//! and resets; a monitor of AXI4-Stream's rules and of SPEC §3a checked every
//! cycle; a scoreboard against the golden model; and the measurements of
//! latency and initiation interval that `raytri info`'s figures are checked
//! against.
//!
//! The driver runs on the native model ([`run_native`]) and records every
//! cycle's inputs and outputs ([`Cycle`]); the emitted Verilog replays those
//! inputs under Icarus and Verilator (`tb/stream_tb.v`, [`replay`]) and must
//! show the same outputs in every cycle.
//!
//! Cycle rules: in each cycle the driver sets the inputs, the design settles,
//! the outputs are sampled, then the rising edge that ends the cycle moves
//! a beat where `tvalid` and `tready` are both 1. Nothing moves at an edge
//! that samples `rst` (the design keeps both handshakes low in that cycle;
//! the monitor checks it).
use raytri_golden::model;
use raytri_rtl::accel::{StreamPorts, StreamTop};
use raytri_spec::config::Config;
use raytri_spec::Request;
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use std::collections::VecDeque;

/// What the host does: its requests and how it disturbs the stream.
#[derive(Clone, Debug)]
pub struct Plan {
    pub reqs: Vec<Request>,
    /// Seed of the gaps, stalls and resets.
    pub seed: u64,
    /// Probability that the host offers no beat in a cycle where it could.
    pub gap: f64,
    /// Probability that `m_axis_tready` is low in a cycle.
    pub stall: f64,
    /// Probability of a reset cycle (0: only cycle 0 resets).
    pub reset: f64,
    /// Cycles in which `m_axis_tready` is held low, whatever `stall` draws.
    pub stalled: Vec<std::ops::Range<u64>>,
}

impl Plan {
    /// `reqs` on an unbroken stream: no gap, no stall, no reset after cycle 0.
    pub fn unbroken(reqs: Vec<Request>) -> Plan {
        Plan { reqs, seed: 0, gap: 0.0, stall: 0.0, reset: 0.0, stalled: vec![] }
    }
}

/// One cycle at the ports: the inputs the host drove and the outputs the
/// design showed (sampled before the edge that ends the cycle).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Cycle {
    pub rst: bool,
    pub s_tvalid: bool,
    /// The beat's W words (zeros while no beat is offered).
    pub beat: Vec<u32>,
    pub m_tready: bool,
    pub s_tready: bool,
    pub m_tvalid: bool,
    pub m_tdata: u64,
}

/// A result that moved: the request it answers (index into `Plan::reqs`),
/// its `m_axis_tdata`, and the cycle it moved in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Moved {
    pub req: usize,
    pub tdata: u64,
    pub cycle: u64,
    /// The first cycle its `m_axis_tvalid` was high (its latency, SPEC §3a:
    /// this minus the cycle of its last beat).
    pub first_valid: u64,
}

/// What a run saw.
#[derive(Clone, Debug, Default)]
pub struct Run {
    /// Every cycle, when recorded.
    pub cycles: Vec<Cycle>,
    /// Cycles run.
    pub cycles_run: u64,
    /// Every result that moved, in order.
    pub results: Vec<Moved>,
    /// The cycle each request's last beat moved in (`None`: it never did,
    /// or a reset dropped it before).
    pub last_beat: Vec<Option<u64>>,
    /// Requests dropped by a reset (in flight or partly sent).
    pub dropped: usize,
    /// Broken rules and wrong answers, one sentence each.
    pub violations: Vec<String>,
}

/// The `m_axis_tdata` the golden model expects for `w`.
pub fn expected_tdata(w: &Request) -> u64 {
    let o = model::intersect_words(w);
    o.data_o as u64 | (o.collision() as u64) << 32
}

/// Cycles the run may go on after the host's last beat, waiting for results.
const DRAIN: u64 = 20_000;

/// A simulator of the stream top, cycle by cycle.
pub trait Side {
    /// Sets this cycle's inputs (`beat`: W words).
    fn inputs(&mut self, rst: bool, s_tvalid: bool, beat: &[u32], m_tready: bool);
    /// `(s_axis_tready, m_axis_tvalid, m_axis_tdata)` with this cycle's inputs applied.
    fn outputs(&mut self) -> (bool, bool, u64);
    /// The rising edge that ends the cycle.
    fn edge(&mut self);
}

impl<B: StreamPorts + super::native::ClockedBlock> Side for super::native::Clocked<B> {
    fn inputs(&mut self, rst: bool, s_tvalid: bool, beat: &[u32], m_tready: bool) {
        self.uut.drive(rst, s_tvalid, beat, m_tready);
    }
    fn outputs(&mut self) -> (bool, bool, u64) {
        self.settle();
        self.uut.outputs()
    }
    fn edge(&mut self) {
        self.cycle();
    }
}

/// Runs `plan` on the native model of `cfg`'s stream top, with the monitor
/// and the scoreboard, recording every cycle.
pub fn run_native(cfg: &Config, plan: &Plan) -> Run {
    run_native_with(cfg, plan, true)
}

/// [`run_native`]; `record` keeps every cycle in [`Run::cycles`].
pub fn run_native_with(cfg: &Config, plan: &Plan, record: bool) -> Run {
    let top = StreamTop::new(cfg);
    raytri_rtl::with_stream!(top, s => drive(&mut super::native::Clocked::new(s), cfg, plan, record))
}

/// [`run_native`] with every signal traced to the VCD file `vcd` (scope
/// `uut`, 10 ns a cycle).
pub fn run_native_traced(cfg: &Config, plan: &Plan, vcd: &std::path::Path) -> anyhow::Result<Run> {
    use anyhow::Context;
    let f = std::fs::File::create(vcd).with_context(|| format!("cannot create {}", vcd.display()))?;
    let top = StreamTop::new(cfg);
    let run = raytri_rtl::with_stream!(top, s => {
        let mut c = super::native::Clocked::new(s);
        c.trace_to(Box::new(std::io::BufWriter::new(f)));
        let run = drive(&mut c, cfg, plan, true);
        c.finish_trace();
        run
    });
    Ok(run)
}

/// The scenario of the stream's timing picture: two requests back to back,
/// the host stalling the first result for `stall` cycles from the cycle it
/// is offered (found by a first run), so the picture shows `m_axis_tvalid`
/// and `m_axis_tdata` held while stalled and the second request's first
/// beat waiting (`s_axis_tready` low) until the lane is free.
pub fn stall_plan(cfg: &Config, reqs: [Request; 2], stall: u64) -> (Plan, u64) {
    let probe = run_native(cfg, &Plan::unbroken(reqs.to_vec()));
    let offered = probe.results.first().map_or(0, |m| m.first_valid);
    let mut plan = Plan::unbroken(reqs.to_vec());
    plan.stalled = vec![offered..offered + stall];
    (plan, offered)
}

/// Runs `plan` on `side`, a stream top of configuration `cfg`, with the
/// monitor and the scoreboard; `record` keeps every cycle in [`Run::cycles`]
/// (for a replay; off for a long soak).
pub fn drive(sim: &mut impl Side, cfg: &Config, plan: &Plan, record: bool) -> Run {
    let w = cfg.stream.words as usize;
    let beats = cfg.stream.beats() as usize;
    let mut rng = StdRng::seed_from_u64(plan.seed);
    let mut run = Run { last_beat: vec![None; plan.reqs.len()], ..Run::default() };
    let (mut r, mut b) = (0usize, 0usize); // the request and beat the host offers next
    let mut offering = false; // s_axis_tvalid was high and the beat has not moved
    let mut in_flight: VecDeque<usize> = VecDeque::new();
    let mut prev: Option<Cycle> = None; // the last cycle, if its m_tvalid result did not move
    let mut valid_since: Option<u64> = None; // the first cycle the offered result was valid
    let mut idle_since: Option<u64> = None;
    let mut cycle = 0u64;
    loop {
        let rst = cycle == 0 || (plan.reset > 0.0 && rng.gen_bool(plan.reset));
        if !offering && r < plan.reqs.len() {
            offering = plan.gap <= 0.0 || !rng.gen_bool(plan.gap);
        }
        let beat: Vec<u32> = if offering { plan.reqs[r][b * w..(b + 1) * w].to_vec() } else { vec![0; w] };
        let m_tready = (plan.stall <= 0.0 || !rng.gen_bool(plan.stall)) && !plan.stalled.iter().any(|r| r.contains(&cycle));
        sim.inputs(rst, offering, &beat, m_tready);
        let (s_tready, m_tvalid, m_tdata) = sim.outputs();
        let c = Cycle { rst, s_tvalid: offering, beat, m_tready, s_tready, m_tvalid, m_tdata };
        // The monitor.
        if rst && (s_tready || m_tvalid) {
            run.violations.push(format!("cycle {cycle}: a handshake is high in a reset cycle (s_axis_tready {}, m_axis_tvalid {})", s_tready as u8, m_tvalid as u8));
        }
        if let Some(p) = &prev {
            if !rst && (!m_tvalid || m_tdata != p.m_tdata) {
                run.violations.push(format!(
                    "cycle {cycle}: m_axis_tvalid/m_axis_tdata changed before the result moved ({} {:016x} -> {} {m_tdata:016x})",
                    p.m_tvalid as u8, p.m_tdata, m_tvalid as u8
                ));
            }
        }
        if m_tvalid && in_flight.is_empty() {
            run.violations.push(format!("cycle {cycle}: m_axis_tvalid high with no request in flight"));
        }
        if m_tvalid && m_tdata >> 33 != 0 {
            run.violations.push(format!("cycle {cycle}: m_axis_tdata bits 63:33 are {:x}, not 0", m_tdata >> 33));
        }
        if m_tvalid && !rst {
            valid_since.get_or_insert(cycle);
        }
        // The edge.
        prev = None;
        if rst {
            run.dropped += in_flight.len() + (b > 0) as usize;
            in_flight.clear();
            if b > 0 {
                run.last_beat[r] = None;
                r += 1;
                b = 0;
            }
            offering = false;
            valid_since = None;
        } else {
            if offering && s_tready {
                offering = false;
                b += 1;
                if b == beats {
                    run.last_beat[r] = Some(cycle);
                    in_flight.push_back(r);
                    r += 1;
                    b = 0;
                }
            }
            if m_tvalid && m_tready {
                match in_flight.pop_front() {
                    Some(q) => {
                        let want = expected_tdata(&plan.reqs[q]);
                        if m_tdata != want {
                            run.violations.push(format!(
                                "cycle {cycle}: request {q}: m_axis_tdata {m_tdata:016x}, golden {want:016x}"
                            ));
                        }
                        run.results.push(Moved { req: q, tdata: m_tdata, cycle, first_valid: valid_since.take().unwrap_or(cycle) });
                    }
                    None => run.violations.push(format!("cycle {cycle}: a result moved with no request in flight")),
                }
            } else if m_tvalid {
                prev = Some(c.clone());
            }
        }
        if record {
            run.cycles.push(c);
        }
        sim.edge();
        cycle += 1;
        run.cycles_run = cycle;
        if r == plan.reqs.len() && b == 0 && !offering {
            if in_flight.is_empty() {
                // A few idle cycles: nothing may come out now.
                if idle_since.map_or(false, |t| cycle - t >= 4) {
                    break;
                }
                idle_since.get_or_insert(cycle);
            } else if idle_since.map_or(false, |t| cycle - t > DRAIN) {
                run.violations.push(format!("{} result(s) lost: none came within {DRAIN} cycles", in_flight.len()));
                break;
            } else {
                idle_since.get_or_insert(cycle);
            }
        }
    }
    run
}

/// The latency of request `w` alone (SPEC §3a): edges from the one that
/// takes its last beat to the first that samples `m_axis_tvalid` high.
pub fn measure_latency(cfg: &Config, w: &Request) -> Result<u64, String> {
    let run = run_native(cfg, &Plan::unbroken(vec![*w]));
    if !run.violations.is_empty() {
        return Err(run.violations.join("; "));
    }
    let last = run.last_beat[0].ok_or("the request's last beat never moved")?;
    let first = run.cycles.iter().enumerate().skip(last as usize + 1).find(|(_, c)| c.m_tvalid);
    match first {
        Some((k, _)) => Ok(k as u64 - last),
        None => Err("no result".into()),
    }
}

/// Cycles per request of an unbroken stream of `n` copies of `w`, over the
/// steady state: between the results of requests `lanes` and `n − 1`
/// (a whole number of turns of the lanes when `n − 1 − lanes` is).
pub fn measure_interval(cfg: &Config, w: &Request, n: usize) -> Result<f64, String> {
    let run = run_native(cfg, &Plan::unbroken(vec![*w; n]));
    if !run.violations.is_empty() {
        return Err(run.violations.join("; "));
    }
    let lanes = cfg.stream.lanes as usize;
    if run.results.len() != n || n <= lanes + 1 {
        return Err(format!("{} results of {n}", run.results.len()));
    }
    let (a, z) = (run.results[lanes].cycle, run.results[n - 1].cycle);
    Ok((z - a) as f64 / (n - 1 - lanes) as f64)
}

/// The stream testbench (`tb/stream_tb.v`).
pub const STREAM_TB: &str = include_str!("tb/stream_tb.v");

/// The stream testbench with the emitted `ray_triangle_stream.v` of `cfg`,
/// compiled with `-DSTREAM_W=W`.
pub fn bench(cfg: &Config) -> super::verilog::Bench {
    use super::verilog;
    Bench {
        name: super::rti_driver::cache_name(cfg, "stream_tb"),
        top: "stream_tb".into(),
        sources: vec![
            ("stream_tb.v".into(), STREAM_TB.into()),
            ("ray_triangle_stream.v".into(), raytri_rtl::emit::stream_verilog_for(cfg)),
        ],
        includes: verilog::includes(&[verilog::TB_FILES_VH]),
        verilator_config: vec![verilog::lint_waivers()],
        defines: vec![format!("STREAM_W={}", cfg.stream.words)],
        trace: false,
    }
}
use super::verilog::Bench;

/// The outputs a log shows: one line per cycle where an output changed
/// (cycle 0 always), as `tb/stream_tb.v` writes it, then `e <cycles>`.
pub fn log_of(cycles: &[Cycle]) -> String {
    let mut out = String::new();
    let mut prev: Option<(bool, bool, u64)> = None;
    for (n, c) in cycles.iter().enumerate() {
        let now = (c.s_tready, c.m_tvalid, c.m_tdata);
        if prev != Some(now) {
            out.push_str(&format!("o {n} {} {} {:016x}\n", c.s_tready as u8, c.m_tvalid as u8, c.m_tdata));
        }
        prev = Some(now);
    }
    out.push_str(&format!("e {}\n", cycles.len()));
    out
}

/// The inputs of `cycles` as the testbench's stimulus (runs of equal cycles).
pub fn stimulus_of(cycles: &[Cycle]) -> String {
    let mut out = String::new();
    let key = |c: &Cycle| (c.rst, c.s_tvalid, c.m_tready, c.beat.clone());
    let mut k = 0;
    while k < cycles.len() {
        let mut n = 1;
        while k + n < cycles.len() && key(&cycles[k + n]) == key(&cycles[k]) {
            n += 1;
        }
        let c = &cycles[k];
        let data: String = c.beat.iter().rev().map(|w| format!("{w:08x}")).collect();
        out.push_str(&format!("{} {} {} {n:x} {data}\n", c.rst as u8, c.s_tvalid as u8, c.m_tready as u8));
        k += n;
    }
    out
}

/// Replays the inputs of a native run on the emitted Verilog under `sim`
/// and returns its log ([`log_of`] of the native run is what it must be).
pub fn replay(sim: super::verilog::Simulator, cfg: &Config, cycles: &[Cycle], workdir: &std::path::Path) -> anyhow::Result<String> {
    use anyhow::Context;
    let compiled = super::verilog::build(sim, &bench(cfg))?;
    play_compiled(&compiled, cycles, workdir).with_context(|| format!("{} of the stream top", sim.name()))
}

/// Plays the inputs of `cycles` on a built stream testbench in `workdir`
/// and returns its log.
fn play_compiled(compiled: &super::verilog::Compiled, cycles: &[Cycle], workdir: &std::path::Path) -> anyhow::Result<String> {
    use anyhow::Context;
    std::fs::create_dir_all(workdir).with_context(|| format!("cannot create {}", workdir.display()))?;
    let stim = workdir.join("stimulus.txt");
    let out = workdir.join("log.txt");
    std::fs::write(&stim, stimulus_of(cycles)).with_context(|| format!("cannot write {}", stim.display()))?;
    let _ = std::fs::remove_file(&out);
    compiled.run(&[format!("vectors={}", stim.display()), format!("out={}", out.display())], workdir)?;
    std::fs::read_to_string(&out).with_context(|| format!("the bench wrote no log {}", out.display()))
}

/// The stream top of `cfg` under Verilator, in process. Verilator's binding
/// takes ports of at most 64 bits, so the model is a wrapper
/// (`stream_words`, written here) that takes the beat as W ports of one
/// word each, `s_w0` (bits 31:0) to `s_w{W-1}`, and concatenates them.
pub struct Verilated {
    m: super::verilated::Model,
    clk: super::verilated::PortId,
    /// `rst`, `s_axis_tvalid`, `m_axis_tready`, then the W words.
    ins: Vec<super::verilated::PortId>,
    /// `s_axis_tready`, `m_axis_tvalid`, `m_axis_tdata`.
    outs: [super::verilated::PortId; 3],
}

/// The wrapper module `stream_words` around `ray_triangle_stream` of W words a beat.
pub fn words_wrapper(w: u32) -> String {
    let ports: Vec<String> = (0..w).map(|k| format!("s_w{k}")).collect();
    let decl: String = ports.iter().map(|p| format!("    input  wire [31:0] {p},\n")).collect();
    let cat: Vec<&str> = ports.iter().rev().map(|p| p.as_str()).collect();
    format!(
        "// stream_words: ray_triangle_stream with its beat as {w} ports of 32 bits\n\
// (for Verilator's in-process binding, which takes at most 64 bits a port).\n\
module stream_words (\n    input  wire clk,\n    input  wire rst,\n    input  wire s_axis_tvalid,\n\
    output wire s_axis_tready,\n{decl}    output wire m_axis_tvalid,\n    input  wire m_axis_tready,\n\
    output wire [63:0] m_axis_tdata\n);\n\
    ray_triangle_stream dut (\n        .clk(clk), .rst(rst), .s_axis_tvalid(s_axis_tvalid), .s_axis_tready(s_axis_tready),\n\
        .s_axis_tdata({{{}}}), .m_axis_tvalid(m_axis_tvalid), .m_axis_tready(m_axis_tready),\n\
        .m_axis_tdata(m_axis_tdata)\n    );\nendmodule\n",
        cat.join(", ")
    )
}

/// The in-process Verilator build of `cfg`'s stream top (memoised).
pub fn verilated_library(cfg: &Config) -> anyhow::Result<std::sync::Arc<super::verilated::Library>> {
    static LIBS: super::memo::Memo<Config, std::sync::Arc<super::verilated::Library>> = super::memo::Memo::new();
    LIBS.get_or(cfg.clone(), || {
        super::verilated::build(&Bench {
            name: super::rti_driver::cache_name(cfg, "stream_words"),
            top: "stream_words".into(),
            sources: vec![
                ("stream_words.v".into(), words_wrapper(cfg.stream.words)),
                ("ray_triangle_stream.v".into(), raytri_rtl::emit::stream_verilog_for(cfg)),
            ],
            includes: vec![],
            verilator_config: super::verilated::emitted_config(),
            defines: vec![],
            trace: false,
        })
    })
}

impl Verilated {
    /// A fresh model of `cfg`'s stream top.
    pub fn new(cfg: &Config) -> anyhow::Result<Verilated> {
        let lib = verilated_library(cfg)?;
        let m = lib.model();
        let mut ins = vec![m.port("rst")?, m.port("s_axis_tvalid")?, m.port("m_axis_tready")?];
        for k in 0..cfg.stream.words {
            ins.push(m.port(&format!("s_w{k}"))?);
        }
        let outs = [m.port("s_axis_tready")?, m.port("m_axis_tvalid")?, m.port("m_axis_tdata")?];
        Ok(Verilated { clk: m.port("clk")?, m, ins, outs })
    }
}

impl Side for Verilated {
    fn inputs(&mut self, rst: bool, s_tvalid: bool, beat: &[u32], m_tready: bool) {
        self.m.set(self.ins[0], rst as u64);
        self.m.set(self.ins[1], s_tvalid as u64);
        self.m.set(self.ins[2], m_tready as u64);
        for (k, w) in beat.iter().enumerate() {
            self.m.set(self.ins[3 + k], *w as u64);
        }
    }
    fn outputs(&mut self) -> (bool, bool, u64) {
        self.m.set(self.clk, 0);
        self.m.eval();
        (self.m.get(self.outs[0]) != 0, self.m.get(self.outs[1]) != 0, self.m.get(self.outs[2]))
    }
    fn edge(&mut self) {
        self.m.cycle(self.clk);
    }
}

/// Runs `plan` on `cfg`'s stream top under Verilator in process, with the
/// monitor and the scoreboard (`record`: keep every cycle).
pub fn run_verilated(cfg: &Config, plan: &Plan, record: bool) -> anyhow::Result<Run> {
    let mut v = Verilated::new(cfg)?;
    Ok(drive(&mut v, cfg, plan, record))
}

/// The answers to `reqs` through the stream top of `cfg` on an unbroken
/// stream, in request order, each with its latency (SPEC §3a: from its last
/// beat to its first cycle of `m_axis_tvalid`), checked by the monitor and
/// the scoreboard on the way.
pub fn responses(run: &Run, reqs: &[Request]) -> anyhow::Result<Vec<raytri_spec::Response>> {
    if !run.violations.is_empty() {
        anyhow::bail!("the stream top broke its contract:\n  {}", run.violations.join("\n  "));
    }
    if run.results.len() != reqs.len() {
        anyhow::bail!("{} results for {} requests", run.results.len(), reqs.len());
    }
    run.results
        .iter()
        .map(|m| {
            let last = run.last_beat[m.req].ok_or_else(|| anyhow::anyhow!("request {} has no last beat", m.req))?;
            Ok(raytri_spec::Response { collision: m.tdata >> 32 & 1 == 1, data: m.tdata as u32, latency: (m.first_valid - last) as u32 })
        })
        .collect()
}

/// Answers `cases` through the stream top of `cfg` (SPEC §3a) on an
/// unbroken stream, on `backend`: native, Verilator in process, or Icarus
/// (the emitted Verilog) or the gate-level netlist (under Icarus), which
/// replay the native run's inputs and must log the same outputs in every
/// cycle (the answers are then the native run's).
pub fn run_stream(backend: super::backend::Backend, cfg: &Config, cases: &[Request]) -> anyhow::Result<Vec<raytri_spec::Response>> {
    use super::backend::Backend;
    backend.available()?;
    let plan = Plan::unbroken(cases.to_vec());
    let run = match backend {
        Backend::Native => run_native_with(cfg, &plan, false),
        Backend::Verilator => run_verilated(cfg, &plan, false)?,
        Backend::Icarus | Backend::Netlist => {
            let native = run_native(cfg, &plan);
            let dir = super::verilog::target_dir().join("stream-runs").join(format!("{backend}-{}-{}", cfg.name, std::process::id()));
            let log = if backend == Backend::Icarus {
                replay(super::verilog::Simulator::Icarus, cfg, &native.cycles, &dir)?
            } else {
                replay_netlist(cfg, &native.cycles, &dir)?
            };
            let _ = std::fs::remove_dir_all(&dir);
            if log != log_of(&native.cycles) {
                anyhow::bail!("the {backend} log of the stream top differs from the native model's");
            }
            native
        }
        b => anyhow::bail!("the stream top runs on native, verilator, icarus or netlist, not {b}"),
    };
    responses(&run, cases)
}

/// Opens DUTs that answer through the stream top of a configuration on a
/// back end ([`run_stream`]): what `raytri render --port stream` renders with.
pub struct StreamOpener {
    pub backend: super::backend::Backend,
    pub config: Config,
}

struct StreamDut {
    backend: super::backend::Backend,
    config: Config,
}

impl super::dut::Dut for StreamDut {
    fn name(&self) -> String {
        format!("{} (stream top)", self.backend)
    }
    fn run(&mut self, reqs: &[Request]) -> anyhow::Result<Vec<raytri_spec::Response>> {
        run_stream(self.backend, &self.config, reqs)
    }
}

impl super::dut::OpenDut for StreamOpener {
    fn name(&self) -> String {
        format!("{} (stream top)", self.backend)
    }
    fn available(&self) -> anyhow::Result<()> {
        self.backend.available()
    }
    fn open(&self) -> anyhow::Result<Box<dyn super::dut::Dut>> {
        if self.backend == super::backend::Backend::Verilator {
            verilated_library(&self.config)?;
        }
        Ok(Box::new(StreamDut { backend: self.backend, config: self.config.clone() }))
    }
}

/// Replays the inputs of a native run on the gate-level netlist of `cfg`'s
/// stream top (`synth/asic.ys` on `synth/cells.lib`, cached; the netlist
/// back end's power-on reset) under Icarus, and returns its log
/// ([`log_of`] of the native run is what it must be).
pub fn replay_netlist(cfg: &Config, cycles: &[Cycle], workdir: &std::path::Path) -> anyhow::Result<String> {
    let top = super::netlist::STREAM_TOP;
    let (netlist, _) = super::netlist::synthesize_top(cfg, top, &raytri_rtl::emit::stream_verilog_for(cfg), false)?;
    replay_netlist_file(cfg, &netlist, cycles, workdir)
}

/// [`replay_netlist`] on the cells.lib netlist in file `netlist` (one
/// `raytri synth` wrote, say).
pub fn replay_netlist_file(cfg: &Config, netlist: &std::path::Path, cycles: &[Cycle], workdir: &std::path::Path) -> anyhow::Result<String> {
    use anyhow::Context;
    let top = super::netlist::STREAM_TOP;
    let text = std::fs::read_to_string(&netlist).with_context(|| format!("cannot read {}", netlist.display()))?;
    let mut b = super::netlist::bench_of(top, "stream_tb", STREAM_TB, &text, None);
    b.name = super::rti_driver::cache_name(cfg, "netlist_tb-stream_tb");
    b.defines = vec![format!("STREAM_W={}", cfg.stream.words)];
    let compiled = super::verilog::build(super::verilog::Simulator::Icarus, &b)?;
    play_compiled(&compiled, cycles, workdir).context("the stream top's netlist")
}
