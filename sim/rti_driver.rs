//! Cycle-trace driver of the accelerator on every simulator.
//!
//! A [`Trace`] is the accelerator's inputs (`rst`, `data_av_i`, `data_i`)
//! cycle by cycle. [`play`] plays it on any simulator's [`Ports`] — the
//! native Rust-HDL model ([`NativePorts`]) or the emitted Verilog Verilated
//! in process ([`VerilatedPorts`]) — and returns a [`Log`] of the outputs in
//! every cycle where `done_o` is high or any output changed;
//! [`run_compiled`] does the same on a built testbench (`tb/rti_tb.v`,
//! Icarus) through files; so the logs of every simulator compare line for
//! line. (One entry for all of them: `super::dut::Dut::play`.)
//!
//! Cycle rules (shared with `tb/rti_tb.v`): in cycle n the outputs are
//! sampled first, then the cycle's inputs are applied; the rising edge that
//! ends cycle n samples them. The native run also checks per-cycle
//! invariants of the design's internals ([`Native`]).
use super::memo::Memo;
use super::native::Clocked;
use super::verilated::{self, PortId};
use super::verilog::{self, Bench, Compiled};
use raytri_rtl::accel::{RayTriangleIntersection, State};
use raytri_spec::config::Config;
use anyhow::{bail, Context, Result};
use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The inputs of one cycle.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Default)]
pub struct CycleIn {
    pub rst: bool,
    pub av: bool,
    pub data: u32,
}

/// Inputs cycle by cycle, run-length encoded.
#[derive(Clone, Debug, Default)]
pub struct Trace {
    runs: Vec<(CycleIn, u32)>,
    cycles: u64,
}

impl Trace {
    pub fn push(&mut self, c: CycleIn) {
        self.push_n(c, 1);
    }

    pub fn push_n(&mut self, c: CycleIn, n: u32) {
        if n == 0 {
            return;
        }
        self.cycles += n as u64;
        match self.runs.last_mut() {
            Some((last, k)) if *last == c && *k < u32::MAX - n => *k += n,
            _ => self.runs.push((c, n)),
        }
    }

    /// Cycles in the trace.
    pub fn cycles(&self) -> u64 {
        self.cycles
    }

    /// Every cycle's inputs, in order.
    pub fn iter(&self) -> impl Iterator<Item = CycleIn> + '_ {
        self.runs.iter().flat_map(|&(c, n)| std::iter::repeat(c).take(n as usize))
    }

    /// The stimulus file of `tb/rti_tb.v`.
    pub fn write(&self, w: &mut impl Write) -> std::io::Result<()> {
        for (c, n) in &self.runs {
            writeln!(w, "{:x} {:x} {:08x} {:x}", c.rst as u8, c.av as u8, c.data, n)?;
        }
        Ok(())
    }
}

/// The accelerator's outputs in one cycle.
#[derive(Copy, Clone, Debug, PartialEq, Eq, Default)]
pub struct Outputs {
    pub done: bool,
    pub collision: bool,
    pub data: u32,
}

/// Outputs of every cycle where `done_o` was high or an output changed
/// (cycle 0 always), and the number of cycles run.
#[derive(Clone, Debug, PartialEq, Eq, Default)]
pub struct Log {
    pub events: Vec<(u64, Outputs)>,
    pub end: u64,
}

impl Log {
    pub fn parse(text: &str) -> Result<Log> {
        let mut log = Log::default();
        let mut ended = false;
        for (n, line) in text.lines().enumerate() {
            let f: Vec<&str> = line.split_whitespace().collect();
            let bad = || anyhow::anyhow!("bad log line {}: {line:?}", n + 1);
            match f.as_slice() {
                ["o", c, d, k, v] => {
                    // Exactly 0 or 1: an x or z on a port is a failure, not a 0.
                    let bit = |s: &str| match s {
                        "0" => Ok(false),
                        "1" => Ok(true),
                        _ => Err(anyhow::anyhow!("log line {}: output is {s:?}, not 0 or 1: {line:?}", n + 1)),
                    };
                    log.events.push((
                        c.parse().map_err(|_| bad())?,
                        Outputs {
                            done: bit(d)?,
                            collision: bit(k)?,
                            data: u32::from_str_radix(v, 16).map_err(|_| bad())?,
                        },
                    ))
                }
                ["e", c] => {
                    log.end = c.parse().map_err(|_| bad())?;
                    ended = true;
                }
                _ => return Err(bad()),
            }
        }
        if !ended {
            bail!("log has no end line (the simulation did not finish)");
        }
        Ok(log)
    }

