//! The FPU harness' stimulus: an [`FpuStream`] is the operations (and
//! resets) fed to one FPU, in order, each [`FpuStep`] saying *when* it
//! starts ([`When`]); [`Sequencer`] holds the rules that turn the steps into
//! start cycles. (The test stimulus of the FPU on its own; the
//! accelerator's microcode schedule is `rtl/accel/schedule.rs`.)
//!
//! The same cycle-by-cycle rules drive the native and the Verilated model
//! (`fpu_driver.rs`), are written in Verilog in `tb/fpu_tb.v` (Icarus,
//! `fpu_bench.rs`) and are replayed by the monitor (`fpu_monitor.rs`), so
//! every simulator sees the same stimulus in the same cycles.
//! [`FpuStream::packed`] starts operations as early as the FPU's overlap
//! rules allow, [`FpuStream::check_legal`] checks a stream against them and
//! [`FpuStream::write_vectors`] writes the testbench's vector file.
use raytri_spec::config::FpuConfig;
use raytri_rtl::fpu::op;
use anyhow::{bail, Result};
use std::collections::HashMap;
use std::fmt::Write as _;
use std::io::Write;

/// Cycles the drivers wait for an outstanding result before giving up.
pub const TIMEOUT: u64 = 64;
/// Idle cycles after the last step, to catch late or spurious pulses.
pub const DRAIN: u64 = 24;

/// When an [`FpuStep`] happens.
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

/// One step of an [`FpuStream`]: an operation (or a reset) and when it happens.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct FpuStep {
    pub when: When,
    pub op: u8,
    pub a: u32,
    pub b: u32,
}

impl FpuStep {
    /// Whether it is an operation (not a reset).
    pub fn is_op(&self) -> bool {
        !matches!(self.when, When::Reset { .. })
    }
}

/// Documented latency of `op` on the FPU of `cfg` (cycles from start to `ready_o`).
pub fn latency(cfg: FpuConfig, op: u8) -> u64 {
    cfg.latency(op & 7) as u64
}

/// The stimulus of one FPU: its steps in order, and the FPU's
/// configuration (its latencies and overlap rules; the drivers build that
/// FPU).
#[derive(Clone, Debug, Default)]
pub struct FpuStream {
    pub steps: Vec<FpuStep>,
    pub fpu: FpuConfig,
}

impl FpuStream {
    /// Every case started by the simple protocol: when the previous result is ready.
    pub fn sequential(cases: &[(u8, u32, u32)]) -> Self {
        FpuStream {
            steps: cases.iter().map(|&(op, a, b)| FpuStep { when: When::AfterReady(0), op, a, b }).collect(),
            fpu: FpuConfig::default(),
        }
    }

    /// The same stream for the FPU of `cfg`. Only a stream whose
    /// timing does not depend on the latencies (`sequential`, or one that
    /// `check_legal` accepts for `cfg`) keeps its meaning.
    pub fn on(mut self, cfg: FpuConfig) -> Self {
        self.fpu = cfg;
        self
    }

