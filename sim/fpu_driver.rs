//! Driving the FPU: schedules of operations, one Rust driver ([`drive`]) for
//! the native model and the Verilated `fpu.v` in process ([`FpuPorts`]),
//! the Verilog testbench `tb/fpu_tb.v` for Icarus, and the protocol monitor.
//!
//! A [`Schedule`] is a list of [`Issue`]s, each saying *when* to start one
//! operation ([`When`]). The same cycle-by-cycle rules ([`Sequencer`]) drive
//! the native simulation and are written in Verilog in `tb/fpu_tb.v`, so all
//! simulators see the same stimulus in the same cycles and produce a [`Log`]
//! in the same format (the tb's log format):
//!
//! - `r <cycle> <result> <flags>` — `ready_o` high in that cycle;
//! - `h <cycle> <result> <flags>` — `result_o`/`flags_o` changed without `ready_o`;
//! - `x <cycle>` — timeout waiting for a result; `e <cycle> <starts> <readies>` — end.
//!
//! [`check`] is the monitor: it replays the sequencer on the logged ready
//! pulses to recover each start cycle, then requires exactly one `ready_o`
//! pulse per operation, in cycle start + L (L from the latency table of the
//! schedule's FPU configuration, `FpuConfig::latency`), none elsewhere, outputs held between results, cleared by
//! reset, and no result for operations a reset cancelled. It returns each
//! operation's result and flags for the scoreboard.
use raytri_spec::config::FpuConfig;
use raytri_rtl::fpu::{op, Fpu};
use crate::dut::Backend;
use crate::native::Clocked;
use crate::verilog::{self, Bench, Compiled, Simulator};
use anyhow::{bail, Context, Result};
use std::collections::HashMap;
use std::fmt::Write as _;
use std::io::Write;
use std::path::{Path, PathBuf};

/// Cycles the drivers wait for an outstanding result before giving up.
pub const TIMEOUT: u64 = 64;
/// Idle cycles after the last issue, to catch late or spurious pulses.
pub const DRAIN: u64 = 24;

/// When an [`Issue`] happens.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum When {
    /// Start once no operation is outstanding (in the cycle the last
    /// outstanding `ready_o` is high), after `n` more idle cycles. The
    /// simple protocol of SPEC §4.
    AfterReady(u32),
    /// Start exactly `n ≥ 1` cycles after the previous start: the
    /// overlapped use the FPU header documents.
    After(u32),
    /// Hold `rst` high for `cycles ≥ 1` cycles, starting `after ≥ 1`
    /// cycles after the previous start; cancels outstanding operations.
    Reset { after: u32, cycles: u32 },
}

/// One step of a schedule: an operation (or a reset) and when it happens.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Issue {
    pub when: When,
    pub op: u8,
    pub a: u32,
    pub b: u32,
}

impl Issue {
    pub fn is_op(&self) -> bool {
        !matches!(self.when, When::Reset { .. })
    }
}

/// Documented latency of `op` on the FPU of `cfg` (cycles from start to `ready_o`).
pub fn latency(cfg: FpuConfig, op: u8) -> u64 {
    cfg.latency(op & 7) as u64
}

/// A sequence of issues, for the FPU of one configuration (its latencies
/// and overlap rules; the drivers build that FPU).
#[derive(Clone, Debug, Default)]
pub struct Schedule {
    pub issues: Vec<Issue>,
    pub fpu: FpuConfig,
}

impl Schedule {
    /// Every case started by the simple protocol: when the previous result is ready.
    pub fn sequential(cases: &[(u8, u32, u32)]) -> Self {
        Schedule {
            issues: cases.iter().map(|&(op, a, b)| Issue { when: When::AfterReady(0), op, a, b }).collect(),
            fpu: FpuConfig::default(),
        }
    }

    /// The same schedule for the FPU of `cfg`. Only a schedule whose
    /// timing does not depend on the latencies (`sequential`, or one that
    /// `check_legal` accepts for `cfg`) keeps its meaning.
    pub fn on(mut self, cfg: FpuConfig) -> Self {
        self.fpu = cfg;
        self
    }

    /// Latency of `op` on this schedule's FPU.
    pub fn latency(&self, op: u8) -> u64 {
        latency(self.fpu, op)
    }

    /// Every case started as early as the FPU's overlap rules allow, in
    /// order: one a cycle where pipelined, divisions `div_interval` apart,
    /// nothing in the `busy` cycles after an operation (the iterative
    /// product, the blocking divider),
    /// and never two results due in the same cycle, on the default FPU. For a
    /// batch of one operation this is streaming at the documented rate.
    pub fn packed(cases: &[(u8, u32, u32)]) -> Self {
        Self::packed_on(FpuConfig::default(), cases)
    }