    pub fn to_text(&self) -> String {
        let mut s = String::new();
        for (c, o) in &self.events {
            s.push_str(&format!("o {c} {} {} {:08x}\n", o.done as u8, o.collision as u8, o.data));
        }
        s.push_str(&format!("e {}\n", self.end));
        s
    }

    /// The outputs of every cycle `0..=end`, expanded from the events (an
    /// output holds its value until the next event).
    pub fn expand(&self) -> Vec<Outputs> {
        let mut out = Vec::with_capacity(self.end as usize + 1);
        let mut cur = Outputs::default();
        let mut k = 0;
        for c in 0..=self.end {
            while k < self.events.len() && self.events[k].0 == c {
                cur = self.events[k].1;
                k += 1;
            }
            out.push(cur);
        }
        out
    }
}

/// A violation of a per-cycle invariant of the design's internals.
#[derive(Clone, Debug)]
pub struct Violation {
    pub cycle: u64,
    pub what: String,
}

/// The accelerator's ports, cycle by cycle: what a cycle-level driver
/// needs of a simulator. In each cycle the outputs are sampled first
/// ([`Ports::outputs`]), then the cycle's inputs applied and the cycle ended
/// by a rising edge ([`Ports::cycle`]).
pub trait Ports {
    /// The outputs of the current cycle, before its inputs apply.
    fn outputs(&mut self) -> Outputs;
    /// Applies `inp` and ends the cycle (rising edge).
    fn cycle(&mut self, inp: CycleIn);
}

/// The monitor of the outputs: plays `trace` on `dut` and logs every cycle
/// where `done_o` is high or an output changed (cycle 0 always).
pub fn play(dut: &mut impl Ports, trace: &Trace) -> Log {
    let mut log = Log::default();
    let mut prev = Outputs::default();
    let mut cycle = 0u64;
    for inp in trace.iter() {
        let o = dut.outputs();
        if cycle == 0 || o.done || o != prev {
            log.events.push((cycle, o));
        }
        prev = o;
        dut.cycle(inp);
        cycle += 1;
    }
    let o = dut.outputs();
    if cycle == 0 || o.done || o != prev {
        log.events.push((cycle, o));
    }
    log.end = cycle;
    log
}

/// The native Rust-HDL model behind [`Ports`], optionally with the monitor
/// of its internals ([`Native`]) and a VCD of every signal.
pub struct NativePorts {
    sim: Clocked<RayTriangleIntersection>,
    monitor: Option<Invariants>,
}

impl NativePorts {
    /// A fresh model of configuration `cfg`; `invariants` checks the
    /// internals every cycle; `vcd` traces every signal.
    pub fn new(cfg: &Config, invariants: bool, vcd: Option<&Path>) -> Result<NativePorts> {
        let mut sim = Clocked::new(RayTriangleIntersection::new(cfg));
        if let Some(p) = vcd {
            if let Some(d) = p.parent() {
                std::fs::create_dir_all(d).ok();
            }
            let f = std::fs::File::create(p).with_context(|| format!("cannot create {}", p.display()))?;
            sim.trace_to(Box::new(std::io::BufWriter::new(f)));
        }
        let monitor = invariants.then(|| Invariants {
            // ROM entries: the steps, or fewer if run-length coded.
            steps: raytri_rtl::accel::schedule_of(cfg).1.issue.len() as u64,
            latency: (0..8).map(|op| cfg.fpu.latency(op) as u64).collect(),
            div_interval: cfg.fpu.div_interval() as u64,
            busy: (0..8).map(|op| cfg.fpu.busy(op) as u64).collect(),
            ..Default::default()
        });
        Ok(NativePorts { sim, monitor })
    }

