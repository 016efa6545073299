//! The FPU's protocol monitor: the log of a run ([`Log`]: one format for
//! every simulator, the testbench's) and its check ([`check`]).
//!
//! - `r <cycle> <result> <flags>` — `ready_o` high in that cycle;
//! - `h <cycle> <result> <flags>` — `result_o`/`flags_o` changed without `ready_o`;
//! - `x <cycle>` — timeout waiting for a result; `e <cycle> <starts> <readies>` — end.
//!
//! [`check`] replays the sequencer (`fpu_stream::Sequencer`) on the logged
//! ready pulses to recover each start cycle, then requires exactly one
//! `ready_o` pulse per operation, in cycle start + L (L from the latency
//! table of the stream's FPU configuration, `FpuConfig::latency`), none
//! elsewhere, outputs held between results, cleared by reset, and no result
//! for operations a reset cancelled. It returns each operation's result and
//! flags for the scoreboard (`fpu_score.rs`).
use super::fpu_stream::{Action, FpuStream, MulBusy, Sequencer};
use anyhow::Result;
use std::collections::HashMap;
use std::fmt::Write as _;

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

/// One problem the monitor found.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct ProtocolError {
    /// Index of the step concerned, if any.
    pub step: Option<usize>,
    pub cycle: u64,
    pub what: String,
}

/// What the monitor concluded about a run.
#[derive(Clone, Debug, Default)]
pub struct Checked {
    /// Per step: (result, flags) if it was delivered at its due cycle.
    pub results: Vec<Option<(u32, u8)>>,
    /// Start cycle per step (replayed).
    pub starts: Vec<Option<u64>>,
    /// Steps a reset legitimately cancelled.
    pub cancelled: Vec<bool>,
    pub errors: Vec<ProtocolError>,
    /// Cycles the run took.
    pub cycles: u64,
}

/// The protocol monitor (see the module header).
pub fn check(stream: &FpuStream, log: &Log) -> Checked {
    let n = stream.steps.len();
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
                step: None,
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
        out.errors.push(ProtocolError { step: None, cycle: 0, what: "log has no end line (run truncated)".into() });
        return out;
    };
    out.cycles = end;
    // Replay the driver on the observed ready pulses.
    let mut seq = Sequencer::new(stream);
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
                    step: Some(i),
                    cycle,
                    what: format!(
                        "no ready_o in cycle {cycle} = start {} + latency {}",
                        out.starts[i].unwrap_or(0),
                        stream.latency(stream.steps[i].op)
                    ),
                }),
            }
        } else if ready {
            out.errors.push(ProtocolError {
                step: None,
                cycle,
                what: format!("ready_o in cycle {cycle}, when no operation is due"),
            });
        }
        match seq.step(cycle, ready) {
            Action::Start(i) => {
                out.starts[i] = Some(cycle);
                if let Err(what) = busy.start(stream.fpu, i, &stream.steps[i], cycle) {
                    out.errors.push(ProtocolError { step: Some(i), cycle, what: format!("stream error: {what}") });
                }
                let d = cycle + stream.latency(stream.steps[i].op);
                if let Some(j) = due.insert(d, i) {
                    out.errors.push(ProtocolError {
                        step: Some(i),
                        cycle,
                        what: format!("stream error: steps {j} and {i} both due in cycle {d}"),
                    });
                }
                outstanding.push(i);
            }
            Action::Reset(i) => {
                if out.starts[i].is_none() {
                    out.starts[i] = Some(cycle);
                    let _ = busy.start(stream.fpu, i, &stream.steps[i], cycle);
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
        out.errors.push(ProtocolError { step: None, cycle: t, what: "driver timed out waiting for ready_o".into() });
    }
    if replay_end != Some(end) {
        out.errors.push(ProtocolError {
            step: None,
            cycle: end,
            what: format!("run ended in cycle {end} but the replayed driver ends in {replay_end:?} (harness mismatch)"),
        });
    }
    for (i, st) in stream.steps.iter().enumerate() {
        if st.is_op() && out.starts[i].is_none() {
            out.errors.push(ProtocolError { step: Some(i), cycle: end, what: "never started".into() });
        }
    }
    for &i in &outstanding {
        if out.results[i].is_none() && !out.cancelled[i] {
            out.errors.push(ProtocolError { step: Some(i), cycle: end, what: "no result by the end of the run".into() });
        }
    }
    out
}