    /// [`Self::packed`] for the FPU of `cfg`.
    pub fn packed_on(cfg: FpuConfig, cases: &[(u8, u32, u32)]) -> Self {
        let latency = |op| latency(cfg, op);
        let mut issues = Vec::with_capacity(cases.len());
        let mut due: std::collections::HashSet<u64> = Default::default();
        let mut t: u64 = 0; // start cycle of the previous issue (relative)
        let mut last_div: Option<u64> = None;
        // First cycle a start may come in (after an operation's busy cycles).
        let mut free_from: u64 = 0;
        for &(op, a, b) in cases {
            let mut s = (t + 1).max(free_from);
            loop {
                let div_ok = op != op::DIV || last_div.is_none_or(|d| s >= d + cfg.div_interval() as u64);
                if div_ok && !due.contains(&(s + latency(op))) {
                    break;
                }
                s += 1;
            }
            due.retain(|&d| d > s);
            due.insert(s + latency(op));
            if op == op::DIV {
                last_div = Some(s);
            }
            free_from = s + 1 + cfg.busy(op & 7) as u64;
            let gap = if issues.is_empty() { 1 } else { (s - t) as u32 };
            issues.push(Issue { when: When::After(gap), op, a, b });
            t = s;
        }
        Schedule { issues, fpu: cfg }
    }

    /// Appends another schedule (for the same FPU).
    pub fn extend(&mut self, other: Schedule) {
        self.issues.extend(other.issues);
    }

    /// Number of operations (resets excluded).
    pub fn ops(&self) -> usize {
        self.issues.iter().filter(|i| i.is_op()).count()
    }

    /// Checks the schedule against the FPU's overlap rules, on the timeline
    /// the documented latencies give: no two results due in one cycle, two
    /// divisions at least `div_interval` apart, no start in the `busy`
    /// cycles after an operation (unless a reset came between), gaps in range.
    pub fn check_legal(&self) -> Result<()> {
        for (i, is) in self.issues.iter().enumerate() {
            match is.when {
                When::After(0) | When::Reset { after: 0, .. } | When::Reset { cycles: 0, .. } => {
                    bail!("issue {i}: {:?} needs values >= 1", is.when)
                }
                _ => {}
            }
        }
        let nominal = nominal_timeline(self);
        let mut due: HashMap<u64, usize> = HashMap::new();
        let mut last_div: Option<(u64, usize)> = None;
        let mut busy = MulBusy::default();
        for (i, is) in self.issues.iter().enumerate() {
            let Some(s) = nominal.starts[i] else { continue };
            if let Err(e) = busy.start(self.fpu, i, is, s) {
                bail!("{e}");
            }
            if nominal.cancelled[i] {
                continue;
            }
            let d = s + self.latency(is.op);
            if let Some(j) = due.insert(d, i) {
                bail!("issues {j} and {i} would both be due in cycle {d}: rule (1) of the FPU header");
            }
            if is.op == op::DIV {
                if let Some((ld, j)) = last_div {
                    let interval = self.fpu.div_interval() as u64;
                    if s < ld + interval {
                        bail!("divisions {j} and {i} start {} cycles apart (< {interval})", s - ld);
                    }
                }
                last_div = Some((s, i));
            }
        }
        Ok(())
    }

    /// Writes the vector file `tb/fpu_tb.v` reads.
    pub fn write_vectors(&self, w: &mut impl Write) -> std::io::Result<()> {
        let mut line = String::with_capacity(40);
        for is in &self.issues {
            let (mode, gap) = match is.when {
                When::AfterReady(n) => (0, n),
                When::After(n) => (1, n),
                When::Reset { cycles, .. } => (2, cycles),
            };
            // A reset carries its delay in the `a` field.
            let a = if let When::Reset { after, .. } = is.when { after } else { is.a };
            line.clear();
            let _ = writeln!(line, "{mode} {gap:x} {:x} {a:08x} {:08x}", is.op, is.b);
            w.write_all(line.as_bytes())?;
        }
        Ok(())
    }
}

/// Rule (3) of the FPU header, for the iterative product and the blocking
/// divider: no operation starts in the `FpuConfig::busy` cycles after a
/// mul's (div's) start; a reset ends them.
#[derive(Default)]
struct MulBusy {
    /// The last cycle in which no operation may start, the busy issue and
    /// its busy cycles.
    until: Option<(u64, usize, u32)>,
}