    /// Stops the VCD; returns the invariant violations and FPU starts.
    pub fn finish(mut self) -> (Vec<Violation>, u64) {
        self.sim.finish_trace();
        self.monitor.map_or((vec![], 0), |m| (m.violations, m.starts))
    }
}

impl Ports for NativePorts {
    fn outputs(&mut self) -> Outputs {
        self.sim.settle();
        let u = &self.sim.uut;
        Outputs { done: u.done_o.val(), collision: u.collision_o.val(), data: u.data_o.val().to_u32() }
    }

    fn cycle(&mut self, inp: CycleIn) {
        let u = &mut self.sim.uut;
        u.rst.next = inp.rst;
        u.data_av_i.next = inp.av;
        u.data_i.next = (inp.data as u64).into();
        if let Some(m) = &mut self.monitor {
            self.sim.settle();
            m.check(&self.sim.uut, inp);
        }
        self.sim.cycle();
    }
}

/// State of the invariant monitor (see [`Native`]).
#[derive(Default)]
struct Invariants {
    steps: u64,
    /// The FPU's latency per operation code and its division interval.
    latency: Vec<u64>,
    div_interval: u64,
    /// Cycles after each operation's start with no start
    /// (`FpuConfig::busy`: the iterative product, the blocking divider).
    busy: Vec<u64>,
    cycle: u64,
    due: BTreeMap<u64, u8>,
    last_div: Option<u64>,
    /// The last cycle of the busy cycles of the operation (code) started last.
    busy_until: Option<(u64, u8)>,
    starts: u64,
    violations: Vec<Violation>,
}

impl Invariants {
    /// The invariants of this cycle, its inputs applied and settled.
    fn check(&mut self, u: &RayTriangleIntersection, inp: CycleIn) {
        let cycle = self.cycle;
        let mut viol = |what: String| self.violations.push(Violation { cycle, what });
        let state = u.state.q.val();
        let pc = u.ucode.pc_o.val().index() as u64;
        // The overlapped load's flags (low without it).
        let full = u.full.is_some() && u.full.q.val();
        let pending = u.pending.is_some() && u.pending.q.val();
        if u.fpu.start_i.val() {
            self.starts += 1;
            let gated = state == State::Run || (state == State::WaitStart && (inp.av || pending));
            if !gated {
                viol(format!("FPU started in state {state:?}"));
            }
            let op = u.fpu.op_i.val().index() as u8;
            let d = cycle + self.latency[op as usize];
            if let Some(other) = self.due.insert(d, op) {
                viol(format!("op {op} result due at cycle {d} together with op {other}"));
            }
            if op == 3 {
                if let Some(l) = self.last_div {
                    if cycle - l < self.div_interval {
                        viol(format!("div {} cycles after the previous one", cycle - l));
                    }
                }
                self.last_div = Some(cycle);
            }
            if let Some((u, b)) = self.busy_until {
                if cycle <= u {
                    viol(format!("op {op} started in the busy cycles of op {b} (until cycle {u})"));
                }
            }
            if self.busy[op as usize] > 0 {
                self.busy_until = Some((cycle + self.busy[op as usize], op));
            }
        }
        if state == State::Run && !inp.rst {
            let m = &u.ucode;
            let fwd = raytri_rtl::accel::microcode::SRC_FORWARD;
            let forwards = m.issue_o.val() && (m.src_a_o.val().to_u32() == fwd || m.src_b_o.val().to_u32() == fwd);
            let consumes = m.we_o.val() || m.chk_mask_o.val().any() || forwards;
            if consumes && !u.fpu.ready_o.val() {
                viol(format!("step {pc} uses result_o but ready_o is low"));
            }
            if pc == 0 || pc >= self.steps {
                viol(format!("pc {pc} outside the program in Run"));
            }
        } else if state != State::Run && pc != 0 {
            viol(format!("pc {pc} in state {state:?}"));
        }
        let word = u.word.q.val().index();
        // With the overlapped load the counter counts the next transaction's
        // words in Run and Done too.
        let counting = state == State::Load || (u.full.is_some() && matches!(state, State::Run | State::Done));
        if word > 14 || (!counting && word != 0) || (full && word != 0) {
            viol(format!("word counter {word} in state {state:?}"));
        }
        if (pending && !full) || ((full || pending) && state == State::Load) {
            viol(format!("full {full}, pending {pending} in state {state:?}"));
        }
        if inp.rst {
            // The FPU is reset too: nothing it had in flight comes out.
            self.due.clear();
            self.last_div = None;
            self.busy_until = None;
        }
        self.due.retain(|&d, _| d > cycle);
        self.cycle += 1;
    }
}