    /// Latency of `op` on this stream's FPU.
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
        let mut steps = Vec::with_capacity(cases.len());
        let mut due: std::collections::HashSet<u64> = Default::default();
        let mut t: u64 = 0; // start cycle of the previous step (relative)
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
            let gap = if steps.is_empty() { 1 } else { (s - t) as u32 };
            steps.push(FpuStep { when: When::After(gap), op, a, b });
            t = s;
        }
        FpuStream { steps, fpu: cfg }
    }

    /// Appends another stream (for the same FPU).
    pub fn extend(&mut self, other: FpuStream) {
        self.steps.extend(other.steps);
    }

    /// Number of operations (resets excluded).
    pub fn ops(&self) -> usize {
        self.steps.iter().filter(|i| i.is_op()).count()
    }

    /// Checks the stream against the FPU's overlap rules, on the timeline
    /// the documented latencies give: no two results due in one cycle, two
    /// divisions at least `div_interval` apart, no start in the `busy`
    /// cycles after an operation (unless a reset came between), gaps in range.
    pub fn check_legal(&self) -> Result<()> {
        for (i, st) in self.steps.iter().enumerate() {
            match st.when {
                When::After(0) | When::Reset { after: 0, .. } | When::Reset { cycles: 0, .. } => {
                    bail!("step {i}: {:?} needs values >= 1", st.when)
                }
                _ => {}
            }
        }
        let nominal = nominal_timeline(self);
        let mut due: HashMap<u64, usize> = HashMap::new();
        let mut last_div: Option<(u64, usize)> = None;
        let mut busy = MulBusy::default();
        for (i, st) in self.steps.iter().enumerate() {
            let Some(s) = nominal.starts[i] else { continue };
            if let Err(e) = busy.start(self.fpu, i, st, s) {
                bail!("{e}");
            }
            if nominal.cancelled[i] {
                continue;
            }
            let d = s + self.latency(st.op);
            if let Some(j) = due.insert(d, i) {
                bail!("steps {j} and {i} would both be due in cycle {d}: rule (1) of the FPU header");
            }
            if st.op == op::DIV {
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
        for st in &self.steps {
            let (mode, gap) = match st.when {
                When::AfterReady(n) => (0, n),
                When::After(n) => (1, n),
                When::Reset { cycles, .. } => (2, cycles),
            };
            // A reset carries its delay in the `a` field.
            let a = if let When::Reset { after, .. } = st.when { after } else { st.a };
            line.clear();
            let _ = writeln!(line, "{mode} {gap:x} {:x} {a:08x} {:08x}", st.op, st.b);
            w.write_all(line.as_bytes())?;
        }
        Ok(())
    }
}

/// Rule (3) of the FPU header, for the iterative product and the blocking
/// divider: no operation starts in the `FpuConfig::busy` cycles after a
/// mul's (div's) start; a reset ends them.
#[derive(Default)]
pub(crate) struct MulBusy {
    /// The last cycle in which no operation may start, the busy step and
    /// its busy cycles.
    until: Option<(u64, usize, u32)>,
}

impl MulBusy {
    /// Step `i` (`st`) starts, or its reset begins, in cycle `cycle`.
    pub(crate) fn start(&mut self, cfg: FpuConfig, i: usize, st: &FpuStep, cycle: u64) -> Result<(), String> {
        if !st.is_op() {
            self.until = None;
            return Ok(());
        }
        if let Some((u, j, b)) = self.until {
            if cycle <= u {
                return Err(format!(
                    "step {i} starts {} cycles after step {j}, within its {b} busy cycles: rule (3) of the FPU header",
                    cycle + b as u64 - u,
                ));
            }
        }
        let b = cfg.busy(st.op & 7);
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
    /// Start the step with this index.
    Start(usize),
    /// Hold `rst` high (step index of the reset).
    Reset(usize),
    /// Gave up waiting for a result.
    Timeout,
    /// The stream is finished (after the drain).
    Done,
}

/// The driver's rules, cycle by cycle — the same as `tb/fpu_tb.v`'s: when
/// each step of a stream starts, given the `ready_o` pulses seen.
pub struct Sequencer<'a> {
    steps: &'a [FpuStep],
    next: usize,
    starts: u64,
    readies: u64,
    last_start: u64,
    wait_from: u64,
    idle: u64,
    rst_left: u64,
    rst_step: usize,
}

impl<'a> Sequencer<'a> {
    /// The rules for `s`, before its first cycle.
    pub fn new(s: &'a FpuStream) -> Self {
        Sequencer { steps: &s.steps, next: 0, starts: 0, readies: 0, last_start: 0, wait_from: 0, idle: 0, rst_left: 0, rst_step: 0 }
    }

    /// Cycle `cycle` (1, 2, …) with `ready` the value of `ready_o` in it:
    /// what the driver does for the rest of the cycle.
    pub fn step(&mut self, cycle: u64, ready: bool) -> Action {
        if ready {
            self.readies += 1;
        }
        if self.rst_left > 0 {
            self.rst_left -= 1;
            return Action::Reset(self.rst_step);
        }
        if let Some(st) = self.steps.get(self.next) {
            let idx = self.next;
            let start = match st.when {
                When::Reset { after, cycles } => {
                    if cycle - self.last_start < after as u64 {
                        return Action::Idle;
                    }
                    self.rst_left = cycles as u64 - 1;
                    self.rst_step = idx;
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

/// Start cycle of each step (None if never started; for a reset its first
/// cycle), and whether a reset cancelled it, on the timeline where every
/// operation is ready exactly at its documented latency.
struct Timeline {
    starts: Vec<Option<u64>>,
    cancelled: Vec<bool>,
}

fn nominal_timeline(s: &FpuStream) -> Timeline {
    let mut seq = Sequencer::new(s);
    let mut starts = vec![None; s.steps.len()];
    let mut cancelled = vec![false; s.steps.len()];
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
                due.entry(cycle + s.latency(s.steps[i].op)).or_default().push(i);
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