impl MulBusy {
    /// Issue `i` (`is`) starts, or its reset begins, in cycle `cycle`.
    fn start(&mut self, cfg: FpuConfig, i: usize, is: &Issue, cycle: u64) -> Result<(), String> {
        if !is.is_op() {
            self.until = None;
            return Ok(());
        }
        if let Some((u, j, b)) = self.until {
            if cycle <= u {
                return Err(format!(
                    "issue {i} starts {} cycles after issue {j}, within its {b} busy cycles: rule (3) of the FPU header",
                    cycle + b as u64 - u,
                ));
            }
        }
        let b = cfg.busy(is.op & 7);
        if b > 0 {
            self.until = Some((cycle + b as u64, i, b));
        }
        Ok(())
    }
}

/// What the driver does in one cycle.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Action {
    Idle,
    /// Start the issue with this index.
    Start(usize),
    /// Hold `rst` high (issue index of the reset).
    Reset(usize),
    /// Gave up waiting for a result.
    Timeout,
    /// The schedule is finished (after the drain).
    Done,
}

/// The driver's rules, cycle by cycle — the same as `tb/fpu_tb.v`'s.
pub struct Sequencer<'a> {
    issues: &'a [Issue],
    next: usize,
    starts: u64,
    readies: u64,
    last_start: u64,
    wait_from: u64,
    idle: u64,
    rst_left: u64,
    rst_issue: usize,
}

impl<'a> Sequencer<'a> {
    pub fn new(s: &'a Schedule) -> Self {
        Sequencer { issues: &s.issues, next: 0, starts: 0, readies: 0, last_start: 0, wait_from: 0, idle: 0, rst_left: 0, rst_issue: 0 }
    }

    /// Cycle `cycle` (1, 2, …) with `ready` the value of `ready_o` in it:
    /// what the driver does for the rest of the cycle.
    pub fn step(&mut self, cycle: u64, ready: bool) -> Action {
        if ready {
            self.readies += 1;
        }
        if self.rst_left > 0 {
            self.rst_left -= 1;
            return Action::Reset(self.rst_issue);
        }
        if let Some(is) = self.issues.get(self.next) {
            let idx = self.next;
            let start = match is.when {
                When::Reset { after, cycles } => {
                    if cycle - self.last_start < after as u64 {
                        return Action::Idle;
                    }
                    self.rst_left = cycles as u64 - 1;
                    self.rst_issue = idx;
                    self.starts = 0;
                    self.readies = 0;
                    self.wait_from = cycle;
                    self.next += 1;
                    return Action::Reset(idx);
                }
                When::After(n) => cycle - self.last_start >= n as u64,
                When::AfterReady(n) => {
                    if self.readies < self.starts {
                        self.idle = 0;
                        if cycle - self.wait_from > TIMEOUT {
                            return Action::Timeout;
                        }
                        false
                    } else if self.idle >= n as u64 {
                        true
                    } else {
                        self.idle += 1;
                        false
                    }
                }
            };
            if start {
                self.starts += 1;
                self.last_start = cycle;
                self.wait_from = cycle;
                self.idle = 0;
                self.next += 1;
                return Action::Start(idx);
            }
            Action::Idle
        } else if self.readies < self.starts && cycle - self.wait_from > TIMEOUT {
            Action::Timeout
        } else if cycle - self.last_start > DRAIN && cycle - self.wait_from > DRAIN && self.readies >= self.starts {
            Action::Done
        } else {
            Action::Idle
        }
    }
}

/// Start cycle of each issue (None if never started; for a reset its first
/// cycle), and whether a reset cancelled it, on the timeline where every
/// operation is ready exactly at its documented latency.
struct Timeline {
    starts: Vec<Option<u64>>,
    cancelled: Vec<bool>,
}

fn nominal_timeline(s: &Schedule) -> Timeline {
    let mut seq = Sequencer::new(s);
    let mut starts = vec![None; s.issues.len()];
    let mut cancelled = vec![false; s.issues.len()];
    let mut due: HashMap<u64, Vec<usize>> = HashMap::new();
    let mut outstanding: Vec<usize> = Vec::new();
    let mut cycle = 0;
    loop {
        cycle += 1;
        let ready = due.remove(&cycle).is_some_and(|v| {
            outstanding.retain(|i| !v.contains(i));
            true
        });
        match seq.step(cycle, ready) {
            Action::Start(i) => {
                starts[i] = Some(cycle);
                due.entry(cycle + s.latency(s.issues[i].op)).or_default().push(i);
                outstanding.push(i);
            }
            Action::Reset(i) => {
                if starts[i].is_none() {
                    starts[i] = Some(cycle);
                }
                for &j in &outstanding {
                    cancelled[j] = true;
                }
                outstanding.clear();
                due.clear();
            }
            Action::Idle => {}
            Action::Timeout | Action::Done => break,
        }
    }
    Timeline { starts, cancelled }
}