/// Native run: the log plus the invariants checked every cycle:
/// - the FPU is started only by the sequencer: in `Run`, or in `WaitStart`
///   in the start-strobe cycle (the sequencer is its only client, so one
///   unit owns it at a time by construction; this checks the FSM gates it);
/// - the FPU's overlap rules (`rtl/fpu/fpu.rs`): no two results due in the
///   same cycle, divisions `DIV_INTERVAL` apart, no start in the `busy`
///   cycles after a mul or div (the iterative product, the blocking divider);
/// - every microcode write, check or forwarded operand of `result_o` finds
///   `ready_o` high (the value is the fresh result the schedule expects);
/// - `pc` is 0 outside `Run` and within the program in `Run`; the word
///   counter is 0 outside `Load` and below 15 in it (with the overlapped
///   load: also counting in `Run` and `Done`, 0 once all 15 words are in;
///   `pending` only with `full`, neither in `Load`).
pub struct Native {
    pub log: Log,
    pub violations: Vec<Violation>,
    pub fpu_starts: u64,
}

/// Plays `trace` on the native model of configuration `cfg`; optionally
/// writes a VCD of every signal.
pub fn run_native(cfg: &Config, trace: &Trace, vcd: Option<&Path>) -> Result<Native> {
    let mut dut = NativePorts::new(cfg, true, vcd)?;
    let log = play(&mut dut, trace);
    let (violations, fpu_starts) = dut.finish();
    Ok(Native { log, violations, fpu_starts })
}

/// The emitted `ray_triangle_intersection.v`, Verilated in process
/// ([`super::verilated`]) behind [`Ports`].
pub struct VerilatedPorts {
    m: verilated::Model,
    clk: PortId,
    /// `rst`, `data_av_i`, `data_i`.
    ins: [PortId; 3],
    /// `done_o`, `collision_o`, `data_o`.
    outs: [PortId; 3],
    /// The outputs after the last cycle.
    now: [u64; 3],
}

/// The name of a cache entry of configuration `cfg`'s build of `name`: the
/// name itself for the default configuration, `name-CONFIG` otherwise.
pub fn cache_name(cfg: &Config, name: &str) -> String {
    if *cfg == raytri_spec::config::DEFAULT {
        name.into()
    } else {
        format!("{name}-{}", cfg.name)
    }
}

/// The emitted accelerator of configuration `cfg` as an in-process
/// Verilator model (no testbench).
pub fn verilated_bench(cfg: &Config, trace: bool) -> Bench {
    Bench {
        name: cache_name(cfg, "ray_triangle_intersection"),
        top: "ray_triangle_intersection".into(),
        sources: vec![("ray_triangle_intersection.v".into(), raytri_rtl::emit::accelerator_verilog_for(cfg))],
        includes: vec![],
        verilator_config: verilated::emitted_config(),
        defines: vec![],
        trace,
    }
}

/// The in-process Verilator build of the emitted accelerator of
/// configuration `cfg`, with VCD support if `trace` (cached under target/,
/// loaded once per process).
pub fn verilated_library(cfg: &Config, trace: bool) -> Result<Arc<verilated::Library>> {
    static LIBS: Memo<(Config, bool), Arc<verilated::Library>> = Memo::new();
    LIBS.get_or((cfg.clone(), trace), || verilated::build(&verilated_bench(cfg, trace)))
}