/// One line of a run's log.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Event {
    Ready { cycle: u64, result: u32, flags: u8 },
    Hold { cycle: u64, result: u32, flags: u8 },
    Timeout { cycle: u64 },
    End { cycle: u64, starts: u64, readies: u64 },
}

/// The events of one run, in order.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct Log {
    pub events: Vec<Event>,
}

impl Log {
    /// Parses the testbench's log text.
    pub fn parse(text: &str) -> Result<Log> {
        let mut events = Vec::new();
        for (n, line) in text.lines().enumerate() {
            let f: Vec<&str> = line.split_whitespace().collect();
            let bad = || anyhow::anyhow!("testbench log line {}: cannot parse {line:?}", n + 1);
            let dec = |s: &str| s.parse::<u64>().map_err(|_| bad());
            let hex = |s: &str| u32::from_str_radix(s, 16).map_err(|_| bad());
            let ev = match (f.first().copied(), f.len()) {
                (Some("r"), 4) => Event::Ready { cycle: dec(f[1])?, result: hex(f[2])?, flags: hex(f[3])? as u8 },
                (Some("h"), 4) => Event::Hold { cycle: dec(f[1])?, result: hex(f[2])?, flags: hex(f[3])? as u8 },
                (Some("x"), 2) => Event::Timeout { cycle: dec(f[1])? },
                (Some("e"), 4) => Event::End { cycle: dec(f[1])?, starts: dec(f[2])?, readies: dec(f[3])? },
                _ => return Err(bad()),
            };
            events.push(ev);
        }
        Ok(Log { events })
    }

    /// The log in the testbench's text format.
    pub fn to_text(&self) -> String {
        let mut s = String::new();
        for e in &self.events {
            let _ = match *e {
                Event::Ready { cycle, result, flags } => writeln!(s, "r {cycle} {result:08x} {flags:02x}"),
                Event::Hold { cycle, result, flags } => writeln!(s, "h {cycle} {result:08x} {flags:02x}"),
                Event::Timeout { cycle } => writeln!(s, "x {cycle}"),
                Event::End { cycle, starts, readies } => writeln!(s, "e {cycle} {starts} {readies}"),
            };
        }
        s
    }
}

/// The FPU's ports as the driver sees them, whichever simulator is behind
/// them: the outputs of this cycle, then the inputs for the rest of it and
/// the rising edge that ends it. The native model and the Verilated model
/// implement it, so one driver ([`drive`]) runs both.
pub trait FpuPorts {
    /// `ready_o`, `result_o`, `flags_o` now.
    fn outputs(&mut self) -> (bool, u32, u8);
    /// Sets `rst`, `start_i`, `op_i`, `a_i`, `b_i` and clocks one cycle.
    fn cycle(&mut self, rst: bool, start: bool, op: u8, a: u32, b: u32);
    /// Flushes and closes the VCD, if any.
    fn finish(&mut self) {}
}

/// The native Rust-HDL model of [`Fpu`].
pub struct NativeFpu(Clocked<Fpu>);

impl NativeFpu {
    /// A fresh model of configuration `cfg`; `vcd` traces it.
    pub fn new(cfg: FpuConfig, vcd: Option<&Path>) -> Result<NativeFpu> {
        let mut sim = Clocked::new(Fpu::new(cfg));
        if let Some(p) = vcd {
            if let Some(d) = p.parent() {
                std::fs::create_dir_all(d)?;
            }
            let f = std::fs::File::create(p).with_context(|| format!("cannot create {}", p.display()))?;
            sim.trace_to(Box::new(std::io::BufWriter::new(f)));
        }
        Ok(NativeFpu(sim))
    }
}

impl FpuPorts for NativeFpu {
    fn outputs(&mut self) -> (bool, u32, u8) {
        let u = &self.0.uut;
        (u.ready_o.val(), u.result_o.val().to_u32(), u.flags_o.val().to_u32() as u8)
    }
    fn cycle(&mut self, rst: bool, start: bool, op: u8, a: u32, b: u32) {
        let u = &mut self.0.uut;
        u.rst.next = rst;
        u.start_i.next = start;
        u.op_i.next = (op as u64).into();
        u.a_i.next = (a as u64).into();
        u.b_i.next = (b as u64).into();
        self.0.cycle();
    }
    fn finish(&mut self) {
        self.0.finish_trace();
    }
}

/// The emitted `fpu.v` of configuration `cfg`, Verilated in process (no testbench).
pub fn verilated_fpu_bench(cfg: FpuConfig, trace: bool) -> Bench {
    let name = if cfg == FpuConfig::default() { "fpu".to_string() } else { format!("fpu-{}", cfg.tag()) };
    Bench {
        name,
        top: "fpu".into(),
        sources: vec![("fpu.v".into(), raytri_rtl::emit::fpu_verilog_of(cfg))],
        includes: vec![],
        verilator_config: vec![
            ("lint.vlt".into(), VERILATOR_WAIVERS.into()),
            ("schedule.vlt".into(), crate::verilated::ISOLATE_ASSIGNMENTS.into()),
        ],
        defines: vec![],
        trace,
    }
}

/// The Verilated FPU of configuration `cfg` (built once per process and
/// configuration, cached under target/).
pub fn verilated_fpu_library(cfg: FpuConfig, trace: bool) -> Result<std::sync::Arc<crate::verilated::Library>> {
    type Libs = HashMap<(FpuConfig, bool), std::sync::Arc<crate::verilated::Library>>;
    static LIBS: std::sync::Mutex<Option<Libs>> = std::sync::Mutex::new(None);
    let mut libs = LIBS.lock().unwrap_or_else(|e| e.into_inner());
    let libs = libs.get_or_insert_with(Default::default);
    if let Some(l) = libs.get(&(cfg, trace)) {
        return Ok(l.clone());
    }
    let lib = crate::verilated::build(&verilated_fpu_bench(cfg, trace))?;
    libs.insert((cfg, trace), lib.clone());
    Ok(lib)
}

/// The Verilated `fpu.v`, driven cycle by cycle from Rust.
pub struct VerilatedFpu {
    m: crate::verilated::Model,
    clk: crate::verilated::PortId,
    /// `rst`, `start_i`, `op_i`, `a_i`, `b_i`.
    ins: [crate::verilated::PortId; 5],
    /// `ready_o`, `result_o`, `flags_o`.
    outs: [crate::verilated::PortId; 3],
    now: [u64; 3],
}

impl VerilatedFpu {
    /// A fresh model of configuration `cfg`; `vcd` traces it.
    pub fn new(cfg: FpuConfig, vcd: Option<&Path>) -> Result<VerilatedFpu> {
        let lib = verilated_fpu_library(cfg, vcd.is_some())?;
        let mut m = lib.model();
        if let Some(p) = vcd {
            m.trace_to(p)?;
        }
        let outs = [m.port("ready_o")?, m.port("result_o")?, m.port("flags_o")?];
        Ok(VerilatedFpu {
            clk: m.port("clk")?,
            ins: [m.port("rst")?, m.port("start_i")?, m.port("op_i")?, m.port("a_i")?, m.port("b_i")?],
            now: outs.map(|p| m.get(p)),
            outs,
            m,
        })
    }
}

impl FpuPorts for VerilatedFpu {
    fn outputs(&mut self) -> (bool, u32, u8) {
        (self.now[0] != 0, self.now[1] as u32, self.now[2] as u8)
    }
    fn cycle(&mut self, rst: bool, start: bool, op: u8, a: u32, b: u32) {
        let v = [rst as u64, start as u64, op as u64, a as u64, b as u64];
        self.m.step(self.clk, &self.ins, &v, &self.outs, &mut self.now);
    }
    fn finish(&mut self) {
        self.m.finish_trace();
    }
}

/// Runs `sched` through the native Rust-HDL simulation of [`Fpu`] (of the
/// schedule's configuration), with the rules of [`Sequencer`]; optionally
/// writes a VCD of the whole run.
pub fn run_native(sched: &Schedule, vcd: Option<&Path>) -> Result<Log> {
    let mut p = NativeFpu::new(sched.fpu, vcd)?;
    Ok(drive(&mut p, sched))
}

/// Runs `sched` through the Verilated `fpu.v` in process, with the same
/// driver as the native model; optionally writes a VCD.
pub fn run_verilated(sched: &Schedule, vcd: Option<&Path>) -> Result<Log> {
    let mut p = VerilatedFpu::new(sched.fpu, vcd)?;
    Ok(drive(&mut p, sched))
}