impl VerilatedPorts {
    /// A fresh model of `lib` (from [`verilated_library`]); `vcd` traces it
    /// (a library built with trace support).
    pub fn new(lib: &Arc<verilated::Library>, vcd: Option<&Path>) -> Result<VerilatedPorts> {
        let mut m = lib.model();
        if let Some(p) = vcd {
            m.trace_to(p)?;
        }
        let outs = [m.port("done_o")?, m.port("collision_o")?, m.port("data_o")?];
        Ok(VerilatedPorts {
            clk: m.port("clk")?,
            ins: [m.port("rst")?, m.port("data_av_i")?, m.port("data_i")?],
            now: outs.map(|p| m.get(p)),
            outs,
            m,
        })
    }

    /// Flushes and closes the VCD, if any.
    pub fn finish(&mut self) {
        self.m.finish_trace();
    }
}

impl Ports for VerilatedPorts {
    #[inline]
    fn outputs(&mut self) -> Outputs {
        Outputs { done: self.now[0] != 0, collision: self.now[1] != 0, data: self.now[2] as u32 }
    }

    #[inline]
    fn cycle(&mut self, inp: CycleIn) {
        let v = [inp.rst as u64, inp.av as u64, inp.data as u64];
        self.m.step(self.clk, &self.ins, &v, &self.outs, &mut self.now);
    }
}

/// The accelerator testbench.
pub const RTI_TB: &str = include_str!("tb/rti_tb.v");

/// The testbench with the emitted `ray_triangle_intersection.v` of
/// configuration `cfg`.
pub fn bench(cfg: &Config, trace: bool) -> Bench {
    accelerator_bench(cfg, "rti_tb", RTI_TB, trace)
}

/// A testbench `top` (source `tb`, its module named `top`) with the emitted
/// `ray_triangle_intersection.v` and the project's Verilator waivers;
/// `trace` builds it with `-DTB_TRACE` (VCD support).
/// The cache entry is named after `top` and the configuration.
pub fn accelerator_bench(cfg: &Config, top: &str, tb: &str, trace: bool) -> Bench {
    let mut b = accelerator_bench_with(top, tb, &raytri_rtl::emit::accelerator_verilog_for(cfg), trace);
    b.name = cache_name(cfg, top);
    b
}

/// [`accelerator_bench`] with the design's Verilog given (e.g. a variant of
/// the emitted file); the cache entry is named after `top`, keyed by content.
pub fn accelerator_bench_with(top: &str, tb: &str, design: &str, trace: bool) -> Bench {
    Bench {
        name: top.into(),
        top: top.into(),
        sources: vec![
            (format!("{top}.v"), tb.into()),
            ("ray_triangle_intersection.v".into(), design.into()),
        ],
        includes: verilog::includes(&[verilog::TB_FILES_VH, verilog::RTI_DUT_VH]),
        verilator_config: vec![verilog::lint_waivers()],
        defines: if trace { vec!["TB_TRACE".into()] } else { vec![] },
        trace,
    }
}

/// Plays `trace` on `bench` (built for a simulator) in `workdir`.
pub fn run_compiled(bench: &Compiled, trace: &Trace, workdir: &Path, vcd: Option<&Path>) -> Result<Log> {
    std::fs::create_dir_all(workdir).with_context(|| format!("cannot create {}", workdir.display()))?;
    let stim = workdir.join("stimulus.txt");
    let out = workdir.join("log.txt");
    {
        let f = std::fs::File::create(&stim).with_context(|| format!("cannot create {}", stim.display()))?;
        let mut w = std::io::BufWriter::new(f);
        trace.write(&mut w)?;
        w.flush()?;
    }
    let _ = std::fs::remove_file(&out);
    let mut args = vec![format!("vectors={}", stim.display()), format!("out={}", out.display())];
    if let Some(v) = vcd {
        args.push(format!("vcd={}", v.display()));
    }
    bench.run(&args, workdir)?;
    let text = std::fs::read_to_string(&out)
        .with_context(|| format!("{} bench wrote no log {}", bench.sim.name(), out.display()))?;
    Log::parse(&text)
}

/// A directory for the files of one run, under `target/rti-runs/`.
pub fn run_dir(name: &str) -> PathBuf {
    verilog::target_dir().join("rti-runs").join(name)
}