/// Drives `sched` through `ports` with the rules of [`Sequencer`] (those of
/// the Verilog testbench `tb/fpu_tb.v`, cycle for cycle) and logs what the
/// FPU answers.
pub fn drive(ports: &mut dyn FpuPorts, sched: &Schedule) -> Log {
    let mut seq = Sequencer::new(sched);
    let mut events = Vec::new();
    // Reset as the testbench does: two cycles with rst, one without, then cycle 1.
    ports.cycle(true, false, 0, 0, 0);
    ports.cycle(true, false, 0, 0, 0);
    ports.cycle(false, false, 0, 0, 0);
    let (mut op_g, mut a_g, mut b_g) = (0u8, 0u32, 0u32);
    let (mut held_r, mut held_f) = (0u32, 0u8);
    let mut rst_prev = true;
    let mut start_prev = false;
    let (mut starts, mut readies) = (0u64, 0u64);
    let mut cycle = 0u64;
    loop {
        cycle += 1;
        let (ready, result, flags) = ports.outputs();
        if ready {
            readies += 1;
            events.push(Event::Ready { cycle, result, flags });
            held_r = result;
            held_f = flags;
        } else {
            if rst_prev {
                held_r = 0;
                held_f = 0;
            }
            if result != held_r || flags != held_f {
                events.push(Event::Hold { cycle, result, flags });
                held_r = result;
                held_f = flags;
            }
        }
        // The cycle after a start, the operand inputs become garbage (as the testbench).
        if start_prev {
            op_g ^= 0b101;
            a_g = !a_g;
            b_g = b_g.rotate_left(1) ^ 0x5A5A_5A5A;
        }
        let mut start = false;
        let mut rst = false;
        match seq.step(cycle, ready) {
            Action::Start(i) => {
                let is = sched.issues[i];
                start = true;
                op_g = is.op & 7;
                a_g = is.a;
                b_g = is.b;
                starts += 1;
            }
            Action::Reset(_) => rst = true,
            Action::Idle => {}
            Action::Timeout => {
                events.push(Event::Timeout { cycle });
                break;
            }
            Action::Done => break,
        }
        rst_prev = rst;
        start_prev = start;
        ports.cycle(rst, start, op_g, a_g, b_g);
    }
    events.push(Event::End { cycle, starts, readies });
    ports.finish();
    Log { events }
}

/// One problem the monitor found.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ProtocolError {
    /// Index of the issue concerned, if any.
    pub issue: Option<usize>,
    pub cycle: u64,
    pub what: String,
}

/// What the monitor concluded about a run.
#[derive(Clone, Debug, Default)]
pub struct Checked {
    /// Per issue: (result, flags) if it was delivered at its due cycle.
    pub results: Vec<Option<(u32, u8)>>,
    /// Start cycle per issue (replayed).
    pub starts: Vec<Option<u64>>,
    /// Issues a reset legitimately cancelled.
    pub cancelled: Vec<bool>,
    pub errors: Vec<ProtocolError>,
    /// Cycles the run took.
    pub cycles: u64,
}

/// The protocol monitor (see the module header).
pub fn check(sched: &Schedule, log: &Log) -> Checked {
    let n = sched.issues.len();
    let mut out = Checked { results: vec![None; n], starts: vec![None; n], cancelled: vec![false; n], ..Default::default() };
    let mut ready_at: HashMap<u64, (u32, u8)> = HashMap::new();
    let mut end = None;
    let mut timeout = None;
    for e in &log.events {
        match *e {
            Event::Ready { cycle, result, flags } => {
                ready_at.insert(cycle, (result, flags));
            }
            Event::Hold { cycle, result, flags } => out.errors.push(ProtocolError {
                issue: None,
                cycle,
                what: format!(
                    "result_o/flags_o changed to {result:08x}/{flags:02x} without ready_o (must hold until the next result; 0 after reset)"
                ),
            }),
            Event::Timeout { cycle } => timeout = Some(cycle),
            Event::End { cycle, .. } => end = Some(cycle),
        }
    }
    let Some(end) = end else {
        out.errors.push(ProtocolError { issue: None, cycle: 0, what: "log has no end line (run truncated)".into() });
        return out;
    };
    out.cycles = end;
    // Replay the driver on the observed ready pulses.
    let mut seq = Sequencer::new(sched);
    let mut due: HashMap<u64, usize> = HashMap::new();
    let mut outstanding: Vec<usize> = Vec::new();
    let mut busy = MulBusy::default();
    let mut replay_end = None;
    for cycle in 1..=end {
        let ready = ready_at.contains_key(&cycle);
        if let Some(i) = due.remove(&cycle) {
            outstanding.retain(|&j| j != i);
            match ready_at.get(&cycle) {
                Some(&r) => out.results[i] = Some(r),
                None => out.errors.push(ProtocolError {
                    issue: Some(i),
                    cycle,
                    what: format!(
                        "no ready_o in cycle {cycle} = start {} + latency {}",
                        out.starts[i].unwrap_or(0),
                        sched.latency(sched.issues[i].op)
                    ),
                }),
            }
        } else if ready {
            out.errors.push(ProtocolError {
                issue: None,
                cycle,
                what: format!("ready_o in cycle {cycle}, when no operation is due"),
            });
        }
        match seq.step(cycle, ready) {
            Action::Start(i) => {
                out.starts[i] = Some(cycle);
                if let Err(what) = busy.start(sched.fpu, i, &sched.issues[i], cycle) {
                    out.errors.push(ProtocolError { issue: Some(i), cycle, what: format!("schedule error: {what}") });
                }
                let d = cycle + sched.latency(sched.issues[i].op);
                if let Some(j) = due.insert(d, i) {
                    out.errors.push(ProtocolError {
                        issue: Some(i),
                        cycle,
                        what: format!("schedule error: issues {j} and {i} both due in cycle {d}"),
                    });
                }
                outstanding.push(i);
            }
            Action::Reset(i) => {
                if out.starts[i].is_none() {
                    out.starts[i] = Some(cycle);
                    let _ = busy.start(sched.fpu, i, &sched.issues[i], cycle);
                }
                for &j in &outstanding {
                    out.cancelled[j] = true;
                }
                outstanding.clear();
                due.clear();
            }
            Action::Idle => {}
            Action::Timeout | Action::Done => {
                replay_end = Some(cycle);
                break;
            }
        }
    }
    if let Some(t) = timeout {
        out.errors.push(ProtocolError { issue: None, cycle: t, what: "driver timed out waiting for ready_o".into() });
    }
    if replay_end != Some(end) {
        out.errors.push(ProtocolError {
            issue: None,
            cycle: end,
            what: format!("run ended in cycle {end} but the replayed driver ends in {replay_end:?} (harness mismatch)"),
        });
    }
    for (i, is) in sched.issues.iter().enumerate() {
        if is.is_op() && out.starts[i].is_none() {
            out.errors.push(ProtocolError { issue: Some(i), cycle: end, what: "never started".into() });
        }
    }
    for &i in &outstanding {
        if out.results[i].is_none() && !out.cancelled[i] {
            out.errors.push(ProtocolError { issue: Some(i), cycle: end, what: "no result by the end of the run".into() });
        }
    }
    out
}

/// Lint waivers for Verilator, each with its reason: the project's one
/// waiver file, `synth/lint.vlt`.
pub const VERILATOR_WAIVERS: &str = include_str!("../synth/lint.vlt");
/// The FPU testbench.
pub const FPU_TB: &str = include_str!("tb/fpu_tb.v");

/// The FPU testbench with the emitted `fpu.v` of configuration `cfg`.
pub fn fpu_bench(cfg: FpuConfig, trace: bool) -> Bench {
    let name = if cfg == FpuConfig::default() {
        "fpu_tb".to_string()
    } else {
        format!("fpu_tb-{}", cfg.tag())
    };
    Bench {
        name,
        top: "fpu_tb".into(),
        sources: vec![("fpu_tb.v".into(), FPU_TB.into()), ("fpu.v".into(), raytri_rtl::emit::fpu_verilog_of(cfg))],
        includes: verilog::includes(&[verilog::TB_FILES_VH]),
        verilator_config: vec![("lint.vlt".into(), VERILATOR_WAIVERS.into())],
        defines: vec![],
        trace,
    }
}

/// The FPU testbench of configuration `cfg` built for `sim` (cached).
pub fn build_fpu_bench(cfg: FpuConfig, sim: Simulator, trace: bool) -> Result<Compiled> {
    verilog::build(sim, &fpu_bench(cfg, trace))
}

/// Writes the vector file of `sched` to `path`.
pub fn write_vector_file(sched: &Schedule, path: &Path) -> Result<()> {
    if let Some(d) = path.parent() {
        std::fs::create_dir_all(d).with_context(|| format!("cannot create {}", d.display()))?;
    }
    let f = std::fs::File::create(path).with_context(|| format!("cannot create {}", path.display()))?;
    let mut w = std::io::BufWriter::new(f);
    sched.write_vectors(&mut w)?;
    w.flush()?;
    Ok(())
}

fn bench_args(vec_path: &Path, out_path: &Path, vcd: Option<&Path>) -> Vec<String> {
    let mut args = vec![format!("vectors={}", vec_path.display()), format!("out={}", out_path.display())];
    if let Some(v) = vcd {
        args.push(format!("vcd={}", v.display()));
    }
    args
}

fn read_log(bench: &Compiled, out_path: &Path) -> Result<Log> {
    let text = std::fs::read_to_string(out_path)
        .with_context(|| format!("{} bench wrote no log {}", bench.sim.name(), out_path.display()))?;
    Log::parse(&text)
}

/// Runs `bench` (built by [`build_fpu_bench`]) on an existing vector file;
/// the log goes to `out_path`, which is parsed and returned.
pub fn run_verilog_file(bench: &Compiled, vec_path: &Path, out_path: &Path, vcd: Option<&Path>) -> Result<Log> {
    let workdir = out_path.parent().unwrap_or(Path::new("."));
    let _ = std::fs::remove_file(out_path);
    bench.run(&bench_args(vec_path, out_path, vcd), workdir)?;
    read_log(bench, out_path)
}

/// A Verilog run started by [`spawn_verilog_file`].
pub struct PendingRun {
    child: std::process::Child,
    out_path: PathBuf,
}

/// Starts `bench` on an existing vector file without waiting (so the caller
/// can score the previous run meanwhile); finish with [`PendingRun::wait`].
pub fn spawn_verilog_file(bench: &Compiled, vec_path: &Path, out_path: &Path) -> Result<PendingRun> {
    let workdir = out_path.parent().unwrap_or(Path::new("."));
    let _ = std::fs::remove_file(out_path);
    let child = bench.spawn(&bench_args(vec_path, out_path, None), workdir)?;
    Ok(PendingRun { child, out_path: out_path.to_path_buf() })
}

impl PendingRun {
    /// Waits for the run and parses its log.
    pub fn wait(self, bench: &Compiled) -> Result<Log> {
        bench.wait(self.child)?;
        read_log(bench, &self.out_path)
    }
}

/// Runs `sched` through `bench` (built by [`build_fpu_bench`]): writes the
/// vector file under `workdir`, runs the simulator, parses its log.
pub fn run_verilog(bench: &Compiled, sched: &Schedule, workdir: &Path, vcd: Option<&Path>) -> Result<Log> {
    let vec_path = workdir.join("vectors.txt");
    write_vector_file(sched, &vec_path)?;
    run_verilog_file(bench, &vec_path, &workdir.join("log.txt"), vcd)
}

/// A directory for the files of one run, under `target/fpu-runs/`.
pub fn run_dir(name: &str) -> PathBuf {
    verilog::target_dir().join("fpu-runs").join(file_safe(name))
}

/// Runs `sched` on `backend`: native and Verilator in process through
/// [`drive`], Icarus through the file-based testbench `tb/fpu_tb.v`; `name`
/// names Icarus' run directory and `vcd` optionally requests a waveform
/// (Verilator: a traced build is made).
pub fn run(backend: Backend, sched: &Schedule, name: &str, vcd: Option<&Path>) -> Result<Log> {
    match (backend, backend.simulator()) {
        (Backend::Native, _) => run_native(sched, vcd),
        (Backend::Verilator, _) => run_verilated(sched, vcd),
        (_, Some(sim)) => {
            let bench = build_fpu_bench(sched.fpu, sim, vcd.is_some() && sim == Simulator::Verilator)?;
            run_verilog(&bench, sched, &sim_run_dir(name, sim), vcd)
        }
        _ => bail!("the FPU runs on a simulator (native, icarus, verilator), not on {backend}: its oracles are in golden/fpu_ref.rs"),
    }
}

/// Removes the run directory [`run`] used for `name` on `backend`, if any
/// (only a file-based simulator has one).
pub fn remove_run_dir(backend: Backend, name: &str) {
    if let (Backend::Icarus, Some(sim)) = (backend, backend.simulator()) {
        let _ = std::fs::remove_dir_all(sim_run_dir(name, sim));
    }
}

/// The run directory of [`run`] for `name` on the file-based simulator `sim`.
fn sim_run_dir(name: &str, sim: Simulator) -> PathBuf {
    run_dir(&format!("{name}-{}", sim.name()))
}

/// `name` with every character but letters, digits, `-`, `_` and `.` replaced by `-`.
pub fn file_safe(name: &str) -> String {
    name.chars().map(|c| if c.is_ascii_alphanumeric() || "-_.".contains(c) { c } else { '-' }).collect()
}
